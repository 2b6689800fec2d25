// Ray–convex polygon intersection (SPEC topic 22): the polygon's plane (topic 21), then the
// half-plane tests of topic 15; a ray lying in the plane is intersected with the edges (topic 23).
//
// The polygon is a convex quadrilateral p0 p1 p2 p3 that dragging cannot bend out of its plane:
// p0, p1 and p3 are free corners, and the fourth vertex is given in the plane's own coordinates,
// p2 = p0 + α (p1 − p0) + β (p3 − p0). With α, β ≥ 0.6 (so α + β > 1) it is always convex.
import {
  add, cross, dot, intersectRayPlane, intersectRayPolygon, normalize, planeFromPointNormal, pointInConvexPolygon,
  polygonNormal, scale, sub,
  type Containment, type Ray, type RayPlaneResult, type RayPolygonResult, type Vec3,
} from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type DemoState, type FormulaLine, type FormulaView } from './types';
import { num, numText, pt, ptText, term, vec, vecText } from './format';
import { at, behindPoint, hitPoint, rayDrawables, scalar, v3, warn } from './lib/rays-common';
import { LENS_INPUT, LENS_PANELS } from './lib/lens-input';

export interface RayPolygonDemoResult {
  readonly ray: Ray;
  readonly vertices: readonly Vec3[];
  /** The core's answer (the authority for hit or miss). */
  readonly result: RayPolygonResult;
  /** The polygon normal N (core polygonNormal), or null when the polygon has no area. */
  readonly N: Vec3 | null;
  readonly D: number | null;
  /** The ray against the polygon's plane (step 1), or null without a plane. */
  readonly plane: RayPlaneResult | null;
  /** The half-plane tests of the point tested (the plane point, or the in-plane hit). */
  readonly tests: Containment | null;
  readonly Nv: number | null;
  readonly NP0: number | null;
}

function polygonOf(state: DemoState): Vec3[] {
  const p0 = v3(state, 'p0'), p1 = v3(state, 'p1'), p3 = v3(state, 'p3');
  const p2 = add(p0, add(scale(sub(p1, p0), scalar(state, 'α')), scale(sub(p3, p0), scalar(state, 'β'))));
  return [p0, p1, p2, p3];
}

function failing(tests: Containment | null): number[] {
  return tests && tests.kind !== 'degenerate' ? tests.tests.filter((t) => !t.passes).map((t) => t.index) : [];
}

function testLine(r: RayPolygonDemoResult): FormulaLine | null {
  const c = r.tests;
  if (!c || c.kind === 'degenerate') return null;
  const parts = c.tests.map((t) => `${num(t.value)} \\le ${num(t.limit)}\\ ${t.passes ? '\\checkmark' : '\\times'}`);
  const bad = failing(c);
  return {
    symbolic: 'n(i) \\bullet P \\le n(i) \\bullet p(i),\\quad n(i) = e(i) \\times N',
    substituted: parts.join(';\\ '),
    result: bad.length === 0 ? '\\text{inside every edge}' : `\\text{outside: edge${bad.length > 1 ? 's' : ''} } ${bad.join(', ')} \\text{ fail${bad.length > 1 ? '' : 's'}}`,
  };
}

