/**
 * Label placement in screen space (pure, no three.js: tested in Node). Every frame the label
 * cache hands over each label's anchor and box size in CSS pixels (y down), and the demo's drawn
 * segments projected to the screen; this module picks a box for each label so that no two boxes
 * overlap, none covers a handle disc or an occluded rectangle (toolbar, help box, the inset
 * view), all stay inside the canvas, and — where there is room — none lies across the lines and
 * arrows of the picture.
 *
 * Greedy, in the order given (the caller sorts by priority): for each label, candidate boxes
 * around its anchor are tried — first its preferred box (e.g. up and to the right of a point),
 * then eight positions close to the anchor, then rings further out (these get a leader line back
 * to the anchor). A label that names an opening (an angle's) also has boxes sliding outward along
 * its direction, which it prefers to any ring. Each candidate is shifted inward to fit the canvas
 * before it is tested.
 *
 * A candidate's cost has two tiers. Hard: its overlap with the boxes placed so far, the discs, the
 * rectangles and its own anchor — a candidate with any is taken only when every candidate has
 * some (the least overlapping, then). Soft: the length of each segment inside the box (weighted:
 * a faint or dashed helper line counts less than an arrow), plus a penalty growing with the
 * distance from the preferred box, so a label steps a little aside from a line rather than far
 * out on a leader to dodge a corner of one. The preferred box wins when it is free of both; else
 * the candidate chosen in the previous frame is kept while it is free of both (a label does not
 * hop between positions as things move nearby); else the cheapest candidate wins — unless none is
 * free, and last frame's costs hardly more: then it stays.
 *
 * Cost: usually one or two candidates are tested; in the crowded case at most
 * {@link CANDIDATE_COUNT} × (labels + discs + rectangles + segments) tests per label, each a few
 * comparisons (segments far from a box are rejected by their bounding box before clipping).
 */

/** One label to place. Positions in CSS px, canvas coordinates, y down. */
export interface LabelRequest {
  /** The anchor: the point the label names. */
  ax: number;
  ay: number;
  /** The label's box size. */
  w: number;
  h: number;
  /** The preferred box's top-left corner relative to the anchor. */
  px: number;
  py: number;
  /** The preferred box is centred on its anchor on purpose (text alone at a point): the anchor is not avoided. */
  onAnchor: boolean;
  /** The candidate chosen in the previous frame (−1: none). */
  prev: number;
  /**
   * The label's outward direction on screen (unit; 0, 0 for none): with `slide`, boxes along it
   * are tried before the rings (an angle's label moves out through the angle's opening).
   */
  ux: number;
  uy: number;
  slide: boolean;
}

/** Where a label went. */
export interface Placement {
  /** Top-left corner of the box (CSS px, canvas coordinates). */
  x: number;
  y: number;
  /** The candidate taken (0 = preferred); store it as the next frame's {@link LabelRequest.prev}. */
  candidate: number;
  /** The box is far from its anchor: draw a line from the anchor to it. */
  leader: boolean;
  /** No free candidate was found: the box overlaps something (as little as possible). */
  crowded: boolean;
}

/** What labels must avoid, and where they must stay. */
export interface LayoutEnv {
  /** The canvas size (CSS px); boxes stay `margin` px inside it. */
  width: number;
  height: number;
  margin: number;
  /** Handle discs as flat (x, y, radius) triples. */
  discs: readonly number[];
  /** Occluded rectangles as flat (x, y, w, h) quadruples. */
  rects: readonly number[];
  /**
   * The picture's segments to keep labels off, as flat (x0, y0, x1, y1, weight) quintuples (weight
   * 1 for an arrow or a solid line, less for a faint helper); {@link segmentCount} of them are read.
   */
  segments: ArrayLike<number>;
  segmentCount: number;
}

