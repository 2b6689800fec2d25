// Two lines in a plane (SPEC topic 23): P0 + t v0 and P1 + s v1, N = v0 × v1, n1 = v1 × N,
// t = (n1 • P1 − n1 • P0) / (n1 • v0). Rays or lines, in space or flattened onto z = 0.
import {
  add, cross, dot, intersectLines, length, normalize, pointAt, scale, sub,
  type Line, type LinesResult, type Vec3,
} from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo, type DemoState, type FormulaLine, type FormulaView } from './types';
import { num, numText, pt, ptText, term, vec, vecText } from './format';
import { arrowIf, behindPoint, hitPoint, isZero, segmentIf, v3, warn } from './lib/rays-common';
import { LENS_INPUT, LENS_PANELS } from './lib/lens-input';

/** The common perpendicular of two skew lines: its feet on line 0 and line 1. */
interface Perpendicular {
  readonly foot0: Vec3;
  readonly foot1: Vec3;
  readonly unitN: Vec3;
}

export interface LineLineDemoResult {
  readonly first: Line<Vec3>;
  readonly second: Line<Vec3>;
  readonly firstIsRay: boolean;
  readonly secondIsRay: boolean;
  readonly flat: boolean;
  readonly result: LinesResult<Vec3>;
  readonly N: Vec3;
  readonly n1: Vec3;
  readonly n0: Vec3;
  readonly perpendicular: Perpendicular | null;
}

function flatten(p: Vec3, flat: boolean): Vec3 {
  return flat ? [p[0], p[1], 0] : p;
}

/**
 * For skew lines: slide line 1 along N̂ by its offset N̂ • (P1 − P0) into the plane that holds
 * line 0 and is parallel to v1, intersect the two there with the core, and slide back.
 */
function commonPerpendicular(a: Line<Vec3>, b: Line<Vec3>, N: Vec3): Perpendicular | null {
  const u = normalize(N);
  if (u.kind !== 'ok') return null;
  const gap = dot(u.value, sub(b.origin, a.origin));
  const moved: Line<Vec3> = { origin: sub(b.origin, scale(u.value, gap)), direction: b.direction };
  const meet = intersectLines(a, moved);
  if (meet.kind !== 'hit') return null;
  return { foot0: meet.point, foot1: add(meet.point, scale(u.value, gap)), unitN: u.value };
}

function lines(r: LineLineDemoResult): FormulaLine[] {
  const { first: a, second: b, result, N, n1, n0 } = r;
  const out: FormulaLine[] = [];
  const zero = result.kind === 'miss' && result.reason === 'degenerate';
  const parallel = result.kind === 'miss' && (result.reason === 'parallel' || result.reason === 'coincident');
  out.push({
    symbolic: 'N = v_0 \\times v_1',
    substituted: `${vec(a.direction)} \\times ${vec(b.direction)}`,
    result: zero ? '\\text{a direction is } 0' : parallel ? 'N = 0:\\ v_0 \\parallel v_1' : `N = ${vec(N)}`,
  });
  if (zero || parallel) return out;
  out.push({
    symbolic: 'n_1 = v_1 \\times N,\\quad n_0 = v_0 \\times N',
    substituted: `n_1 = ${vec(b.direction)} \\times ${vec(N)},\\ n_0 = ${vec(a.direction)} \\times ${vec(N)}`,
    result: `n_1 = ${vec(n1)},\\ n_0 = ${vec(n0)}`,
  });
  if (result.kind === 'miss' && result.reason === 'skew') {
    const nw = dot(N, sub(b.origin, a.origin));
    out.push({
      symbolic: 'd = \\dfrac{|N \\bullet (P_1 - P_0)|}{|N|}',
      substituted: `\\dfrac{|${num(nw)}|}{${num(length(N))}}`,
      result: `d = ${num(result.distance)} \\ne 0:\\ \\text{skew, not in one plane}`,
    });
    return out;
  }
  const t = result.kind === 'hit' || result.reason === 'behind-origin' ? result.t : null;
  const s = result.kind === 'hit' || result.reason === 'behind-origin' ? result.s : null;
  if (t === null || s === null) return out;
  out.push({
    symbolic: 't = \\dfrac{n_1 \\bullet P_1 - n_1 \\bullet P_0}{n_1 \\bullet v_0}',
    substituted: `\\dfrac{${num(dot(n1, b.origin))} - ${term(dot(n1, a.origin))}}{${num(dot(n1, a.direction))}}`,
    result: `t = ${num(t)}${r.firstIsRay && t < 0 ? ' < 0:\\ \\text{behind } P_0' : ''}`,
  });
  out.push({
    symbolic: 's = \\dfrac{n_0 \\bullet P_0 - n_0 \\bullet P_1}{n_0 \\bullet v_1}',
    substituted: `\\dfrac{${num(dot(n0, a.origin))} - ${term(dot(n0, b.origin))}}{${num(dot(n0, b.direction))}}`,
    result: `s = ${num(s)}${r.secondIsRay && s < 0 ? ' < 0:\\ \\text{behind } P_1' : ''}`,
  });
  if (result.kind === 'hit') {
    out.push({
      symbolic: 'P = P_0 + t v_0',
      substituted: `${pt(a.origin)} + ${term(t)}\\, ${vec(a.direction)}`,
      result: `P = ${pt(result.point)}`,
    });
  }
  return out;
}

