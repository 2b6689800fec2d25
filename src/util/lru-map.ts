/**
 * A map that keeps at most `limit` entries: setting one more forgets the least recently used
 * (a `get` or a `set` makes an entry the most recent). The caches of the lab — typeset formulas,
 * their probes, a row's earlier structures, laid-out label texts, the lens's reports — are each
 * one of these, so a long session (thousands of drags, of distinct numbers) holds a bounded
 * amount of memory, and the entries a drag keeps coming back to stay.
 */
export class LruMap<K, V> {
  private readonly entries = new Map<K, V>();

  constructor(readonly limit: number) {
    if (!(limit >= 1)) throw new RangeError(`LruMap: limit must be at least 1, got ${limit}`);
  }

  get size(): number {
    return this.entries.size;
  }

  has(key: K): boolean {
    return this.entries.has(key);
  }

  /** The value of `key` (now the most recent), or undefined. */
  get(key: K): V | undefined {
    if (!this.entries.has(key)) return undefined;
    const v = this.entries.get(key) as V;
    this.entries.delete(key);
    this.entries.set(key, v);
    return v;
  }

  /** The value of `key` without making it recent (a look that is not a use). */
  peek(key: K): V | undefined {
    return this.entries.get(key);
  }

  /** Sets `key` (the most recent now); the least recently used entry goes when over the limit. */
  set(key: K, value: V): this {
    this.entries.delete(key);
    this.entries.set(key, value);
    if (this.entries.size > this.limit) this.entries.delete(this.entries.keys().next().value as K);
    return this;
  }

  /** The value of `key`, made by `make` (and kept) the first time. */
  getOr(key: K, make: () => V): V {
    if (this.entries.has(key)) return this.get(key) as V;
    const v = make();
    this.set(key, v);
    return v;
  }

  delete(key: K): boolean {
    return this.entries.delete(key);
  }

  clear(): void {
    this.entries.clear();
  }
}
