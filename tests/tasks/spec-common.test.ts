// The JSON-reading helpers both task spec readers share: one wording of a value in a message,
// one quote length, one plain-object test, one deep freeze.
import { describe, expect, it } from 'vitest';
import { deepFreeze, describeValue, ID_PATTERN, isPlainObject, quote } from '../../src/tasks/spec-common';
import { MAX_PROMPT } from '../../src/tasks/limits';
import { parseConstructTaskSpec, parseTaskSpec } from '../../src/tasks';

describe('spec-common', () => {
  it('quote shortens outside text to 40 characters unless told', () => {
    expect(quote('abc')).toBe('“abc”');
    expect(quote('x'.repeat(41))).toBe(`“${'x'.repeat(40)}…”`);
    expect(quote('x'.repeat(21), 20)).toBe(`“${'x'.repeat(20)}…”`);
  });

  it('describeValue names every kind of value', () => {
    expect([undefined, null, [1], 'hi', 2.5, {}, true].map((v) => describeValue(v))).toEqual(
      ['nothing', 'null', 'a list', 'the text “hi”', '2.5', 'an object', 'a boolean'],
    );
  });

  it('isPlainObject: plain and null-prototype objects only', () => {
    expect([{}, Object.create(null), [], null, new Date(), 'x'].map(isPlainObject)).toEqual([true, true, false, false, false, false]);
  });

  it('deepFreeze freezes every level and returns its argument', () => {
    const v = { a: [{ b: 1 }] };
    expect(deepFreeze(v)).toBe(v);
    expect(Object.isFrozen(v.a[0])).toBe(true);
  });

  it('ID_PATTERN: letters, digits, - _ . starting with a letter or digit', () => {
    expect(['ray-sphere.t_2', '-x', 'a b'].map((s) => ID_PATTERN.test(s))).toEqual([true, false, false]);
  });

  it('both readers word a value the same way (a demo task quotes 20 characters, a construction task 40)', () => {
    const errors = (r: { kind: string; errors?: readonly string[] }) => r.errors ?? [];
    expect(errors(parseConstructTaskSpec({ kind: true }))).toContain('kind: expected "construct", got a boolean');
    expect(errors(parseConstructTaskSpec({ kind: 'construct', prompt: {} }))).toContain(`prompt: expected text of 1 to ${MAX_PROMPT} characters, got an object`);
    expect(errors(parseTaskSpec('x'.repeat(30), 'ray-sphere'))).toEqual([`expected an object, got the text “${'x'.repeat(20)}…”`]);
  });
});