function lineDrawables(line: Line<Vec3>, isRay: boolean, names: [string, string], color: 'input' | 'input2', dimBehind: boolean): Drawable[] {
  const [p, d] = names;
  const out: Drawable[] = [{ kind: 'point', key: p, at: line.origin, color, label: p }];
  if (isZero(line.direction)) return out;
  out.push({ kind: 'line', key: `line-${p}`, origin: line.origin, direction: line.direction, ray: isRay, color, opacity: 0.8 });
  if (isRay && dimBehind) out.push({ kind: 'line', key: `behind-${p}`, origin: line.origin, direction: line.direction, color: 'helper', dashed: true, opacity: 0.35 });
  out.push(...arrowIf(d, line.origin, line.direction, color, d));
  return out;
}

/** In the flattened mode: dashed drops from the dragged handles to the points actually used. */
function dropDrawables(state: DemoState, r: LineLineDemoResult): Drawable[] {
  if (!r.flat) return [];
  const out: Drawable[] = [];
  for (const [p, d] of [['P0', 'v0'], ['P1', 'v1']] as const) {
    const origin = v3(state, p);
    const tip = add(origin, v3(state, d));
    const used = p === 'P0' ? r.first : r.second;
    out.push(...segmentIf(`drop-${p}`, origin, used.origin, 'helper', `${p} dropped to z = 0`, { dashed: true, opacity: 0.5 }));
    out.push(...segmentIf(`drop-${d}`, tip, add(used.origin, used.direction), 'helper', '', { dashed: true, opacity: 0.5 }));
  }
  return out;
}

