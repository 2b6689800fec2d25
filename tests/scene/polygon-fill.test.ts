// The polygon fill's fan fast path: convex(…) must say yes only when a fan triangulation is exact.
import { describe, expect, it } from 'vitest';
import { Vector2 } from 'three';
import { convex } from '../../src/scene/objects/polygon';

const poly = (...xy: number[]) => Array.from({ length: xy.length / 2 }, (_, i) => new Vector2(xy[2 * i], xy[2 * i + 1]));
const isConvex = (p: Vector2[]) => convex(p, p.length);

describe('convex (fan triangulation of polygon fills)', () => {
  it('accepts convex polygons of either orientation, and straight vertices', () => {
    expect(isConvex(poly(0, 0, 1, 0, 1, 1, 0, 1))).toBe(true);
    expect(isConvex(poly(0, 0, 0, 1, 1, 1, 1, 0))).toBe(true);
    expect(isConvex(poly(0, 0, 1, 0, 2, 0, 2, 1, 0, 1))).toBe(true);
    expect(isConvex(poly(0, 0, 1, 0, 0, 1))).toBe(true);
  });
  it('refuses concave, self-intersecting, doubled-back and degenerate ones', () => {
    expect(isConvex(poly(0, 0, 2, 0, 2, 2, 1, 1, 0, 2))).toBe(false); // a notch
    const star = Array.from({ length: 5 }, (_, i) => new Vector2(Math.cos((i * 4 * Math.PI) / 5), Math.sin((i * 4 * Math.PI) / 5)));
    expect(isConvex(star)).toBe(false); // every turn the same way, but twice around
    expect(isConvex(poly(0, 0, 1, 0, 1, 1, 1, 0.5))).toBe(false); // doubles back along an edge
    expect(isConvex(poly(0, 0, 1, 0, 1, 0, 0, 1))).toBe(false); // repeated vertex
    expect(isConvex(poly(0, 0, 1, 0, 2, 0))).toBe(false); // collinear: no area
    expect(isConvex(poly(0, 0, 1, 1))).toBe(false);
  });
});
