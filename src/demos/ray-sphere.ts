// Ray–sphere intersection, algebraic (SPEC topic 18) and geometric (SPEC topic 19), with the
// notes' pitfall (the unsigned |R|) side by side.
import {
  add, distancePointLine, dot, intersectRaySphere, intersectRaySphereGeometric, length, lengthSquared, normalize, scale, sub,
  type Ray, type RaySphereGeometricResult, type RaySphereResult, type Sphere, type Vec3,
} from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type FormulaLine, type FormulaView } from './types';
import { num, numText, pt, ptText, sqrtExact, term, vec } from './format';
import {
  arrowIf, describeQuadricHit, isZero, quadricHitDrawables, rayDrawables, sameT, scalar, segmentIf, signed, sortedRoots, tangentMessage, tangentOf, v3, warn,
  type Tangent,
} from './lib/rays-common';
import { LENS_INPUT, LENS_PANELS } from './lib/lens-input';

type Method = 'algebraic' | 'geometric';

/** The quadratic's coefficients, from core dot products (for the formula panel). */
interface Quadratic {
  readonly A: Vec3;
  /** A • v */
  readonly Av: number;
  /** |v|² */
  readonly vv: number;
  /** |A|² − r² */
  readonly c: number;
  /** (A • v)² − |v|² (|A|² − r²) */
  readonly disc: number;
}

export interface RaySphereDemoResult {
  readonly ray: Ray;
  readonly sphere: Sphere;
  readonly method: Method;
  /** The method's own result (the geometric one carries `steps`). */
  readonly result: RaySphereResult | RaySphereGeometricResult;
  readonly quad: Quadratic;
  /** Both roots t1 ≤ t2 when they are real (negative ones too), or null. */
  readonly roots: readonly [number, number] | null;
  /** The notes' version (s = |R|, unsigned), when the pitfall toggle is on. */
  readonly pitfall: RaySphereGeometricResult | null;
  /** Δ = 0 within the core tolerance: the ray's line touches the sphere (the double root). */
  readonly tangent: Tangent | null;
}

function stepsOf(r: RaySphereResult | RaySphereGeometricResult) {
  return 'steps' in r ? r.steps : undefined;
}

/** Does the notes' version report a hit the signed version does not (or a different one)? */
function pitfallIsWrong(r: RaySphereDemoResult): boolean {
  const p = r.pitfall;
  if (!p || p.kind !== 'hit') return false;
  return r.result.kind !== 'hit' || !sameT(p.t, r.result.t);
}

function algebraicLines(r: RaySphereDemoResult): FormulaLine[] {
  const { quad: k, ray, sphere, result, roots } = r;
  const lines: FormulaLine[] = [
    {
      symbolic: 'A = C - P_0',
      substituted: `${pt(sphere.center)} - ${pt(ray.origin)}`,
      result: `A = ${vec(k.A)}`,
    },
    {
      symbolic: '|v|^2 t^2 - 2 (A \\bullet v)\\, t + (|A|^2 - r^2) = 0',
      substituted: `${num(k.vv)}\\, t^2 - 2 \\cdot ${term(k.Av)}\\, t + ${term(k.c)} = 0`,
      result: `${num(k.vv)}\\, t^2 ${signed(-2 * k.Av)}\\, t ${signed(k.c)} = 0`,
    },
  ];
  if (result.kind === 'miss' && result.reason === 'degenerate') return lines;
  lines.push({
    symbolic: '\\Delta = (A \\bullet v)^2 - |v|^2 (|A|^2 - r^2)',
    substituted: `${term(k.Av)}^2 - ${num(k.vv)} \\cdot ${term(k.c)}`,
    result: r.tangent
      ? '\\Delta = 0:\\ \\text{one double root, the ray grazes the sphere}'
      : result.kind === 'miss' && result.reason === 'no-real-roots'
        ? `\\Delta = ${num(k.disc)} < 0:\\ \\text{no real roots}`
        : `\\Delta = ${num(Math.max(k.disc, 0))}`,
  });
  if (roots) {
    lines.push({
      symbolic: 't = \\dfrac{(A \\bullet v) \\mp \\sqrt{\\Delta}}{|v|^2}',
      substituted: `\\dfrac{${num(k.Av)} \\mp ${sqrtExact(Math.max(k.disc, 0))}}{${num(k.vv)}} = ${num(roots[0])},\\ ${num(roots[1])}`,
      result: hitResult(r),
    });
  }
  return lines;
}