export default defineDemo<LineLineDemoResult>({
  id: 'line-line',
  title: 'Two lines in a plane',
  part: 4,
  topics: [23],
  explanation:
    'Two lines P0 + t v0 and P1 + s v1 have their own parameters. N = v0 × v1 is normal to the plane they share, so n1 = v1 × N lies in that plane and is perpendicular to the second line: ' +
    'dotting the first line with n1 removes s and leaves t. Parallel lines have N = 0; in space, lines that are not in one plane (skew) never meet, and a ray only counts its t ≥ 0 half.',
  dim: 3,
  // At ~45° to the plane of the two lines, so both lines and N show (the default oblique view
  // looks almost along v0).
  view: [0.2, 0.5, 0.85],
  inputs: [
    { kind: 'point', name: 'P0', description: 'a point of the first line (the ray origin)', default: [-3, -1, -1.5] },
    { kind: 'vector', name: 'v0', description: 'direction of the first line', default: [2, 1, 1], from: 'P0' },
    { kind: 'point', name: 'P1', description: 'a point of the second line', default: [2, -2, 1], color: 'input2' },
    { kind: 'vector', name: 'v1', description: 'direction of the second line', default: [-1, 2, -0.5], from: 'P1', color: 'input2' },
    { kind: 'toggle', name: 'firstIsRay', description: 'the first is a ray (t ≥ 0) rather than a line', default: true },
    { kind: 'toggle', name: 'secondIsRay', description: 'the second is a ray (s ≥ 0) rather than a line', default: false },
    {
      kind: 'choice', name: 'space', description: 'where the lines live', default: '3d',
      options: [
        { value: '3d', label: 'in space (3D)' },
        { value: 'z0', label: 'in the plane z = 0 (drops every input onto it)' },
      ],
    },
    LENS_INPUT,
  ],
  panels: LENS_PANELS,
  preset: {
    label: 'Instructive: skew lines — not in one plane, 1.5 apart',
    state: { P0: [-3, -1, 0], v0: [2, 1, 0], P1: [2, -2, 1.5], v1: [-1, 2, 0], firstIsRay: false, secondIsRay: false, space: '3d' },
  },
  tasks: [
    {
      id: 'parallel',
      prompt: 'Turn v1 until the two lines are parallel.',
      goals: [{ readout: 'N', of: 'length', equals: 0, tol: 0.05, feedback: { off: 'N = v0 × v1 is not zero: the directions differ' } }],
      lock: ['P0', 'v0', 'P1'],
      hints: ['The lines are parallel when N = v0 × v1 = 0.'],
      solution: { v1: [-2, -1, -1] },
    },
    {
      id: 'skew',
      prompt: 'Lift P1 so that the lines no longer meet: they become skew.',
      goals: [{ readout: 'distance', min: 0.5, feedback: { missing: 'the lines still meet (or are parallel)', low: 'the lines are skew, but still closer than 0.5' } }],
      lock: ['P0', 'v0', 'v1', 'space'],
      hints: ['In 3D two lines that are not parallel meet only when they lie in one plane.'],
      solution: { P1: [2, -2, 2] },
    },
    {
      id: 'behind',
      prompt: 'Move the ray origin P0 along the ray past the crossing, so that the lines meet behind it (t < 0).',
      goals: [{ readout: 't', max: -0.1, feedback: { high: 'the crossing is still on the ray (t ≥ 0)', missing: 'the lines do not meet' } }],
      lock: ['v0', 'P1', 'v1', 'firstIsRay', 'space'],
      hints: ['t = (n1 • P1 − n1 • P0) / (n1 • v0) counts steps of v0 from P0 to the crossing.'],
      solution: { P0: [3, 2, 1.5] },
    },
  ],
  compute(state) {
    const flat = state.space === 'z0';
    const first: Line<Vec3> = { origin: flatten(v3(state, 'P0'), flat), direction: flatten(v3(state, 'v0'), flat) };
    const second: Line<Vec3> = { origin: flatten(v3(state, 'P1'), flat), direction: flatten(v3(state, 'v1'), flat) };
    const firstIsRay = state.firstIsRay === true;
    const secondIsRay = state.secondIsRay === true;
    const result = intersectLines(first, second, { firstIsRay, secondIsRay });
    const N = cross(first.direction, second.direction);
    const n1 = cross(second.direction, N);
    const n0 = cross(first.direction, N);
    const perpendicular = result.kind === 'miss' && result.reason === 'skew' ? commonPerpendicular(first, second, N) : null;
    return { first, second, firstIsRay, secondIsRay, flat, result, N, n1, n0, perpendicular };
  },
  draw(state, r) {
    const res = r.result;
    const behind = res.kind === 'miss' && res.reason === 'behind-origin';
    const out: Drawable[] = [
      ...lineDrawables(r.first, r.firstIsRay, ['P0', 'v0'], 'input', behind),
      ...lineDrawables(r.second, r.secondIsRay, ['P1', 'v1'], 'input2', behind),
      ...dropDrawables(state, r),
    ];
    const nUnit = normalize(r.N);
    const base = res.kind === 'hit' ? res.point : r.first.origin;
    const degenerate = res.kind === 'miss' && res.reason === 'degenerate';
    if (!degenerate && nUnit.kind === 'ok') {
      out.push({ kind: 'arrow', key: 'N', from: base, to: add(base, scale(nUnit.value, 1.5)), color: 'result', label: 'N (direction)' });
      const n1Unit = normalize(r.n1);
      if (n1Unit.kind === 'ok') {
        out.push({ kind: 'arrow', key: 'n1', from: r.second.origin, to: add(r.second.origin, scale(n1Unit.value, 1.5)), color: 'helper', label: 'n1 (direction)' });
        out.push({ kind: 'right-angle', key: 'right-n1', at: r.second.origin, u: r.second.direction, v: n1Unit.value });
      }
    }
    if (res.kind === 'hit') out.push(hitPoint('hit', res.point, `P (t = ${numText(res.t)}, s = ${numText(res.s)})`));
    if (res.kind === 'miss' && res.reason === 'behind-origin') {
      const where = r.firstIsRay && res.t < 0 ? 'behind P0' : 'behind P1';
      out.push(behindPoint('behind', pointAt(r.first, res.t), res.t, `s = ${numText(res.s)}, ${where}`));
    }
    const perp = r.perpendicular;
    if (perp && res.kind === 'miss' && res.reason === 'skew') {
      out.push(
        { kind: 'segment', key: 'skew-distance', from: perp.foot0, to: perp.foot1, color: 'result', dashed: true, label: `skew distance = ${numText(res.distance)}` },
        { kind: 'right-angle', key: 'right-foot0', at: perp.foot0, u: r.first.direction, v: perp.unitN },
        { kind: 'right-angle', key: 'right-foot1', at: perp.foot1, u: r.second.direction, v: scale(perp.unitN, -1) },
      );
    }
    return out;
  },
  formula(_state, r): FormulaView {
    const l = lines(r);
    const res = r.result;
    if (res.kind === 'miss') {
      const extra = res.reason === 'skew' ? ` (their distance is ${numText(res.distance)})` : '';
      return warn(l, res.message + extra);
    }
    return { lines: l, tone: 'ok' };
  },
  readouts(_state, r) {
    const res = r.result;
    const ts = res.kind === 'hit' || res.reason === 'behind-origin' ? res : null;
    return {
      N: r.N,
      n1: r.n1,
      t: ts ? ts.t : null,
      s: ts ? ts.s : null,
      P: res.kind === 'hit' ? res.point : null,
      distance: res.kind === 'miss' && res.reason === 'skew' ? res.distance : null,
    };
  },
  describe(_state, r) {
    const name = (isRay: boolean, p: string, d: string, k: string) => `the ${isRay ? 'ray' : 'line'} ${p} + ${k} ${d}`;
    const first = `${name(r.firstIsRay, 'P0', 'v0', 't')} from ${ptText(r.first.origin)} along ${vecText(r.first.direction)}`;
    const second = `${name(r.secondIsRay, 'P1', 'v1', 's')} from ${ptText(r.second.origin)} along ${vecText(r.second.direction)}`;
    const both = `${first[0].toUpperCase()}${first.slice(1)} and ${second}${r.flat ? ' (dropped onto z = 0)' : ''}`;
    const res = r.result;
    if (res.kind === 'hit') return `${both} meet at P = ${ptText(res.point)}, where t = ${numText(res.t)} and s = ${numText(res.s)}.`;
    switch (res.reason) {
      case 'skew': return `${both} are skew: not in one plane, so they never meet; they pass ${numText(res.distance)} apart.`;
      case 'parallel': return `${both} are parallel (N = v0 × v1 = 0) and distinct, so they never meet.`;
      case 'coincident': return `${both} are the same line: every point is common.`;
      case 'behind-origin': {
        const where = r.firstIsRay && res.t < 0 ? 'P0' : 'P1';
        return `${both} would meet at t = ${numText(res.t)}, s = ${numText(res.s)}, but that is behind ${where}, off the ray: no hit.`;
      }
      default: return `${both} cannot be intersected: ${res.message}.`;
    }
  },
});
