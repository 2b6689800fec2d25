// The ray-tracer demo as a declaration: its default scene is the tracer's
// DEFAULT_SCENE; the picked pixel's readouts are the pixel function's (tracePixel) for the same
// scene, for the default pixel and for seeded random states and pixels; the formula shows each
// step with the tree's own numbers (v = Vz + sx Vx + sy Vy, t = min t_i, N, the shadow rays,
// R = L − 2 (L • N) N); the picture draws the tree up to the bounce step; the degenerate camera
// and the acne preset are explained. Before its `load` (the ray tree's code, loaded after a deep
// link's first frame) it gives the first picture without the tree; after it, the full
// result. (The generic properties are in all-demos.test.ts.)
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import demo from '../../src/demos/ray-tracer';
import { IMAGE_HEIGHT, IMAGE_WIDTH, OBJECT, optionsOf, PENTAGON_CENTRE, sceneOf } from '../../src/demos/lib/tracer-scene';
import { num, term, vec } from '../../src/demos/format';
import type { StateValue } from '../../src/demos/types';
import { add, dot, scale, type Vec3 } from '../../src/core';
import { colourBytes, compileScene, DEFAULT_SCENE, tracePixel, type PixelTrace } from '../../src/trace';
import { isDemoCodeLoaded, loadDemoCode } from '../../src/demos/load';
import { byKey, run, tex } from './rays-helpers';

type State = Record<string, StateValue>;

const defaults = (): State => Object.fromEntries(demo.inputs.map((i) => [i.name, i.default])) as State;

/** tracePixel for the state's scene, options and picked pixel, straight from src/trace. */
function pixelOf(state: State): PixelTrace {
  const c = compileScene(sceneOf(state));
  if (c.kind !== 'ok') throw new Error(c.message);
  return tracePixel(c.value, state.px as number, state.py as number, IMAGE_WIDTH, IMAGE_HEIGHT, optionsOf(state));
}

/** The readouts tracePixel's tree gives, named as the demo names them. */
function expectedReadouts(t: PixelTrace) {
  const n0 = t.ray, hit = n0.hit, n1 = n0.reflection;
  const light = (i: number) => (hit ? n0.shadows[i] : undefined);
  return {
    pixel: [t.x, t.y],
    rgba: [...t.rgba],
    v: n0.direction,
    object: hit ? hit.index : null,
    t: hit ? hit.t : null,
    P: hit ? hit.point : null,
    N: hit ? hit.normal : null,
    'L1 lambert': light(0) ? light(0)!.lambert : null,
    'L1 blocker': light(0)?.blockedBy?.index ?? null,
    'L2 lambert': light(1) ? light(1)!.lambert : null,
    'L2 blocker': light(1)?.blockedBy?.index ?? null,
    lighting: hit ? n0.lighting : null,
    R: n1 ? n1.direction : null,
    'bounce object': n1?.hit ? n1.hit.index : null,
    'bounce t': n1?.hit ? n1.hit.t : null,
  };
}

/** The readouts that need the ray tree (everything but the pixel and its primary direction v). */
const TREE_READOUTS = ['rgba', 'object', 't', 'P', 'N', 'L1 lambert', 'L1 blocker', 'L2 lambert', 'L2 blocker', 'lighting', 'R', 'bounce object', 'bounce t', 'bounces'];

/** Drawables of the first picture: the scene's objects and lights, the camera, its frame, the image plane, the pixel. */
const FIRST_PICTURE = ['object-ground', 'light-0', 'light-1', 'eye', 'lookat', 'up', 'frame', 'image-plane', 'pixel'];

