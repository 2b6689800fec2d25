// The projection demo (SPEC topic 6) as a construction: B onto the vector A (p = proj_A B,
// r = B − p), or onto the plane through the origin with normal N (r = proj_N B, p = B − r).
import { derived, free, type DemoConversion } from './types';

/** The projection demo as a construction. */
export const projection: DemoConversion = {
  demoId: 'projection',
  defaults: { onto: 'A', A: [4, 0, 2], B: [1, 3, 3], N: [0, 2, 1] },
  readouts: {
    p: { id: 'p' }, r: { id: 'r' }, 'p + r': { id: 'sum' },
    'A•B': { id: 'AB' }, '|A|²': { id: 'AA' }, 'B•N': { id: 'BN' }, '|N|²': { id: 'NN' },
  },
  leavesOut: 'the choice "onto": the construction is built for the one chosen',
  objects: (s) => {
    const given = [free('A', 'vector', s.A), free('B', 'vector', s.B, { color: 'input2' }), free('N', 'vector', s.N, { color: 'input3' })];
    const split = s.onto === 'N'
      ? [derived('r', 'project', ['B', 'N'], 'r = proj_N B'), derived('p', 'project-onto-plane', ['B', 'N'], 'p = B − proj_N B'),
        derived('BN', 'dot', ['B', 'N'], 'B • N'), derived('NN', 'dot', ['N', 'N'], '|N|²')]
      : [derived('p', 'project', ['B', 'A'], 'p = proj_A B'), derived('r', 'difference', ['B', 'p'], 'r = B − p'),
        derived('AB', 'dot', ['A', 'B'], 'A • B'), derived('AA', 'dot', ['A', 'A'], '|A|²')];
    return [...given, ...split, derived('sum', 'sum', ['p', 'r'], 'p + r')];
  },
};
