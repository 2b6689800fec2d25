// Share links: a construction deflated and in base64url; round trips exactly; hostile text
// (garbage, cut short, a zip bomb, too long) gives an error, never a throw.
import fc from 'fast-check';
import { deflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { isDerived, serialize, type Construction } from '../../../src/construct';
import { decodeConstruction, encodeConstruction, MAX_LINK_TEXT } from '../../../src/features/construct/link-codec';
import { build, constructionArb, FIFTY_OBJECTS, MIXED } from './fixture';

/** The 50-object construction of the share-link size claim, with a camera and an answer. */
const fiftyObjects = (): Construction => build(FIFTY_OBJECTS, 3, { camera: { position: [6, 4, 8], target: [0, 0, 0] }, answer: 'H' });

const errorOf = (text: unknown) => {
  const r = decodeConstruction(text);
  return r.kind === 'invalid' ? r.errors.map((e) => e.text).join('; ') : 'decoded';
};

describe('encodeConstruction / decodeConstruction', () => {
  it('a 50-object construction fits in 2,000 characters of base64url', () => {
    const c = fiftyObjects();
    expect(c.objects).toHaveLength(50);
    const text = encodeConstruction(c);
    expect(text).toMatch(/^1[A-Za-z0-9_-]+$/);
    expect(text.length).toBeLessThan(2000);
    expect(decodeConstruction(text)).toEqual({ kind: 'ok', construction: c });
  });

  it('round-trips exactly (property, 2D and 3D, display fields included)', () => {
    for (const dim of [2, 3] as const) {
      fc.assert(fc.property(constructionArb(dim), (c) => {
        const back = decodeConstruction(encodeConstruction(c));
        expect(back.kind).toBe('ok');
        if (back.kind === 'ok') expect(serialize(back.construction)).toEqual(serialize(c));
      }), { numRuns: 60 });
    }
  });

  it('the arbitrary makes derived objects too (so the round trip covers them)', () => {
    const samples = fc.sample(constructionArb(3), 30);
    expect(samples.some((c) => c.objects.some(isDerived))).toBe(true);
  });

  it('refuses what is not a link: nothing, another format, characters outside base64url, too long', () => {
    expect(errorOf(undefined)).toBe('the link holds no construction');
    expect(errorOf('')).toBe('the link holds no construction');
    expect(errorOf('2abc')).toMatch(/unknown format/);
    expect(errorOf('1abc+/==')).toMatch(/not base64url/);
    expect(errorOf('1abcde')).toMatch(/not base64url/); // 5 characters: an impossible length
    expect(errorOf(`1${'A'.repeat(MAX_LINK_TEXT)}`)).toMatch(/characters long/);
  });

  it('refuses damaged data: garbage, cut short, not text, not JSON, not a construction', () => {
    const good = encodeConstruction(build(MIXED));
    expect(errorOf(good.slice(0, Math.floor(good.length / 2)))).toMatch(/cut short|damaged/);
    expect(errorOf(`1${'_'.repeat(40)}`)).toMatch(/damaged|cut short/);
    const link = (bytes: Uint8Array) => `1${Buffer.from(bytes).toString('base64url')}`;
    expect(errorOf(link(deflateSync(new Uint8Array([0xff, 0xfe, 0xfd]))))).toBe('the link\'s data is not text');
    expect(errorOf(link(deflateSync(new TextEncoder().encode('{"version": 1,'))))).toMatch(/^not JSON/);
    expect(errorOf(link(deflateSync(new TextEncoder().encode('{"version": 1, "dimension": 3, "objects": [{"id": "u"}]}'))))).toMatch(/neither an op/);
  });

  it('a zip bomb stops at the limit, unread', () => {
    const bomb = deflateSync(new TextEncoder().encode(`{"version": 1, "dimension": 3, "objects": [], "x": "${' '.repeat(5_000_000)}"}`), { level: 9 });
    const text = `1${Buffer.from(bomb).toString('base64url')}`;
    expect(text.length).toBeLessThan(MAX_LINK_TEXT);
    expect(errorOf(text)).toMatch(/larger than 1 MB once unpacked/);
  });

  it('property: random text never throws', () => {
    fc.assert(fc.property(fc.string({ maxLength: 300 }), (s) => {
      expect(() => decodeConstruction(`1${s}`)).not.toThrow();
      expect(decodeConstruction(`1${s}`).kind).toBe('invalid');
    }), { numRuns: 300 });
    fc.assert(fc.property(fc.uint8Array({ maxLength: 400 }), (bytes) => {
      expect(() => decodeConstruction(`1${Buffer.from(bytes).toString('base64url')}`)).not.toThrow();
    }), { numRuns: 300 });
  });
});
