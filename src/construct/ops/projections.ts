/**
 * Rows of the op table: projections (SPEC topic 6, and the feet of topics 13–14) and
 * reflections (topic 17) — of a vector about a normal, and of a ray where it hits a plane or a
 * sphere (the reflected ray starts at the hit and leaves along R = 2 proj_N(−v) + v).
 */
import {
  closestPointOnLine, closestPointOnPlane, intersectRayPlane, intersectRaySphere, projectOnto, projectOntoPlane, reflect, scale, sub,
} from '../../core';
import type { Line, Vec3 } from '../../core';
import { texLine, texPlane, texPoint, texSphere, texVec } from '../tex';
import { built, defineOp, fail, ok, type OpOutcome } from './define';

/** The ray leaving `point` after `direction` meets a surface with normal `normal` there. */
function bounce(point: Vec3, direction: Vec3, normal: Vec3): OpOutcome<Line<Vec3>> {
  // reflect() takes L toward the light (away from the surface): the incoming direction reversed.
  const r = reflect(scale(direction, -1), normal);
  return r.kind === 'ok' ? ok({ origin: point, direction: r.value }) : fail(r.reason, r.message);
}

const RAY_PLANE_MISSES = {
  parallel: '{r} is parallel to {π} and off it: it never hits it',
  'in-plane': '{r} runs in {π}: there is no single hit to reflect at',
  'behind-origin': '{π} is behind the origin of {r} (t < 0)',
  degenerate: '{r} has a zero direction, or the hit is beyond the floating-point range',
};

const RAY_SPHERE_MISSES = {
  'no-real-roots': 'the line of {r} passes outside {s}: no real root',
  'behind-origin': '{s} lies behind the origin of {r}: both roots are negative',
  degenerate: '{r} has a zero direction, or the hit is beyond the floating-point range',
  'zero-vector': '{s} has radius 0: it has no normal at the hit',
};