function hitResult(r: RaySphereDemoResult): string {
  const res = r.result;
  if (res.kind !== 'hit') return '\\text{both roots } t < 0:\\ \\text{no hit}';
  const note = res.inside ? '\\ (P_0 \\text{ inside: the far root})' : '';
  return `t = ${num(res.t)},\\ P = ${pt(res.point)}${note}`;
}

function geometricLines(r: RaySphereDemoResult): FormulaLine[] {
  const { ray, sphere, result, roots } = r;
  const steps = stepsOf(result);
  const v = ray.direction;
  if (!steps) {
    return [{ symbolic: 'A = C - P_0', substituted: `${pt(sphere.center)} - ${pt(ray.origin)}`, result: `A = ${vec(r.quad.A)}` }];
  }
  const Av = dot(steps.A, v);
  const vv = lengthSquared(v);
  const lv = length(v);
  const rr = sphere.radius;
  const exits = steps.h === undefined;
  const lines: FormulaLine[] = [
    {
      symbolic: 'A = C - P_0,\\quad R = \\dfrac{A \\bullet v}{|v|^2}\\, v',
      substituted: `A = ${pt(sphere.center)} - ${pt(ray.origin)},\\ R = \\dfrac{${num(Av)}}{${num(vv)}}\\, ${vec(v)}`,
      result: `A = ${vec(steps.A)},\\ R = ${vec(steps.R)}`,
    },
    {
      symbolic: 's = \\dfrac{A \\bullet v}{|v|},\\quad q = \\sqrt{|A|^2 - |R|^2}',
      substituted: `s = \\dfrac{${num(Av)}}{${num(lv)}},\\ q = \\sqrt{${num(lengthSquared(steps.A))} - ${num(lengthSquared(steps.R))}}`,
      result: exits
        ? `s = ${num(steps.s)},\\ q = ${num(steps.q)} > r = ${num(rr)} \\Rightarrow \\text{stop: no intersection}`
        : `s = ${num(steps.s)},\\ q = ${num(steps.q)} \\le r = ${num(rr)}`,
    },
  ];
  if (steps.h === undefined) return lines;
  lines.push({
    symbolic: 'h = \\sqrt{r^2 - q^2}',
    substituted: `\\sqrt{${num(rr * rr)} - ${num(steps.q * steps.q)}}`,
    result: r.tangent ? 'h = 0:\\ q = r,\\ \\text{the ray grazes the sphere}' : `h = ${num(steps.h)}`,
  });
  lines.push({
    symbolic: 't = \\dfrac{s \\mp h}{|v|}',
    substituted: roots
      ? `\\dfrac{${num(steps.s)} \\mp ${num(steps.h)}}{${num(lv)}} = ${num(roots[0])},\\ ${num(roots[1])}`
      : `\\dfrac{${num(steps.s)} \\mp ${num(steps.h)}}{${num(lv)}}`,
    result: hitResult(r),
  });
  return lines;
}

