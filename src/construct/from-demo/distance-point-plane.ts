// The distance-point-plane demo (SPEC topic 14) as a construction: the plane through a with
// normal N, and p's projection, signed distance, distance and foot.
import { derived, free, type DemoConversion } from './types';

/** The distance-point-plane demo as a construction. */
export const distancePointPlane: DemoConversion = {
  demoId: 'distance-point-plane',
  defaults: { a: [1, 0, 1], N: [1, 2, 0], p: [2, 3, 2] },
  readouts: {
    D: { id: 'D' }, 'N • p': { id: 'Np' }, 'p − a': { id: 'w' }, 'proj_N (p − a)': { id: 'proj' },
    'signed dist': { id: 'sd' }, dist: { id: 'dist' }, foot: { id: 'foot' },
  },
  objects: (s) => [
    free('a', 'point', s.a),
    free('N', 'vector', s.N, { tail: 'a' }),
    free('p', 'point', s.p, { color: 'input2' }),
    derived('π', 'plane', ['a', 'N'], 'N • P = D'),
    derived('D', 'offset', ['π'], 'D'),
    derived('Np', 'dot', ['N', 'p'], 'N • p'),
    derived('w', 'vector-between', ['a', 'p'], 'p − a'),
    derived('proj', 'project', ['w', 'N'], 'proj_N (p − a)'),
    derived('sd', 'signed-distance', ['p', 'π'], 'signed dist'),
    derived('dist', 'distance-point-plane', ['p', 'π'], 'dist'),
    derived('foot', 'foot-on-plane', ['p', 'π'], 'foot'),
  ],
};
