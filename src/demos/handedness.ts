// SPEC topic 1: coordinate systems and handedness. A fixed right-handed triad next to one the
// user turns by dragging the tips of its x′ and y′ axes (and may mirror); det [x; y; z] decides
// which can be aligned.
//
// The state holds the dragged x′ and y′ only (one source of truth); the frame drawn is made
// orthonormal from them: x̂′ = x′ / |x′|, ŷ′ = Gram–Schmidt of y′ against x̂′, and z′ = x̂′ × ŷ′,
// or −x̂′ × ŷ′ when mirrored.
import { cross, dot, handedness, isParallel, length, lengthSquared, normalize, projectOnto, scale, sub, vectorBetween } from '../core';
import type { Handedness, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { DemoState, FormulaLine } from './types';
import { matrix, num, numText, vec, vecText } from './format';
import { sqrtTex, text, vec3Of } from './lib/ops-util';

const E: readonly [Vec3, Vec3, Vec3] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
/** Where the two triads stand, side by side — above the world's x axis, so their arrows are not drawn over it. */
const FIXED_AT: Vec3 = [-2, 1.5, 0];
const USER_AT: Vec3 = [2, 1.5, 0];
/** Captions above the triads and the verdict below the user's, clear of any turned axis (length 1). */
const CAPTION_DY = 1.55;
const VERDICT_DY = -1.45;
/**
 * How close (in length, the frames being unit) each turned axis must come to the fixed one to
 * count as laid onto it: 0.02 is about 1°, as close as a drag gets by hand.
 */
const ALIGN_DISTANCE = 0.02;
/** A dragged vector this far from its unit axis (length, direction) is drawn too, dashed. */
const SHOW_RAW_DISTANCE = 0.05;

/** The turned frame, when x′ and y′ give one. */
interface Frame {
  readonly x: Vec3;
  readonly y: Vec3;
  readonly z: Vec3;
  /** y′ • x̂′, the part of y′ along x̂′ that Gram–Schmidt removes. */
  readonly yAlongX: number;
  readonly handedness: Handedness;
}

interface Result {
  /** The dragged vectors, as in the state. */
  readonly rawX: Vec3;
  readonly rawY: Vec3;
  readonly mirror: boolean;
  readonly fixed: Handedness;
  /** Null when x′ = 0 or y′ lies along x′ (no frame); `why` says which. */
  readonly frame: Frame | null;
  readonly why: string | null;
  /** Same handedness: a rotation can carry one triad onto the other. */
  readonly alignable: boolean;
  /** The turned triad lies on the fixed one (each axis within ALIGN_DISTANCE). */
  readonly aligned: boolean;
}

function signWord(h: Handedness): string {
  return h.kind === 'right-handed' ? 'right-handed' : h.kind === 'left-handed' ? 'left-handed' : 'no handedness';
}

function frameOf(rawX: Vec3, rawY: Vec3, mirror: boolean): { frame: Frame | null; why: string | null } {
  const x = normalize(rawX);
  if (x.kind !== 'ok') return { frame: null, why: "x′ is the zero vector, so it gives no direction for the frame's x axis" };
  if (length(rawY) === 0) return { frame: null, why: "y′ is the zero vector, so it gives no direction for the frame's y axis" };
  if (isParallel(rawX, rawY)) return { frame: null, why: 'y′ lies along x′, so nothing of it is left at right angles to x′ to make the y axis' };
  const along = projectOnto(rawY, x.value);
  const y = along.kind === 'ok' ? normalize(sub(rawY, along.value)) : null;
  if (!y || y.kind !== 'ok') return { frame: null, why: 'y′ lies along x′, so nothing of it is left at right angles to x′ to make the y axis' };
  const z = scale(cross(x.value, y.value), mirror ? -1 : 1);
  return {
    frame: { x: x.value, y: y.value, z, yAlongX: dot(rawY, x.value), handedness: handedness(x.value, y.value, z) },
    why: null,
  };
}

function verdictText(r: Result): string {
  if (!r.frame) return 'no frame';
  return r.aligned ? 'aligned with the fixed frame' : r.alignable ? 'can be aligned (same hand)' : 'cannot be aligned (opposite hand)';
}

export default defineDemo<Result>({
  id: 'handedness',
  title: 'Coordinate systems and handedness',
  part: 1,
  topics: [1],
  explanation:
    'The left triad is a fixed right-handed frame. Turn the right one by dragging the tips of its x′ and y′ axes ' +
    'and try to lay it exactly over the faint copy of the fixed frame; the frame stays at right angles (x′ is ' +
    'scaled to length 1, y′ is made perpendicular to it) and z′ follows. The sign of det [x; y; z] (the three axis ' +
    'vectors as rows) says which hand a frame is: turning never changes it, so a mirrored (left-handed) frame can ' +
    'never be turned onto a right-handed one — only another mirror undoes a mirror.',
  dim: 3,
  inputs: [
    { name: "x'", description: "the turned frame's x axis: drag its tip (it is scaled to length 1)", kind: 'vector', default: [0.8, 0, -0.6], from: USER_AT, color: 'x' },
    { name: "y'", description: "the turned frame's y axis: drag its tip (it is made perpendicular to x′, length 1)", kind: 'vector', default: [0.168, 0.96, 0.224], from: USER_AT, color: 'y' },
    { name: 'mirror', description: 'mirror the frame: z′ = −x′ × y′ instead of x′ × y′', kind: 'toggle', default: false },
  ],
  preset: {
    label: 'Instructive: a mirrored frame — no turn brings it onto the right-handed one',
    state: { "x'": [1, 0, 0], "y'": [0, 1, 0], mirror: true },
  },
  tasks: [
    {
      id: 'left-handed',
      prompt: "Make the frame x', y', z' left-handed: det[x'; y'; z'] = −1.",
      goals: [{ readout: "det[x';y';z']", equals: -1, tol: 0.01, feedback: { high: 'the frame is still right-handed (det = +1)' } }],
      hints: ['Turning the frame never changes its handedness: the determinant stays +1 wherever you drag x′ and y′.', 'A mirror does: it flips one axis (z → −z).'],
      solution: { mirror: true },
    },
    {
      id: 'align',
      prompt: "Turn the frame back onto the world axes: x' along x and y' along y.",
      goals: [
        { readout: "x'", equals: [1, 0, 0], tol: 0.02, feedback: { off: "x' does not point along the world x axis yet" } },
        { readout: "y'", equals: [0, 1, 0], tol: 0.02, feedback: { off: "y' does not point along the world y axis yet" } },
      ],
      lock: ['mirror'],
      hints: ['Drag the tip of x′ onto the faint x axis of the target frame drawn at the same origin.', 'Then drag the tip of y′ onto the faint y axis: z′ = x′ × y′ follows by itself.'],
      solution: { "x'": [1, 0, 0], "y'": [0, 1, 0] },
    },
  ],

  compute(state: DemoState): Result {
    const rawX = vec3Of(state, "x'");
    const rawY = vec3Of(state, "y'");
    const mirror = state.mirror === true;
    const fixed = handedness(E[0], E[1], E[2]);
    const { frame, why } = frameOf(rawX, rawY, mirror);
    const alignable = frame !== null && fixed.kind !== 'degenerate' && fixed.kind === frame.handedness.kind;
    const aligned = frame !== null && [frame.x, frame.y, frame.z].every((a, i) => length(vectorBetween(a, E[i])) <= ALIGN_DISTANCE);
    return { rawX, rawY, mirror, fixed, frame, why, alignable, aligned };
  },

  draw(_state, r): readonly Drawable[] {
    const out: Drawable[] = [
      { kind: 'axes', key: 'fixed', origin: FIXED_AT, x: E[0], y: E[1], z: E[2], labels: ['x', 'y', 'z'] },
      { kind: 'label', key: 'fixed-caption', at: [FIXED_AT[0], FIXED_AT[1] + CAPTION_DY, 0], text: 'fixed: right-handed' },
      // The fixed frame's ghost at the user's triad: the target to turn onto.
      { kind: 'axes', key: 'target', origin: USER_AT, x: E[0], y: E[1], z: E[2], labels: ['', '', ''], opacity: 0.3, dashed: true },
    ];
    const f = r.frame;
    if (f) {
      out.push({ kind: 'axes', key: 'user', origin: USER_AT, x: f.x, y: f.y, z: f.z, labels: ["x'", "y'", "z'"] });
      // Where the handles really are, when the drag left them off the unit axes.
      for (const [key, raw, unit] of [["x'-dragged", r.rawX, f.x], ["y'-dragged", r.rawY, f.y]] as const) {
        if (length(vectorBetween(raw, unit)) > SHOW_RAW_DISTANCE) {
          out.push({ kind: 'segment', key, from: USER_AT, to: [USER_AT[0] + raw[0], USER_AT[1] + raw[1], USER_AT[2] + raw[2]], color: 'helper', dashed: true, opacity: 0.45 });
        }
      }
    } else {
      for (const [key, raw] of [["x'-dragged", r.rawX], ["y'-dragged", r.rawY]] as const) {
        if (length(raw) > 0) out.push({ kind: 'segment', key, from: USER_AT, to: [USER_AT[0] + raw[0], USER_AT[1] + raw[1], USER_AT[2] + raw[2]], color: 'helper', dashed: true });
      }
    }
    out.push(
      { kind: 'label', key: 'user-caption', at: [USER_AT[0], USER_AT[1] + CAPTION_DY, 0], text: f ? `yours: ${signWord(f.handedness)}` : 'yours: no frame' },
      {
        kind: 'label',
        key: 'verdict',
        at: [USER_AT[0], USER_AT[1] + VERDICT_DY, 0],
        text: verdictText(r),
        color: r.alignable ? 'ok' : 'bad',
      },
    );
    return out;
  },

  formula(_state, r) {
    const f = r.frame;
    const detOf = (h: Handedness) => (h.kind === 'degenerate' ? '0' : num(h.det));
    const lines: FormulaLine[] = [
      {
        symbolic: "\\hat x' = \\dfrac{x'}{|x'|}",
        substituted: `\\dfrac{${vec(r.rawX)}}{${sqrtTex(lengthSquared(r.rawX))}}`,
        result: f ? vec(f.x) : text('undefined'),
      },
    ];
    if (!f) return { lines, tone: 'warn' as const, message: `${r.why}. Drag it away to make a frame again.` };
    const zTex = r.mirror ? "z' = -\\hat x' \\times \\hat y'\\ (\\text{mirrored})" : "z' = \\hat x' \\times \\hat y'";
    const verdict = r.aligned
      ? text('aligned: the two frames coincide')
      : r.alignable
        ? text('same hand: a turn brings one onto the other')
        : text('opposite hands: no turn can, only a mirror');
    lines.push(
      {
        symbolic: "\\hat y' = \\dfrac{y' - (y' \\bullet \\hat x')\\,\\hat x'}{|y' - (y' \\bullet \\hat x')\\,\\hat x'|}",
        substituted: `${vec(r.rawY)} - ${num(f.yAlongX)}\\,${vec(f.x)}\\ \\text{, scaled to length 1}`,
        result: vec(f.y),
      },
      { symbolic: zTex, substituted: `${r.mirror ? '-' : ''}${vec(f.x)} \\times ${vec(f.y)}`, result: vec(f.z) },
      { symbolic: '\\det[x; y; z]', substituted: `\\det ${matrix(E)}`, result: `${detOf(r.fixed)} > 0 \\Rightarrow ${text(signWord(r.fixed))}` },
      {
        symbolic: "\\det[x'; y'; z']",
        substituted: `\\det ${matrix([f.x, f.y, f.z])}`,
        result: `${detOf(f.handedness)} ${f.handedness.kind === 'left-handed' ? '< 0' : '> 0'} \\Rightarrow ${text(signWord(f.handedness))}`,
      },
      { symbolic: "\\operatorname{sign}\\det[x; y; z] = \\operatorname{sign}\\det[x'; y'; z'] ?", result: verdict },
    );
    if (f.handedness.kind === 'degenerate') return { lines, tone: 'warn' as const, message: f.handedness.message };
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    const f = r.frame;
    return {
      'det[x;y;z]': r.fixed.kind === 'degenerate' ? null : r.fixed.det,
      "det[x';y';z']": f && f.handedness.kind !== 'degenerate' ? f.handedness.det : null,
      "x'": f ? f.x : null,
      "y'": f ? f.y : null,
      "z'": f ? f.z : null,
    };
  },

  describe(_state, r) {
    const f = r.frame;
    if (!f) return `There is no turned frame: ${r.why}. The fixed frame x, y, z is right-handed.`;
    const axes = `x′ = ${vecText(f.x)}, y′ = ${vecText(f.y)}, z′ = ${vecText(f.z)}`;
    const det = f.handedness.kind === 'degenerate' ? '0' : numText(f.handedness.det);
    const hand = `${r.mirror ? 'mirrored and ' : ''}${signWord(f.handedness)} (det = ${det})`;
    if (r.aligned) return `Your frame ${axes} is ${hand} and lies on the fixed right-handed frame x, y, z.`;
    if (r.alignable) return `Your frame ${axes} is ${hand}, like the fixed frame x, y, z, so a turn can lay it onto the fixed one.`;
    return `Your frame ${axes} is ${hand}, while the fixed frame x, y, z is right-handed: no turn can lay one onto the other, only a mirror.`;
  },
});
