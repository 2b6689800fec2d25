// The reflection demo (SPEC topic 17) as a construction: p = proj_N L, q = p − L, R = 2p − L,
// their lengths and the angles of L and R with N.
import { DEGREES, derived, free, type DemoConversion } from './types';

/** The reflection demo as a construction. */
export const reflection: DemoConversion = {
  demoId: 'reflection',
  defaults: { L: [-2, 2, 1], N: [0, 1.5, 0] },
  readouts: {
    'N•L': { id: 'NL' }, p: { id: 'p' }, q: { id: 'q' }, R: { id: 'R' }, '|R|': { id: 'lR' }, '|L|': { id: 'lL' },
    'θL°': { id: 'θL', scale: DEGREES }, 'θR°': { id: 'θR', scale: DEGREES },
  },
  objects: (s) => [
    free('L', 'vector', s.L),
    free('N', 'vector', s.N, { color: 'input2' }),
    derived('NL', 'dot', ['N', 'L'], 'N • L'),
    derived('p', 'project', ['L', 'N'], 'p = proj_N L'),
    derived('q', 'difference', ['p', 'L'], 'q = p − L'),
    derived('R', 'reflect', ['L', 'N'], 'R = 2p − L'),
    derived('lR', 'length', ['R'], '|R|'),
    derived('lL', 'length', ['L'], '|L|'),
    derived('θL', 'angle', ['L', 'N'], 'θL'),
    derived('θR', 'angle', ['R', 'N'], 'θR'),
  ],
};
