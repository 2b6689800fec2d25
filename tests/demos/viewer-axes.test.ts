import { describe, expect, it } from 'vitest';
import demo from '../../src/demos/viewer-axes';
import { det3, viewerAxes } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';

describe('viewer-axes demo', () => {
  it("preset: the notes' check eye 0, lookat (0,0,−1), up (0,1,0) gives Vx <1,0,0>, Vy <0,1,0>, Vz <0,0,−1>", () => {
    const r = runPreset(demo);
    expect(r.readouts.Vx).toEqual([1, 0, 0]);
    expect(r.readouts.Vy).toEqual([0, 1, 0]);
    expect(r.readouts.Vz).toEqual([0, 0, -1]);
    expect(r.readouts['det[Vx; Vy; Vz]']).toBe(-1);
    expect(r.formula.tone).toBe('ok');
    expect(r.formula.lines.map((l) => l.result)).toEqual(expect.arrayContaining([
      '\\langle 0, 0, -1 \\rangle', '\\langle 1, 0, 0 \\rangle', '\\langle 0, 1, 0 \\rangle',
    ]));
    expect(r.tex).toContain('\\text{ left-handed}');
  });

  it('draws the frame at the eye and an inset view from it, among scene objects', () => {
    const r = run(demo);
    expect(drawable(r, 'viewer')).toMatchObject({ kind: 'axes', origin: [3, 2, 2], labels: ['Vx', 'Vy', 'Vz'] });
    expect(drawable(r, 'inset')).toMatchObject({ kind: 'inset-view', eye: [3, 2, 2], lookat: [0, 0, -4], up: [0, 1, 0] });
    expect(r.keys).toEqual(expect.arrayContaining(['scene-cube', 'scene-tetra', 'scene-ball']));
  });

  it('degenerate: up parallel to the view direction — warn, no frame, no inset', () => {
    const r = run(demo, { eye: [0, 0, 0], lookat: [0, 3, 0], up: [0, 1, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/parallel/);
    expect(r.keys).not.toContain('viewer');
    expect(r.keys).not.toContain('inset');
    expect(r.readouts.Vx).toBeNull();
  });

  it('degenerate: lookat = eye — warn, no frame, no inset', () => {
    const r = run(demo, { eye: [1, 1, 1], lookat: [1, 1, 1] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/lookat equals eye/);
    expect(r.keys).not.toContain('viewer');
    expect(r.keys).not.toContain('inset');
  });

  it('degenerate: a zero up vector — warn, no up arrow, no frame', () => {
    const r = run(demo, { up: [0, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/up vector is zero/);
    expect(r.keys).not.toContain('up');
    expect(r.keys).not.toContain('viewer');
  });

  it('readouts equal what the core computes', () => {
    const eye: Vec3 = [2.5, -1, 3];
    const lookat: Vec3 = [-0.5, 0.75, -2];
    const up: Vec3 = [0.2, 1, 0.3];
    const r = run(demo, { eye, lookat, up });
    const a = viewerAxes(eye, lookat, up);
    if (a.kind !== 'ok') throw new Error('expected axes');
    expect(r.readouts.Vx).toEqual(a.value.x);
    expect(r.readouts.Vy).toEqual(a.value.y);
    expect(r.readouts.Vz).toEqual(a.value.z);
    expect(r.readouts['unit Vx']).toEqual(a.value.unit.x);
    expect(r.readouts['unit Vy']).toEqual(a.value.unit.y);
    expect(r.readouts['unit Vz']).toEqual(a.value.unit.z);
    expect(r.readouts['det[Vx; Vy; Vz]']).toBe(det3(a.value.x, a.value.y, a.value.z));
    expect(r.readouts['det[Vx; Vy; Vz]'] as number).toBeLessThan(0);
  });

  it('default: the cube is named above its top, not at its centre where the lookat is named', () => {
    const r = run(demo);
    expect(drawable(r, 'scene-cube')).not.toHaveProperty('label');
    expect(drawable(r, 'scene-cube-label')).toMatchObject({ kind: 'label', text: 'cube', at: [0, 1.05, -4] });
    expect(drawable(r, 'lookat')).toMatchObject({ at: [0, 0, -4], label: 'lookat' });
  });
});
