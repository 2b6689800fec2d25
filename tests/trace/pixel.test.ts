// The pixel function (src/trace/pixel.ts) for known rays against hand-computed values: a sphere
// straight ahead (t, P, N, the Lambert value, the bytes), a shadowed point (which object blocks
// the light, at which t), a mirror bounce (R = L − 2 (L • N) N and the next hit); misuse.
import { describe, expect, it } from 'vitest';
import { compileScene, tracePixel, type SceneObject, type TraceOptions, type TraceScene } from '../../src/trace';

const OPTS: TraceOptions = { depth: 2, shadows: true, offsetOrigins: true };
const matte = (colour: [number, number, number]) => ({ colour, reflectivity: 0 });
const scene = (objects: SceneObject[], over: Partial<TraceScene> = {}): TraceScene => ({
  camera: { eye: [0, 0, 0], lookat: [0, 0, -1], up: [0, 1, 0], fov: 90 },
  lights: [{ position: [0, 0, 0], intensity: 1 }],
  objects, sky: [0.2, 0.3, 0.4], ambient: 0.1, ...over,
});
const close = (a: readonly number[], b: readonly number[], tol = 1e-12) => a.every((x, i) => Math.abs(x - b[i]) <= tol);

describe('a sphere straight ahead', () => {
  // Eye at the origin looking down −z; the centre pixel of a 3 × 3 image looks exactly along
  // v = <0, 0, −1>. Sphere C = (0, 0, −5), r = 1: t = |C| − r = 4, P = (0, 0, −4), N = <0, 0, 1>.
  // The light at the eye: L = <0, 0, 4>, N • L̂ = 1, lighting = ambient 0.1 + 1 = 1.1.
  const s = scene([{ kind: 'sphere', id: 'ball', name: 'ball', center: [0, 0, -5], radius: 1, material: matte([1, 0.5, 0.25]) }]);
  const p = tracePixel(s, 1, 1, 3, 3, OPTS);
  it('the primary ray: from the eye along the view axis', () => {
    expect(p.ray.origin).toEqual([0, 0, 0]);
    expect(p.ray.direction).toEqual([0, 0, -1]);
  });
  it('t = 4, P = (0, 0, −4), N = <0, 0, 1> (the outward normal, facing the ray)', () => {
    expect(p.ray.hit).toMatchObject({ id: 'ball', kind: 'sphere', index: 0, t: 4, point: [0, 0, -4], normal: [0, 0, 1] });
  });
  it('the shadow ray sees the light: Lambert 1, lighting 1.1, colour 1.1 × albedo, bytes clamped', () => {
    expect(p.ray.shadows).toHaveLength(1);
    expect(p.ray.shadows[0]).toMatchObject({ light: 0, facing: true, blockedBy: null, lambert: 1 });
    expect(p.ray.lighting).toBeCloseTo(1.1, 15);
    expect(close(p.ray.colour, [1.1, 0.55, 0.275], 1e-15)).toBe(true);
    expect(p.rgba).toEqual([255, 140, 70, 255]);
    expect(p.ray.reflection).toBeNull();
  });
  it('a corner pixel misses: the sky colour', () => {
    const corner = tracePixel(s, 0, 0, 3, 3, OPTS);
    expect(corner.ray.hit).toBeNull();
    expect(corner.ray.colour).toEqual([0.2, 0.3, 0.4]);
  });
});

describe('a shadowed point', () => {
  // The ground y = 0 under a ball at (0, 2, 0), r = 1, and a light straight above at (0, 5, 0).
  // The camera looks at the origin from (0, 0.5, 5): the ground point below the ball is hit; its
  // shadow ray (0, 5, 0) − P is blocked by the ball's bottom at y = 1, i.e. t ≈ 1 / 5.
  const s = scene([
    { kind: 'plane', id: 'ground', name: 'ground', normal: [0, 1, 0], d: 0, material: matte([0.8, 0.8, 0.8]) },
    { kind: 'sphere', id: 'ball', name: 'ball', center: [0, 2, 0], radius: 1, material: matte([1, 0, 0]) },
  ], { camera: { eye: [0, 0.5, 5], lookat: [0, 0, 0], up: [0, 1, 0], fov: 30 }, lights: [{ position: [0, 5, 0], intensity: 1 }] });
  const p = tracePixel(s, 2, 2, 5, 5, OPTS);
  it('the primary ray hits the ground at the origin (t = |eye|, v a unit vector)', () => {
    expect(p.ray.hit).toMatchObject({ id: 'ground', kind: 'plane', normal: [0, 1, 0] });
    expect(p.ray.hit!.t).toBeCloseTo(Math.hypot(0.5, 5), 12);
    expect(close(p.ray.hit!.point, [0, 0, 0], 1e-12)).toBe(true);
  });
  it('the shadow ray is blocked by the ball at t ≈ 0.2: no Lambert term, the ambient light only', () => {
    const sh = p.ray.shadows[0];
    expect(sh.facing).toBe(true);
    expect(sh.blockedBy).toMatchObject({ id: 'ball', name: 'ball', index: 1 });
    expect(sh.blockedBy!.t).toBeCloseTo(0.2, 10);
    expect(sh.lambert).toBe(0);
    expect(p.ray.lighting).toBe(0.1);
    expect(close(p.ray.colour, [0.08, 0.08, 0.08], 1e-15)).toBe(true);
  });
  it('without shadow rays the light is seen', () => {
    const q = tracePixel(s, 2, 2, 5, 5, { ...OPTS, shadows: false });
    expect(q.ray.shadows[0].blockedBy).toBeNull();
    expect(q.ray.lighting).toBeGreaterThan(1);
  });
});

