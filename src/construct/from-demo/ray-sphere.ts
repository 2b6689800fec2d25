// The ray-sphere demo (SPEC topics 18, 19) as a construction: the ray P0 + t v, the sphere
// (C, r), A = C − P0, A • v, |v|², and the hit: t and P.
import { derived, free, type DemoConversion } from './types';

/** The ray-sphere demo as a construction. */
export const raySphere: DemoConversion = {
  demoId: 'ray-sphere',
  defaults: { P0: [-4, 3, 0], v: [2, 0, 0], C: [1, 0, 0], r: 5 },
  readouts: { A: { id: 'A' }, 'A•v': { id: 'Av' }, '|v|²': { id: 'vv' }, t: { id: 't' }, P: { id: 'P' } },
  leavesOut: 'the choice of method (the construction solves the quadratic; the geometric method gives the same hit) and the pitfall',
  objects: (s) => [
    free('P0', 'point', s.P0),
    free('v', 'vector', s.v, { tail: 'P0' }),
    free('C', 'point', s.C, { color: 'input2' }),
    free('r', 'scalar', s.r, { min: 0, max: 6, step: 0.1 }),
    derived('ray', 'ray', ['P0', 'v'], 'P0 + t v'),
    derived('S', 'sphere', ['C', 'r'], 'sphere'),
    derived('A', 'difference', ['C', 'P0'], 'A = C − P0'),
    derived('Av', 'dot', ['A', 'v'], 'A • v'),
    derived('vv', 'dot', ['v', 'v'], '|v|²'),
    derived('t', 'intersect-ray-sphere-t', ['ray', 'S'], 't'),
    derived('P', 'intersect-ray-sphere', ['ray', 'S'], 'P'),
  ],
};
