// parseConstruction: every problem is refused with a message that names the object and the
// problem; nothing throws; a valid construction comes back frozen, in the stored form.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parseConstruction, serialize, type Construction } from '../../src/construct';

const U = { id: 'u', type: 'vector', value: [3, 1, 0] };
const V = { id: 'v', type: 'vector', value: [1, 2, 2] };

function errorsOf(input: unknown): string[] {
  const r = parseConstruction(input);
  if (r.kind === 'ok') throw new Error('expected it to be refused');
  return r.errors.map((e) => e.text);
}
const withObjects = (objects: unknown[], extra: object = {}) => ({ version: 1, dimension: 3, objects, ...extra });
const oneError = (input: unknown) => {
  const errs = errorsOf(input);
  expect(errs).toHaveLength(1);
  return errs[0];
};

describe('the issue\'s example', () => {
  it('parses, deeply frozen', () => {
    const r = parseConstruction({ version: 1, dimension: 3, objects: [U, V, { id: 'n', op: 'cross', args: ['u', 'v'], label: 'u × v' }], camera: {} });
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    expect(Object.isFrozen(r.construction)).toBe(true);
    expect(Object.isFrozen(r.construction.objects[0])).toBe(true);
    expect(Object.isFrozen((r.construction.objects[0] as { value: unknown }).value)).toBe(true);
    expect(r.construction.objects[2]).toEqual({ id: 'n', op: 'cross', args: ['u', 'v'], label: 'u × v' });
  });
  it('reads JSON text too', () => {
    expect(parseConstruction(JSON.stringify(withObjects([U]))).kind).toBe('ok');
  });
});

