/**
 * Rows of the op table: distances (SPEC topics 13, 14; two lines, 23) and orientation — which
 * side of a plane a point is on, and the turn from one vector to another (topic 3's signs).
 */
import {
  closestPointsOfLines, distanceLineLine, distancePointLine, distancePointPlane, sideOfPlane, signedDistancePointPlane, turnSign,
} from '../../core';
import { texLine, texPoint, texTerm, texVec } from '../tex';
import { built, defineOp, fail, ok } from './define';

const ZERO_NORMAL = { 'zero-vector': '{π} has a zero normal: it is no plane' };

/** The distance and orientation rows. */
export const DISTANCE_OPS = [
  defineOp({
    name: 'distance-point-line', title: 'distance from point p to a line', group: 'distance', result: 'scalar', core: ['distancePointLine'],
    args: [{ name: 'p', type: 'point' }, { name: 'l', type: 'linear' }],
    compute: ([p, l]) => built(distancePointLine(p, l)),
    symbol: ([p, l]) => `\\dfrac{|v \\times (${p} - P_0)|}{|v|} \\quad (${l} = P_0 + t\\,v)`,
    tex: ([p, l]) => `\\operatorname{dist}(${texPoint(p)},\\ ${texLine(l)})`,
    reasons: { 'zero-vector': '{l} has a zero direction: it is no line' },
  }),
  defineOp({
    name: 'distance-point-plane', title: 'distance from point p to a plane', group: 'distance', result: 'scalar', core: ['distancePointPlane'], dimensions: [3],
    args: [{ name: 'p', type: 'point' }, { name: 'π', type: 'plane' }],
    compute: ([p, pl]) => built(distancePointPlane(p, pl)),
    symbol: ([p, pl]) => `\\dfrac{|N \\bullet ${p} - d|}{|N|} \\quad (${pl}: N \\bullet P = d)`,
    tex: ([p, pl]) => `\\dfrac{|${texVec(pl.normal)} \\bullet ${texPoint(p)} - ${texTerm(pl.d)}|}{|${texVec(pl.normal)}|}`,
    reasons: ZERO_NORMAL,
  }),
  defineOp({
    name: 'signed-distance', title: 'signed distance from point p to a plane (positive on the side N points to)', group: 'distance', result: 'scalar',
    core: ['signedDistancePointPlane'], dimensions: [3],
    args: [{ name: 'p', type: 'point' }, { name: 'π', type: 'plane' }],
    compute: ([p, pl]) => built(signedDistancePointPlane(p, pl)),
    symbol: ([p, pl]) => `\\dfrac{N \\bullet ${p} - d}{|N|} \\quad (${pl}: N \\bullet P = d)`,
    tex: ([p, pl]) => `\\dfrac{${texVec(pl.normal)} \\bullet ${texPoint(p)} - ${texTerm(pl.d)}}{|${texVec(pl.normal)}|}`,
    reasons: ZERO_NORMAL,
  }),
  defineOp({
    name: 'distance-line-line', title: 'distance between two lines', group: 'distance', result: 'scalar', core: ['distanceLineLine'],
    args: [{ name: 'l', type: 'linear' }, { name: 'm', type: 'linear' }],
    compute: ([l, m]) => built(distanceLineLine(l, m)),
    symbol: ([l, m]) => `\\dfrac{|(P_1 - P_0) \\bullet (v_0 \\times v_1)|}{|v_0 \\times v_1|} \\quad (${l}, ${m})`,
    tex: ([l, m]) => `\\operatorname{dist}(${texLine(l)},\\ ${texLine(m)})`,
    reasons: { 'zero-vector': '{l} or {m} has a zero direction: it is no line' },
  }),
  defineOp({
    name: 'closest-point', title: 'the point of line l closest to line m', group: 'distance', result: 'point', core: ['closestPointsOfLines'],
    args: [{ name: 'l', type: 'linear' }, { name: 'm', type: 'linear' }],
    compute: ([l, m]) => {
      const c = closestPointsOfLines(l, m);
      return c.kind === 'ok' ? ok(c.value.p) : fail(c.reason, c.message);
    },
    symbol: ([l, m]) => `P_0 + \\dfrac{((P_1 - P_0) \\times v_1) \\bullet N}{|N|^2}\\, v_0 \\quad (N = v_0 \\times v_1;\\ ${l}, ${m})`,
    tex: ([l, m]) => `\\text{closest point of } ${texLine(l)} \\text{ to } ${texLine(m)}`,
    reasons: {
      parallel: '{l} and {m} are parallel: every point of one is equally close to the other',
      'zero-vector': '{l} or {m} has a zero direction: it is no line',
    },
  }),
  defineOp({
    name: 'side', title: 'which side of plane π point p is on: +1, 0 or −1', group: 'orientation', result: 'scalar', core: ['sideOfPlane'], dimensions: [3],
    args: [{ name: 'p', type: 'point' }, { name: 'π', type: 'plane' }],
    compute: ([p, pl]) => built(sideOfPlane(p, pl)),
    symbol: ([p, pl]) => `\\operatorname{sign}(N \\bullet ${p} - d) \\quad (${pl}: N \\bullet P = d)`,
    tex: ([p, pl]) => `\\operatorname{sign}(${texVec(pl.normal)} \\bullet ${texPoint(p)} - ${texTerm(pl.d)})`,
    reasons: ZERO_NORMAL,
  }),
  defineOp({
    name: 'turn', title: 'turn from u to v seen from +z: +1 counter-clockwise, −1 clockwise, 0 none', group: 'orientation', result: 'scalar',
    core: ['turnSign'],
    args: [{ name: 'u', type: 'vector' }, { name: 'v', type: 'vector' }],
    compute: ([u, v]) => ok(turnSign(u, v)),
    symbol: ([u, v]) => `\\operatorname{sign} \\det \\begin{bmatrix} ${u}_x & ${u}_y \\\\ ${v}_x & ${v}_y \\end{bmatrix}`,
    tex: ([u, v]) => `\\operatorname{sign}(${texTerm(u[0])} \\cdot ${texTerm(v[1])} - ${texTerm(u[1])} \\cdot ${texTerm(v[0])})`,
  }),
];
