// Ray–ellipsoid intersection (SPEC topic 20): scale space by M = diag(1/a, 1/b, 1/c) so the
// ellipsoid becomes the unit sphere, solve there, and keep t.
import {
  add, applyTransform, distancePointLine, dot, intersectRayEllipsoid, lengthSquared, pointAt, sub,
  type Ellipsoid, type Matrix, type Ray, type RayEllipsoidResult, type Vec3,
} from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type FormulaLine, type FormulaView } from './types';
import { matrix, num, numText, pt, ptText, sqrtExact, term, vec } from './format';
import {
  allFinite, describeQuadricHit, isZero, quadricHitDrawables, rayDrawables, scalar, segmentIf, signed, sortedRoots,
  tangentMessage, tangentOf, v3, warn, type Tangent,
} from './lib/rays-common';

/** The scaled problem, from core transforms and dot products (for the panel and the scaled view). */
interface Scaled {
  readonly M: Matrix;
  readonly v1: Vec3;
  readonly P1: Vec3;
  /** |v1|² */
  readonly a: number;
  /** P1 • v1 */
  readonly b: number;
  /** |P1|² */
  readonly PP: number;
  /** |P1|² − 1 */
  readonly c: number;
  /** (P1 • v1)² − |v1|² (|P1|² − 1) */
  readonly disc: number;
}

export interface RayEllipsoidDemoResult {
  readonly ray: Ray;
  readonly ellipsoid: Ellipsoid;
  readonly result: RayEllipsoidResult;
  /** Null when M does not exist (a zero half-axis) or overflows. */
  readonly scaled: Scaled | null;
  readonly roots: readonly [number, number] | null;
  readonly showScaled: boolean;
  /** Δ = 0 within the core tolerance: the ray's line touches the ellipsoid (the double root). */
  readonly tangent: Tangent | null;
}

function scaledProblem(ray: Ray, e: Ellipsoid): Scaled | null {
  const [ra, rb, rc] = e.radii;
  const inv = [1 / ra, 1 / rb, 1 / rc];
  if (!allFinite(inv)) return null;
  const M: Matrix = [[inv[0], 0, 0], [0, inv[1], 0], [0, 0, inv[2]]];
  const v1 = applyTransform(ray.direction, M);
  const P0M = applyTransform(ray.origin, M);
  const CM = applyTransform(e.center, M);
  if (!allFinite(v1, P0M, CM)) return null;
  const P1 = sub(P0M, CM);
  if (!allFinite(P1)) return null;
  const a = lengthSquared(v1);
  const b = dot(P1, v1);
  const PP = lengthSquared(P1);
  const c = PP - 1;
  const disc = b * b - a * c;
  if (!allFinite(P1, a, b, c, disc)) return null;
  return { M, v1, P1, a, b, PP, c, disc };
}

function lines(r: RayEllipsoidDemoResult): FormulaLine[] {
  const { ray, ellipsoid: e, scaled: k, result, roots } = r;
  const [ra, rb, rc] = e.radii;
  const out: FormulaLine[] = [
    {
      symbolic: 'M = \\mathrm{diag}\\left(\\frac{1}{a}, \\frac{1}{b}, \\frac{1}{c}\\right)',
      substituted: `\\mathrm{diag}\\left(\\frac{1}{${num(ra)}}, \\frac{1}{${num(rb)}}, \\frac{1}{${num(rc)}}\\right)`,
      result: k ? `M = ${matrix(k.M)}` : '\\text{does not exist: a half-axis is } 0',
    },
  ];
  if (!k) return out;
  out.push({
    symbolic: 'v_1 = v M,\\quad P_1 = P_0 M - C M',
    substituted: `v_1 = ${vec(ray.direction)} M,\\ P_1 = ${pt(ray.origin)} M - ${pt(e.center)} M`,
    result: `v_1 = ${vec(k.v1)},\\ P_1 = ${vec(k.P1)}`,
  });
  if (result.kind === 'miss' && result.reason === 'degenerate') return out;
  out.push({
    symbolic: '|v_1|^2 t^2 + 2 (P_1 \\bullet v_1)\\, t + |P_1|^2 - 1 = 0',
    substituted: `${num(k.a)}\\, t^2 + 2 \\cdot ${term(k.b)}\\, t + ${num(k.PP)} - 1 = 0`,
    result: `${num(k.a)}\\, t^2 ${signed(2 * k.b)}\\, t ${signed(k.c)} = 0`,
  });
  const noRoots = result.kind === 'miss' && result.reason === 'no-real-roots';
  // The discriminant on its own line (as for the sphere): inside the root the whole formula is
  // wider than the panel.
  out.push({
    symbolic: '\\Delta = (P_1 \\bullet v_1)^2 - |v_1|^2 (|P_1|^2 - 1)',
    substituted: `${term(k.b)}^2 - ${num(k.a)} \\cdot ${term(k.c)}`,
    result: r.tangent
      ? '\\Delta = 0:\\ \\text{one double root, the ray grazes the ellipsoid}'
      : noRoots ? `\\Delta = ${num(k.disc)} < 0:\\ \\text{no real roots}` : `\\Delta = ${num(Math.max(k.disc, 0))}`,
  });
  if (noRoots) return out;
  out.push({
    symbolic: 't = \\dfrac{-(P_1 \\bullet v_1) \\mp \\sqrt{\\Delta}}{|v_1|^2}',
    substituted: `\\dfrac{${num(-k.b)} \\mp ${sqrtExact(Math.max(k.disc, 0))}}{${num(k.a)}}${roots ? ` = ${num(roots[0])},\\ ${num(roots[1])}` : ''}`,
    result: result.kind === 'hit'
        ? `t = ${num(result.t)},\\ P = P_0 + t v = ${pt(result.point)}${result.inside ? '\\ (P_0 \\text{ inside: the far root})' : ''}`
        : '\\text{both roots } t < 0:\\ \\text{no hit}',
  });
  return out;
}

