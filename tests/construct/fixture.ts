// Shared by the construct tests (not a test file): free objects of every type, and helpers
// that add derived objects and evaluate them.
import { expect } from 'vitest';
import { evaluate, parseConstruction, type Construction, type ObjectResult } from '../../src/construct';

/** Free objects of every type (3D): vectors, points, scalars, lines, rays, planes, a sphere, a square at z = 1. */
export const FREE = [
  { id: 'u', type: 'vector', value: [3, 1, 0] },
  { id: 'v', type: 'vector', value: [1, 2, 2] },
  { id: 'w', type: 'vector', value: [0, -1, 4] },
  { id: 'z', type: 'vector', value: [0, 0, 0] },
  { id: 'P', type: 'point', value: [1, 2, 3] },
  { id: 'Q', type: 'point', value: [4, 0, -1] },
  { id: 'R', type: 'point', value: [0, 5, 1] },
  { id: 'k', type: 'scalar', value: 2.5 },
  { id: 'm', type: 'scalar', value: -4 },
  { id: 'zero', type: 'scalar', value: 0 },
  { id: 'c0', type: 'point', value: [-1, -1, 1] },
  { id: 'c1', type: 'point', value: [1, -1, 1] },
  { id: 'c2', type: 'point', value: [1, 1, 1] },
  { id: 'c3', type: 'point', value: [-1, 1, 1] },
  { id: 'l', type: 'line', value: { origin: [0, 0, 0], direction: [1, 1, 0] } },
  { id: 'l2', type: 'line', value: { origin: [0, 0, 3], direction: [0, 1, 1] } },
  { id: 'l3', type: 'line', value: { origin: [2, 0, 0], direction: [0, 1, 0] } },
  { id: 'lp', type: 'line', value: { origin: [5, 5, 0], direction: [2, 2, 0] } },
  { id: 'lz', type: 'line', value: { origin: [0.2, 0.1, 5], direction: [0, 0, 1] } },
  { id: 'rz', type: 'ray', value: { origin: [0.2, 0.1, 5], direction: [0, 0, -1] } },
  { id: 'rc', type: 'ray', value: { origin: [0, 0, 5], direction: [0, 0, -1] } },
  { id: 'rx', type: 'ray', value: { origin: [0, 0, 5], direction: [1, 0, 0] } },
  { id: 'g', type: 'segment', value: { origin: [0, 0, 0], direction: [2, 0, 0] } },
  { id: 'π', type: 'plane', value: { normal: [0, 0, 1], d: 1 } },
  { id: 'σ', type: 'plane', value: { normal: [1, 0, 0], d: 2 } },
  { id: 'π2', type: 'plane', value: { normal: [0, 0, 3], d: 9 } },
  { id: 'S', type: 'sphere', value: { center: [0, 0, 0], radius: 2 } },
  { id: 'S0', type: 'sphere', value: { center: [0, 0, 0], radius: 0 } },
  { id: 'Q4', type: 'polygon', value: [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]] },
] as const;

/** A construction of FREE plus `extra`, which must parse. */
export function construction(extra: readonly object[] = [], dimension: 2 | 3 = 3): Construction {
  const r = parseConstruction({ version: 1, dimension, objects: [...FREE, ...extra] });
  if (r.kind !== 'ok') throw new Error(r.errors.map((e) => e.text).join('\n'));
  return r.construction;
}

/** The result of `{ id: 'x', op, args }` over FREE (plus `extra` objects before it). */
export function resultOf(op: string, args: readonly string[], extra: readonly object[] = []): ObjectResult {
  return evaluate(construction([...extra, { id: 'x', op, args }])).get('x')!;
}

/** The value of an object that must be defined. */
export function valueOf(r: ObjectResult): unknown {
  if (r.kind !== 'ok') expect.fail(`expected a value, got undefined: ${r.message}`);
  return r.value;
}

/** The free value of `id` in FREE. */
export function freeValue<T = any>(id: string): T {
  return FREE.find((o) => o.id === id)!.value as T;
}