/** The projection and reflection rows. */
export const PROJECTION_OPS = [
  defineOp({
    name: 'project', title: 'projection of b onto a', group: 'projection', result: 'vector', core: ['projectOnto'],
    args: [{ name: 'b', type: 'vector' }, { name: 'a', type: 'vector' }],
    compute: ([b, a]) => built(projectOnto(b, a)),
    symbol: ([b, a]) => `\\operatorname{proj}_{${a}} ${b} = \\dfrac{${a} \\bullet ${b}}{|${a}|^2}\\, ${a}`,
    tex: ([b, a]) => `\\dfrac{${texVec(a)} \\bullet ${texVec(b)}}{|${texVec(a)}|^2}\\, ${texVec(a)}`,
    reasons: { 'zero-vector': 'cannot project onto {a}: it is the zero vector and has no direction' },
  }),
  defineOp({
    name: 'project-onto-plane', title: 'projection of b onto the plane through the origin with normal n', group: 'projection', result: 'vector',
    core: ['projectOntoPlane'], dimensions: [3],
    args: [{ name: 'b', type: 'vector' }, { name: 'n', type: 'vector' }],
    compute: ([b, n]) => built(projectOntoPlane(b, n)),
    symbol: ([b, n]) => `${b} - \\dfrac{${b} \\bullet ${n}}{|${n}|^2}\\, ${n}`,
    tex: ([b, n]) => `${texVec(b)} - \\dfrac{${texVec(b)} \\bullet ${texVec(n)}}{|${texVec(n)}|^2}\\, ${texVec(n)}`,
    reasons: { 'zero-vector': '{n} is the zero vector: it is the normal of no plane' },
  }),
  defineOp({
    name: 'foot-on-line', title: 'projection of point p onto a line (the closest point)', group: 'projection', result: 'point', core: ['closestPointOnLine'],
    args: [{ name: 'p', type: 'point' }, { name: 'l', type: 'linear' }],
    compute: ([p, l]) => {
      const c = closestPointOnLine(p, l);
      return c.kind === 'ok' ? ok(c.value.point) : fail(c.reason, c.message);
    },
    symbol: ([p, l]) => `P_0 + \\dfrac{(${p} - P_0) \\bullet v}{|v|^2}\\, v \\quad (${l} = P_0 + t\\,v)`,
    tex: ([p, l]) => `\\text{foot of } ${texPoint(p)} \\text{ on } ${texLine(l)}`,
    reasons: { 'zero-vector': '{l} has a zero direction: it is no line' },
  }),
  defineOp({
    name: 'foot-on-plane', title: 'projection of point p onto a plane (the closest point)', group: 'projection', result: 'point', core: ['closestPointOnPlane'],
    dimensions: [3],
    args: [{ name: 'p', type: 'point' }, { name: 'π', type: 'plane' }],
    compute: ([p, pl]) => built(closestPointOnPlane(p, pl)),
    symbol: ([p, pl]) => `${p} - \\dfrac{N \\bullet ${p} - d}{|N|^2}\\, N \\quad (${pl}: N \\bullet P = d)`,
    tex: ([p, pl]) => `\\text{foot of } ${texPoint(p)} \\text{ on } ${texPlane(pl)}`,
    reasons: { 'zero-vector': '{π} has a zero normal: it is no plane' },
  }),
  defineOp({
    name: 'reflect', title: 'reflection of l about the normal n', group: 'reflection', result: 'vector', core: ['reflect'],
    args: [{ name: 'l', type: 'vector' }, { name: 'n', type: 'vector' }],
    compute: ([l, n]) => built(reflect(l, n)),
    symbol: ([l, n]) => `2\\,\\dfrac{${n} \\bullet ${l}}{|${n}|^2}\\, ${n} - ${l}`,
    tex: ([l, n]) => `2\\,\\dfrac{${texVec(n)} \\bullet ${texVec(l)}}{|${texVec(n)}|^2}\\, ${texVec(n)} - ${texVec(l)}`,
    reasons: { 'zero-vector': 'cannot reflect about {n}: it is the zero vector' },
  }),
  defineOp({
    name: 'reflect-ray-plane', title: 'the reflected ray where ray r hits plane π', group: 'reflection', result: 'ray',
    core: ['intersectRayPlane', 'reflect'], dimensions: [3],
    args: [{ name: 'r', type: 'ray' }, { name: 'π', type: 'plane' }],
    compute: ([r, pl]) => {
      const h = intersectRayPlane(r, pl);
      return h.kind === 'hit' ? bounce(h.point, r.direction, pl.normal) : fail(h.reason, h.message);
    },
    symbol: ([r, pl]) => `P + t\\,(2\\operatorname{proj}_N(-v) + v) \\quad (P = ${r} \\cap ${pl})`,
    tex: ([r, pl]) => `\\text{reflect } ${texLine(r)} \\text{ at } ${texPlane(pl)}`,
    reasons: RAY_PLANE_MISSES,
  }),
  defineOp({
    name: 'reflect-ray-sphere', title: 'the reflected ray where ray r hits sphere s', group: 'reflection', result: 'ray',
    core: ['intersectRaySphere', 'sub', 'reflect'],
    args: [{ name: 'r', type: 'ray' }, { name: 's', type: 'sphere' }],
    compute: ([r, s]) => {
      const h = intersectRaySphere(r, s);
      return h.kind === 'hit' ? bounce(h.point, r.direction, sub(h.point, s.center)) : fail(h.reason, h.message);
    },
    symbol: ([r, s]) => `P + t\\,(2\\operatorname{proj}_{P - C}(-v) + v) \\quad (P = ${r} \\cap ${s})`,
    tex: ([r, s]) => `\\text{reflect } ${texLine(r)} \\text{ at } ${texSphere(s)}`,
    reasons: RAY_SPHERE_MISSES,
  }),
];

/** The words for a ray's misses of a plane and a sphere (the intersection rows share them). */
export { RAY_PLANE_MISSES, RAY_SPHERE_MISSES };
