/**
 * Rows of the op table: intersections (SPEC Part IV, and topic 23) — a ray or a whole line with
 * a plane, a sphere and a convex polygon (the point, and for rays also t along the ray), two
 * lines, and two planes (a line).
 */
import {
  intersectLinePlane, intersectLinePolygon, intersectLines, intersectLineSphere, intersectPlanes, intersectRayPlane,
  intersectRayPolygon, intersectRaySphere,
} from '../../core';
import { texLine, texPlane, texPolygon, texSphere } from '../tex';
import { built, defineOp, hit } from './define';
import { RAY_PLANE_MISSES, RAY_SPHERE_MISSES } from './projections';

const RAY_POLYGON_MISSES = {
  parallel: '{r} is parallel to the plane of {Q} and off it',
  'in-plane': "{r} runs in {Q}'s plane",
  'behind-origin': "{Q}'s plane is behind the origin of {r} (t < 0)",
  outside: "{r} meets {Q}'s plane outside {Q}",
  degenerate: '{Q} has no area, or {r} has a zero direction',
};

/** The ray–sphere words without the reflection's own ("radius 0: no normal at the hit"). */
const SPHERE_MISSES = Object.fromEntries(Object.entries(RAY_SPHERE_MISSES).filter(([k]) => k !== 'zero-vector'));

/** A ray row's words for the whole-line row: no 'behind-origin', and the line named {l}. */
const lineWords = (words: Readonly<Record<string, string>>) =>
  Object.fromEntries(Object.entries(words).filter(([k]) => k !== 'behind-origin').map(([k, w]) => [k, w.replace(/\{r\}/g, '{l}')]));