describe('a mirror bounce', () => {
  // A mirror floor y = 0 seen from (0, 1, 1) at 45°: v = <0, −1, −1> / √2 hits P = 0 at t = √2,
  // N = <0, 1, 0>, R = v − 2 (v • N) N = <0, 1, −1> / √2; R meets the ball at (0, 3, −3), r = 1,
  // at s = 3√2 − 1 (its centre is 3√2 along R), point C − R̂, normal −R̂.
  const s = scene([
    { kind: 'plane', id: 'mirror', name: 'mirror floor', normal: [0, 1, 0], d: 0, material: { colour: [1, 1, 1], reflectivity: 1 } },
    { kind: 'sphere', id: 'ball', name: 'ball', center: [0, 3, -3], radius: 1, material: matte([0, 1, 0]) },
  ], { camera: { eye: [0, 1, 1], lookat: [0, 0, 0], up: [0, 1, 0], fov: 20 }, lights: [{ position: [0, 10, 0], intensity: 0.5 }] });
  const p = tracePixel(s, 1, 1, 3, 3, OPTS);
  const r2 = Math.SQRT1_2;
  it('the primary ray hits the mirror at the origin', () => {
    expect(p.ray.hit).toMatchObject({ id: 'mirror' });
    expect(p.ray.hit!.t).toBeCloseTo(Math.SQRT2, 14);
  });
  it('R = L − 2 (L • N) N = <0, 1, −1> / √2, from just above the mirror', () => {
    const refl = p.ray.reflection!;
    expect(refl.depth).toBe(1);
    expect(close(refl.direction, [0, r2, -r2], 1e-15)).toBe(true);
    expect(refl.origin[1]).toBeGreaterThan(0); // offset off the surface, on the side of N
    expect(refl.origin[1]).toBeLessThan(1e-11);
  });
  it('the reflected ray hits the ball at s = 3√2 − 1, with the normal −R̂', () => {
    const next = p.ray.reflection!.hit!;
    expect(next).toMatchObject({ id: 'ball', kind: 'sphere' });
    expect(next.t).toBeCloseTo(3 * Math.SQRT2 - 1, 10);
    expect(close(next.point, [0, 3 - r2, -3 + r2], 1e-10)).toBe(true);
    expect(close(next.normal, [0, -r2, r2], 1e-10)).toBe(true);
  });
  it('a perfect mirror returns the reflected colour; depth 0 traces no reflection', () => {
    expect(close(p.ray.colour, p.ray.reflection!.colour, 0)).toBe(true);
    const flat = tracePixel(s, 1, 1, 3, 3, { ...OPTS, depth: 0 });
    expect(flat.ray.reflection).toBeNull();
  });
});

describe('misuse and degenerate scenes', () => {
  const s = scene([{ kind: 'sphere', id: 'b', name: 'b', center: [0, 0, -5], radius: 1, material: matte([1, 1, 1]) }]);
  it('a pixel outside the image throws, naming the coordinate', () => {
    expect(() => tracePixel(s, 3, 0, 3, 3, OPTS)).toThrow(/tracePixel: x must be an integer pixel in \[0, 2\]/);
    expect(() => tracePixel(s, 0, -1, 3, 3, OPTS)).toThrow(/tracePixel: y must be/);
  });
  it('a bad field throws, naming it', () => {
    expect(() => compileScene({ ...s, objects: [{ ...s.objects[0], radius: -1 } as SceneObject] })).toThrow(/compileScene: scene\.objects\[0\]\.radius must be in \[0, Infinity\]/);
    expect(() => compileScene({ ...s, ambient: NaN })).toThrow(/compileScene: scene\.ambient must be a finite number/);
    expect(() => compileScene({ ...s, objects: [{ kind: 'torus' } as unknown as SceneObject] })).toThrow(/compileScene: scene\.objects\[0\]/);
  });
  it('lookat = eye is degenerate (explained), a flat polygon is never hit (with a note)', () => {
    expect(compileScene({ ...s, camera: { eye: [1, 1, 1], lookat: [1, 1, 1], up: [0, 1, 0], fov: 45 } })).toMatchObject({ kind: 'degenerate', reason: 'camera' });
    const c = compileScene({ ...s, objects: [{ kind: 'polygon', id: 'p', name: 'flat', vertices: [[0, 0, -1], [1, 1, -1], [2, 2, -1]], material: matte([1, 1, 1]) }] });
    expect(c.kind === 'ok' && c.value.objects).toEqual([]);
    expect(c.kind === 'ok' && c.value.notes[0]).toMatch(/^flat: the polygon has no area/);
  });
});