// Runs first in this file: nothing has loaded the tracing code yet (each test file has its own modules).
describe('ray-tracer demo before its load (the first frame of a deep link)', () => {
  let before: ReturnType<typeof run<any>>;
  let beforeText: string;

  it('before load: the first picture without the ray tree, the tree’s readouts null, formula and text say it is tracing', () => {
    expect(isDemoCodeLoaded(demo)).toBe(false);
    expect(typeof demo.load).toBe('function');
    before = run(demo);
    beforeText = demo.describe(before.state, before.result);
    const keys = before.drawables.map((d) => d.key);
    for (const k of FIRST_PICTURE) expect(keys, k).toContain(k);
    expect(keys.some((k) => k?.startsWith('tree-'))).toBe(false);
    for (const k of TREE_READOUTS) expect(before.readouts[k], k).toBeNull();
    expect(before.readouts.pixel).toEqual([380, 245]);
    expect(before.readouts.v).toEqual(pixelOf(before.state).ray.direction);
    expect(before.formula).toEqual({ lines: [], tone: 'ok', message: 'Tracing the picked pixel (380, 245)…' });
    expect(beforeText).toBe('The camera at the eye (0, 2.2, 7.5) looks at (0, 0.8, 0). Tracing the picked pixel (380, 245)…');
    // A camera without a frame says so before the load as after it (it needs no tracing).
    const flat = run(demo, { lookat: defaults().eye });
    expect(flat.formula.tone).toBe('warn');
    expect(flat.readouts.v).toBeNull();
  });

  it('after await loadDemoCode: the full result — the first picture’s drawables unchanged, plus the tree; tracePixel’s readouts', async () => {
    await loadDemoCode(demo);
    expect(isDemoCodeLoaded(demo)).toBe(true);
    await expect(demo.load!()).resolves.toBeUndefined(); // again: at once, nothing to do
    const after = run(demo);
    const t = pixelOf(after.state);
    expect(after.readouts).toEqual({ ...expectedReadouts(t), bounces: 2 });
    for (const d of before.drawables) expect(byKey(after.drawables, d.key!)).toEqual(d);
    expect(after.drawables.filter((d) => d.key?.startsWith('tree-')).length).toBeGreaterThan(3);
    expect(after.formula.message).toBe('Pixel (380, 245), bounce 0 of 2: the primary ray. Step on to bounce 1 to follow its reflection.');
    const text = demo.describe(after.state, after.result);
    expect(text.startsWith('The camera at the eye (0, 2.2, 7.5) looks at (0, 0.8, 0); the picked pixel (380, 245) is RGB (70, 89, 145).')).toBe(true);
    expect(text).not.toBe(beforeText);
  });
});

