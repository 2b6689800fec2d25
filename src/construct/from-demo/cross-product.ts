// The cross-product demo (SPEC topic 7) as a construction: a × b, its length (the
// parallelogram's area), the angle, and a • (a × b), b • (a × b).
import { DEGREES, derived, free, type DemoConversion } from './types';

/** The cross-product demo as a construction. */
export const crossProduct: DemoConversion = {
  demoId: 'cross-product',
  defaults: { a: [2, 0, 1], b: [1, 1, -1] },
  readouts: {
    'a × b': { id: 'c' }, '|a × b|': { id: 'area' }, 'θ°': { id: 'θ', scale: DEGREES }, 'a•(a×b)': { id: 'ac' }, 'b•(a×b)': { id: 'bc' },
  },
  objects: (s) => [
    free('a', 'vector', s.a),
    free('b', 'vector', s.b, { color: 'input2' }),
    derived('c', 'cross', ['a', 'b'], 'a × b'),
    derived('area', 'length', ['c'], '|a × b|'),
    derived('θ', 'angle', ['a', 'b'], 'θ'),
    derived('ac', 'dot', ['a', 'c'], 'a • (a × b)'),
    derived('bc', 'dot', ['b', 'c'], 'b • (a × b)'),
  ],
};
