// src/core/validate.ts: misuse throws a TypeError naming the function and the argument, and
// showing the offending value.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { assertFinite, assertLine, assertPlane, assertVec, assertVec3, assertSameDim, assertMatrix, assertSquare } from '../../src/core/validate';
import { seeded, extreme, NON_FINITE } from './helpers';

const thrown = (f: () => unknown): Error => {
  try {
    f();
  } catch (e) {
    return e as Error;
  }
  throw new Error('expected a throw');
};

describe('assertFinite', () => {
  it('accepts finite numbers, including −0 and the extremes of the range', () => {
    for (const x of [0, -0, 1, -1e300, Number.MAX_VALUE, Number.MIN_VALUE]) expect(() => assertFinite('f', 'x', x)).not.toThrow();
  });
  it.each([
    [NaN, 'NaN'], [Infinity, 'Infinity'], [-Infinity, '-Infinity'], ['3', 'string'], [undefined, 'undefined'], [null, 'null'], [[1], '[1]'],
  ])('rejects %s, naming the function and the argument and showing the value', (x, shown) => {
    const e = thrown(() => assertFinite('myFn', 'k', x));
    expect(e).toBeInstanceOf(TypeError);
    expect(e.message).toBe(`myFn: k must be a finite number, got ${shown}`);
  });
});

describe('assertVec, assertVec3', () => {
  it('accepts finite tuples of any length when no dimension is asked', () => {
    expect(() => assertVec('f', 'v', [1])).not.toThrow();
    expect(() => assertVec('f', 'v', [1, 2, 3, 4, 5, 6, 7])).not.toThrow();
  });
  it('rejects a non-array', () => {
    expect(thrown(() => assertVec('f', 'v', 'abc')).message).toBe('f: v must be a tuple of numbers, got string');
    expect(thrown(() => assertVec('f', 'v', undefined)).message).toBe('f: v must be a tuple of numbers, got undefined');
    expect(thrown(() => assertVec('f', 'v', new Float64Array(3))).message).toBe('f: v must be a tuple of numbers, got object');
  });
  it('rejects a wrong tuple length, showing the tuple', () => {
    expect(thrown(() => assertVec('f', 'v', [1, 2], 3)).message).toBe('f: v must have 3 components, got 2 ([1, 2])');
    expect(thrown(() => assertVec3('g', 'w', [1, 2, 3, 4])).message).toBe('g: w must have 3 components, got 4 ([1, 2, 3, 4])');
  });
  it('rejects an empty tuple', () => {
    expect(thrown(() => assertVec('f', 'v', [])).message).toBe('f: v must not be empty');
    expect(thrown(() => assertVec('f', 'v', [], 3)).message).toBe('f: v must have 3 components, got 0 ([])');
  });
  it.each([...NON_FINITE, '1', null, undefined])('rejects a %s component, naming its index', (bad) => {
    const e = thrown(() => assertVec('f', 'v', [0, bad, 2]));
    expect(e).toBeInstanceOf(TypeError);
    expect(e.message).toMatch(/^f: v\[1\] must be a finite number, got .* in \[0, .*, 2\]$/);
  });
  it('rejects a sparse array (a hole is not a number)', () => {
    // eslint-disable-next-line no-sparse-arrays
    expect(thrown(() => assertVec('f', 'v', [1, , 3])).message).toMatch(/^f: v\[1\] must be a finite number/);
  });
});

describe('assertSameDim', () => {
  it('accepts equal lengths', () => {
    expect(() => assertSameDim('f', 'a', [1, 2], 'b', [3, 4])).not.toThrow();
  });
  it('names the second argument when the lengths differ', () => {
    expect(thrown(() => assertSameDim('f', 'a', [1, 2], 'b', [3, 4, 5])).message).toBe('f: b must have 2 components, got 3 ([3, 4, 5])');
  });
  it('names the first argument when it is bad', () => {
    expect(thrown(() => assertSameDim('f', 'a', [NaN], 'b', [3])).message).toMatch(/^f: a\[0\]/);
  });
});