/** Distance (px) from the anchor to the nearest candidates: clears a highlighted handle (radius ≈ 10.4 px). */
export const NEAR_PX = 12;
/** A box further than this from its anchor gets a leader line. */
export const LEADER_PX = 20;
/** A non-centred label keeps its own anchor point this clear (px). */
const ANCHOR_CLEAR_PX = 4;
/** Segments count inside a box grown by this much (px): half a line's width and a little air. */
const SEGMENT_PAD_PX = 2;
/** Soft cost of one px of a (weight 1) segment inside a box, in px of distance a label would rather move. */
const SEGMENT_COST = 4;
/** Any hard overlap outweighs every soft cost. */
const HARD = 1e6;
/** Where no box is free, a label keeps last frame's unless another costs this much less (px of distance). */
const KEEP_MARGIN = 30;
/** Along its outward direction a label slides out this cheaply (a share of the distance). */
const SLIDE_SHARE = 0.5;
/** A sliding label leaves its direction (for a ring box) only to save this much. */
const OFF_DIRECTION = 60;
/** Distances (px from the anchor) of the boxes sliding outward. */
const SLIDES = [0, 12, 24, 40, 64, 100, 150];

/** Rings of candidates: distance from the anchor (px) and number of directions. */
const RINGS: readonly (readonly [number, number])[] = [[NEAR_PX, 8], [24, 8], [40, 16], [64, 16], [100, 16], [150, 16], [220, 16]];
/** Directions of an 8-ring, most pleasing first (degrees, y down: −45 is up and to the right). */
const ORDER_8 = [-45, 0, -135, 180, 45, 135, -90, 90];
/** A 16-ring adds the directions between those of the 8-ring. */
const ORDER_16 = [...ORDER_8, -22.5, -67.5, -112.5, -157.5, 22.5, 67.5, 112.5, 157.5];

/** Flat (distance, cos, sin) per candidate after the preferred one. */
const TABLE: number[] = [];
for (const [d, n] of RINGS) {
  for (const deg of n === 8 ? ORDER_8 : ORDER_16) {
    const a = (deg * Math.PI) / 180;
    TABLE.push(d, Math.cos(a), Math.sin(a));
  }
}
/** Index of the first ring candidate's successor: the sliding boxes follow the rings. */
const FIRST_SLIDE = 1 + TABLE.length / 3;
/** Candidates per label: the preferred box, every ring position and every sliding box. */
export const CANDIDATE_COUNT = FIRST_SLIDE + SLIDES.length;

/**
 * The order candidates are tried in and the soft penalty of each, for a label that does not
 * slide and one that does: sorted by penalty (ties keep the table's order, the rings' most
 * pleasing directions first), so a scan can stop once no later candidate can win.
 */
interface ScanOrder {
  readonly order: readonly number[];
  /** Penalty by candidate index (Infinity: not tried). */
  readonly penalty: readonly number[];
}

function scanOrder(slide: boolean): ScanOrder {
  const penalty: number[] = [0];
  for (let k = 1; k < FIRST_SLIDE; k++) penalty.push(TABLE[(k - 1) * 3] + (slide ? OFF_DIRECTION : 0));
  for (const d of SLIDES) penalty.push(slide ? SLIDE_SHARE * d : Infinity);
  const order = penalty.map((_, k) => k).filter((k) => k > 0 && penalty[k] < Infinity);
  order.sort((a, b) => penalty[a] - penalty[b] || a - b);
  return { order, penalty };
}

const PLAIN = scanOrder(false);
const SLIDING = scanOrder(true);

/**
 * The top-left corner of a `w × h` box in direction (ux, uy) (unit) at distance d from the anchor
 * (ax, ay), into `out`. Aligned the way map labels are: a box to the right of the anchor starts
 * at ax + d·ux, one above ends at ay + d·uy, and in between the box slides from centred to
 * aligned, so its nearest point stays about d from the anchor.
 */
export function alignedBox(ax: number, ay: number, w: number, h: number, ux: number, uy: number, d: number, out: { x: number; y: number }): void {
  const fx = Math.max(-1, Math.min(1, ux * 1.5));
  const fy = Math.max(-1, Math.min(1, uy * 1.5));
  out.x = ax + ux * d + ((fx - 1) * w) / 2;
  out.y = ay + uy * d + ((fy - 1) * h) / 2;
}

