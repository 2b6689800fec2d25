/**
 * Label placement in screen space (pure, no three.js: tested in Node). Every frame the label
 * cache hands over each label's anchor and box size in CSS pixels (y down); this module picks a
 * box for each so that no two boxes overlap, none covers a handle disc or an occluded rectangle
 * (toolbar, help box, the inset view), and all stay inside the canvas.
 *
 * Greedy, in the order given (the caller sorts by priority): for each label, candidate boxes
 * around its anchor are tried — first its preferred box (e.g. up and to the right of a point),
 * then eight positions close to the anchor, then rings further out (these get a leader line back
 * to the anchor). Each candidate is shifted inward to fit the canvas before it is tested. The
 * first free candidate wins, except that the candidate chosen in the previous frame is kept while
 * it stays free (unless the preferred box is free again): a label does not hop between positions
 * as things move nearby. When no candidate is free, the one overlapping least is taken.
 *
 * Cost: at most {@link CANDIDATE_COUNT} candidates × (labels + discs + rectangles) box tests per
 * label, in the rare crowded case; usually the first candidate is free.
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
}

/** Distance (px) from the anchor to the nearest candidates: clears a highlighted handle (radius ≈ 10.4 px). */
export const NEAR_PX = 12;
/** A box further than this from its anchor gets a leader line. */
export const LEADER_PX = 20;
/** A non-centred label keeps its own anchor point this clear (px). */
const ANCHOR_CLEAR_PX = 4;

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
/** Candidates per label: the preferred box and every ring position. */
export const CANDIDATE_COUNT = 1 + TABLE.length / 3;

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
 * Places labels greedily; reuses the objects of `out` (grown as needed) and returns it.
 * Deterministic: the same requests and environment give the same placements.
 */
export class LabelPlacer {
  /** Boxes placed so far in this run (flat x, y, w, h). */
  private readonly placed: number[] = [];
  private readonly box = { x: 0, y: 0 };

  place(requests: readonly LabelRequest[], count: number, env: LayoutEnv, out: Placement[]): Placement[] {
    const placed = this.placed;
    placed.length = 0;
    while (out.length < count) out.push({ x: 0, y: 0, candidate: 0, leader: false, crowded: false });
    for (let i = 0; i < count; i++) {
      const r = requests[i];
      const p = out[i];
      let best = 0;
      let crowded = false;
      if (this.cost(r, 0, env) === 0) best = 0;
      else if (r.prev > 0 && r.prev < CANDIDATE_COUNT && this.cost(r, r.prev, env) === 0) best = r.prev;
      else {
        // The preferred box wins ties: crowded everywhere, a label stays home.
        let bestCost = this.cost(r, 0, env);
        for (let k = 1; k < CANDIDATE_COUNT && bestCost > 0; k++) {
          const c = this.cost(r, k, env);
          if (c < bestCost) {
            bestCost = c;
            best = k;
          }
        }
        crowded = bestCost > 0;
      }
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

  /** Candidate `k` shifted inward to fit the canvas, into this.box. */
  private fitted(r: LabelRequest, k: number, env: LayoutEnv): void {
    const b = this.box;
    candidateBox(r, k, b);
    const m = env.margin;
    b.x = Math.max(m, Math.min(env.width - m - r.w, b.x));
    b.y = Math.max(m, Math.min(env.height - m - r.h, b.y));
  }

  /**
   * How much candidate `k` collides: 0 when free, else the overlap area with the boxes placed so
   * far, the discs (as their bounding squares), the occluded rectangles and its own anchor.
   */
  private cost(r: LabelRequest, k: number, env: LayoutEnv): number {
    this.fitted(r, k, env);
    const { x, y } = this.box;
    const { w, h } = r;
    let cost = 0;
    const placed = this.placed;
    for (let j = 0; j < placed.length; j += 4) {
      cost += overlapArea(x, y, w, h, placed[j], placed[j + 1], placed[j + 2], placed[j + 3]);
    }
    const discs = env.discs;
    for (let j = 0; j < discs.length; j += 3) {
      const cx = discs[j];
      const cy = discs[j + 1];
      const rad = discs[j + 2];
      if (distanceToBox(cx, cy, x, y, w, h) < rad) cost += overlapArea(x, y, w, h, cx - rad, cy - rad, 2 * rad, 2 * rad) || 1;
    }
    const rects = env.rects;
    for (let j = 0; j < rects.length; j += 4) cost += overlapArea(x, y, w, h, rects[j], rects[j + 1], rects[j + 2], rects[j + 3]);
    if (!r.onAnchor && distanceToBox(r.ax, r.ay, x, y, w, h) < ANCHOR_CLEAR_PX) cost += 4 * ANCHOR_CLEAR_PX * ANCHOR_CLEAR_PX;
    return cost;
  }
}
