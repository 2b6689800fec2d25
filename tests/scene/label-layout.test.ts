// Label placement on synthetic boxes (src/scene/label-layout.ts): labels never overlap each
// other, handle discs or occluded rectangles when there is room, stay inside the canvas, keep
// their preferred place when it is free, get a leader line when moved far, and the result is
// deterministic and stable from frame to frame. With segments (the picture's lines and arrows on
// screen): a label steps off the segments crossing its box when a free place exists nearby, an
// angle's label slides out through the angle's opening, a segment never pushes a label onto
// another one, and a label keeps last frame's place while no segment crosses it.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CANDIDATE_COUNT, LabelPlacer, LEADER_PX, lengthInBox, type LabelRequest, type LayoutEnv, type Placement } from '../../src/scene/labels/label-layout';

const label = (ax: number, ay: number, w = 60, h = 19, prev = -1): LabelRequest => ({ ax, ay, w, h, px: 8, py: -h - 6, onAnchor: false, prev, ux: 0, uy: 0, slide: false });
const env = (over: Partial<LayoutEnv> = {}): LayoutEnv => ({ width: 800, height: 600, margin: 2, discs: [], rects: [], segments: [], segmentCount: 0, ...over });

function place(reqs: LabelRequest[], e = env()): Placement[] {
  return new LabelPlacer().place(reqs, reqs.length, e, []).map((p) => ({ ...p }));
}

function overlap(a: { x: number; y: number }, ar: LabelRequest, b: { x: number; y: number }, br: LabelRequest): boolean {
  return a.x < b.x + br.w && b.x < a.x + ar.w && a.y < b.y + br.h && b.y < a.y + ar.h;
}

function discHit(p: { x: number; y: number }, r: LabelRequest, cx: number, cy: number, rad: number): boolean {
  const dx = Math.max(p.x - cx, 0, cx - (p.x + r.w));
  const dy = Math.max(p.y - cy, 0, cy - (p.y + r.h));
  return dx * dx + dy * dy < rad * rad;
}

function inside(p: { x: number; y: number }, r: LabelRequest, e: LayoutEnv): boolean {
  return p.x >= e.margin && p.y >= e.margin && p.x + r.w <= e.width - e.margin && p.y + r.h <= e.height - e.margin;
}