/** The top-left corner of candidate `k` of `r` (before fitting it into the canvas), into `out`. */
export function candidateBox(r: LabelRequest, k: number, out: { x: number; y: number }): void {
  if (k === 0) {
    out.x = r.ax + r.px;
    out.y = r.ay + r.py;
    return;
  }
  if (k >= FIRST_SLIDE) {
    alignedBox(r.ax, r.ay, r.w, r.h, r.ux, r.uy, SLIDES[k - FIRST_SLIDE], out);
    return;
  }
  const i = (k - 1) * 3;
  alignedBox(r.ax, r.ay, r.w, r.h, TABLE[i + 1], TABLE[i + 2], TABLE[i], out);
}

/** The distance from (x, y) to the box (bx, by, w, h); 0 inside. */
function distanceToBox(x: number, y: number, bx: number, by: number, w: number, h: number): number {
  const dx = Math.max(bx - x, 0, x - (bx + w));
  const dy = Math.max(by - y, 0, y - (by + h));
  return Math.sqrt(dx * dx + dy * dy);
}

/** Overlap area of two boxes (0 when apart or touching). */
function overlapArea(ax: number, ay: number, aw: number, ah: number, bx: number, by: number, bw: number, bh: number): number {
  const ox = Math.min(ax + aw, bx + bw) - Math.max(ax, bx);
  const oy = Math.min(ay + ah, by + bh) - Math.max(ay, by);
  return ox > 0 && oy > 0 ? ox * oy : 0;
}

/**
 * The length of the segment (x0, y0)–(x1, y1) inside the box [bx, bx + w] × [by, by + h]
 * (Liang–Barsky clipping); 0 when it misses the box.
 */
export function lengthInBox(x0: number, y0: number, x1: number, y1: number, bx: number, by: number, w: number, h: number): number {
  const dx = x1 - x0;
  const dy = y1 - y0;
  let t0 = 0;
  let t1 = 1;
  // Each box side in turn: p < 0 where the segment enters, p > 0 where it leaves.
  for (let side = 0; side < 4; side++) {
    const p = side === 0 ? -dx : side === 1 ? dx : side === 2 ? -dy : dy;
    const q = side === 0 ? x0 - bx : side === 1 ? bx + w - x0 : side === 2 ? y0 - by : by + h - y0;
    if (p === 0) {
      if (q < 0) return 0;
      continue;
    }
    const t = q / p;
    if (p < 0) {
      if (t > t1) return 0;
      if (t > t0) t0 = t;
    } else {
      if (t < t0) return 0;
      if (t < t1) t1 = t;
    }
  }
  return (t1 - t0) * Math.sqrt(dx * dx + dy * dy);
}

/**
 * Places labels greedily; reuses the objects of `out` (grown as needed) and returns it.
 * Deterministic: the same requests and environment give the same placements.
 */
export class LabelPlacer {
  /** Boxes placed so far in this run (flat x, y, w, h). */
  private readonly placed: number[] = [];
  private readonly box = { x: 0, y: 0 };
  /** The hard overlap of the candidate last costed. */
  private hard = 0;

  place(requests: readonly LabelRequest[], count: number, env: LayoutEnv, out: Placement[]): Placement[] {
    const placed = this.placed;
    placed.length = 0;
    while (out.length < count) out.push({ x: 0, y: 0, candidate: 0, leader: false, crowded: false });
    for (let i = 0; i < count; i++) {
      const r = requests[i];
      const p = out[i];
      const best = this.choose(r, env);
      this.cost(r, best, env);
      const crowded = this.hard > 0;
      this.fitted(r, best, env);
      p.x = this.box.x;
      p.y = this.box.y;
      p.candidate = best;
      p.crowded = crowded;
      p.leader = distanceToBox(r.ax, r.ay, p.x, p.y, r.w, r.h) > LEADER_PX;
      placed.push(p.x, p.y, r.w, r.h);
    }
    return out;
  }

