// The ray-polygon demo (SPEC topic 22) as a construction: the quadrilateral p0 p1 p2 p3 with
// p2 = p0 + α (p1 − p0) + β (p3 − p0), its normal and D, and the hit: t and P.
import { derived, free, type DemoConversion } from './types';

/** The ray-polygon demo as a construction. */
export const rayPolygon: DemoConversion = {
  demoId: 'ray-polygon',
  defaults: { P0: [0.5, 0.5, 5], v: [-0.25, 0.25, -2], p0: [-2, -2, 0], p1: [2, -2, 0.5], p3: [-2, 2, 0.5], α: 1.2, β: 1 },
  readouts: { p2: { id: 'p2' }, N: { id: 'N' }, D: { id: 'D' }, 'N•v': { id: 'Nv' }, t: { id: 't' }, P: { id: 'P' } },
  leavesOut: 'the reportInPlane toggle (a ray in the polygon\'s plane is crossed with the edges, the toggle\'s default)',
  objects: (s) => [
    free('P0', 'point', s.P0),
    free('v', 'vector', s.v, { tail: 'P0' }),
    free('p0', 'point', s.p0, { color: 'input2' }),
    free('p1', 'point', s.p1, { color: 'input2' }),
    free('p3', 'point', s.p3, { color: 'input2' }),
    free('α', 'scalar', s.α, { min: 0.6, max: 2, step: 0.05 }),
    free('β', 'scalar', s.β, { min: 0.6, max: 2, step: 0.05 }),
    derived('e1', 'difference', ['p1', 'p0'], 'p1 − p0'),
    derived('e3', 'difference', ['p3', 'p0'], 'p3 − p0'),
    derived('a1', 'scale', ['e1', 'α'], 'α (p1 − p0)'),
    derived('b3', 'scale', ['e3', 'β'], 'β (p3 − p0)'),
    derived('s', 'sum', ['a1', 'b3']),
    derived('p2', 'translate', ['p0', 's'], 'p2'),
    derived('Q', 'polygon', ['p0', 'p1', 'p2', 'p3'], 'p0 p1 p2 p3'),
    derived('N', 'polygon-normal', ['Q'], 'N'),
    derived('π', 'plane', ['p0', 'N'], 'N • P = D'),
    derived('D', 'offset', ['π'], 'D'),
    derived('Nv', 'dot', ['N', 'v'], 'N • v'),
    derived('ray', 'ray', ['P0', 'v'], 'P0 + t v'),
    derived('t', 'intersect-ray-polygon-t', ['ray', 'Q'], 't'),
    derived('P', 'intersect-ray-polygon', ['ray', 'Q'], 'P'),
  ],
};