describe('LabelPlacer', () => {
  it('keeps a lone label at its preferred place, with no leader', () => {
    const [p] = place([label(100, 100)]);
    expect(p).toEqual({ x: 108, y: 100 - 19 - 6, candidate: 0, leader: false, crowded: false });
  });

  it('moves the second of two labels at the same anchor, and never onto the first', () => {
    const reqs = [label(300, 300), label(300, 300)];
    const [a, b] = place(reqs);
    expect(a.candidate).toBe(0);
    expect(b.candidate).toBeGreaterThan(0);
    expect(overlap(a, reqs[0], b, reqs[1])).toBe(false);
    expect(b.crowded).toBe(false);
  });

  it('six labels at one point (ray-polyhedron\'s preset) all find room, the far ones with a leader', () => {
    const reqs = Array.from({ length: 6 }, () => label(400, 300, 110, 19));
    const ps = place(reqs);
    for (let i = 0; i < ps.length; i++) {
      for (let j = i + 1; j < ps.length; j++) expect(overlap(ps[i], reqs[i], ps[j], reqs[j])).toBe(false);
      const dx = Math.max(ps[i].x - 400, 0, 400 - (ps[i].x + reqs[i].w));
      const dy = Math.max(ps[i].y - 300, 0, 300 - (ps[i].y + reqs[i].h));
      expect(ps[i].leader).toBe(Math.hypot(dx, dy) > LEADER_PX);
    }
    expect(ps.some((p) => p.leader)).toBe(true);
  });

  it('keeps clear of handle discs, its own anchor included', () => {
    const e = env({ discs: [100, 100, 11, 170, 92, 11] });
    const reqs = [label(100, 100, 60, 19)];
    const [p] = place(reqs, e);
    expect(discHit(p, reqs[0], 100, 100, 11)).toBe(false);
    expect(discHit(p, reqs[0], 170, 92, 11)).toBe(false);
  });

  it('keeps out of occluded rectangles (a toolbar along the top)', () => {
    const e = env({ rects: [0, 0, 800, 50] });
    const reqs = [label(200, 55)];
    const [p] = place(reqs, e);
    expect(p.y).toBeGreaterThanOrEqual(50);
  });

  it('shifts a label at the canvas edge inward instead of clipping it', () => {
    const e = env();
    const reqs = [label(795, 8, 120, 19), label(3, 598, 120, 19)];
    const ps = place(reqs, e);
    ps.forEach((p, i) => expect(inside(p, reqs[i], e)).toBe(true));
  });

  it('a centred label stays on its anchor when free', () => {
    const r: LabelRequest = { ax: 200, ay: 200, w: 40, h: 19, px: -20, py: -9.5, onAnchor: true, prev: -1, ux: 0, uy: 0, slide: false };
    expect(place([r])[0]).toMatchObject({ x: 180, y: 190.5, candidate: 0 });
  });

  it('keeps last frame\'s place while it stays free, and goes home when home is free again', () => {
    const blocker = label(300, 300);
    const moved = label(300, 300);
    const [, first] = place([blocker, moved]);
    expect(first.candidate).toBeGreaterThan(0);
    // The blocker moves a little: the second label stays where it was (relative to its anchor).
    const next = place([label(303, 301), label(300, 300, 60, 19, first.candidate)]);
    expect(next[1].candidate).toBe(first.candidate);
    expect(next[1].x).toBe(first.x);
    // The blocker goes away: home again.
    expect(place([label(300, 300, 60, 19, first.candidate)])[0].candidate).toBe(0);
  });

  it('is deterministic, and stable when nothing moved', () => {
    const reqs = [label(400, 300, 90), label(405, 305, 70), label(395, 298, 110), label(410, 290, 40)];
    const a = place(reqs);
    expect(place(reqs)).toEqual(a);
    const again = place(reqs.map((r, i) => ({ ...r, prev: a[i].candidate })));
    expect(again).toEqual(a);
  });

  it('reuses its output objects between frames', () => {
    const placer = new LabelPlacer();
    const out: Placement[] = [];
    placer.place([label(10, 10)], 1, env(), out);
    const first = out[0];
    placer.place([label(50, 50)], 1, env(), out);
    expect(out[0]).toBe(first);
    expect(out[0].x).toBe(58);
  });

  it('property: up to 12 labels anywhere on an 800×600 canvas never overlap each other, the discs or the canvas edge', () => {
    const anchor = fc.record({ x: fc.integer({ min: 0, max: 800 }), y: fc.integer({ min: 0, max: 600 }), w: fc.integer({ min: 12, max: 160 }) });
    fc.assert(
      fc.property(fc.array(anchor, { minLength: 1, maxLength: 12 }), fc.array(fc.tuple(fc.integer({ min: 0, max: 800 }), fc.integer({ min: 0, max: 600 })), { maxLength: 4 }), (as, ds) => {
        const e = env({ discs: ds.flatMap(([x, y]) => [x, y, 11]) });
        const reqs = as.map((a) => label(a.x, a.y, a.w, 19));
        const ps = place(reqs, e);
        for (let i = 0; i < ps.length; i++) {
          expect(ps[i].crowded).toBe(false);
          expect(inside(ps[i], reqs[i], e)).toBe(true);
          for (const [x, y] of ds) expect(discHit(ps[i], reqs[i], x, y, 11)).toBe(false);
          for (let j = 0; j < i; j++) expect(overlap(ps[i], reqs[i], ps[j], reqs[j])).toBe(false);
          expect(ps[i].candidate).toBeLessThan(CANDIDATE_COUNT);
        }
      }),
      { seed: 7, numRuns: 300 },
    );
  });

  it('when nothing is free, takes the least overlapping place and says so', () => {
    // A canvas barely larger than one label: the second one cannot avoid the first.
    const e = env({ width: 70, height: 26 });
    const centred = (ax: number): LabelRequest => ({ ax, ay: 13, w: 60, h: 19, px: -30, py: -9.5, onAnchor: true, prev: -1, ux: 0, uy: 0, slide: false });
    const reqs = [centred(35), centred(40)];
    const ps = place(reqs, e);
    expect(ps[0].crowded).toBe(false);
    expect(ps[1].crowded).toBe(true);
    ps.forEach((p, i) => expect(inside(p, reqs[i], e)).toBe(true));
  });
});

