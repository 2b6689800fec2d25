// sameValue: numbers and tuples entry by entry; figures as the point sets they are; vectors by
// direction or line, numbers by sign, when a task asks.
import { describe, expect, it } from 'vitest';
import { matchModesFor, sameValue } from '../../src/construct';

const T = 1e-6;

describe('sameValue', () => {
  it('numbers: within tol (absolute below 1, relative above); by sign', () => {
    expect(sameValue('scalar', 1, 1 + 5e-7, T)).toBe(true);
    expect(sameValue('scalar', 1, 1 + 5e-6, T)).toBe(false);
    expect(sameValue('scalar', 1e6, 1e6 + 0.5, T)).toBe(true);
    expect(sameValue('scalar', 3, 0.1, T, 'sign')).toBe(true);
    expect(sameValue('scalar', -3, 0.1, T, 'sign')).toBe(false);
    expect(sameValue('scalar', 1e-9, 0, T, 'sign')).toBe(true);
  });
  it('points and vectors entry by entry; vectors by direction (positive multiple) or line (any non-zero multiple)', () => {
    expect(sameValue('point', [1, 2, 3], [1, 2, 3 + 1e-8], T)).toBe(true);
    expect(sameValue('vector', [1, 2, 3], [2, 4, 6], T)).toBe(false);
    expect(sameValue('vector', [1, 2, 3], [2, 4, 6], T, 'direction')).toBe(true);
    expect(sameValue('vector', [1, 2, 3], [-2, -4, -6], T, 'direction')).toBe(false);
    expect(sameValue('vector', [1, 2, 3], [-2, -4, -6], T, 'parallel')).toBe(true);
    expect(sameValue('vector', [0, 0, 0], [0, 0, 0], T, 'parallel')).toBe(true);
    expect(sameValue('vector', [0, 0, 0], [1, 0, 0], T, 'parallel')).toBe(false);
  });
  it('lines: the same set of points, whatever origin and direction', () => {
    expect(sameValue('line', { origin: [0, 0, 0], direction: [1, 1, 0] }, { origin: [3, 3, 0], direction: [-2, -2, 0] }, T)).toBe(true);
    expect(sameValue('line', { origin: [0, 0, 0], direction: [1, 1, 0] }, { origin: [3, 3, 1], direction: [1, 1, 0] }, T)).toBe(false);
  });
  it('rays: the same origin and a positive multiple of the direction; segments: the same ends, either way', () => {
    expect(sameValue('ray', { origin: [1, 0, 0], direction: [0, 2, 0] }, { origin: [1, 0, 0], direction: [0, 5, 0] }, T)).toBe(true);
    expect(sameValue('ray', { origin: [1, 0, 0], direction: [0, 2, 0] }, { origin: [1, 0, 0], direction: [0, -5, 0] }, T)).toBe(false);
    expect(sameValue('segment', { origin: [0, 0, 0], direction: [2, 0, 0] }, { origin: [2, 0, 0], direction: [-2, 0, 0] }, T)).toBe(true);
    expect(sameValue('segment', { origin: [0, 0, 0], direction: [2, 0, 0] }, { origin: [0, 0, 0], direction: [4, 0, 0] }, T)).toBe(false);
    // Ends are origin + direction: off the origin, and one end apart by more than the tolerance.
    expect(sameValue('segment', { origin: [1, 2, 3], direction: [1, 0, -1] }, { origin: [2, 2, 2], direction: [-1, 0, 1] }, T)).toBe(true);
    expect(sameValue('segment', { origin: [1, 2, 3], direction: [1, 0, -1] }, { origin: [2, 2, 2.001], direction: [-1, 0, 1] }, T)).toBe(false);
  });
  it('planes: the same plane for −2N and −2d; spheres; polygons up to where they start and which way they run', () => {
    expect(sameValue('plane', { normal: [0, 0, 1], d: 3 }, { normal: [0, 0, -2], d: -6 }, T)).toBe(true);
    expect(sameValue('plane', { normal: [0, 0, 1], d: 3 }, { normal: [0, 0, 2], d: 3 }, T)).toBe(false);
    expect(sameValue('sphere', { center: [1, 2, 3], radius: 2 }, { center: [1, 2, 3], radius: 2.1 }, T)).toBe(false);
    const sq = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]] as const;
    expect(sameValue('polygon', sq, [sq[2], sq[3], sq[0], sq[1]], T)).toBe(true);
    expect(sameValue('polygon', sq, [sq[0], sq[3], sq[2], sq[1]], T)).toBe(true);
    expect(sameValue('polygon', sq, [sq[0], sq[2], sq[1], sq[3]], T)).toBe(false);
  });
  it('the modes each type takes', () => {
    expect(matchModesFor('vector')).toEqual(['value', 'direction', 'parallel']);
    expect(matchModesFor('scalar')).toEqual(['value', 'sign']);
    expect(matchModesFor('plane')).toEqual(['value']);
  });
});
