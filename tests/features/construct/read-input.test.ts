// A construction from outside in any form (src/features/construct/read-input.ts): JSON text, a
// parsed object, a link's code; anything else — or a hostile one — is refused with the reason,
// naming the object, and never throws. The demos that can be opened as a construction are
// listed on their own for the page (src/construct/from-demo/ids.ts) in step with the conversions.
import { describe, expect, it } from 'vitest';
import { demosWithConstructions, serialize } from '../../../src/construct';
import { DEMOS_WITH_CONSTRUCTIONS } from '../../../src/construct/from-demo/ids';
import { encodeConstruction } from '../../../src/features/construct/link-codec';
import { problemsText, readConstructionInput } from '../../../src/features/construct/read-input';
import { build, MIXED } from './fixture';

const c = build(MIXED);
const textOf = (input: unknown) => {
  const r = readConstructionInput(input);
  return r.kind === 'ok' ? 'ok' : problemsText(r.errors);
};

describe('readConstructionInput', () => {
  it('reads the JSON as text or as an object, and a link’s code, to the same construction', () => {
    for (const input of [JSON.stringify(serialize(c)), `  ${JSON.stringify(serialize(c))}\n`, serialize(c), encodeConstruction(c), ` ${encodeConstruction(c)} `]) {
      const r = readConstructionInput(input);
      expect(r.kind).toBe('ok');
      if (r.kind === 'ok') expect(serialize(r.construction)).toEqual(serialize(c));
    }
  });

  it('refuses other values, with what it got', () => {
    expect(textOf('')).toMatch(/empty/);
    expect(textOf('hello')).toMatch(/got text starting “hello”/);
    expect(textOf(42)).toMatch(/got a number/);
    expect(textOf(null)).toMatch(/got null/);
    expect(textOf([1, 2])).toMatch(/got a list/);
    expect(textOf(new Date())).toMatch(/another kind/);
    expect(textOf({ version: 1, dimension: 3, objects: [new Date()] })).toMatch(/objects\[0\]: expected an object, got an object that is not plain JSON data/);
    expect(textOf('{"version": 1, "dimension": 3, "objects": [')).toMatch(/not JSON/);
    expect(textOf('1!!!!')).toMatch(/base64url/);
  });

  it('a hostile construction is refused naming its objects; markup in a label is only text', () => {
    const bad = {
      version: 1, dimension: 3, objects: [
        { id: 'u', type: 'vector', value: [1, 0, 0] },
        { id: 'n', op: 'crosss', args: ['u', 'u'] },
        { id: '<img src=x onerror=alert(1)>', type: 'point', value: [0, 0, 0] },
        { id: 'p', type: 'point', value: [0, 0, 1e300] },
        { id: 'q', type: 'point', value: [0, 0, 0], __proto__: { polluted: true } },
      ],
    };
    const text = textOf(bad);
    expect(text).toMatch(/objects\[1\]\.op “n”: unknown op “crosss”/);
    expect(text).toMatch(/objects\[2\]\.id: “<img src=x onerror=alert\(1\)>” is not an id/);
    expect(text).toMatch(/and \d+ more/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    const labelled = readConstructionInput({ version: 1, dimension: 3, objects: [{ id: 'u', type: 'vector', value: [1, 0, 0], label: '<script>alert(1)</script>' }] });
    expect(labelled.kind).toBe('ok');
    if (labelled.kind === 'ok') expect(labelled.construction.objects[0].label).toBe('<script>alert(1)</script>');
  });
});

describe('DEMOS_WITH_CONSTRUCTIONS', () => {
  it('lists the demos the conversions cover, in order', () => {
    expect(DEMOS_WITH_CONSTRUCTIONS).toEqual(demosWithConstructions());
  });
});