function pitfallLine(r: RaySphereDemoResult): FormulaLine | null {
  const p = r.pitfall;
  if (!p || !p.steps) return null;
  const lv = length(r.ray.direction);
  const { s, h } = p.steps;
  const substituted = h === undefined
    ? `s = |R| = ${num(s)}`
    : `s = |R| = ${num(s)} \\Rightarrow t = \\dfrac{${num(s)} \\mp ${num(h)}}{${num(lv)}}`;
  let result: string;
  if (p.kind !== 'hit') result = '\\text{no hit either}';
  else if (pitfallIsWrong(r) && r.result.kind === 'hit') result = `t = ${num(p.t)}:\\ \\text{wrong (the signed } s \\text{ gives } t = ${num(r.result.t)}),\\ A \\bullet v = ${num(r.quad.Av)} < 0`;
  else if (pitfallIsWrong(r)) result = `t = ${num(p.t)}:\\ \\text{a false hit, since } A \\bullet v = ${num(r.quad.Av)} < 0`;
  else result = `t = ${num(p.t)}\\ \\text{(the same here, since } A \\bullet v \\ge 0)`;
  return { symbolic: '\\text{the notes: } s = |R|\\ \\text{(unsigned)}', substituted, result };
}

function constructionDrawables(r: RaySphereDemoResult): Drawable[] {
  const steps = stepsOf(r.result);
  if (!steps) return [];
  const { ray, sphere } = r;
  const p0 = ray.origin, v = ray.direction, c = sphere.center;
  const foot = add(p0, steps.R);
  const toC = sub(c, foot);
  // A is named at its middle: its tip is C, named there. Short names (the formulas are in the panel).
  const out: Drawable[] = [
    ...arrowIf('A', p0, steps.A, 'helper', ''),
    ...(isZero(steps.A) ? [] : [{ kind: 'label', key: 'A-label', at: add(p0, scale(steps.A, 0.5)), text: 'A' } as const]),
    ...arrowIf('R', p0, steps.R, 'result', 'R'),
    ...segmentIf('q', foot, c, 'helper', steps.h === undefined ? `q = ${numText(steps.q)} > r: stop` : `q = ${numText(steps.q)}`, { dashed: true }),
  ];
  if (steps.q > 1e-9 * (1 + length(steps.A))) out.push({ kind: 'right-angle', key: 'right-q', at: foot, u: v, v: toC });
  const unit = normalize(v);
  if (steps.h !== undefined && steps.h > 0 && unit.kind === 'ok') {
    const x = add(foot, scale(unit.value, -steps.h));
    out.push(...segmentIf('h', foot, x, 'result', `h = ${numText(steps.h)}`));
    out.push(...segmentIf('r', c, x, 'helper', `r = ${numText(sphere.radius)}`, { dashed: true }));
  }
  return out;
}

function hitDrawables(r: RaySphereDemoResult): Drawable[] {
  const out = quadricHitDrawables(r.ray, r.result, r.roots, r.tangent);
  if (r.method === 'algebraic' && r.result.kind === 'hit' && !r.result.inside) {
    out.push(...segmentIf('radius', r.sphere.center, r.result.point, 'helper', `r = ${numText(r.sphere.radius)}`, { dashed: true }));
  }
  return out;
}

function pitfallDrawables(r: RaySphereDemoResult): Drawable[] {
  const p = r.pitfall;
  if (!p || p.kind !== 'hit' || !pitfallIsWrong(r)) return [];
  // Only the false hit: the version's far root lies farther out still (it is in the panel), and
  // drawing it would crowd the labels along the ray and push the sphere to a corner of the view.
  return [{ kind: 'point', key: 'pitfall-hit', at: p.point, color: 'bad', size: 1.2, label: `✗ false hit t = ${numText(p.t)}` }];
}

