// The lab's one bounded cache (src/util/lru-map.ts): never more than its limit, the least
// recently used forgotten first, a get or a set a use, a peek not.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LruMap } from '../../src/util/lru-map';

describe('LruMap', () => {
  it('forgets the least recently used entry past its limit', () => {
    const m = new LruMap<string, number>(2);
    m.set('a', 1).set('b', 2);
    expect(m.get('a')).toBe(1); // a is now the most recent
    m.set('c', 3);
    expect([m.has('a'), m.has('b'), m.has('c')]).toEqual([true, false, true]);
    expect(m.peek('a')).toBe(1); // a peek is not a use: a stays the older one
    m.set('d', 4);
    expect([m.has('a'), m.has('c'), m.has('d')]).toEqual([false, true, true]);
  });
  it('getOr makes a value once and keeps it', () => {
    const m = new LruMap<string, number>(3);
    let made = 0;
    expect(m.getOr('x', () => ++made)).toBe(1);
    expect(m.getOr('x', () => ++made)).toBe(1);
    expect(made).toBe(1);
  });
  it('a value of undefined is kept like any other', () => {
    const m = new LruMap<string, undefined>(1);
    m.set('u', undefined);
    expect(m.has('u')).toBe(true);
    expect(m.getOr('u', () => { throw new Error('made again'); })).toBeUndefined();
  });
  it('refuses a limit below 1', () => {
    expect(() => new LruMap(0)).toThrow(/at least 1/);
  });
  it('property: never more than its limit, and the last `limit` keys set are all there', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 8 }), fc.array(fc.integer({ min: 0, max: 20 }), { maxLength: 60 }), (limit, keys) => {
      const m = new LruMap<number, number>(limit);
      for (const k of keys) m.set(k, k);
      expect(m.size).toBeLessThanOrEqual(limit);
      const recent = [...new Set([...keys].reverse())].slice(0, limit);
      for (const k of recent) expect(m.peek(k)).toBe(k);
    }));
  });
});