function lines(r: RayPolygonDemoResult): FormulaLine[] {
  const [p0, p1, p2, p3] = r.vertices;
  const out: FormulaLine[] = [];
  const c1 = cross(sub(p1, p0), sub(p2, p0));
  const c2 = cross(sub(p2, p0), sub(p3, p0));
  out.push({
    symbolic: 'N = (p_1 - p_0) \\times (p_2 - p_0) + (p_2 - p_0) \\times (p_3 - p_0),\\ D = N \\bullet p_0',
    substituted: `${vec(c1)} + ${vec(c2)}`,
    result: r.N && r.D !== null ? `N = ${vec(r.N)},\\ D = ${num(r.D)}` : '\\text{no plane: the polygon has no area}',
  });
  const plane = r.plane;
  if (!plane || r.D === null || r.NP0 === null || r.Nv === null) return out;
  if (plane.kind === 'miss' && plane.reason === 'degenerate') return out;
  const t = plane.kind === 'hit' ? plane.t : plane.reason === 'behind-origin' ? plane.t : null;
  if (t !== null) {
    out.push({
      symbolic: 't = \\dfrac{D - N \\bullet P_0}{N \\bullet v},\\quad P = P_0 + t v',
      substituted: `\\dfrac{${num(r.D)} - ${term(r.NP0)}}{${num(r.Nv)}}`,
      result: plane.kind === 'hit' ? `t = ${num(t)},\\ P = ${pt(plane.point)}` : `t = ${num(t)} < 0:\\ \\text{behind } P_0`,
    });
  } else {
    out.push({
      symbolic: 't = \\dfrac{D - N \\bullet P_0}{N \\bullet v}',
      substituted: `N \\bullet v = ${num(r.Nv)},\\ N \\bullet P_0 = ${num(r.NP0)}`,
      result: plane.kind === 'miss' && plane.reason === 'in-plane'
        ? 'N \\bullet v = 0,\\ N \\bullet P_0 = D:\\ \\text{the ray lies in the plane}'
        : 'N \\bullet v = 0:\\ \\text{parallel, no hit}',
    });
  }
  const res = r.result;
  if (res.kind === 'hit' && res.inPlane) {
    out.push({
      symbolic: 'P_0 + t v \\text{ against each edge } p(i) + u\\, e(i)',
      substituted: res.t === 0 ? 'P_0 \\text{ is inside the polygon}' : '\\text{the smallest } t \\ge 0 \\text{ with } 0 \\le u \\le 1',
      result: `t = ${num(res.t)},\\ P = ${pt(res.point)}`,
    });
  } else if (res.kind === 'miss' && res.reason === 'outside' && plane.kind === 'miss' && plane.reason === 'in-plane') {
    out.push({
      symbolic: 'P_0 + t v \\text{ against each edge } p(i) + u\\, e(i)',
      substituted: '\\text{no crossing with } t \\ge 0,\\ 0 \\le u \\le 1',
      result: '\\text{no hit}',
    });
  }
  const tl = testLine(r);
  if (tl) out.push(tl);
  return out;
}

function edgeDrawables(r: RayPolygonDemoResult): Drawable[] {
  const c = r.tests;
  const n = r.vertices.length;
  return r.vertices.map((p, i) => {
    const q = r.vertices[(i + 1) % n];
    const test = c && c.kind !== 'degenerate' ? c.tests[i] : null;
    const d: Drawable = test
      ? { kind: 'segment', key: `edge-${i}`, from: p, to: q, color: test.passes ? 'ok' : 'bad', label: `e(${i}) ${test.passes ? '✓ inside' : '✗ outside'}` }
      : { kind: 'segment', key: `edge-${i}`, from: p, to: q, color: 'helper' };
    return d;
  });
}

