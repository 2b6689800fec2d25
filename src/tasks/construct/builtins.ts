/**
 * The built-in construction tasks, from the notes: build the projection from dot products,
 * a plane's normal, a reflected ray, the closest point of a line, t along a ray to a sphere, a
 * point's distance to a plane, a vector perpendicular to two others, and which side of a plane
 * a point is on. Each has a prompt, hints and a solution; each is checked like any spec.
 */
import { deepFreeze } from '../spec-common';
import type { ConstructTaskSpec } from './task';

type Obj = Readonly<Record<string, unknown>>;
const free = (id: string, type: string, value: unknown, extra: Obj = {}): Obj => ({ id, type, value, ...extra });
const op = (id: string, name: string, ...args: string[]): Obj => ({ id, op: name, args });
const start = (...objects: Obj[]): Obj => ({ version: 1, dimension: 3, objects });

/** A plane given by a point a and a normal N, and a point p (three tasks use it). */
const PLANE_AND_POINT = start(
  free('a', 'point', [1, 0, 1]), free('N', 'vector', [1, 2, 2], { tail: 'a' }), op('π', 'plane', 'a', 'N'), free('p', 'point', [2, 3, 3], { color: 'input2' }),
);

/** The eight built-in construction tasks (deeply frozen). */
export const CONSTRUCT_TASKS: readonly ConstructTaskSpec[] = deepFreeze([
  {
    kind: 'construct', id: 'projection-dot-scale',
    prompt: 'Build the projection of v onto u, proj_u v, with dot products, a ratio and scaling only.',
    start: start(free('u', 'vector', [3, 1, 0]), free('v', 'vector', [1, 2, 2], { color: 'input2' })), locked: ['u', 'v'],
    reference: [op('p', 'project', 'v', 'u')], answer: 'p', tools: ['dot', 'ratio', 'scale'],
    hints: ['proj_u v = ((u • v) / (u • u)) u: a number times u.', 'Build u • v and u • u, divide them, then scale u by the ratio.'],
    solution: [op('uv', 'dot', 'u', 'v'), op('uu', 'dot', 'u', 'u'), op('k', 'ratio', 'uv', 'uu'), op('p', 'scale', 'u', 'k')],
  },
  {
    kind: 'construct', id: 'plane-normal',
    prompt: 'Build a normal vector of the plane through A, B and C (any length, either way).',
    start: start(free('A', 'point', [1, 1, 1]), free('B', 'point', [1, 0, 1]), free('C', 'point', [2, 1, 2])), locked: ['A', 'B', 'C'],
    reference: [op('π', 'plane-through', 'A', 'B', 'C'), op('N', 'normal', 'π')], answer: 'N', match: 'parallel',
    tools: ['vector-between', 'difference', 'cross'],
    hints: ['Two edges of the triangle lie in the plane: B − A and C − A.', 'Their cross product is perpendicular to both.'],
    solution: [op('e1', 'vector-between', 'A', 'B'), op('e2', 'vector-between', 'A', 'C'), op('N', 'cross', 'e1', 'e2')],
  },
  {
    kind: 'construct', id: 'reflect-ray-plane',
    prompt: 'Build the ray that the ray r becomes when it reflects off the plane π: it starts where r hits π.',
    start: start(
      free('P0', 'point', [-3, 0, 4]), free('v', 'vector', [1, 0, -1], { tail: 'P0' }), op('r', 'ray', 'P0', 'v'),
      free('a', 'point', [0, 0, 0]), free('N', 'vector', [0, 0.5, 2], { tail: 'a' }), op('π', 'plane', 'a', 'N'),
    ),
    locked: ['r', 'π'],
    reference: [op('R', 'reflect-ray-plane', 'r', 'π')], answer: 'R', forbid: ['reflect-ray-plane', 'reflect-ray-sphere'],
    hints: ['First find the hit: where r meets π.', 'reflect(L, N) reflects L, which points away from the surface: L = −v.', 'The reflected ray starts at the hit and runs along the reflected direction.'],
    solution: [
      free('neg', 'scalar', -1), op('L', 'scale', 'v', 'neg'), op('d', 'reflect', 'L', 'N'), op('H', 'intersect-ray-plane', 'r', 'π'), op('R', 'ray', 'H', 'd'),
    ],
  },
  {
    kind: 'construct', id: 'closest-point-line',
    prompt: 'Build the point F of the line l closest to the point p (the foot of the perpendicular).',
    start: start(free('A', 'point', [0, 1, 0]), free('d', 'vector', [2, 1, 0], { tail: 'A' }), op('l', 'line', 'A', 'd'), free('p', 'point', [1, 3, 2], { color: 'input2' })),
    locked: ['l'],
    reference: [op('F', 'foot-on-line', 'p', 'l')], answer: 'F', tools: ['vector-between', 'difference', 'dot', 'ratio', 'scale', 'translate', 'point-at'],
    hints: ['F = A + t d for the t at which p − F is perpendicular to d.', 't = ((p − A) • d) / (d • d).'],
    solution: [op('w', 'vector-between', 'A', 'p'), op('wd', 'dot', 'w', 'd'), op('dd', 'dot', 'd', 'd'), op('t', 'ratio', 'wd', 'dd'), op('F', 'point-at', 'l', 't')],
  },
  {
    kind: 'construct', id: 'ray-sphere-t',
    prompt: 'Find t, the parameter along the ray P0 + t v of its first hit with the sphere S (undefined when it misses).',
    start: start(
      free('P0', 'point', [-5, 0.5, 0]), free('v', 'vector', [2, 0, 0], { tail: 'P0' }), op('ray', 'ray', 'P0', 'v'),
      free('C', 'point', [0, 0, 0], { color: 'input2' }), free('r', 'scalar', 2, { min: 0.5, max: 4, step: 0.1 }), op('S', 'sphere', 'C', 'r'),
    ),
    locked: ['ray', 'S'],
    reference: [op('t', 'intersect-ray-sphere-t', 'ray', 'S')], answer: 't', forbid: ['intersect-ray-sphere-t'],
    hints: ['The hit point H is P0 + t v: find H first.', 'Then t = ((H − P0) • v) / (v • v).'],
    solution: [op('H', 'intersect-ray-sphere', 'ray', 'S'), op('w', 'vector-between', 'P0', 'H'), op('wv', 'dot', 'w', 'v'), op('vv', 'dot', 'v', 'v'), op('t', 'ratio', 'wv', 'vv')],
  },
  {
    kind: 'construct', id: 'distance-point-plane',
    prompt: 'Build the distance from the point p to the plane π through a with normal N.',
    start: PLANE_AND_POINT, locked: ['π', 'p'],
    reference: [op('dist', 'distance-point-plane', 'p', 'π')], answer: 'dist',
    forbid: ['distance-point-plane', 'signed-distance', 'foot-on-plane', 'side'],
    hints: ['The distance is the length of the projection of p − a onto N.', 'N need not be a unit vector: project, then take the length.'],
    solution: [op('w', 'vector-between', 'a', 'p'), op('pr', 'project', 'w', 'N'), op('dist', 'length', 'pr')],
  },
  {
    kind: 'construct', id: 'perpendicular-to-both',
    prompt: 'Build a vector perpendicular to both u and v (any length, either way).',
    start: start(free('u', 'vector', [2, 0, 1]), free('v', 'vector', [1, 1, -1], { color: 'input2' })), locked: ['u', 'v'],
    reference: [op('n', 'cross', 'u', 'v')], answer: 'n', match: 'parallel', forbid: ['plane', 'plane-through', 'normal', 'polygon-normal'],
    hints: ['The cross product of two vectors is perpendicular to both.'],
    solution: [op('n', 'cross', 'v', 'u')],
  },
  {
    kind: 'construct', id: 'which-side',
    prompt: 'Build a number whose sign says which side of the plane π the point p is on: positive on the side N points to, negative on the other.',
    start: PLANE_AND_POINT, locked: ['π'],
    reference: [op('s', 'side', 'p', 'π')], answer: 's', match: 'sign', forbid: ['side', 'signed-distance', 'distance-point-plane', 'foot-on-plane'],
    hints: ['p − a points from the plane to p.', 'Its dot product with N is positive when it leans toward N.'],
    solution: [op('w', 'vector-between', 'a', 'p'), op('s', 'dot', 'N', 'w')],
  },
] as ConstructTaskSpec[]);

/** The built-in construction task with this id, or undefined. */
export function builtInConstructTask(id: string): ConstructTaskSpec | undefined {
  return CONSTRUCT_TASKS.find((t) => t.id === id);
}
