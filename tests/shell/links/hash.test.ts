// The URL hash: parsing never throws; formatting round-trips.
import { describe, expect, it } from 'vitest';
import { formatHash, parseHash } from '../../../src/shell/links/hash';

describe('parseHash', () => {
  it('reads demo, state and world options', () => {
    const state = { P0: [1, 2, 3], k: 0.5, mode: 'a&b=c', on: true };
    const h = formatHash('ray-sphere', state, { handedness: 'left', up: 'z' });
    expect(h).toMatch(/^#demo=ray-sphere&state=.*&world=left&up=z$/);
    expect(parseHash(h)).toEqual({ demo: 'ray-sphere', state, stateError: undefined, world: { handedness: 'left', up: 'z' }, worldErrors: [] });
  });

  it('leaves default world options out of the hash', () => {
    expect(formatHash('plane', { a: 1 }, { handedness: 'right', up: 'y' })).toBe('#demo=plane&state=%7B%22a%22%3A1%7D');
  });

  it('no hash or no demo is the home page', () => {
    expect(parseHash('').demo).toBeNull();
    expect(parseHash('#').demo).toBeNull();
    expect(parseHash('#state=%7B%7D').demo).toBeNull();
  });

  it('reports broken JSON, bad URI escapes and unknown world values without throwing', () => {
    expect(parseHash('#demo=x&state=%7Bbad').stateError).toMatch(/JSON/);
    expect(parseHash('#demo=x&state=%E0%A4%A').stateError).toMatch(/URI/);
    expect(parseHash('#demo=x&world=up&up=w').worldErrors).toHaveLength(2);
    expect(parseHash('#demo=%E0%A4%A').demo).toBeNull();
  });
});