describe('refused, with the object and the problem named', () => {
  it('not JSON, not an object', () => {
    expect(oneError('{"version": 1,')).toMatch(/^not JSON/);
    expect(oneError([1, 2])).toBe('expected a construction object, got a list');
  });
  it('a bad version', () => {
    expect(oneError({ version: 2, dimension: 3, objects: [] })).toBe('version: expected 1, got 2 (this lab reads version 1)');
    expect(oneError({ dimension: 3, objects: [] })).toBe('version: missing: expected 1');
  });
  it('a bad dimension', () => {
    expect(oneError({ version: 1, dimension: 4, objects: [] })).toBe('dimension: expected 2 or 3, got 4');
  });
  it('an unknown op', () => {
    expect(oneError(withObjects([U, V, { id: 'n', op: 'crosss', args: ['u', 'v'] }]))).toBe('objects[2].op “n”: unknown op “crosss”');
  });
  it('a wrong argument type', () => {
    const t = oneError(withObjects([U, { id: 'P', type: 'point', value: [0, 0, 0] }, { id: 'n', op: 'normalize', args: ['P'] }]));
    expect(t).toBe("objects[2].args[0] “n”: normalize's v must be a vector; “P” is a point");
  });
  it('the wrong number of arguments', () => {
    expect(oneError(withObjects([U, { id: 'n', op: 'cross', args: ['u'] }]))).toBe('objects[1].args “n”: cross takes 2 arguments (a, b), got 1');
  });
  it('a missing id, an argument that is no object, a duplicate id', () => {
    expect(oneError(withObjects([{ type: 'vector', value: [1, 0, 0] }]))).toBe('objects[0].id: expected an id, got nothing');
    expect(oneError(withObjects([U, { id: 'n', op: 'length', args: ['w'] }]))).toBe('objects[1].args[0] “n”: “w” is not an object of this construction');
    expect(oneError(withObjects([U, { ...V, id: 'u' }]))).toBe('objects[1].id “u”: “u” is used by an earlier object: ids must be unique');
  });
  it('a cycle (and a self-reference)', () => {
    const t = oneError(withObjects([U, { id: 'a', op: 'sum', args: ['u', 'b'] }, { id: 'b', op: 'sum', args: ['a', 'u'] }]));
    expect(t).toMatch(/^objects\[\d\] “[ab]”: a cycle: (a → b → a|b → a → b)/);
    expect(oneError(withObjects([U, { id: 'a', op: 'sum', args: ['u', 'a'] }]))).toMatch(/a cycle: a → a/);
  });
  it('a number that is not finite, or too large', () => {
    expect(oneError(withObjects([{ id: 'u', type: 'vector', value: [1, NaN, 0] }]))).toBe('objects[0].value “u”: y: NaN is not a finite number');
    expect(oneError(withObjects([{ id: 'k', type: 'scalar', value: Infinity }]))).toBe('objects[0].value “k”: Infinity is not a finite number');
    expect(oneError(withObjects([{ id: 'k', type: 'scalar', value: 1e300 }]))).toMatch(/too large/);
    expect(oneError(withObjects([{ id: 'k', type: 'scalar', value: '3' }]))).toBe('objects[0].value “k”: expected a number, got text');
  });
  it('more than 500 objects', () => {
    const objects = Array.from({ length: 501 }, (_, i) => ({ id: `p${i}`, type: 'point', value: [i, 0, 0] }));
    expect(oneError(withObjects(objects))).toBe('objects: 501 objects: a construction has at most 500');
    expect(parseConstruction(withObjects(objects.slice(0, 500))).kind).toBe('ok');
  });
  it('z ≠ 0 in 2D; 3D-only ops and planes in 2D', () => {
    expect(oneError({ version: 1, dimension: 2, objects: [{ id: 'P', type: 'point', value: [1, 2, 3] }] })).toBe('objects[0].value “P”: z = 3, but every z is 0 in a 2D construction');
    expect(parseConstruction({ version: 1, dimension: 2, objects: [{ id: 'P', type: 'point', value: [1, 2] }] }).kind).toBe('ok');
    expect(oneError({ version: 1, dimension: 2, objects: [{ ...U }, { ...V, value: [1, 2] }, { id: 'n', op: 'cross', args: ['u', 'v'] }] }))
      .toBe('objects[2].op “n”: cross (cross product a × b) is 3D only, and this construction is 2D');
    expect(oneError({ version: 1, dimension: 2, objects: [{ id: 'π', type: 'plane', value: { normal: [0, 0, 1], d: 0 } }] })).toBe('objects[0].value “π”: a 2D construction has no planes');
  });
  it('ids that are not short plain text', () => {
    for (const id of ['', 'a b', '<b>x</b>', '1st', 'a'.repeat(25), 'x;alert(1)', 'ab-c']) {
      expect(oneError(withObjects([{ ...U, id }]))).toMatch(/^objects\[0\]\.id: “.*” is not an id/);
    }
    expect(parseConstruction(withObjects([{ ...U, id: 'α' }, { ...U, id: 'P0' }, { ...U, id: 'N_2' }, { ...U, id: 'P′' }])).kind).toBe('ok');
  });
  it('unknown and prototype keys, a bad label, colour or hidden', () => {
    expect(oneError(withObjects([{ ...U, size: 3 }]))).toBe('objects[0] “u”: unknown key “size” (expected one of id, type, value, label, color, hidden, tail)');
    expect(oneError(JSON.parse('{"version":1,"dimension":3,"objects":[],"__proto__":{"x":1}}'))).toBe('the key “__proto__” is not allowed');
    expect(oneError(withObjects([{ ...U, label: 'a\nb' }]))).toMatch(/^objects\[0\]\.label “u”: expected plain text/);
    expect(oneError(withObjects([{ ...U, color: 'red;x' }]))).toMatch(/^objects\[0\]\.color “u”/);
    expect(oneError(withObjects([{ ...U, hidden: 'yes' }]))).toBe('objects[0].hidden “u”: expected true or false, got text');
  });
  it('neither a type nor an op; an unknown type', () => {
    expect(oneError(withObjects([{ id: 'x', value: 1 }]))).toBe('objects[0] “x”: neither an op (a derived object) nor a type (a free object)');
    expect(oneError(withObjects([{ id: 'x', type: 'circle', value: 1 }]))).toMatch(/unknown type “circle”/);
  });
  it('a derived object whose declared type is not its op\'s', () => {
    expect(oneError(withObjects([U, V, { id: 'n', op: 'dot', args: ['u', 'v'], type: 'vector' }]))).toBe('objects[2].type “n”: dot gives a scalar, not “vector”');
  });
  it('values of the wrong shape: zero directions and normals, coincident points, bent polygons, a negative radius', () => {
    expect(oneError(withObjects([{ id: 'l', type: 'line', value: { origin: [0, 0, 0], direction: [0, 0, 0] } }]))).toMatch(/zero vector gives no direction/);
    expect(oneError(withObjects([{ id: 'l', type: 'ray', value: { points: [[1, 1, 1], [1, 1, 1]] } }]))).toMatch(/coincide/);
    expect(oneError(withObjects([{ id: 'π', type: 'plane', value: { normal: [0, 0, 0], d: 1 } }]))).toMatch(/normal of no plane/);
    expect(oneError(withObjects([{ id: 'π', type: 'plane', value: { points: [[0, 0, 0], [1, 1, 1], [2, 2, 2]] } }]))).toMatch(/lie on one line/);
    expect(oneError(withObjects([{ id: 'Q', type: 'polygon', value: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]] }]))).toMatch(/do not lie in one plane/);
    expect(oneError(withObjects([{ id: 'S', type: 'sphere', value: { center: [0, 0, 0], radius: -1 } }]))).toMatch(/radius: -1 is negative/);
  });
  it('a scalar out of its range, a tail that is not a point, an answer that is no object', () => {
    expect(oneError(withObjects([{ id: 'k', type: 'scalar', value: 7, min: 0, max: 6 }]))).toBe('objects[0].value “k”: 7 is outside its range [0, 6]');
    expect(oneError(withObjects([U, { ...V, tail: 'u' }]))).toBe('objects[1].tail “v”: “u” is a vector, not a point');
    expect(oneError(withObjects([U], { answer: 'n' }))).toBe('answer: expected the id of an object of this construction, got “n”');
  });
  it('several problems at once, each named', () => {
    const errs = errorsOf(withObjects([{ id: 'u', type: 'vector', value: [1, 2] }, { id: 'n', op: 'nope', args: [] }, { id: 'n', type: 'scalar', value: 1 }]));
    expect(errs).toHaveLength(3);
  });
  it('never throws, whatever the input', () => {
    fc.assert(fc.property(fc.anything(), (x) => {
      const r = parseConstruction(x);
      expect(['ok', 'invalid']).toContain(r.kind);
    }), { seed: 7201, numRuns: 300 });
    fc.assert(fc.property(fc.array(fc.record({ id: fc.string(), op: fc.constantFrom('sum', 'dot', 'cross', 'x'), args: fc.array(fc.string()) }), { maxLength: 6 }), (objects) => {
      expect(['ok', 'invalid']).toContain(parseConstruction(withObjects([U, V, ...objects])).kind);
    }), { seed: 7202, numRuns: 300 });
  });
});

