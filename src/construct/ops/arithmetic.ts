/**
 * Rows of the op table: vector arithmetic and measures (SPEC topics 2–7) — sum, difference,
 * scale, dot, cross, length, normalize, angle, the triple product — and the ratio of two numbers.
 */
import { add, angleBetween, cross, det3, dot, length, normalize, ratio, scale, sub, vectorBetween } from '../../core';
import { texMatrix, texNum, texPoint, texTerm, texVec } from '../tex';
import { built, defineOp, ok } from './define';

const ZERO_ANGLE = 'a zero vector ({a} or {b}) makes no angle';

/** The arithmetic and measure rows. */
export const ARITHMETIC_OPS = [
  defineOp({
    name: 'sum', title: 'sum of two vectors a + b', group: 'arithmetic', result: 'vector', core: ['add'],
    args: [{ name: 'a', type: 'vector' }, { name: 'b', type: 'vector' }],
    compute: ([a, b]) => ok(add(a, b)),
    symbol: ([a, b]) => `${a} + ${b}`,
    tex: ([a, b]) => `${texVec(a)} + ${texVec(b)}`,
  }),
  defineOp({
    name: 'difference', title: 'difference a − b (of points: the vector from b to a)', group: 'arithmetic', result: 'vector', core: ['sub'],
    args: [{ name: 'a', type: 'vec' }, { name: 'b', type: 'vec' }],
    compute: ([a, b]) => ok(sub(a, b)),
    symbol: ([a, b]) => `${a} - ${b}`,
    tex: ([a, b]) => `${texVec(a)} - ${texVec(b)}`,
  }),
  defineOp({
    name: 'vector-between', title: 'vector from point p to point q, q − p', group: 'arithmetic', result: 'vector', core: ['vectorBetween'],
    args: [{ name: 'p', type: 'point' }, { name: 'q', type: 'point' }],
    compute: ([p, q]) => ok(vectorBetween(p, q)),
    symbol: ([p, q]) => `${q} - ${p}`,
    tex: ([p, q]) => `${texPoint(q)} - ${texPoint(p)}`,
  }),
  defineOp({
    name: 'translate', title: 'point P moved by vector v, P + v', group: 'arithmetic', result: 'point', core: ['add'],
    args: [{ name: 'P', type: 'point' }, { name: 'v', type: 'vector' }],
    compute: ([p, v]) => ok(add(p, v)),
    symbol: ([p, v]) => `${p} + ${v}`,
    tex: ([p, v]) => `${texPoint(p)} + ${texVec(v)}`,
  }),
  defineOp({
    name: 'scale', title: 'vector times a number, k v', group: 'arithmetic', result: 'vector', core: ['scale'],
    args: [{ name: 'v', type: 'vec' }, { name: 'k', type: 'scalar' }],
    compute: ([v, k]) => ok(scale(v, k)),
    symbol: ([v, k]) => `${k}\\,${v}`,
    tex: ([v, k]) => `${texTerm(k)}\\,${texVec(v)}`,
  }),
  defineOp({
    name: 'ratio', title: 'ratio of two numbers a / b', group: 'arithmetic', result: 'scalar', core: ['ratio'],
    args: [{ name: 'a', type: 'scalar' }, { name: 'b', type: 'scalar' }],
    compute: ([a, b]) => built(ratio(a, b)),
    symbol: ([a, b]) => `\\dfrac{${a}}{${b}}`,
    tex: ([a, b]) => `\\dfrac{${texNum(a)}}{${texNum(b)}}`,
    reasons: { 'zero-divisor': '{b} is zero (or too small): the ratio {a} / {b} is undefined' },
  }),
  defineOp({
    name: 'dot', title: 'dot product a • b', group: 'measure', result: 'scalar', core: ['dot'],
    args: [{ name: 'a', type: 'vec' }, { name: 'b', type: 'vec' }],
    compute: ([a, b]) => ok(dot(a, b)),
    symbol: ([a, b]) => `${a} \\bullet ${b}`,
    tex: ([a, b]) => `${texVec(a)} \\bullet ${texVec(b)}`,
  }),
  defineOp({
    name: 'cross', title: 'cross product a × b', group: 'measure', result: 'vector', core: ['cross'], dimensions: [3],
    args: [{ name: 'a', type: 'vec' }, { name: 'b', type: 'vec' }],
    compute: ([a, b]) => ok(cross(a, b)),
    symbol: ([a, b]) => `${a} \\times ${b}`,
    tex: ([a, b]) => `${texVec(a)} \\times ${texVec(b)}`,
  }),
  defineOp({
    name: 'length', title: 'length |v|', group: 'measure', result: 'scalar', core: ['length'],
    args: [{ name: 'v', type: 'vec' }],
    compute: ([v]) => ok(length(v)),
    symbol: ([v]) => `|${v}|`,
    tex: ([v]) => `|${texVec(v)}|`,
  }),
  defineOp({
    name: 'normalize', title: 'unit vector v / |v|', group: 'measure', result: 'vector', core: ['normalize'],
    args: [{ name: 'v', type: 'vector' }],
    compute: ([v]) => built(normalize(v)),
    symbol: ([v]) => `\\dfrac{${v}}{|${v}|}`,
    tex: ([v]) => `\\dfrac{${texVec(v)}}{|${texVec(v)}|}`,
    reasons: { 'zero-vector': '{v} is the zero vector: it has no direction, so no unit vector' },
  }),
  defineOp({
    name: 'angle', title: 'angle θ between a and b (radians)', group: 'measure', result: 'scalar', core: ['angleBetween'],
    args: [{ name: 'a', type: 'vector' }, { name: 'b', type: 'vector' }],
    compute: ([a, b]) => built(angleBetween(a, b)),
    symbol: ([a, b]) => `\\arccos \\dfrac{${a} \\bullet ${b}}{|${a}|\\,|${b}|}`,
    tex: ([a, b]) => `\\angle(${texVec(a)}, ${texVec(b)})`,
    reasons: { 'zero-vector': ZERO_ANGLE },
  }),
  defineOp({
    name: 'triple', title: 'triple product det [u; v; w] = u • (v × w)', group: 'measure', result: 'scalar', core: ['det3'], dimensions: [3],
    args: [{ name: 'u', type: 'vec' }, { name: 'v', type: 'vec' }, { name: 'w', type: 'vec' }],
    compute: ([u, v, w]) => ok(det3(u, v, w)),
    symbol: ([u, v, w]) => `${u} \\bullet (${v} \\times ${w})`,
    tex: ([u, v, w]) => `\\det ${texMatrix([u, v, w])}`,
  }),
];