/** Flat (x0, y0, x1, y1, weight) segments for a LayoutEnv. */
const segs = (...list: [number, number, number, number][]): Pick<LayoutEnv, 'segments' | 'segmentCount'> => ({
  segments: list.flatMap(([x0, y0, x1, y1]) => [x0, y0, x1, y1, 1]),
  segmentCount: list.length,
});

/** How much of the segments runs inside the placed box of r (px). */
function crossing(p: { x: number; y: number }, r: LabelRequest, e: LayoutEnv): number {
  let len = 0;
  for (let j = 0; j < e.segmentCount * 5; j += 5) len += lengthInBox(e.segments[j], e.segments[j + 1], e.segments[j + 2], e.segments[j + 3], p.x, p.y, r.w, r.h);
  return len;
}

describe('lengthInBox', () => {
  it('is the length of the part of a segment inside a box', () => {
    expect(lengthInBox(0, 5, 20, 5, 5, 0, 10, 10)).toBeCloseTo(10, 12); // straight through
    expect(lengthInBox(6, 5, 8, 5, 5, 0, 10, 10)).toBeCloseTo(2, 12); // wholly inside
    expect(lengthInBox(0, 0, 20, 20, 5, 5, 10, 10)).toBeCloseTo(10 * Math.SQRT2, 12); // the diagonal
    expect(lengthInBox(0, 20, 20, 20, 5, 5, 10, 10)).toBe(0); // below
    expect(lengthInBox(0, 0, 4, 4, 5, 5, 10, 10)).toBe(0); // stops short
    expect(lengthInBox(7, -5, 7, 30, 5, 5, 10, 10)).toBeCloseTo(10, 12); // vertical
  });

  it('property: agrees with sampling the segment', () => {
    const n = fc.integer({ min: -50, max: 150 });
    fc.assert(
      fc.property(n, n, n, n, fc.integer({ min: 0, max: 80 }), fc.integer({ min: 0, max: 80 }), fc.integer({ min: 1, max: 60 }), fc.integer({ min: 1, max: 40 }), (x0, y0, x1, y1, bx, by, w, h) => {
        const steps = 4000;
        let inside = 0;
        for (let i = 0; i < steps; i++) {
          const t = (i + 0.5) / steps;
          const x = x0 + (x1 - x0) * t;
          const y = y0 + (y1 - y0) * t;
          if (x >= bx && x <= bx + w && y >= by && y <= by + h) inside++;
        }
        const len = Math.hypot(x1 - x0, y1 - y0);
        expect(lengthInBox(x0, y0, x1, y1, bx, by, w, h)).toBeCloseTo((inside / steps) * len, 0);
      }),
      { seed: 3, numRuns: 300 },
    );
  });
});