  /** The candidate label `r` takes (see the module comment for the rule). */
  private choose(r: LabelRequest, env: LayoutEnv): number {
    const scan = r.slide && (r.ux !== 0 || r.uy !== 0) ? SLIDING : PLAIN;
    const { order, penalty } = scan;
    const c0 = this.cost(r, 0, env);
    if (c0 === 0) return 0;
    const prev = r.prev > 0 && r.prev < CANDIDATE_COUNT && penalty[r.prev] < Infinity ? r.prev : -1;
    let prevCost = Infinity;
    if (prev > 0) {
      prevCost = this.cost(r, prev, env);
      if (prevCost === 0) return prev;
      prevCost += penalty[prev];
    }
    // The preferred box wins ties: crowded everywhere, a label stays home.
    let best = 0;
    let bestCost = c0;
    let bestFree = false;
    for (let j = 0; j < order.length; j++) {
      const k = order[j];
      if (bestCost <= penalty[k]) break; // no later candidate can cost less
      const c = this.cost(r, k, env, bestCost - penalty[k]);
      if (c + penalty[k] < bestCost) {
        bestCost = c + penalty[k];
        best = k;
        bestFree = c === 0;
      }
    }
    // Where no box is free of everything, last frame's stays unless another is clearly better.
    return !bestFree && prev > 0 && prevCost < HARD && prevCost <= bestCost + KEEP_MARGIN ? prev : best;
  }

  /** Candidate `k` shifted inward to fit the canvas, into this.box. */
  private fitted(r: LabelRequest, k: number, env: LayoutEnv): void {
    const b = this.box;
    candidateBox(r, k, b);
    const m = env.margin;
    b.x = Math.max(m, Math.min(env.width - m - r.w, b.x));
    b.y = Math.max(m, Math.min(env.height - m - r.h, b.y));
  }

  /**
   * How much candidate `k` collides: 0 when free, else {@link HARD} × the hard overlap (with the
   * boxes placed so far, the discs as their bounding squares, the occluded rectangles and its own
   * anchor; also left in this.hard) plus the soft cost of the segments inside it. Counting stops
   * once the cost reaches `limit` (the candidate cannot win then): the value returned is at least
   * `limit`, but not the whole cost.
   */
  private cost(r: LabelRequest, k: number, env: LayoutEnv, limit = Infinity): number {
    this.fitted(r, k, env);
    const { x, y } = this.box;
    const { w, h } = r;
    let hard = 0;
    const placed = this.placed;
    for (let j = 0; j < placed.length; j += 4) {
      hard += overlapArea(x, y, w, h, placed[j], placed[j + 1], placed[j + 2], placed[j + 3]);
    }
    const discs = env.discs;
    for (let j = 0; j < discs.length; j += 3) {
      const cx = discs[j];
      const cy = discs[j + 1];
      const rad = discs[j + 2];
      if (distanceToBox(cx, cy, x, y, w, h) < rad) hard += overlapArea(x, y, w, h, cx - rad, cy - rad, 2 * rad, 2 * rad) || 1;
    }
    const rects = env.rects;
    for (let j = 0; j < rects.length; j += 4) hard += overlapArea(x, y, w, h, rects[j], rects[j + 1], rects[j + 2], rects[j + 3]);
    if (!r.onAnchor && distanceToBox(r.ax, r.ay, x, y, w, h) < ANCHOR_CLEAR_PX) hard += 4 * ANCHOR_CLEAR_PX * ANCHOR_CLEAR_PX;
    this.hard = hard;
    const base = hard * HARD;
    if (base >= limit) return base;
    const softLimit = (limit - base) / SEGMENT_COST;
    let soft = 0;
    const s = env.segments;
    const x0 = x - SEGMENT_PAD_PX;
    const y0 = y - SEGMENT_PAD_PX;
    const x1 = x + w + SEGMENT_PAD_PX;
    const y1 = y + h + SEGMENT_PAD_PX;
    for (let j = 0, n = env.segmentCount * 5; j < n; j += 5) {
      const ax = s[j];
      const ay = s[j + 1];
      const bx = s[j + 2];
      const by = s[j + 3];
      // Most segments are nowhere near the box: their bounding box tells.
      if ((ax < x0 && bx < x0) || (ax > x1 && bx > x1) || (ay < y0 && by < y0) || (ay > y1 && by > y1)) continue;
      soft += s[j + 4] * lengthInBox(ax, ay, bx, by, x0, y0, x1 - x0, y1 - y0);
      if (soft >= softLimit) break;
    }
    return base + soft * SEGMENT_COST;
  }
}
