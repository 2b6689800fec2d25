/**
 * The lens's "farther" control: the demo's object moved 10^k times farther from P0 along the
 * ray (k = 0 … 9), the ray still aimed at it the same way, and the error series of each method
 * against k (pure data for the plot).
 *
 * What moves and what stays, per demo (f = 10^k; the ray P0 + t v never changes):
 * - ray-sphere: the centre moves along v, `C' = C + (f − 1) R` with `R = ((A • v) / |v|²) v` the
 *   projection of `A = C − P0` on v: its distance along the ray is multiplied by f, its offset
 *   from the ray's line (so where the ray meets the sphere), the radius and v stay.
 * - ray-plane: the plane's point scales about P0, `Q' = P0 + f (Q − P0)`; N stays: t becomes f t.
 * - ray-polygon: the free corners p0, p1, p3 move by `(f − 1) R`, R the projection on v of
 *   `G − P0` (G the centroid of the four vertices); α, β, so the shape and size, stay: the ray
 *   meets the polygon at the same point of it.
 * - line-line: the second line moves along the first, `P1' = P1 + (f − 1) t v0` with t the exact
 *   crossing (or closest-point) parameter, so the crossing moves to `P0 + f t v0` at the same
 *   angle (parallel lines: by the projection of P1 − P0 on v0).
 * - point-in-polygon (no ray): the whole figure, polygon and p, moves by `(f − 1) (w, w)`, w the
 *   polygon's width, so its distance from the origin grows like 10^k w; shape and p's place stay.
 * The moved inputs are rounded to doubles (the exact reference is for those doubles).
 */
import type { Vec, Vec2, Vec3 } from '../core/types';
import { add, dot, lengthSquared, scale, sub } from '../core/vectors';
import { exactClosestPoints, qToDouble } from '../core/exact';
import lineLineDemo from '../demos/line-line';
import rayPolygonDemo from '../demos/ray-polygon';
import type { DemoState } from '../demos/types';
import { lensReport } from './report';
import type { LensDemoId, MethodId, VerdictKind } from './types';

/** The k of the control: 0 … 9. */
export const FARTHER_STEPS: readonly number[] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9];

/** The projection of a on v, `((a • v) / |v|²) v` (0 for v = 0). */
function along(a: Vec3, v: Vec3): Vec3 {
  const vv = lengthSquared(v);
  return vv === 0 ? [0, 0, 0] : scale(v, dot(a, v) / vv);
}

function moved(p: Vec, by: Vec): Vec {
  return p.length === 2 ? [p[0] + by[0], p[1] + by[1]] : add(p, by.length === 3 ? by : [by[0], by[1], 0]);
}

/**
 * The state with the object 10^k times farther along the ray (see the module comment). k must be
 * an integer 0 … 9 (a RangeError otherwise); k = 0 returns the state itself.
 */
export function fartherState(demo: LensDemoId, state: DemoState, k: number): DemoState {
  if (!Number.isInteger(k) || k < 0 || k > 9) throw new RangeError(`fartherState: k must be an integer 0 … 9, got ${k}`);
  if (k === 0) return state;
  const f = 10 ** k;
  const v3 = (name: string) => state[name] as unknown as Vec3;
  switch (demo) {
    case 'ray-sphere': {
      const R = along(sub(v3('C'), v3('P0')), v3('v'));
      return { ...state, C: add(v3('C'), scale(R, f - 1)) };
    }
    case 'ray-plane':
      return { ...state, Q: add(v3('P0'), scale(sub(v3('Q'), v3('P0')), f)) };
    case 'ray-polygon': {
      const vs = rayPolygonDemo.compute(state).vertices;
      const G = scale(vs.reduce((a, b) => add(a, b)), 1 / vs.length);
      const T = scale(along(sub(G, v3('P0')), v3('v')), f - 1);
      return { ...state, p0: add(v3('p0'), T), p1: add(v3('p1'), T), p3: add(v3('p3'), T) };
    }
    case 'line-line': {
      const d = lineLineDemo.compute(state);
      const c = exactClosestPoints(d.first, d.second);
      const t = 't' in c ? qToDouble(c.t) : dot(sub(d.second.origin, d.first.origin), d.first.direction) / (lengthSquared(d.first.direction) || 1);
      return { ...state, P1: add(v3('P1'), scale(d.first.direction, (f - 1) * t)) };
    }
    case 'point-in-polygon': {
      const names = ['P0', 'P1', 'P2', 'P3', 'P4'];
      const pts = names.map((n) => state[n] as unknown as Vec2);
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      const w = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) || 1;
      const by: Vec2 = [(f - 1) * w, (f - 1) * w];
      const out: Record<string, unknown> = { ...state, p: moved(state.p as unknown as Vec2, by) };
      for (const n of names) out[n] = moved(state[n] as unknown as Vec2, by);
      return out as DemoState;
    }
  }
}

/** One series per method: a value per k, null where the method (or the exact answer) has none. */
export type PerMethod<T> = Readonly<Record<MethodId, readonly T[]>>;

/** The error of each method against k, for the plot. */
export interface FartherSeries {
  readonly demo: LensDemoId;
  readonly k: readonly number[];
  /** 10^k. */
  readonly factor: readonly number[];
  readonly ulps: PerMethod<number | null>;
  readonly bitsLost: PerMethod<number | null>;
  readonly relativeError: PerMethod<number | null>;
  /** The verdict kind per k (a false miss at k = 8, …), or null. */
  readonly verdicts: PerMethod<VerdictKind | null>;
}

/** Runs the lens at k = 0 … 9 (or the given ks) from a base state. */
export function fartherSeries(demo: LensDemoId, state: DemoState, ks: readonly number[] = FARTHER_STEPS): FartherSeries {
  const reports = ks.map((k) => lensReport(demo, fartherState(demo, state, k)));
  const per = <T>(pick: (m: (typeof reports)[number]['methods'][number]) => T): PerMethod<T> => ({
    textbook: reports.map((r) => pick(r.methods[0])),
    float32: reports.map((r) => pick(r.methods[1])),
    stable: reports.map((r) => pick(r.methods[2])),
  });
  return {
    demo,
    k: ks,
    factor: ks.map((k) => 10 ** k),
    ulps: per((m) => m.ulps),
    bitsLost: per((m) => m.bitsLost),
    relativeError: per((m) => m.relativeError),
    verdicts: per((m) => m.verdict?.kind ?? null),
  };
}
