// Every worked example of SPEC.md ("Worked examples as a checklist" and the topics' checks),
// reproduced exactly.
import { describe, expect, it } from 'vitest';
import {
  add, scale, dot, length, cross, lineThrough, pointAt, planeFromPoints, viewerAxes, det, normalize,
  intersectRaySphere, intersectRaySphereGeometric, intersectRayPlane,
} from '../../src/core';

describe('SPEC worked examples', () => {
  it('topic 2: |<2, 3>| = sqrt(13)', () => {
    expect(length([2, 3])).toBe(Math.sqrt(13));
  });
  it('topic 2: the unit vector of <a, b> is <a, b> / sqrt(a² + b²)', () => {
    const n = normalize([2, 3]);
    expect(n).toEqual({ kind: 'ok', value: [2 / Math.sqrt(13), 3 / Math.sqrt(13)] });
  });
  it('topic 3: det [[4, 2], [5, 3]] = 2', () => {
    expect(det([[4, 2], [5, 3]])).toBe(2);
  });
  it('topic 4: <2, 4, −1> + <5, 1, 6> = <7, 5, 5>', () => {
    expect(add([2, 4, -1], [5, 1, 6])).toEqual([7, 5, 5]);
  });
  it('topic 4: <2, 5, 1> * 3 = <6, 15, 3>', () => {
    expect(scale([2, 5, 1], 3)).toEqual([6, 15, 3]);
  });
  it('topic 5: <1, 2, 3> • <4, 5, 6> = 32', () => {
    expect(dot([1, 2, 3], [4, 5, 6])).toBe(32);
  });
  it('topic 9: the line through <2, 1, 3> and <4, 0, 5> has v = <2, −1, 2> and gives <6, −1, 7> at t = 2', () => {
    const line = lineThrough([2, 1, 3], [4, 0, 5]);
    if (line.kind !== 'ok') throw new Error('expected a line');
    expect(line.value.direction).toEqual([2, -1, 2]);
    expect(pointAt(line.value, 2)).toEqual([6, -1, 7]);
    expect(pointAt(line.value, 2)).not.toEqual([4, -1, 7]); // the notes' misprint
  });
  it('topic 10: the notes cross <0, 1, 0> × <1, 0, 1> = <1, 0, −1>', () => {
    expect(cross([0, 1, 0], [1, 0, 1])).toEqual([1, 0, -1]);
  });
  it('topic 10: the plane through (1,1,1), (1,0,1), (2,1,2) is x − z = 0, normal ∥ <1, 0, −1>', () => {
    const plane = planeFromPoints([1, 1, 1], [1, 0, 1], [2, 1, 2]);
    if (plane.kind !== 'ok') throw new Error('expected a plane');
    const { normal, d } = plane.value;
    const k = normal[0]; // normal = k <1, 0, −1>
    expect(k).not.toBe(0);
    expect(normal).toEqual([k, 0, -k]);
    expect(d).toBe(0);
  });
  it('topic 12: eye 0, lookat (0,0,−1), up (0,1,0) give Vx <1,0,0>, Vy <0,1,0>, Vz <0,0,−1>', () => {
    const axes = viewerAxes([0, 0, 0], [0, 0, -1], [0, 1, 0]);
    if (axes.kind !== 'ok') throw new Error('expected axes');
    expect(axes.value.x).toEqual([1, 0, 0]);
    expect(axes.value.y).toEqual([0, 1, 0]);
    expect(axes.value.z).toEqual([0, 0, -1]);
    expect(det([axes.value.x, axes.value.y, axes.value.z])).toBeLessThan(0);
  });
  it('topic 18/19: both sphere methods give t = 4.5 and 5.5 for a sphere 10 ahead, v of length 2', () => {
    const ray = { origin: [0, 0, 0], direction: [0, 0, 2] } as const;
    const sphere = { center: [0, 0, 10], radius: 1 } as const;
    for (const r of [intersectRaySphere(ray, sphere), intersectRaySphereGeometric(ray, sphere)]) {
      expect(r).toMatchObject({ kind: 'hit', t: 4.5, point: [0, 0, 9], other: { t: 5.5, point: [0, 0, 11] }, inside: false });
    }
  });
  it('topic 19 pitfall: with the unsigned |R| a ray pointing away is wrongly reported as a hit', () => {
    const ray = { origin: [0, 0, 0], direction: [0, 0, -1] } as const;
    const sphere = { center: [0, 0, 10], radius: 1 } as const;
    expect(intersectRaySphereGeometric(ray, sphere).kind).toBe('miss');
    expect(intersectRaySphereGeometric(ray, sphere, { signedProjection: false }).kind).toBe('hit');
  });
  it('topic 21: t = (D − N • P0) / (N • v)', () => {
    expect(intersectRayPlane({ origin: [0, 0, 0], direction: [0, 0, 2] }, { normal: [0, 0, 1], d: 4 })).toEqual({
      kind: 'hit', t: 2, point: [0, 0, 4],
    });
  });
});
