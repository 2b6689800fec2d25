/**
 * The precision lens for demo states: the one place where src/lens (plain inputs, src/core only)
 * meets the demos. Each lens demo's state read as its lens input ({@link lensInput}) — the
 * geometry as the demo's own compute derives it (the ray-polygon's fourth corner, line-line's
 * flattening onto z = 0), so the lens measures exactly what the demo shows; the report of a
 * state ({@link lensReport}); the farther control's moves of a state ({@link fartherState}) and
 * their error series ({@link fartherSeries}); the ulp map of a point-in-polygon state.
 *
 * What moves, per demo (f = 10^k; the ray P0 + t v never changes):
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
import type { Vec, Vec2, Vec3 } from '../../core/types';
import { add, dot, lengthSquared, scale, sub } from '../../core/vectors';
import { exactClosestPoints, qToDouble } from '../../core/exact';
import lineLineDemo from '../../demos/line-line';
import pointInPolygonDemo from '../../demos/point-in-polygon';
import rayPolygonDemo from '../../demos/ray-polygon';
import raySphereDemo from '../../demos/ray-sphere';
import type { DemoState } from '../../demos/types';
import {
  FARTHER_STEPS, fartherSeriesOf, lensReportOf, pointInPolygonUlpMapOf,
  type FartherSeries, type LensDemoId, type LensInputs, type LensReport, type PolygonUlpMapOptions, type UlpMap,
} from '../../lens';

const v3 = (state: DemoState, name: string) => state[name] as unknown as Vec3;

/** How each lens demo's state reads as its lens input. */
const READERS: { readonly [D in LensDemoId]: (state: DemoState) => LensInputs[D] } = {
  'ray-sphere': (state) => {
    const { ray, sphere, method } = raySphereDemo.compute(state);
    return { ray, sphere, method };
  },
  'ray-plane': (state) => ({ ray: { origin: v3(state, 'P0'), direction: v3(state, 'v') }, point: v3(state, 'Q'), normal: v3(state, 'N') }),
  'ray-polygon': (state) => {
    const { ray, vertices } = rayPolygonDemo.compute(state);
    return { ray, vertices, reportInPlane: state.reportInPlane === true };
  },
  'point-in-polygon': (state) => ({
    p: state.p as unknown as Vec2,
    polygon: pointInPolygonDemo.compute(state).P,
    normal: state.N === 'fan' ? 'fan' : 'first-edges',
  }),
  'line-line': (state) => {
    const { first, second, firstIsRay, secondIsRay } = lineLineDemo.compute(state);
    return { first, second, firstIsRay, secondIsRay };
  },
};

/** A lens demo's state (complete: the demo's defaults merged with its inputs) as its lens input. */
export function lensInput<D extends LensDemoId>(demo: D, state: DemoState): LensInputs[D] {
  return READERS[demo](state);
}

/**
 * The lens report for a demo state (a complete state: the demo's defaults merged with its
 * inputs, as the shell holds it). Pure; never throws for a finite state.
 */
export function lensReport(demo: LensDemoId, state: DemoState): LensReport {
  return lensReportOf(demo, lensInput(demo, state));
}

/**
 * The ulp map of a point-in-polygon state: around the point of an edge nearest p (see
 * pointInPolygonUlpMapOf in src/lens). Null when the polygon has no area.
 */
export function pointInPolygonUlpMap(state: DemoState, options: PolygonUlpMapOptions = {}): (UlpMap & { readonly edge: number }) | null {
  return pointInPolygonUlpMapOf(lensInput('point-in-polygon', state), options);
}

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
  switch (demo) {
    case 'ray-sphere': {
      const R = along(sub(v3(state, 'C'), v3(state, 'P0')), v3(state, 'v'));
      return { ...state, C: add(v3(state, 'C'), scale(R, f - 1)) };
    }
    case 'ray-plane':
      return { ...state, Q: add(v3(state, 'P0'), scale(sub(v3(state, 'Q'), v3(state, 'P0')), f)) };
    case 'ray-polygon': {
      const vs = lensInput('ray-polygon', state).vertices;
      const G = scale(vs.reduce((a, b) => add(a, b)), 1 / vs.length);
      const T = scale(along(sub(G, v3(state, 'P0')), v3(state, 'v')), f - 1);
      return { ...state, p0: add(v3(state, 'p0'), T), p1: add(v3(state, 'p1'), T), p3: add(v3(state, 'p3'), T) };
    }
    case 'line-line': {
      const { first, second } = lensInput('line-line', state);
      const c = exactClosestPoints(first, second);
      const t = 't' in c ? qToDouble(c.t) : dot(sub(second.origin, first.origin), first.direction) / (lengthSquared(first.direction) || 1);
      return { ...state, P1: add(v3(state, 'P1'), scale(first.direction, (f - 1) * t)) };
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

/** Runs the lens at k = 0 … 9 (or the given ks) from a base state: each method's error against k. */
export function fartherSeries(demo: LensDemoId, state: DemoState, ks: readonly number[] = FARTHER_STEPS): FartherSeries {
  return fartherSeriesOf(demo, ks, ks.map((k) => lensReport(demo, fartherState(demo, state, k))));
}