/** The intersection rows. */
export const INTERSECTION_OPS = [
  defineOp({
    name: 'intersect-ray-plane', title: 'where ray r hits plane π', group: 'intersection', result: 'point', core: ['intersectRayPlane'], dimensions: [3],
    args: [{ name: 'r', type: 'ray' }, { name: 'π', type: 'plane' }],
    compute: ([r, p]) => hit(intersectRayPlane(r, p), (h) => h.point),
    symbol: ([r, p]) => `P_0 + t\\,v,\\ t = \\dfrac{d - N \\bullet P_0}{N \\bullet v} \\quad (${r} \\cap ${p})`,
    tex: ([r, p]) => `${texLine(r)} \\cap ${texPlane(p)}`,
    reasons: RAY_PLANE_MISSES,
  }),
  defineOp({
    name: 'intersect-ray-plane-t', title: 't along ray r where it hits plane π', group: 'intersection', result: 'scalar', core: ['intersectRayPlane'],
    dimensions: [3],
    args: [{ name: 'r', type: 'ray' }, { name: 'π', type: 'plane' }],
    compute: ([r, p]) => hit(intersectRayPlane(r, p), (h) => h.t),
    symbol: ([r, p]) => `\\dfrac{d - N \\bullet P_0}{N \\bullet v} \\quad (${r} \\cap ${p})`,
    tex: ([r, p]) => `t:\\ ${texLine(r)} \\cap ${texPlane(p)}`,
    reasons: RAY_PLANE_MISSES,
  }),
  defineOp({
    name: 'intersect-ray-sphere', title: 'where ray r first hits sphere s', group: 'intersection', result: 'point', core: ['intersectRaySphere'],
    args: [{ name: 'r', type: 'ray' }, { name: 's', type: 'sphere' }],
    compute: ([r, s]) => hit(intersectRaySphere(r, s), (h) => h.point),
    symbol: ([r, s]) => `P_0 + t\\,v,\\ |v|^2 t^2 - 2 (A \\bullet v)\\, t + |A|^2 - r^2 = 0 \\quad (${r} \\cap ${s})`,
    tex: ([r, s]) => `${texLine(r)} \\cap ${texSphere(s)}`,
    reasons: SPHERE_MISSES,
  }),
  defineOp({
    name: 'intersect-ray-sphere-t', title: 't along ray r where it first hits sphere s', group: 'intersection', result: 'scalar', core: ['intersectRaySphere'],
    args: [{ name: 'r', type: 'ray' }, { name: 's', type: 'sphere' }],
    compute: ([r, s]) => hit(intersectRaySphere(r, s), (h) => h.t),
    symbol: ([r, s]) => `t = \\dfrac{(A \\bullet v) \\mp \\sqrt{\\Delta}}{|v|^2},\\ A = C - P_0 \\quad (${r} \\cap ${s})`,
    tex: ([r, s]) => `t:\\ ${texLine(r)} \\cap ${texSphere(s)}`,
    reasons: SPHERE_MISSES,
  }),
  defineOp({
    name: 'intersect-ray-polygon', title: 'where ray r hits convex polygon Q', group: 'intersection', result: 'point', core: ['intersectRayPolygon'],
    args: [{ name: 'r', type: 'ray' }, { name: 'Q', type: 'polygon' }],
    compute: ([r, q]) => hit(intersectRayPolygon(r, q), (h) => h.point),
    symbol: ([r, q]) => `P_0 + t\\,v \\text{ in the plane of } ${q},\\ n(i) \\bullet P \\le n(i) \\bullet p(i) \\quad (${r})`,
    tex: ([r, q]) => `${texLine(r)} \\cap [${texPolygon(q)}]`,
    reasons: RAY_POLYGON_MISSES,
  }),
  defineOp({
    name: 'intersect-ray-polygon-t', title: 't along ray r where it hits convex polygon Q', group: 'intersection', result: 'scalar', core: ['intersectRayPolygon'],
    args: [{ name: 'r', type: 'ray' }, { name: 'Q', type: 'polygon' }],
    compute: ([r, q]) => hit(intersectRayPolygon(r, q), (h) => h.t),
    symbol: ([r, q]) => `t \\text{ of } ${r} \\cap ${q}`,
    tex: ([r, q]) => `t:\\ ${texLine(r)} \\cap [${texPolygon(q)}]`,
    reasons: RAY_POLYGON_MISSES,
  }),
  defineOp({
    name: 'intersect-line-plane', title: 'where a line meets plane π', group: 'intersection', result: 'point', core: ['intersectLinePlane'], dimensions: [3],
    args: [{ name: 'l', type: 'linear' }, { name: 'π', type: 'plane' }],
    compute: ([l, p]) => hit(intersectLinePlane(l, p), (h) => h.point),
    symbol: ([l, p]) => `${l} \\cap ${p}`,
    tex: ([l, p]) => `${texLine(l)} \\cap ${texPlane(p)}`,
    reasons: lineWords(RAY_PLANE_MISSES),
  }),
  defineOp({
    name: 'intersect-line-sphere', title: 'where a line first meets sphere s (smallest t)', group: 'intersection', result: 'point', core: ['intersectLineSphere'],
    args: [{ name: 'l', type: 'linear' }, { name: 's', type: 'sphere' }],
    compute: ([l, s]) => hit(intersectLineSphere(l, s), (h) => h.point),
    symbol: ([l, s]) => `${l} \\cap ${s}`,
    tex: ([l, s]) => `${texLine(l)} \\cap ${texSphere(s)}`,
    reasons: lineWords(SPHERE_MISSES),
  }),
  defineOp({
    name: 'intersect-line-polygon', title: 'where a line crosses convex polygon Q', group: 'intersection', result: 'point', core: ['intersectLinePolygon'],
    dimensions: [3],
    args: [{ name: 'l', type: 'linear' }, { name: 'Q', type: 'polygon' }],
    compute: ([l, q]) => hit(intersectLinePolygon(l, q), (h) => h.point),
    symbol: ([l, q]) => `${l} \\cap ${q}`,
    tex: ([l, q]) => `${texLine(l)} \\cap [${texPolygon(q)}]`,
    reasons: lineWords(RAY_POLYGON_MISSES),
  }),
  defineOp({
    name: 'intersect-lines', title: 'where two lines meet (each read as its whole line)', group: 'intersection', result: 'point', core: ['intersectLines'],
    args: [{ name: 'l', type: 'linear' }, { name: 'm', type: 'linear' }],
    compute: ([l, m]) => hit(intersectLines(l, m), (h) => h.point as readonly [number, number, number]),
    symbol: ([l, m]) => `P_0 + t\\,v_0,\\ t = \\dfrac{n_1 \\bullet P_1 - n_1 \\bullet P_0}{n_1 \\bullet v_0} \\quad (${l} \\cap ${m})`,
    tex: ([l, m]) => `${texLine(l)} \\cap ${texLine(m)}`,
    reasons: {
      parallel: '{l} and {m} are parallel and distinct: they never meet',
      coincident: '{l} and {m} are the same line: every point is common',
      skew: '{l} and {m} are skew: not in one plane, so they never meet',
      degenerate: '{l} or {m} has a zero direction, or the crossing is beyond the floating-point range',
    },
  }),
  defineOp({
    name: 'intersect-planes', title: 'the line where two planes meet', group: 'intersection', result: 'line', core: ['intersectPlanes'], dimensions: [3],
    args: [{ name: 'π', type: 'plane' }, { name: 'σ', type: 'plane' }],
    compute: ([p, q]) => built(intersectPlanes(p, q)),
    symbol: ([p, q]) => `${p} \\cap ${q}:\\ \\text{direction } N_1 \\times N_2`,
    tex: ([p, q]) => `${texPlane(p)} \\cap ${texPlane(q)}`,
    reasons: {
      parallel: '{π} and {σ} are parallel and distinct: they never meet',
      coincident: '{π} and {σ} are the same plane: they meet everywhere, not in a line',
      'zero-vector': '{π} or {σ} has a zero normal: it is no plane',
    },
  }),
];
