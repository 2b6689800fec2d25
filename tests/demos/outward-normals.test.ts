import { describe, expect, it } from 'vitest';
import demo, { TETRA_FACES } from '../../src/demos/outward-normals';
import { dot, edgeOutwardNormals, faceOutwardNormal, polygonNormal, signedParallelepipedVolume, sub, vectorBetween } from '../../src/core';
import type { Vec3 } from '../../src/core';
import { drawable, run, runPreset } from './apps-helpers';
import { labelAnchors } from './label-anchors';

const names = ['V0', 'V1', 'V2', 'V3'] as const;

function tetra(r: ReturnType<typeof run>): Vec3[] {
  return names.map((k) => r.state[k] as unknown as Vec3);
}

describe('outward-normals demo', () => {
  it('default: every face normal points away from the opposite vertex (outward)', () => {
    const r = run(demo);
    expect(r.formula.tone).toBe('ok');
    const V = tetra(r);
    TETRA_FACES.forEach((f, i) => {
      const opposite = V[[0, 1, 2, 3].find((k) => !f.includes(k))!];
      const n = r.readouts[`N${i}`] as Vec3;
      expect(dot(n, sub(opposite, V[f[0]]))).toBeLessThan(0);
      expect(drawable(r, `face-n${i}`)?.color).toBe('result');
    });
    expect(r.readouts.det).toBe(8);
  });

  it('default: the polygon edge normals lie in its plane and point out of it', () => {
    const r = run(demo);
    const N = r.readouts.N as Vec3;
    expect(N).toEqual([-5, 0, 10]);
    const p = (['p0', 'p1', 'p2', 'p3'] as const).map((k) => r.state[k] as unknown as Vec3);
    for (let i = 0; i < 4; i++) {
      const n = r.readouts[`n(${i})`] as Vec3;
      expect(dot(n, N)).toBe(0);
      // every other vertex is on the inner side of edge i
      for (let j = 0; j < 4; j++) if (j !== i && j !== (i + 1) % 4) expect(dot(n, sub(p[j], p[i]))).toBeLessThan(0);
    }
    expect(r.readouts['n(0)']).toEqual([0, -25, 0]);
  });

  it('default: no label shares its anchor with another (e(i) is named along its edge, not at the next vertex), and the normals have short names', () => {
    const r = run(demo);
    const anchors = labelAnchors(r.drawables);
    const at = new Map<string, string[]>();
    for (const a of anchors) at.set(a.at.join(','), [...(at.get(a.at.join(',')) ?? []), a.text]);
    expect([...at.values()].filter((texts) => texts.length > 1)).toEqual([]);
    expect(drawable(r, 'e0-label')).toMatchObject({ kind: 'label', text: 'e(0)', at: [1.6, -1, 0.3] });
    expect(drawable(r, 'n0')).toMatchObject({ label: 'n(0)' });
  });

  it('preset / inside out: a vertex dragged through the opposite face flips every normal inward, and says so', () => {
    const r = runPreset(demo);
    expect(r.readouts.det).toBe(-6);
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/inward/);
    for (let i = 0; i < 4; i++) {
      expect(drawable(r, `face-n${i}`)).toMatchObject({ color: 'bad', label: `N${i} (inward!)` });
    }
    // polyhedron only: no polygon drawn
    expect(r.keys).not.toContain('polygon');
  });

  it('degenerate: a flat tetrahedron (four coplanar vertices) has no outside — warn, no face normals', () => {
    const r = run(demo, { show: 'polyhedron', V3: [-2, 0, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/flat/);
    expect(r.keys.filter((k) => k.startsWith('face-n'))).toEqual([]);
    expect(r.readouts.det).toBe(0);
  });

  it('degenerate: a polygon with its vertices on one line has no normal — warn, no edge normals', () => {
    const r = run(demo, { show: 'polygon', p0: [0, 0, 0], p1: [1, 1, 0], p2: [2, 2, 0], p3: [3, 3, 0] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/one line/);
    expect(r.keys.filter((k) => /^n\d$/.test(k) || k === 'poly-N')).toEqual([]);
    expect(r.readouts.N).toBeNull();
    expect(r.readouts['n(0)']).toBeNull();
  });

  it('a polygon that is not flat is reported (the edge normals are only approximately in-plane)', () => {
    const r = run(demo, { show: 'polygon', p2: [3, 1, 2] });
    expect(r.formula.tone).toBe('warn');
    expect(r.formula.message).toMatch(/the polygon is not flat: p\d is [0-9.]+ off the plane/);
  });

  it('the show choice picks the shapes', () => {
    const poly = run(demo, { show: 'polygon' });
    expect(poly.keys).toContain('polygon');
    expect(poly.keys).not.toContain('tetra');
    const both = run(demo, { show: 'both' });
    expect(both.keys).toContain('polygon');
    expect(both.keys).toContain('tetra');
  });

  it('readouts equal what the core computes', () => {
    const state = {
      V0: [0.5, -1, 0.25], V1: [2, 0.5, -0.5], V2: [-0.75, 1.5, 0], V3: [0.3, 0.2, 2.5],
      p0: [0, 0, 1], p1: [2, 0.5, 1], p2: [2.5, 2, 1], p3: [-0.5, 1.5, 1],
    } as const;
    const r = run(demo, state);
    const V = [state.V0, state.V1, state.V2, state.V3];
    TETRA_FACES.forEach((f, i) => {
      const n = faceOutwardNormal(f.map((k) => V[k]));
      expect(n.kind).toBe('ok');
      if (n.kind === 'ok') expect(r.readouts[`N${i}`]).toEqual(n.value);
    });
    expect(r.readouts.det).toBe(signedParallelepipedVolume(vectorBetween(V[0], V[1]), vectorBetween(V[0], V[2]), vectorBetween(V[0], V[3])));
    const p = [state.p0, state.p1, state.p2, state.p3];
    const N = polygonNormal(p);
    const n = edgeOutwardNormals(p);
    if (N.kind !== 'ok' || n.kind !== 'ok') throw new Error('expected a polygon');
    expect(r.readouts.N).toEqual(N.value);
    n.value.forEach((x, i) => expect(r.readouts[`n(${i})`]).toEqual(x));
  });
});
