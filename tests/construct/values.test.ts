import { describe, expect, it } from 'vitest';
import { isPlainObject } from '../../src/construct/values';
import { parseConstruction } from '../../src/construct/parse';

describe('isPlainObject (the one check for JSON objects in src/construct)', () => {
  it('accepts JSON objects and null-prototype objects, and nothing else', () => {
    expect(isPlainObject({})).toBe(true);
    expect(isPlainObject(JSON.parse('{"a":1}'))).toBe(true);
    expect(isPlainObject(Object.create(null))).toBe(true);
    for (const v of [null, undefined, [], [1], 'x', 3, new Date(0), new Map(), new (class Point {})()]) expect(isPlainObject(v)).toBe(false);
  });

  it('is what the parser uses: a class instance in place of the construction is refused', () => {
    const res = parseConstruction(new (class NotJson {})());
    expect(res.kind).toBe('invalid');
  });
});