describe('assertLine, assertPlane', () => {
  it('pass well-formed lines (3D by default, or the given dimension) and planes', () => {
    expect(() => assertLine('f', 'ray', { origin: [0, 0, 0], direction: [1, 0, 0] })).not.toThrow();
    expect(() => assertLine('f', 'line', { origin: [0, 0], direction: [1, 0] }, 2)).not.toThrow();
    expect(() => assertPlane('f', 'plane', { normal: [0, 0, 1], d: -2 })).not.toThrow();
  });

  it('name the function and the argument, whole or by field', () => {
    expect(thrown(() => assertLine('f', 'ray', null)).message).toBe('f: ray must be { origin, direction }');
    expect(thrown(() => assertLine('f', 'first', 7)).message).toBe('f: first must be { origin, direction }');
    expect(thrown(() => assertLine('f', 'second', { origin: [0, 0, 0] })).message).toBe('f: second.direction must be a tuple of numbers, got undefined');
    expect(thrown(() => assertLine('f', 'ray', { origin: [0, 0], direction: [1, 0, 0] })).message).toBe('f: ray.origin must have 3 components, got 2 ([0, 0])');
    expect(thrown(() => assertLine('f', 'line', { origin: [0, 0], direction: [1, 0, 0] }, 2)).message).toBe('f: line.direction must have 2 components, got 3 ([1, 0, 0])');
    expect(thrown(() => assertLine('f', 'line', { origin: [0, NaN, 0, 0], direction: [1, 0, 0, 0] }, 4)).message).toBe('f: line.origin[1] must be a finite number, got NaN in [0, NaN, 0, 0]');
    expect(thrown(() => assertPlane('f', 'plane', undefined)).message).toBe('f: plane must be { normal, d }');
    expect(thrown(() => assertPlane('f', 'first', { normal: [0, 1], d: 0 })).message).toBe('f: first.normal must have 3 components, got 2 ([0, 1])');
    expect(thrown(() => assertPlane('f', 'second', { normal: [0, 0, 1], d: Infinity })).message).toBe('f: second.d must be a finite number, got Infinity');
    expect(thrown(() => assertLine('f', 'ray', null))).toBeInstanceOf(TypeError);
    expect(thrown(() => assertPlane('f', 'plane', null))).toBeInstanceOf(TypeError);
  });
});

describe('assertMatrix, assertSquare', () => {
  it('accepts rectangular matrices', () => {
    expect(() => assertMatrix('f', 'm', [[1, 2, 3], [4, 5, 6]])).not.toThrow();
    expect(() => assertSquare('f', 'm', [[1, 2], [3, 4]])).not.toThrow();
  });
  it('rejects an empty matrix or a non-array', () => {
    expect(thrown(() => assertMatrix('f', 'm', [])).message).toBe('f: m must be a non-empty array of rows, got []');
    expect(thrown(() => assertMatrix('f', 'm', 5)).message).toBe('f: m must be a non-empty array of rows, got 5');
  });
  it('rejects ragged rows, naming the row', () => {
    expect(thrown(() => assertMatrix('f', 'm', [[1, 2], [3]])).message).toBe('f: m must be rectangular: row 1 has 1 entries, row 0 has 2');
    expect(thrown(() => assertMatrix('f', 'm', [[1, 2], 7])).message).toBe('f: m must be rectangular: row 1 has no entries, row 0 has 2');
  });
  it('rejects a bad entry, naming row and column', () => {
    expect(thrown(() => assertMatrix('f', 'm', [[1, 2], [3, NaN]])).message).toMatch(/^f: m\[1\]\[1\] must be a finite number, got NaN/);
  });
  it('rejects empty rows', () => {
    expect(thrown(() => assertMatrix('f', 'm', [[]])).message).toBe('f: m[0] must not be empty');
  });
  it('assertSquare rejects a non-square matrix, with its size', () => {
    expect(thrown(() => assertSquare('f', 'm', [[1, 2, 3], [4, 5, 6]])).message).toBe('f: m must be square, got 2 × 3');
  });
});

describe('properties (seeded, 1,000 runs each)', () => {
  it('every finite tuple passes; putting one non-finite value anywhere makes it throw, naming that index', () => {
    fc.assert(
      fc.property(fc.array(extreme, { minLength: 1, maxLength: 8 }), fc.nat(), fc.constantFrom(...NON_FINITE), (v, i, bad) => {
        expect(() => assertVec('f', 'v', v, v.length)).not.toThrow();
        const k = i % v.length;
        const w = v.slice();
        w[k] = bad;
        expect(thrown(() => assertVec('f', 'v', w)).message).toMatch(new RegExp(`^f: v\\[${k}\\] must be a finite number`));
      }),
      seeded(11001),
    );
  });
});