function scaledDrawables(r: RayEllipsoidDemoResult): Drawable[] {
  const k = r.scaled;
  if (!r.showScaled || !k || isZero(k.v1)) return [];
  const scaledRay: Ray = { origin: k.P1, direction: k.v1 };
  const out: Drawable[] = [
    { kind: 'sphere', key: 'unit-sphere', center: [0, 0, 0], radius: 1, color: 'helper', opacity: 0.2, label: 'scaled space: unit sphere' },
    { kind: 'point', key: 'P1', at: k.P1, color: 'input3', label: 'P1' },
    { kind: 'line', key: 'scaled-ray', origin: k.P1, direction: k.v1, ray: true, color: 'input3', dashed: true },
    { kind: 'arrow', key: 'v1', from: k.P1, to: pointAt(scaledRay, 1), color: 'input3', label: 'v1' },
  ];
  if (r.result.kind === 'hit') {
    out.push({ kind: 'point', key: 'scaled-hit', at: pointAt(scaledRay, r.result.t), color: 'hit', opacity: 0.6, label: `same t = ${numText(r.result.t)}` });
  }
  return out;
}

export default defineDemo<RayEllipsoidDemoResult>({
  id: 'ray-ellipsoid',
  title: 'Ray–ellipsoid intersection',
  part: 4,
  topics: [20],
  explanation:
    'An axis-aligned ellipsoid is a unit sphere stretched by its half-axes a, b, c. Multiplying every point by M = diag(1/a, 1/b, 1/c) undoes the stretch: ' +
    'the ray becomes P1 + t v1 and the ellipsoid the unit sphere at the origin, where the sphere quadratic applies. ' +
    'Scaling keeps the parameter t, so the t found in the scaled space gives the hit P0 + t v on the real ellipsoid.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P0', description: 'ray origin', default: [-3, 1.2, 0.72] },
    { kind: 'vector', name: 'v', description: 'ray direction (any length)', default: [3, 0, 0], from: 'P0' },
    { kind: 'point', name: 'C', description: 'ellipsoid centre', default: [1, 0, 0], color: 'input2' },
    { kind: 'scalar', name: 'a', description: 'half-axis along x', default: 2, min: 0, max: 6, step: 0.1 },
    { kind: 'scalar', name: 'b', description: 'half-axis along y', default: 2.5, min: 0, max: 6, step: 0.1 },
    { kind: 'scalar', name: 'c', description: 'half-axis along z', default: 2, min: 0, max: 6, step: 0.1 },
    { kind: 'toggle', name: 'scaled', description: 'also show the scaled space: the unit sphere and the ray P1 + t v1', default: false },
  ],
  preset: {
    label: 'Instructive: the scaled space shown — the unit sphere is hit at the same t',
    state: { P0: [-3, 1.2, 0.72], v: [3, 0, 0], C: [1, 0, 0], a: 2, b: 2.5, c: 2, scaled: true },
  },
  tasks: [
    {
      id: 'graze',
      prompt: 'Change the half-axis b until the ray just touches the ellipsoid.',
      goals: [
        { readout: 'Δ', equals: 0, tol: 0.05, feedback: { high: 'the ray still cuts the ellipsoid twice', low: 'the ray misses the ellipsoid' } },
        { readout: 't', min: 0, feedback: { missing: 'no hit ahead of P0' } },
      ],
      lock: ['P0', 'v', 'C', 'a', 'c'],
      hints: ['In the scaled space the ellipsoid is the unit sphere: the ray touches it when Δ = (P1 • v1)² − |v1|² (|P1|² − 1) = 0.', 'A smaller b squeezes the ellipsoid toward the x axis.'],
      solution: { b: 1.3 },
    },
    {
      id: 'miss',
      prompt: 'Shrink the half-axis c until the ray misses the ellipsoid.',
      goals: [{ readout: 'Δ', max: -0.1, feedback: { high: 'the ray still meets the ellipsoid' } }],
      lock: ['P0', 'v', 'C', 'a', 'b'],
      hints: ['The ray runs at height z = 0.72: a flatter ellipsoid passes under it.'],
      solution: { c: 0.7 },
    },
  ],
  compute(state) {
    const ray: Ray = { origin: v3(state, 'P0'), direction: v3(state, 'v') };
    const ellipsoid: Ellipsoid = { center: v3(state, 'C'), radii: [scalar(state, 'a'), scalar(state, 'b'), scalar(state, 'c')] };
    const result = intersectRayEllipsoid(ray, ellipsoid);
    const scaled = scaledProblem(ray, ellipsoid);
    const roots = sortedRoots(ray, result, (back) => intersectRayEllipsoid(back, ellipsoid));
    // Δ's terms are at most |v1|² (|P1|² + 1): the size its rounding error is relative to.
    const solvable = scaled !== null && scaled.a > 0 && !(result.kind === 'miss' && result.reason === 'degenerate');
    const tangent = solvable ? tangentOf(ray, scaled.disc, scaled.a * (scaled.PP + 1), -scaled.b / scaled.a) : null;
    return { ray, ellipsoid, result, scaled, roots, showScaled: state.scaled === true, tangent };
  },
  draw(_state, r) {
    const { center: C, radii } = r.ellipsoid;
    const out: Drawable[] = [];
    if (radii.every((x) => x > 0)) out.push({ kind: 'ellipsoid', key: 'ellipsoid', center: C, radii, color: 'surface', opacity: 0.35 });
    out.push({ kind: 'point', key: 'C', at: C, color: 'input2', label: 'C' });
    const names = ['a', 'b', 'c'];
    radii.forEach((x, i) => {
      const tip = add(C, [i === 0 ? x : 0, i === 1 ? x : 0, i === 2 ? x : 0]);
      out.push(...segmentIf(`axis-${names[i]}`, C, tip, 'helper', `${names[i]} = ${numText(x)}`));
    });
    const behind = r.result.kind === 'miss' && r.result.reason === 'behind-origin';
    out.push(...rayDrawables(r.ray.origin, r.ray.direction, { showBehind: behind }));
    out.push(...quadricHitDrawables(r.ray, r.result, r.roots, r.tangent), ...scaledDrawables(r));
    return out;
  },
  formula(_state, r): FormulaView {
    const l = lines(r);
    if (r.tangent) {
      const m = tangentMessage(r.tangent, 'ellipsoid', r.result);
      return r.result.kind === 'hit' ? { lines: l, tone: 'ok', message: m } : warn(l, m);
    }
    if (r.result.kind === 'miss') return warn(l, r.result.message);
    return { lines: l, tone: 'ok' };
  },
  readouts(_state, r) {
    const k = r.scaled;
    const hit = r.result.kind === 'hit' ? r.result : null;
    return {
      v1: k ? k.v1 : null,
      P1: k ? k.P1 : null,
      '|v1|²': k ? k.a : null,
      'P1•v1': k ? k.b : null,
      '|P1|²−1': k ? k.c : null,
      'Δ': k && k.a > 0 ? k.disc : null,
      t: hit ? hit.t : null,
      P: hit ? hit.point : null,
      t1: r.roots ? r.roots[0] : null,
      t2: r.roots ? r.roots[1] : null,
    };
  },
  describe(_state, r) {
    const { center, radii } = r.ellipsoid;
    const what = `the ellipsoid of centre C ${ptText(center)} and half-axes a = ${numText(radii[0])}, b = ${numText(radii[1])}, c = ${numText(radii[2])}`;
    const k = r.scaled;
    const d = k ? distancePointLine([0, 0, 0], { origin: k.P1, direction: k.v1 }) : null;
    const passBy = d && d.kind === 'ok'
      ? `at distance ${numText(d.value)} from the centre of the unit sphere once scaled by M = diag(1/a, 1/b, 1/c), more than its radius 1`
      : 'outside it';
    const text = describeQuadricHit(r.ray, what, r.result, r.roots, r.tangent, passBy);
    return r.showScaled && k && r.result.kind === 'hit'
      ? `${text} Scaled by M = diag(1/a, 1/b, 1/c), the ray P1 + t v1 from P1 ${ptText(k.P1)} meets the unit sphere at the same t.`
      : text;
  },
});
