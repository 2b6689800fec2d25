// The plane demo (SPEC topic 10) as a construction: the plane through P1, P2, P3, its edges,
// normal N and D in N • P = D, and the notes' normal (P1 − P2) × (P3 − P1).
import { derived, free, type DemoConversion } from './types';

/** The plane demo as a construction. */
export const plane: DemoConversion = {
  demoId: 'plane',
  defaults: { P1: [2, 0, 0], P2: [0, 2, 0], P3: [0, 0, 2] },
  readouts: { 'P2 − P1': { id: 'e1' }, 'P3 − P1': { id: 'e2' }, N: { id: 'N' }, D: { id: 'D' }, 'N (notes)': { id: 'Nnotes' } },
  objects: (s) => [
    free('P1', 'point', s.P1),
    free('P2', 'point', s.P2, { color: 'input2' }),
    free('P3', 'point', s.P3, { color: 'input3' }),
    derived('e1', 'vector-between', ['P1', 'P2'], 'P2 − P1'),
    derived('e2', 'vector-between', ['P1', 'P3'], 'P3 − P1'),
    derived('π', 'plane-through', ['P1', 'P2', 'P3'], 'N • P = D'),
    derived('N', 'normal', ['π'], 'N'),
    derived('D', 'offset', ['π'], 'D'),
    derived('e1notes', 'vector-between', ['P2', 'P1'], 'P1 − P2'),
    derived('Nnotes', 'cross', ['e1notes', 'e2'], 'N (notes)'),
  ],
};
