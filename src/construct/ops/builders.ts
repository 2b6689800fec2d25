/**
 * Rows of the op table that build objects from others (SPEC topics 9, 10, 15): lines, rays and
 * segments from a point and a direction or two points, the point at t, planes from a point and
 * a normal, three points or a normal and d, spheres, polygons — and what can be read back from
 * them (a plane's normal and d, a line's origin and direction, a sphere's centre and radius, a
 * polygon's normal).
 */
import { length, lineThrough, planeFromPointNormal, planeFromPoints, pointAt, polygonNormal } from '../../core';
import type { Line, Vec3 } from '../../core';
import { MAX_VERTICES } from '../limits';
import { planarPolygon } from '../planar';
import { texLine, texNum, texPlane, texPoint, texPolygon, texSphere, texVec } from '../tex';
import { built, defineOp, fail, ok, type OpOutcome } from './define';

const COINCIDENT = '{p} and {q} coincide: two equal points fix no line';
const ZERO_DIRECTION = '{v} is the zero vector: it gives no direction';

function along(origin: Vec3, direction: Vec3): OpOutcome<Line<Vec3>> {
  return length(direction) === 0 ? fail('zero-vector', 'the direction is the zero vector') : ok({ origin, direction });
}

/** The rows that build objects, and the accessors. */
export const BUILDER_OPS = [
  defineOp({
    name: 'line', title: 'line through P along v', group: 'build', result: 'line', core: ['length'],
    args: [{ name: 'P', type: 'point' }, { name: 'v', type: 'vector' }],
    compute: ([p, v]) => along(p, v),
    symbol: ([p, v]) => `${p} + t\\,${v}`,
    tex: ([p, v]) => texLine({ origin: p, direction: v }),
    reasons: { 'zero-vector': ZERO_DIRECTION },
  }),
  defineOp({
    name: 'line-through', title: 'line through two points p, q', group: 'build', result: 'line', core: ['lineThrough'],
    args: [{ name: 'p', type: 'point' }, { name: 'q', type: 'point' }],
    compute: ([p, q]) => built(lineThrough(p, q)),
    symbol: ([p, q]) => `${p} + t\\,(${q} - ${p})`,
    tex: ([p, q]) => `${texPoint(p)} + t\\,(${texPoint(q)} - ${texPoint(p)})`,
    reasons: { coincident: COINCIDENT },
  }),
  defineOp({
    name: 'ray', title: 'ray from P along v', group: 'build', result: 'ray', core: ['length'],
    args: [{ name: 'P', type: 'point' }, { name: 'v', type: 'vector' }],
    compute: ([p, v]) => along(p, v),
    symbol: ([p, v]) => `${p} + t\\,${v},\\ t \\ge 0`,
    tex: ([p, v]) => `${texLine({ origin: p, direction: v })},\\ t \\ge 0`,
    reasons: { 'zero-vector': ZERO_DIRECTION },
  }),
  defineOp({
    name: 'ray-through', title: 'ray from p through q', group: 'build', result: 'ray', core: ['lineThrough'],
    args: [{ name: 'p', type: 'point' }, { name: 'q', type: 'point' }],
    compute: ([p, q]) => built(lineThrough(p, q)),
    symbol: ([p, q]) => `${p} + t\\,(${q} - ${p}),\\ t \\ge 0`,
    tex: ([p, q]) => `${texPoint(p)} + t\\,(${texPoint(q)} - ${texPoint(p)}),\\ t \\ge 0`,
    reasons: { coincident: COINCIDENT },
  }),
  defineOp({
    name: 'segment', title: 'segment from p to q', group: 'build', result: 'segment', core: ['lineThrough'],
    args: [{ name: 'p', type: 'point' }, { name: 'q', type: 'point' }],
    compute: ([p, q]) => built(lineThrough(p, q)),
    symbol: ([p, q]) => `${p} + t\\,(${q} - ${p}),\\ 0 \\le t \\le 1`,
    tex: ([p, q]) => `${texPoint(p)} + t\\,(${texPoint(q)} - ${texPoint(p)}),\\ 0 \\le t \\le 1`,
    reasons: { coincident: COINCIDENT },
  }),
  defineOp({
    name: 'point-at', title: 'point at parameter t of a line, ray or segment', group: 'build', result: 'point', core: ['pointAt'],
    args: [{ name: 'l', type: 'linear' }, { name: 't', type: 'scalar' }],
    compute: ([l, t]) => ok(pointAt(l, t)),
    symbol: ([l, t]) => `${l}(${t})`,
    tex: ([l, t]) => `${texPoint(l.origin)} + ${texNum(t)}\\,${texVec(l.direction)}`,
  }),
  defineOp({
    name: 'plane', title: 'plane through a with normal N', group: 'build', result: 'plane', core: ['planeFromPointNormal'], dimensions: [3],
    args: [{ name: 'a', type: 'point' }, { name: 'N', type: 'vector' }],
    compute: ([a, n]) => built(planeFromPointNormal(a, n)),
    symbol: ([a, n]) => `${n} \\bullet P = ${n} \\bullet ${a}`,
    tex: ([a, n]) => `${texVec(n)} \\bullet P = ${texVec(n)} \\bullet ${texPoint(a)}`,
    reasons: { 'zero-vector': '{N} is the zero vector: it is the normal of no plane' },
  }),
  defineOp({
    name: 'plane-through', title: 'plane through three points a, b, c', group: 'build', result: 'plane', core: ['planeFromPoints'], dimensions: [3],
    args: [{ name: 'a', type: 'point' }, { name: 'b', type: 'point' }, { name: 'c', type: 'point' }],
    compute: ([a, b, c]) => built(planeFromPoints(a, b, c)),
    symbol: ([a, b, c]) => `N = (${b} - ${a}) \\times (${c} - ${a}),\\ N \\bullet P = N \\bullet ${a}`,
    tex: ([a, b, c]) => `(${texPoint(b)} - ${texPoint(a)}) \\times (${texPoint(c)} - ${texPoint(a)})`,
    reasons: {
      coincident: 'two of {a}, {b}, {c} coincide: they fix no plane',
      collinear: '{a}, {b} and {c} lie on one line: they fix no plane',
    },
  }),
  defineOp({
    name: 'plane-normal-d', title: 'plane N • P = d', group: 'build', result: 'plane', core: ['length'], dimensions: [3],
    args: [{ name: 'N', type: 'vector' }, { name: 'd', type: 'scalar' }],
    compute: ([n, d]) => (length(n) === 0 ? fail('zero-vector', 'the normal is the zero vector') : ok({ normal: n, d })),
    symbol: ([n, d]) => `${n} \\bullet P = ${d}`,
    tex: ([n, d]) => texPlane({ normal: n, d }),
    reasons: { 'zero-vector': '{N} is the zero vector: it is the normal of no plane' },
  }),
  defineOp({
    name: 'sphere', title: 'sphere with centre C and radius r', group: 'build', result: 'sphere', core: [],
    args: [{ name: 'C', type: 'point' }, { name: 'r', type: 'scalar' }],
    compute: ([c, r]) => (r < 0 ? fail('negative-radius') : ok({ center: c, radius: r })),
    symbol: ([c, r]) => `|P - ${c}| = ${r}`,
    tex: ([c, r]) => texSphere({ center: c, radius: r }),
    reasons: { 'negative-radius': 'the radius {r} is negative: there is no such sphere' },
  }),
  defineOp({
    name: 'polygon', title: 'polygon through three or more points in one plane', group: 'build', result: 'polygon',
    core: ['polygonNormal', 'planeFromPointNormal', 'signedDistancePointPlane'],
    args: [{ name: 'p', type: 'point' }], variadic: { min: 3, max: MAX_VERTICES },
    compute: (points) => { const r = planarPolygon(points as unknown as readonly Vec3[]); return r.kind === 'ok' ? ok(r.value) : fail(r.reason, r.message); },
    symbol: (names) => names.join(' \\to '),
    tex: (points) => texPolygon(points as unknown as readonly Vec3[]),
    reasons: {
      collinear: 'the vertices lie on one line (or cancel out): the polygon has no area',
      'too-few-vertices': 'a polygon needs at least three vertices',
      'not-planar': 'the vertices do not lie in one plane',
    },
  }),
  defineOp({
    name: 'polygon-normal', title: "polygon's normal N (counter-clockwise vertices)", group: 'build', result: 'vector', core: ['polygonNormal'], dimensions: [3],
    args: [{ name: 'Q', type: 'polygon' }],
    compute: ([q]) => built(polygonNormal(q)),
    symbol: ([q]) => `N_{${q}}`,
    tex: ([q]) => `N(${texPolygon(q)})`,
    reasons: { collinear: 'the polygon {Q} has no area: it has no normal' },
  }),
  defineOp({
    name: 'normal', title: "plane's normal N", group: 'build', result: 'vector', core: [], dimensions: [3],
    args: [{ name: 'π', type: 'plane' }],
    compute: ([p]) => ok(p.normal),
    symbol: ([p]) => `N_{${p}}`,
    tex: ([p]) => `N(${texPlane(p)})`,
  }),
  defineOp({
    name: 'offset', title: "plane's d in N • P = d", group: 'build', result: 'scalar', core: [], dimensions: [3],
    args: [{ name: 'π', type: 'plane' }],
    compute: ([p]) => ok(p.d),
    symbol: ([p]) => `d_{${p}}`,
    tex: ([p]) => `d(${texPlane(p)})`,
  }),
  defineOp({
    name: 'origin', title: 'origin of a line, ray or segment', group: 'build', result: 'point', core: [],
    args: [{ name: 'l', type: 'linear' }],
    compute: ([l]) => ok(l.origin),
    symbol: ([l]) => `${l}(0)`,
    tex: ([l]) => texPoint(l.origin),
  }),
  defineOp({
    name: 'direction', title: 'direction of a line, ray or segment', group: 'build', result: 'vector', core: [],
    args: [{ name: 'l', type: 'linear' }],
    compute: ([l]) => ok(l.direction),
    symbol: ([l]) => `v_{${l}}`,
    tex: ([l]) => texVec(l.direction),
  }),
  defineOp({
    name: 'center', title: "sphere's centre", group: 'build', result: 'point', core: [],
    args: [{ name: 's', type: 'sphere' }],
    compute: ([s]) => ok(s.center),
    symbol: ([s]) => `C_{${s}}`,
    tex: ([s]) => texPoint(s.center),
  }),
  defineOp({
    name: 'radius', title: "sphere's radius", group: 'build', result: 'scalar', core: [],
    args: [{ name: 's', type: 'sphere' }],
    compute: ([s]) => ok(s.radius),
    symbol: ([s]) => `r_{${s}}`,
    tex: ([s]) => texNum(s.radius),
  }),
];