export default defineDemo<RayPolygonDemoResult>({
  id: 'ray-polygon',
  title: 'Ray–polygon intersection',
  part: 4,
  topics: [22],
  explanation:
    "First the ray is intersected with the polygon's plane; then the point found is tested against every edge: it is inside the convex polygon when it lies on the inner side of each edge's half-plane. " +
    'If the ray runs inside the plane itself, that plane point does not exist, so the ray is intersected with each edge instead. ' +
    'Drag the corners p0, p1, p3; the fourth vertex p2 is set by α and β in the plane, so the quadrilateral always stays flat and convex.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P0', description: 'ray origin', default: [0.5, 0.5, 5] },
    { kind: 'vector', name: 'v', description: 'ray direction (any length)', default: [-0.25, 0.25, -2], from: 'P0' },
    { kind: 'point', name: 'p0', description: 'polygon corner p0', default: [-2, -2, 0], color: 'input2' },
    { kind: 'point', name: 'p1', description: 'polygon corner p1 (after p0, counter-clockwise)', default: [2, -2, 0.5], color: 'input2' },
    { kind: 'point', name: 'p3', description: 'polygon corner p3 (before p0)', default: [-2, 2, 0.5], color: 'input2' },
    { kind: 'scalar', name: 'α', description: 'fourth vertex p2 = p0 + α (p1 − p0) + β (p3 − p0): the p1 share', default: 1.2, min: 0.6, max: 2, step: 0.05 },
    { kind: 'scalar', name: 'β', description: 'fourth vertex p2 = p0 + α (p1 − p0) + β (p3 − p0): the p3 share', default: 1, min: 0.6, max: 2, step: 0.05 },
    { kind: 'toggle', name: 'reportInPlane', description: "report a ray lying in the polygon's plane as 'in plane' instead of crossing the edges", default: false },
    LENS_INPUT,
  ],
  panels: LENS_PANELS,
  preset: {
    label: "Instructive: a ray lying in the polygon's plane — the edge-crossing method",
    state: { P0: [-5, 0.5, 0], v: [2, 0.5, 0], p0: [-2, -2, 0], p1: [2, -2, 0], p3: [-2, 2, 0], α: 1.2, β: 1, reportInPlane: false },
  },
  tasks: [
    {
      id: 'miss',
      prompt: "Aim the ray so that it crosses the polygon's plane outside the polygon.",
      goals: [
        { readout: 't (plane)', min: 0, feedback: { missing: 'the ray does not cross the plane ahead of P0' } },
        { readout: 't', exists: false, feedback: { off: 'the ray still hits the polygon' } },
      ],
      lock: ['p0', 'p1', 'p3', 'α', 'β', 'P0'],
      hints: ['First intersect with the plane, then test the point against every edge (topic 15).'],
      solution: { v: [2, 0.5, -2] },
    },
    {
      id: 'aim',
      prompt: 'Aim the ray so that it hits the polygon at the point above the origin, (0, 0, 0.5).',
      goals: [{ readout: 'P', equals: [0, 0, 0.5], tol: 0.05, feedback: { off: 'the ray hits the polygon elsewhere', missing: 'the ray misses the polygon' } }],
      lock: ['p0', 'p1', 'p3', 'α', 'β', 'P0'],
      hints: ['The hit point is P0 + t v: point v from P0 toward the target.'],
      solution: { v: [-0.5, -0.5, -4.5] },
    },
  ],
  compute(state) {
    const ray: Ray = { origin: v3(state, 'P0'), direction: v3(state, 'v') };
    const vertices = polygonOf(state);
    const n = polygonNormal(vertices);
    // Core gap (see the report): for sub-1e-308 polygons polygonNormal returns a NaN normal as 'ok'
    // and intersectRayPolygon then throws; such a polygon is reported as degenerate here.
    const broken = n.kind === 'ok' && !n.value.every(Number.isFinite);
    const result: RayPolygonResult = broken
      ? { kind: 'miss', reason: 'degenerate', message: 'the polygon is too small for the floating-point range: its normal cannot be computed' }
      : intersectRayPolygon(ray, vertices, { reportInPlane: state.reportInPlane === true });
    const N = n.kind === 'ok' && !broken ? n.value : null;
    const built = N ? planeFromPointNormal(vertices[0], N) : null;
    const D = built?.kind === 'ok' ? built.value.d : null;
    const plane = built?.kind === 'ok' ? intersectRayPlane(ray, built.value) : null;
    let tests: Containment | null = null;
    // The hit point when there is one (the core decides relative to the polygon, so it can differ
    // from the plane point in the last bits), else the plane point that missed.
    if (result.kind === 'hit') tests = pointInConvexPolygon(result.point, vertices);
    else if (plane?.kind === 'hit') tests = pointInConvexPolygon(plane.point, vertices);
    return {
      ray, vertices, result, N, D, plane, tests,
      Nv: N ? dot(N, ray.direction) : null,
      NP0: N ? dot(N, ray.origin) : null,
    };
  },
  draw(_state, r) {
    const [p0, p1, p2, p3] = r.vertices;
    const out: Drawable[] = [];
    if (r.N) out.push({ kind: 'polygon', key: 'polygon', vertices: r.vertices, color: 'surface', opacity: 0.4 });
    out.push(...edgeDrawables(r));
    out.push(
      { kind: 'point', key: 'p0', at: p0, color: 'input2', label: 'p0' },
      { kind: 'point', key: 'p1', at: p1, color: 'input2', label: 'p1' },
      { kind: 'point', key: 'p2', at: p2, color: 'helper', label: 'p2 (from α, β)' },
      { kind: 'point', key: 'p3', at: p3, color: 'input2', label: 'p3' },
    );
    if (r.N) {
      const unit = normalize(r.N);
      if (unit.kind === 'ok') {
        const centre = scale(add(add(p0, p1), add(p2, p3)), 0.25);
        out.push({ kind: 'arrow', key: 'N', from: centre, to: add(centre, scale(unit.value, 1.5)), color: 'result', label: 'N (direction)' });
      }
    }
    const plane = r.plane;
    const behind = plane?.kind === 'miss' && plane.reason === 'behind-origin';
    out.push(...rayDrawables(r.ray.origin, r.ray.direction, { showBehind: behind }));
    const res = r.result;
    if (res.kind === 'hit') {
      out.push(hitPoint('hit', res.point, res.inPlane ? `hit t = ${numText(res.t)} (in plane)` : `hit t = ${numText(res.t)}`));
    } else if (plane?.kind === 'hit') {
      out.push({ kind: 'point', key: 'plane-point', at: plane.point, color: 'bad', label: `✗ plane point t = ${numText(plane.t)}: outside` });
    } else if (plane?.kind === 'miss' && plane.reason === 'behind-origin') {
      out.push(behindPoint('behind', at(r.ray, plane.t), plane.t));
    }
    return out;
  },
  formula(_state, r): FormulaView {
    const l = lines(r);
    const res = r.result;
    if (res.kind === 'miss') {
      const bad = failing(r.tests);
      const which = res.reason === 'outside' && bad.length > 0 ? ` (it fails the test of edge${bad.length > 1 ? 's' : ''} ${bad.join(', ')})` : '';
      return warn(l, res.message + which);
    }
    return { lines: l, tone: 'ok' };
  },
  readouts(_state, r) {
    const res = r.result;
    const c = r.tests && r.tests.kind !== 'degenerate' ? r.tests.tests : null;
    const planeT = r.plane?.kind === 'hit' ? r.plane.t : r.plane?.kind === 'miss' && r.plane.reason === 'behind-origin' ? r.plane.t : null;
    return {
      p2: r.vertices[2],
      N: r.N,
      D: r.D,
      'N•v': r.Nv,
      't (plane)': planeT,
      'n(i)•P': c ? c.map((t) => t.value) : null,
      'n(i)•p(i)': c ? c.map((t) => t.limit) : null,
      t: res.kind === 'hit' ? res.t : null,
      P: res.kind === 'hit' ? res.point : null,
    };
  },
  describe(_state, r) {
    const ray = `The ray from P0 ${ptText(r.ray.origin)} along v = ${vecText(r.ray.direction)}`;
    const res = r.result;
    const plane = r.plane;
    if (!r.N || !plane) return `${ray} has no polygon to meet: the quadrilateral p0 p1 p2 p3 has no area, so it has no plane.`;
    if (res.kind === 'hit' && res.inPlane) {
      return `${ray} lies in the plane of the quadrilateral p0 p1 p2 p3 (N • v = 0, N • P0 = D), so it is crossed with each edge instead: ${res.t === 0 ? 'P0 is already inside, t = 0' : `it first reaches the polygon at t = ${numText(res.t)}, P = ${ptText(res.point)}`}.`;
    }
    if (res.kind === 'hit') return `${ray} meets the plane of the quadrilateral p0 p1 p2 p3 at t = ${numText(res.t)}, P = ${ptText(res.point)}, which is on the inner side of all four edges: a hit.`;
    if (plane.kind === 'hit') {
      const bad = failing(r.tests);
      return `${ray} meets the plane of the quadrilateral p0 p1 p2 p3 at t = ${numText(plane.t)}, P = ${ptText(plane.point)}, but that point is outside edge${bad.length > 1 ? 's' : ''} ${bad.join(', ')}: no hit.`;
    }
    if (plane.kind === 'miss' && plane.reason === 'behind-origin') {
      return `${ray} points away from the quadrilateral p0 p1 p2 p3: its line meets the plane at t = ${numText(plane.t)} < 0, behind P0, so there is no hit.`;
    }
    return `${ray} misses the quadrilateral p0 p1 p2 p3: ${res.kind === 'miss' ? res.message : 'no hit'}.`;
  },
});