describe('the stored form and round-trips', () => {
  it('every value form is read into one stored form', () => {
    const r = parseConstruction(withObjects([
      { id: 'l', type: 'line', value: { points: [[1, 0, 0], [3, 1, 0]] } },
      { id: 'π', type: 'plane', value: { point: [0, 0, 1], normal: [0, 0, 2] } },
      { id: 'σ', type: 'plane', value: { points: [[1, 1, 1], [1, 0, 1], [2, 1, 2]] } },
    ]));
    if (r.kind !== 'ok') throw new Error();
    expect(r.construction.objects.map((o) => (o as { value: unknown }).value)).toEqual([
      { origin: [1, 0, 0], direction: [2, 1, 0] }, { normal: [0, 0, 2], d: 2 }, { normal: [-1, 0, 1], d: 0 },
    ]);
  });
  it('2D points as [x, y] are stored with z = 0', () => {
    const r = parseConstruction({ version: 1, dimension: 2, objects: [{ id: 'P', type: 'point', value: [1, -0] }] });
    if (r.kind !== 'ok') throw new Error();
    expect((r.construction.objects[0] as unknown as { value: number[] }).value).toEqual([1, 0, 0]);
    expect(Object.is((r.construction.objects[0] as unknown as { value: number[] }).value[1], 0)).toBe(true);
  });
  it('property: parse(serialize(c)) equals c, and serialize gives plain JSON', () => {
    const vec = fc.tuple(fc.integer({ min: -9, max: 9 }), fc.integer({ min: -9, max: 9 }), fc.integer({ min: -9, max: 9 }));
    fc.assert(fc.property(vec, vec, fc.option(fc.string({ maxLength: 10 }).filter((s) => !/[\u0000-\u001f\u007f]/.test(s))), fc.boolean(), (a, b, label, hidden) => {
      const r = parseConstruction(withObjects([
        { id: 'u', type: 'vector', value: a, ...(label === null ? {} : { label }) },
        { id: 'P', type: 'point', value: b, hidden },
        { id: 'k', type: 'scalar', value: a[0], min: -9, max: 9, step: 0.5 },
        { id: 'w', op: 'translate', args: ['P', 'u'], color: '#ff8800' },
      ], { answer: 'w', camera: { position: [1, 2, 3] } }));
      if (r.kind !== 'ok') throw new Error(r.errors[0].text);
      const json = serialize(r.construction);
      const again = parseConstruction(JSON.parse(JSON.stringify(json)));
      expect(again.kind === 'ok' && again.construction).toEqual(r.construction as Construction);
    }), { seed: 7203, numRuns: 200 });
  });
});
