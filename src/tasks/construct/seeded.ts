/**
 * A small seeded pseudo-random generator for the construction tasks' trial positions, so that
 * one seed gives the same positions — and the same verdict — in the browser and on a server.
 * mulberry32 (Tommy Ettinger's 32-bit generator, public domain): a 32-bit state advanced by a
 * Weyl sequence and mixed by two multiply–xorshift rounds; fast, with a period of 2³², far more
 * than the few hundred numbers a check draws. Not for anything secret.
 */

/** A generator of numbers in [0, 1) from a 32-bit seed (any number; it is taken modulo 2³²). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