describe('LabelPlacer with segments', () => {
  it('no segment near: the preferred place, as without segments', () => {
    const e = env(segs([0, 500, 800, 500]));
    expect(place([label(100, 100)], e)[0]).toEqual(place([label(100, 100)])[0]);
  });

  it('a line through the preferred box: the label steps aside, close to its anchor, off the line', () => {
    // A line from the anchor up and to the right, through the preferred box (up and to the right).
    const e = env(segs([100, 100, 300, -100]));
    const reqs = [label(100, 100)];
    const [p] = place(reqs, e);
    expect(p.candidate).toBeGreaterThan(0);
    expect(crossing(p, reqs[0], e)).toBe(0);
    expect(p.leader).toBe(false);
    expect(p.crowded).toBe(false);
  });

  it('an arrow through its tip and a line across: still off both', () => {
    // The arrow comes in from the lower left to the anchor; a dashed line runs across it.
    const e = env(segs([20, 180, 100, 100], [0, 90, 800, 90], [0, 110, 800, 110]));
    const reqs = [label(100, 100, 70, 15)];
    const [p] = place(reqs, e);
    expect(crossing(p, reqs[0], e)).toBe(0);
    expect(p.crowded).toBe(false);
  });

  it('an angle\'s label slides out through the opening, clear of both sides', () => {
    // The vertex at (200, 400); sides to the right and up-right at 40°; the anchor on the bisector.
    const vx = 200;
    const vy = 400;
    const side = (deg: number): [number, number, number, number] => [vx, vy, vx + 400 * Math.cos((deg * Math.PI) / 180), vy - 400 * Math.sin((deg * Math.PI) / 180)];
    const e = env(segs(side(0), side(40)));
    const bis = (20 * Math.PI) / 180;
    const [ux, uy] = [Math.cos(bis), -Math.sin(bis)];
    const ax = vx + 60 * ux;
    const ay = vy + 60 * uy;
    const w = 130;
    const h = 15;
    const r: LabelRequest = { ax, ay, w, h, px: -w / 2, py: -h / 2, onAnchor: true, prev: -1, ux, uy, slide: true };
    const [p] = place([r], e);
    expect(crossing(p, r, e)).toBe(0);
    // Every corner of the box inside the opening: between the two sides, ahead of the vertex.
    for (const [x, y] of [[p.x, p.y], [p.x + w, p.y], [p.x, p.y + h], [p.x + w, p.y + h]]) {
      const angle = (Math.atan2(vy - y, x - vx) * 180) / Math.PI;
      expect(angle).toBeGreaterThan(0);
      expect(angle).toBeLessThan(40);
    }
    // Centred on its anchor, the same box would lie across the lower side.
    expect(crossing({ x: ax - w / 2, y: ay - h / 2 }, r, e)).toBeGreaterThan(0);
  });

  it('a segment never pushes a label onto another label', () => {
    // Two labels at one anchor, in a canvas so narrow that only two places exist side by side,
    // and a line through the second one's only other place.
    const e = env({ width: 140, height: 60, ...segs([0, 30, 140, 30]) });
    const centred = (ax: number): LabelRequest => ({ ax, ay: 30, w: 60, h: 19, px: -30, py: -9.5, onAnchor: true, prev: -1, ux: 0, uy: 0, slide: false });
    const reqs = [centred(40), centred(100)];
    const ps = place(reqs, e);
    expect(overlap(ps[0], reqs[0], ps[1], reqs[1])).toBe(false);
    expect(ps.every((p) => !p.crowded)).toBe(true);
  });

  it('keeps last frame\'s place while no segment crosses it, and leaves it when one does', () => {
    const blocker = [100, 100, 300, -100] as [number, number, number, number];
    const first = place([label(100, 100)], env(segs(blocker)))[0];
    expect(first.candidate).toBeGreaterThan(0);
    // The line turns a little: last frame's place is still free, the label stays.
    const turned = [100, 100, 300, -110] as [number, number, number, number];
    const again = place([label(100, 100, 60, 19, first.candidate)], env(segs(turned)))[0];
    expect(again.candidate).toBe(first.candidate);
    // A line through last frame's place: the label moves, and off every line.
    const through = [first.x - 5, first.y + 10, first.x + 70, first.y + 10] as [number, number, number, number];
    const e = env(segs(turned, through));
    const moved = place([label(100, 100, 60, 19, first.candidate)], e)[0];
    expect(moved.candidate).not.toBe(first.candidate);
    expect(crossing(moved, label(100, 100), e)).toBe(0);
  });

  it('property: with up to 8 random segments, labels still never overlap each other, the discs or the canvas edge', () => {
    const anchor = fc.record({ x: fc.integer({ min: 0, max: 800 }), y: fc.integer({ min: 0, max: 600 }), w: fc.integer({ min: 12, max: 160 }) });
    const seg = fc.tuple(fc.integer({ min: -100, max: 900 }), fc.integer({ min: -100, max: 700 }), fc.integer({ min: -100, max: 900 }), fc.integer({ min: -100, max: 700 }));
    fc.assert(
      fc.property(fc.array(anchor, { minLength: 1, maxLength: 10 }), fc.array(seg, { maxLength: 8 }), fc.array(fc.tuple(fc.integer({ min: 0, max: 800 }), fc.integer({ min: 0, max: 600 })), { maxLength: 4 }), (as, ss, ds) => {
        const e = env({ discs: ds.flatMap(([x, y]) => [x, y, 11]), ...segs(...ss) });
        const reqs = as.map((a) => label(a.x, a.y, a.w, 19));
        const ps = place(reqs, e);
        for (let i = 0; i < ps.length; i++) {
          expect(ps[i].crowded).toBe(false);
          expect(inside(ps[i], reqs[i], e)).toBe(true);
          for (const [x, y] of ds) expect(discHit(ps[i], reqs[i], x, y, 11)).toBe(false);
          for (let j = 0; j < i; j++) expect(overlap(ps[i], reqs[i], ps[j], reqs[j])).toBe(false);
        }
      }),
      { seed: 11, numRuns: 200 },
    );
  });
});