describe('ray-tracer demo', () => {
  beforeAll(() => loadDemoCode(demo));

  it('its default state is the tracer’s DEFAULT_SCENE with the default options (two bounces, shadows, offsets)', () => {
    expect(sceneOf(defaults())).toEqual(DEFAULT_SCENE);
    expect(optionsOf(defaults())).toEqual({ depth: 2, shadows: true, offsetOrigins: true });
    expect(optionsOf({ ...defaults(), acne: true }).offsetOrigins).toBe(false);
    expect(optionsOf({ ...defaults(), depth: 3.4 }).depth).toBe(3);
  });

  it('the state moves the objects: sphere centres and radii, the ellipsoid, the pentagon and the cube as a whole', () => {
    const shift: Vec3 = [0.5, -0.25, 1];
    const s = sceneOf({ ...defaults(), C1: [1, 2, 3], r1: 1.5, E: [0, 1, 0], Q: add(PENTAGON_CENTRE, shift) });
    expect(s.objects[OBJECT.sphere1]).toMatchObject({ kind: 'sphere', center: [1, 2, 3], radius: 1.5 });
    expect(s.objects[OBJECT.ellipsoid]).toMatchObject({ kind: 'ellipsoid', center: [0, 1, 0] });
    const before = DEFAULT_SCENE.objects[OBJECT.pentagon], after = s.objects[OBJECT.pentagon];
    if (before.kind !== 'polygon' || after.kind !== 'polygon') throw new Error('not a polygon');
    after.vertices.forEach((p, i) => p.forEach((x, k) => expect(x).toBeCloseTo(before.vertices[i][k] + shift[k], 12)));
  });

  it('default pixel (380, 245): the mirror sphere, L2 blocked by the cube, the reflection on the cube — the readouts are tracePixel’s', () => {
    const out = run(demo);
    const t = pixelOf(out.state);
    expect(out.readouts).toEqual({ ...expectedReadouts(t), bounces: 2 });
    expect(out.readouts.object).toBe(OBJECT.sphere2);
    expect(out.readouts['L1 blocker']).toBeNull();
    expect(out.readouts['L1 lambert']).toBeGreaterThan(0);
    expect(out.readouts['L2 blocker']).toBe(OBJECT.cube);
    expect(out.readouts['L2 lambert']).toBe(0);
    expect(out.readouts['bounce object']).toBe(OBJECT.cube);
    expect(out.formula.tone).toBe('ok');
    expect(tex(out.formula)).toContain('\\text{blocked by the } \\text{blue cube} \\text{ at } s = ');
  });

  it('for seeded random scenes and pixels, the readouts are tracePixel’s for the same scene and pixel', () => {
    const coord = fc.double({ min: -5, max: 5, noNaN: true });
    const point = fc.tuple(coord, fc.double({ min: 0.2, max: 4, noNaN: true }), coord);
    fc.assert(
      fc.property(point, point, point, fc.integer({ min: 0, max: IMAGE_WIDTH - 1 }), fc.integer({ min: 0, max: IMAGE_HEIGHT - 1 }), fc.integer({ min: 0, max: 4 }), fc.boolean(),
        (C1, C2, L1, px, py, depth, acne) => {
          const out = run(demo, { C1, C2, L1, px, py, depth, acne });
          const t = pixelOf(out.state);
          const { bounces, ...rest } = out.readouts;
          expect(rest).toEqual(expectedReadouts(t));
          let n = 0;
          for (let r = t.ray.reflection; r; r = r.reflection) n++;
          expect(bounces).toBe(n);
          expect(n).toBeLessThanOrEqual(depth);
        }),
      { numRuns: 60, seed: 808 },
    );
  });

  it('the formula shows the primary ray v = Vz + sx Vx + sy Vy with the camera frame’s numbers', () => {
    const out = run(demo);
    const c = compileScene(sceneOf(out.state));
    if (c.kind !== 'ok') throw new Error('camera');
    const f = c.value.frame;
    const sy = (1 - (2 * 245.5) / IMAGE_HEIGHT) * f.tanHalf, sx = ((2 * 380.5) / IMAGE_WIDTH - 1) * f.tanHalf * (IMAGE_WIDTH / IMAGE_HEIGHT);
    const v = add(f.z, add(scale(f.x, sx), scale(f.y, sy)));
    (out.readouts.v as number[]).forEach((x, i) => expect(x).toBeCloseTo(v[i], 14));
    const first = out.formula.lines[0];
    expect(first.symbolic).toBe('v = V_z + s_x V_x + s_y V_y');
    expect(first.substituted).toBe(`(x, y) = (380, 245):\\ s_x = ${num(sx)},\\ s_y = ${num(sy)}`);
    expect(first.result).toContain(vec(out.readouts.v as Vec3));
  });

  it('the formula shows R = L − 2 (L • N) N with the tree’s numbers, and each bounce in turn', () => {
    for (const step of [0, 1]) {
      const out = run(demo, { step });
      const t = pixelOf(out.state);
      let node = t.ray;
      for (let k = 0; k < step; k++) node = node.reflection!;
      const line = out.formula.lines.find((l) => l.symbolic === 'R = L - 2 (L \\bullet N) N,\\quad L = v')!;
      expect(line, `step ${step}`).toBeDefined();
      const L = node.direction, N = node.hit!.normal;
      expect(line.substituted).toBe(`${vec(L)} - 2 \\cdot ${term(dot(L, N))}\\, ${vec(N)}`);
      expect(line.result).toBe(`R = ${vec(node.reflection!.direction)}`);
      // R = L − 2 (L • N) N, recomputed here.
      const R = add(L, scale(N, -2 * dot(L, N)));
      node.reflection!.direction.forEach((x, i) => expect(x).toBeCloseTo(R[i], 14));
      expect(tex(out.formula)).toContain(`t = ${num(node.hit!.t)}`);
      expect(out.formula.message).toContain(`bounce ${step} of 2`);
    }
    // Step 1 starts at the first hit, moved off the surface, along R₀.
    const out = run(demo, { step: 1 });
    expect(out.formula.lines[0].symbolic).toBe('P_0 = P_{0} + \\varepsilon N,\\quad v = R_{0}');
    expect(out.formula.lines[0].result).toContain(vec(out.readouts.R as Vec3));
    // Past the end of the tree, the last ray is shown.
    expect(run(demo, { step: 4 }).formula.message).toContain('bounce 2 of 2');
  });

  it('the picture draws the tree up to the bounce step: rays, hits, normals, shadow rays, R', () => {
    const at0 = run(demo);
    for (const k of ['tree-0-ray', 'tree-0-hit', 'tree-0-N', 'tree-0-shadow-0', 'tree-0-shadow-1', 'tree-0-shadow-1-beyond', 'tree-0-R', 'pixel', 'eye', 'lookat', 'up', 'frame', 'image-plane']) {
      expect(byKey(at0.drawables, k), k).toBeDefined();
    }
    expect(byKey(at0.drawables, 'tree-0-shadow-0')).toMatchObject({ kind: 'segment', color: 'ok', label: 'L1: lit ✓' });
    expect(byKey(at0.drawables, 'tree-0-shadow-1-beyond')).toMatchObject({ color: 'bad', label: 'L2: blocked ✗' });
    expect(byKey(at0.drawables, 'tree-0-hit')).toMatchObject({ label: 'hit 0: mirror sphere' });
    expect(at0.drawables.some((d) => d.key?.startsWith('tree-1-'))).toBe(false);
    const at2 = run(demo, { step: 2 });
    expect(byKey(at2.drawables, 'tree-2-hit')).toMatchObject({ label: 'hit 2: ground plane' });
    expect(byKey(at2.drawables, 'tree-0-hit')?.label).toBeUndefined(); // labels on the last step only
    expect(byKey(at2.drawables, 'tree-2-R')).toBeUndefined(); // depth 2 reached: no further reflection
    // The pixel on the image plane is the tip of v from the eye.
    expect(byKey(at0.drawables, 'pixel')).toMatchObject({ at: add(DEFAULT_SCENE.camera.eye, at0.readouts.v as Vec3) });
  });

  it('a ray to the sky: no hit, the sky colour, and so said', () => {
    const out = run(demo, { px: 320, py: 10 });
    expect(out.readouts.object).toBeNull();
    expect(out.readouts.rgba).toEqual(colourBytes(DEFAULT_SCENE.sky));
    expect(tex(out.formula)).toContain('\\text{no hit: the sky colour}');
    expect(demo.describe(out.state, out.result)).toContain('hits nothing and brings back the sky colour');
    expect(byKey(out.drawables, 'tree-0-sky')).toMatchObject({ kind: 'arrow', label: 'to the sky' });
  });

  it('the acne preset: without the offset, both shadow rays hit the red sphere itself, and the panel says so', () => {
    const out = run(demo, demo.preset!.state as State);
    expect(out.readouts.object).toBe(OBJECT.sphere1);
    expect(out.readouts['L1 blocker']).toBe(OBJECT.sphere1);
    expect(out.readouts['L2 blocker']).toBe(OBJECT.sphere1);
    expect(tex(out.formula)).toContain('\\text{acne}');
    expect(byKey(out.drawables, 'tree-0-shadow-0-beyond')).toMatchObject({ label: 'L1: acne ✗' });
    // With the offset the same pixel is lit by both lights.
    const fixed = run(demo, { ...(demo.preset!.state as State), acne: false });
    expect(fixed.readouts['L1 blocker']).toBeNull();
    expect(fixed.readouts['L1 lambert']).toBeGreaterThan(0);
  });

  it('a camera without a frame (lookat = eye, or up along the view) is explained, with no ray and no readouts', () => {
    for (const over of [{ lookat: DEFAULT_SCENE.camera.eye }, { up: [0, -1.4, -7.5] }] as State[]) {
      const out = run(demo, over);
      expect(out.formula.tone).toBe('warn');
      expect(out.formula.message).toMatch(/the camera has no frame/);
      expect(out.readouts.t).toBeNull();
      expect(out.readouts.rgba).toBeNull();
      expect(out.drawables.some((d) => d.key?.startsWith('tree-'))).toBe(false);
      expect(demo.describe(out.state, out.result)).toMatch(/has no frame/);
    }
  });
});