export default defineDemo<RaySphereDemoResult>({
  id: 'ray-sphere',
  title: 'Ray–sphere intersection',
  part: 4,
  topics: [18, 19],
  explanation:
    'A ray P0 + t v meets a sphere where its distance from the centre C equals r. Substituting the ray into |P − C|² = r² gives a quadratic in t; ' +
    'the geometric method gets the same roots by projecting A = C − P0 on v, which also gives an early exit when the line passes farther than r from C. ' +
    'The smallest t ≥ 0 is the hit (the far root when P0 is inside). Turn on the pitfall to see why the projection length must keep its sign.',
  dim: 3,
  inputs: [
    { kind: 'point', name: 'P0', description: 'ray origin', default: [-4, 3, 0] },
    { kind: 'vector', name: 'v', description: 'ray direction (any length)', default: [2, 0, 0], from: 'P0' },
    { kind: 'point', name: 'C', description: 'sphere centre', default: [1, 0, 0], color: 'input2' },
    { kind: 'scalar', name: 'r', description: 'sphere radius', default: 5, min: 0, max: 6, step: 0.1 },
    {
      kind: 'choice', name: 'method', description: 'how t is computed', default: 'algebraic',
      options: [
        { value: 'algebraic', label: 'algebraic: the quadratic (topic 18)' },
        { value: 'geometric', label: 'geometric: project A on v (topic 19)' },
      ],
    },
    { kind: 'toggle', name: 'pitfall', description: "also run the notes' geometric version with the unsigned |R| for s", default: false },
    LENS_INPUT,
  ],
  panels: LENS_PANELS,
  // The ray, C and the construction (A, R, q, h) lie in the plane z = 0: seen nearly face-on they spread out.
  view: [0.3, 0.35, 1],
  preset: {
    label: "The notes' pitfall: a ray pointing away from the sphere, wrongly hit with s = |R|",
    // P0 well away from the sphere, so the false hit, P0 and the true (negative) roots are spread along the ray.
    state: { P0: [-6, 3, 0], v: [-1, 0, 0], C: [1, 0, 0], r: 5, method: 'geometric', pitfall: true },
  },
  tasks: [
    {
      id: 'graze',
      prompt: 'Drag v until the ray just grazes the sphere: it touches it at a single point ahead of P0.',
      goals: [
        { readout: 'Δ', equals: 0, tol: 0.5, feedback: { high: 'the ray still cuts the sphere twice', low: 'the line misses the sphere' } },
        { readout: 't', min: 0, feedback: { missing: 'no hit ahead of P0: the ray must touch the sphere, not point away from it' } },
      ],
      lock: ['P0', 'C', 'r'],
      hints: ['Δ = (A • v)² − |v|² (|A|² − r²): Δ < 0 is a miss, Δ > 0 two hits, Δ = 0 a single touching point.', 'C is 5 to the right of P0 and r = 5: try a ray straight up or down.'],
      solution: { v: [0, -2, 0] },
      attempts: 3,
    },
    {
      id: 'miss',
      prompt: 'Drag v so that the ray misses the sphere: no real root.',
      goals: [{ readout: 'Δ', max: -1, feedback: { high: 'the line of the ray still meets the sphere' } }],
      lock: ['P0', 'C', 'r'],
      hints: ['A negative discriminant Δ means no intersection.', 'The line must pass farther than r from C.'],
      solution: { v: [1, 2, 0] },
    },
    {
      id: 'inside',
      prompt: 'Grow the sphere until the ray starts inside it: the hit is then the far root.',
      goals: [{ readout: '|A|²−r²', max: -0.5, feedback: { high: 'P0 is still outside the sphere (or on it)' } }],
      lock: ['P0', 'v', 'C'],
      hints: ['P0 is inside when its distance |A| = |C − P0| from the centre is less than r.'],
      solution: { r: 6 },
    },
  ],
  compute(state) {
    const ray: Ray = { origin: v3(state, 'P0'), direction: v3(state, 'v') };
    const sphere: Sphere = { center: v3(state, 'C'), radius: scalar(state, 'r') };
    const method: Method = state.method === 'geometric' ? 'geometric' : 'algebraic';
    const A = sub(sphere.center, ray.origin);
    const Av = dot(A, ray.direction);
    const vv = lengthSquared(ray.direction);
    const c = lengthSquared(A) - sphere.radius * sphere.radius;
    const quad: Quadratic = { A, Av, vv, c, disc: Av * Av - vv * c };
    const result = method === 'geometric' ? intersectRaySphereGeometric(ray, sphere) : intersectRaySphere(ray, sphere);
    const roots = sortedRoots(ray, result, (back) => intersectRaySphere(back, sphere));
    const pitfall = state.pitfall === true ? intersectRaySphereGeometric(ray, sphere, { signedProjection: false }) : null;
    // Δ's terms are at most |v|² (|A|² + r²): the size its rounding error is relative to.
    const tangent = vv > 0 ? tangentOf(ray, quad.disc, vv * (lengthSquared(A) + sphere.radius * sphere.radius), Av / vv) : null;
    return { ray, sphere, method, result, quad, roots, pitfall, tangent };
  },
  draw(_state, r) {
    const out: Drawable[] = [];
    if (r.sphere.radius > 0) out.push({ kind: 'sphere', key: 'sphere', center: r.sphere.center, radius: r.sphere.radius, color: 'surface', opacity: 0.35 });
    out.push({ kind: 'point', key: 'C', at: r.sphere.center, color: 'input2', label: 'C' });
    const behind = r.result.kind === 'miss' && r.result.reason === 'behind-origin';
    out.push(...rayDrawables(r.ray.origin, r.ray.direction, { showBehind: behind || pitfallIsWrong(r) }));
    out.push(...constructionDrawables(r), ...hitDrawables(r), ...pitfallDrawables(r));
    return out;
  },
  formula(_state, r): FormulaView {
    const lines = r.method === 'geometric' ? geometricLines(r) : algebraicLines(r);
    const p = pitfallLine(r);
    if (p) lines.push(p);
    const wrong = pitfallIsWrong(r) && r.pitfall?.kind === 'hit'
      ? `; the notes' version with the unsigned |R| wrongly reports a hit at t = ${numText(r.pitfall.t)}`
      : '';
    if (r.tangent) {
      const m = tangentMessage(r.tangent, 'sphere', r.result);
      return r.result.kind === 'hit' ? { lines, tone: 'ok', message: m } : warn(lines, m + wrong);
    }
    if (r.result.kind === 'miss') return warn(lines, r.result.message + wrong);
    return { lines, tone: 'ok' };
  },
  readouts(_state, r) {
    const steps = stepsOf(r.result);
    const hit = r.result.kind === 'hit' ? r.result : null;
    const p = r.pitfall;
    return {
      A: r.quad.A,
      'A•v': r.quad.Av,
      '|v|²': r.quad.vv,
      '|A|²−r²': r.quad.c,
      'Δ': r.quad.vv > 0 ? r.quad.disc : null,
      R: steps ? steps.R : null,
      s: steps ? steps.s : null,
      q: steps ? steps.q : null,
      h: steps?.h ?? null,
      t: hit ? hit.t : null,
      P: hit ? hit.point : null,
      t1: r.roots ? r.roots[0] : null,
      t2: r.roots ? r.roots[1] : null,
      's (|R|)': p?.steps ? p.steps.s : null,
      't (|R|)': p && p.kind === 'hit' ? p.t : null,
    };
  },
  describe(_state, r) {
    const { center, radius } = r.sphere;
    const what = `the sphere of centre C ${ptText(center)} and radius ${numText(radius)}`;
    const q = distancePointLine(center, { origin: r.ray.origin, direction: r.ray.direction });
    const passBy = q.kind === 'ok' ? `at distance ${numText(q.value)} from C, more than r = ${numText(radius)}` : 'nowhere near it';
    const text = describeQuadricHit(r.ray, what, r.result, r.roots, r.tangent, passBy);
    const wrong = pitfallIsWrong(r) && r.pitfall?.kind === 'hit'
      ? ` The notes' version with the unsigned |R| wrongly reports a hit at t = ${numText(r.pitfall.t)}.`
      : '';
    return text + wrong;
  },
});
