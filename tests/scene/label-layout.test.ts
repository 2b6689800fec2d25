// Label placement on synthetic boxes (src/scene/label-layout.ts): labels never overlap each
// other, handle discs or occluded rectangles when there is room, stay inside the canvas, keep
// their preferred place when it is free, get a leader line when moved far, and the result is
// deterministic and stable from frame to frame.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { CANDIDATE_COUNT, LabelPlacer, LEADER_PX, type LabelRequest, type LayoutEnv, type Placement } from '../../src/scene/label-layout';

const label = (ax: number, ay: number, w = 60, h = 19, prev = -1): LabelRequest => ({ ax, ay, w, h, px: 8, py: -h - 6, onAnchor: false, prev });
const env = (over: Partial<LayoutEnv> = {}): LayoutEnv => ({ width: 800, height: 600, margin: 2, discs: [], rects: [], ...over });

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
    const r: LabelRequest = { ax: 200, ay: 200, w: 40, h: 19, px: -20, py: -9.5, onAnchor: true, prev: -1 };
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
    const centred = (ax: number): LabelRequest => ({ ax, ay: 13, w: 60, h: 19, px: -30, py: -9.5, onAnchor: true, prev: -1 });
    const reqs = [centred(35), centred(40)];
    const ps = place(reqs, e);
    expect(ps[0].crowded).toBe(false);
    expect(ps[1].crowded).toBe(true);
    ps.forEach((p, i) => expect(inside(p, reqs[i], e)).toBe(true));
  });
});
