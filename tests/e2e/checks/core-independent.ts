/**
 * For each demo, a few readouts recomputed here from the browser's state with direct src/core
 * calls (or by hand: slabs for the cube, the viewer axes for a pixel's ray), independently of
 * the demo module's own compute and readouts.
 */
import { expect } from 'vitest';
import {
  add, applyTransform, cross, det, det3, dot, faceOutwardNormal, intersectRayEllipsoid, intersectRayPlane,
  intersectRayPolygon, intersectRaySphere, length, matMul, pointInConvexPolygon, projectOnto, reflect, scale, sub,
  type Matrix, type Vec, type Vec3,
} from '../../../src/core';
import type { Readout } from '../../../src/demos/types';
import { readoutClose, type Readouts, type State } from './readouts';

const v = (s: State, k: string) => s[k] as unknown as Vec3;
const n = (s: State, k: string) => s[k] as number;
const okOr = <T>(b: { kind: string; value?: T }): T | null => (b.kind === 'ok' ? b.value! : null);
const hitT = (h: { kind: string; t?: number }): number | null => (h.kind === 'hit' ? h.t! : null);
const unflat4 = (m: Readout): Matrix => [0, 1, 2, 3].map((i) => (m as number[]).slice(4 * i, 4 * i + 4));
/** A ray against the axis-aligned cube |x − C| ≤ h (slabs; not the demo's face-plane method). */
function slabCube(P0: Vec3, d: Vec3, C: Vec3, h: number): number | null {
  let t0 = -Infinity, t1 = Infinity;
  for (let i = 0; i < 3; i++) {
    const a = (C[i] - h - P0[i]) / d[i], b = (C[i] + h - P0[i]) / d[i];
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  if (!(t1 >= Math.max(t0, 0))) return null;
  return t0 >= 0 ? t0 : t1;
}

/** Per demo id: the [readout key, value computed here] pairs for a state and the browser's readouts. */
export const independent: Record<string, (s: State, r: Readouts) => [string, Readout][]> = {
  handedness: (s, r) => [["det[x';y';z']", det3(r["x'"] as Vec3, r["y'"] as Vec3, r["z'"] as Vec3)], ["det[x';y';z']", s.mirror ? -1 : 1]],
  'points-vectors': (s) => [['|Q − P|', length(sub(v(s, 'Q'), v(s, 'P')))], ['|v|', length(v(s, 'v'))]],
  determinant: (s) => (s.mode === '3D'
    ? [['det[u;v;w]', det([v(s, 'u'), v(s, 'v'), v(s, 'w')])]]
    : [['det[u;v]', det([v(s, 'u').slice(0, 2), v(s, 'v').slice(0, 2)])]]),
  'add-scale': (s) => [['A + kB', add(v(s, 'A'), scale(v(s, 'B'), n(s, 'k')))]],
  'dot-product': (s) => [['u•v', dot(v(s, 'u'), v(s, 'v'))]],
  projection: (s) => (s.onto === 'N' ? [['r', okOr(projectOnto(v(s, 'B'), v(s, 'N')))]] : [['p', okOr(projectOnto(v(s, 'B'), v(s, 'A')))]]),
  'cross-product': (s) => [['a × b', cross(v(s, 'a'), v(s, 'b'))]],
  'matrix-transform': (s, r) => {
    const T = matMul(unflat4(r.T1), unflat4(r.T2));
    return [['T1T2', T.flat()], ['x T1 T2', applyTransform(v(s, 'x'), T)]];
  },
  'line-ray': (s) => [['p', add(v(s, 'P'), scale(sub(v(s, 'Q'), v(s, 'P')), n(s, 't')))]],
  plane: (s) => [['N', cross(sub(v(s, 'P2'), v(s, 'P1')), sub(v(s, 'P3'), v(s, 'P1')))]],
  'outward-normals': (s) => [
    ['N0', okOr(faceOutwardNormal([v(s, 'V0'), v(s, 'V2'), v(s, 'V1')]))],
    ['det', det3(sub(v(s, 'V1'), v(s, 'V0')), sub(v(s, 'V2'), v(s, 'V0')), sub(v(s, 'V3'), v(s, 'V0')))],
  ],
  'viewer-axes': (s) => {
    const z = sub(v(s, 'lookat'), v(s, 'eye'));
    const x = cross(z, v(s, 'up'));
    return [['Vz', z], ['Vx', x], ['Vy', cross(x, z)]];
  },
  'distance-point-line': (s) => [['dist', length(cross(v(s, 'v'), sub(v(s, 'p'), v(s, 'P1')))) / length(v(s, 'v'))]],
  'distance-point-plane': (s) => [['signed dist', (dot(v(s, 'N'), v(s, 'p')) - dot(v(s, 'N'), v(s, 'a'))) / length(v(s, 'N'))]],
  'point-in-polygon': (s) => {
    const c = pointInConvexPolygon(s.p as Vec, ['P0', 'P1', 'P2', 'P3', 'P4'].map((k) => s[k] as Vec));
    return [['failing', c.kind === 'degenerate' ? null : c.tests.filter((t) => !t.passes).length]];
  },
  'point-in-polyhedron': (s) => (s.solid !== 'cube' ? [] : [[
    'failing', [0, 1, 2].reduce((k, i) => k + Number(Math.abs(v(s, 'p')[i] - v(s, 'C')[i]) > n(s, 's')), 0),
  ]]),
  reflection: (s) => [['R', okOr(reflect(v(s, 'L'), v(s, 'N')))], ['|L|', length(v(s, 'L'))]],
  'ray-sphere': (s) => [
    ['t', hitT(intersectRaySphere({ origin: v(s, 'P0'), direction: v(s, 'v') }, { center: v(s, 'C'), radius: n(s, 'r') }))],
    ['A•v', dot(sub(v(s, 'C'), v(s, 'P0')), v(s, 'v'))],
  ],
  'ray-ellipsoid': (s) => [['t', hitT(intersectRayEllipsoid(
    { origin: v(s, 'P0'), direction: v(s, 'v') }, { center: v(s, 'C'), radii: [n(s, 'a'), n(s, 'b'), n(s, 'c')] },
  ))]],
  'ray-plane': (s) => {
    const h = intersectRayPlane({ origin: v(s, 'P0'), direction: v(s, 'v') }, { normal: v(s, 'N'), d: dot(v(s, 'N'), v(s, 'Q')) });
    return [['t', h.kind === 'hit' ? h.t : h.reason === 'behind-origin' ? h.t : null], ['N•v', dot(v(s, 'N'), v(s, 'v'))]];
  },
  'ray-polygon': (s) => {
    const [p0, p1, p3] = [v(s, 'p0'), v(s, 'p1'), v(s, 'p3')];
    const p2 = add(p0, add(scale(sub(p1, p0), n(s, 'α')), scale(sub(p3, p0), n(s, 'β'))));
    const h = intersectRayPolygon({ origin: v(s, 'P0'), direction: v(s, 'v') }, [p0, p1, p2, p3], { reportInPlane: s.reportInPlane === true });
    return [['p2', p2], ['t', hitT(h)]];
  },
  'line-line': (s) => (s.space === 'z0' ? [] : [['N', cross(v(s, 'v0'), v(s, 'v1'))]]),
  'ray-polyhedron': (s) => (s.shape !== 'cube' ? [] : [['t', slabCube(v(s, 'P0'), v(s, 'v'), v(s, 'C'), n(s, 'size'))]]),
  'ray-tracer': (s) => {
    // The picked pixel's primary ray from the viewer axes (topic 12), v = Vz + sx Vx + sy Vy (unit axes, fov 45°, 640 × 480).
    const unit = (a: Vec3) => scale(a, 1 / length(a));
    const z = sub(v(s, 'lookat'), v(s, 'eye')), x = cross(z, v(s, 'up')), y = cross(x, z);
    const th = Math.tan(Math.PI / 8), sx = ((2 * (n(s, 'px') + 0.5)) / 640 - 1) * th * (640 / 480), sy = (1 - (2 * (n(s, 'py') + 0.5)) / 480) * th;
    return [['v', add(unit(z), add(scale(unit(x), sx), scale(unit(y), sy)))]];
  },
};

/** The independent checks of a demo hold for the browser's state and readouts; returns how many had a value. */
export function expectIndependent(id: string, state: State, r: Readouts): number {
  const pairs = independent[id](state, r);
  const wrong = pairs.filter(([k, e]) => !readoutClose(r[k], e)).map(([k, e]) => `${k}: browser ${JSON.stringify(r[k])}, core ${JSON.stringify(e)}`);
  expect(wrong, `${id}: independent core check`).toEqual([]);
  return pairs.filter(([, e]) => e !== null).length;
}
