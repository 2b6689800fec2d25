import { describe, expect, it } from 'vitest';
import { lazyModule, staticModule } from '../../../src/shell/lab/module-source';

describe('module sources', () => {
  it('a lazy module is not there until loaded, is imported once, and is there afterwards', async () => {
    let calls = 0;
    const m = { name: 'io' };
    const source = lazyModule(async () => {
      calls++;
      return m;
    });
    expect(source.module()).toBeNull();
    const [a, b] = await Promise.all([source.load(), source.load()]);
    expect(a).toBe(m);
    expect(b).toBe(m);
    expect(calls).toBe(1);
    expect(source.module()).toBe(m);
  });

  it('a failed load is tried again next time', async () => {
    let calls = 0;
    const source = lazyModule(async () => {
      calls++;
      if (calls === 1) throw new Error('offline');
      return { ok: true };
    });
    await expect(source.load()).rejects.toThrow('offline');
    expect(source.module()).toBeNull();
    expect(await source.load()).toEqual({ ok: true });
    expect(calls).toBe(2);
  });

  it('a static module is there at once', async () => {
    const m = { name: 'tasks' };
    const source = staticModule(m);
    expect(source.module()).toBe(m);
    expect(await source.load()).toBe(m);
  });
});
