// SPEC topic 1: coordinate systems and handedness. A fixed right-handed triad next to one the
// user turns (yaw, pitch, roll) and may mirror; det [x; y; z] decides which can be aligned.
import {
  applyTransform, compose, handedness, identity, isNegligible, length, rotationX, rotationY, rotationZ, scaling, sub,
} from '../core';
import type { Handedness, Matrix, Vec3 } from '../core';
import type { Drawable } from '../scene/drawables';
import { defineDemo } from './types';
import type { DemoState } from './types';
import { deg, matrix, num } from './format';
import { numOf, snapMatrix, snapVec, text } from './lib/ops-util';

const E: readonly Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
/** Where the two triads stand, side by side — above the world's x axis, so their arrows are not drawn over it. */
const FIXED_AT: Vec3 = [-2, 1.5, 0];
const USER_AT: Vec3 = [2, 1.5, 0];
/** Captions above the triads and the verdict below the user's, clear of any turned axis (length 1). */
const CAPTION_DY = 1.55;
const VERDICT_DY = -1.45;
const RAD = Math.PI / 180;

interface Result {
  /** The transform applied to the user's triad: mirror first, then roll, pitch, yaw (row vectors). */
  readonly T: Matrix;
  readonly axes: readonly [Vec3, Vec3, Vec3];
  readonly fixed: Handedness;
  readonly user: Handedness;
  /** Same handedness: a rotation can carry one triad onto the other. */
  readonly alignable: boolean;
  /** The user's triad coincides with the fixed one right now. */
  readonly aligned: boolean;
}

function signWord(h: Handedness): string {
  return h.kind === 'right-handed' ? 'right-handed' : h.kind === 'left-handed' ? 'left-handed' : 'no handedness';
}

export default defineDemo<Result>({
  id: 'handedness',
  title: 'Coordinate systems and handedness',
  part: 1,
  topics: [1],
  explanation:
    'The left triad is a fixed right-handed frame; turn the right one with yaw, pitch and roll and try to lay it ' +
    'exactly over the faint copy of the fixed frame. The sign of det [x; y; z] (the three axis vectors as rows) ' +
    'says which hand a frame is: rotations never change it, so a mirrored (left-handed) frame can never be turned ' +
    'onto a right-handed one — only another mirror undoes a mirror.',
  dim: 3,
  inputs: [
    { name: 'yaw', description: 'turn about the y axis, in degrees', kind: 'scalar', default: 35, min: -180, max: 180, step: 1 },
    { name: 'pitch', description: 'tilt about the x axis, in degrees', kind: 'scalar', default: 20, min: -180, max: 180, step: 1 },
    { name: 'roll', description: 'roll about the z axis, in degrees', kind: 'scalar', default: 0, min: -180, max: 180, step: 1 },
    { name: 'mirror', description: 'mirror the frame in its xy plane (z → −z)', kind: 'toggle', default: false },
  ],
  preset: {
    label: 'Instructive: a mirrored frame — no yaw, pitch or roll brings it onto the right-handed one',
    state: { yaw: 0, pitch: 0, roll: 0, mirror: true },
  },
  tasks: [
    {
      id: 'left-handed',
      prompt: "Make the frame x', y', z' left-handed: det[x'; y'; z'] = −1.",
      goals: [{ readout: "det[x';y';z']", equals: -1, tol: 0.01, feedback: { high: 'the frame is still right-handed (det = +1)' } }],
      hints: ['Turning the frame never changes its handedness: the determinant stays +1 whatever yaw, pitch and roll say.', 'A mirror does: it flips one axis (z → −z).'],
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
      hints: ['Each angle turns the frame about one axis: undo them one at a time.', 'All three angles at 0 give the world frame back.'],
      solution: { yaw: 0, pitch: 0, roll: 0 },
    },
  ],

  compute(state: DemoState): Result {
    const M = state.mirror ? scaling(1, 1, -1) : identity(4);
    const T = compose(compose(compose(M, rotationZ(numOf(state, 'roll') * RAD)), rotationX(numOf(state, 'pitch') * RAD)), rotationY(numOf(state, 'yaw') * RAD));
    const axes = E.map((e) => applyTransform(e, T)) as unknown as [Vec3, Vec3, Vec3];
    const fixed = handedness(E[0], E[1], E[2]);
    const user = handedness(axes[0], axes[1], axes[2]);
    const alignable = fixed.kind !== 'degenerate' && fixed.kind === user.kind;
    const aligned = axes.every((a, i) => isNegligible(length(sub(a, E[i])), 1e3));
    return { T, axes, fixed, user, alignable, aligned };
  },

  draw(_state, r): readonly Drawable[] {
    const [x, y, z] = r.axes;
    const out: Drawable[] = [
      { kind: 'axes', key: 'fixed', origin: FIXED_AT, x: E[0], y: E[1], z: E[2], labels: ['x', 'y', 'z'] },
      { kind: 'label', key: 'fixed-caption', at: [FIXED_AT[0], FIXED_AT[1] + CAPTION_DY, 0], text: 'fixed: right-handed' },
      // The fixed frame's ghost at the user's triad: the target to turn onto.
      { kind: 'axes', key: 'target', origin: USER_AT, x: E[0], y: E[1], z: E[2], labels: ['', '', ''], opacity: 0.3, dashed: true },
      { kind: 'axes', key: 'user', origin: USER_AT, x, y, z, labels: ["x'", "y'", "z'"] },
      { kind: 'label', key: 'user-caption', at: [USER_AT[0], USER_AT[1] + CAPTION_DY, 0], text: `yours: ${signWord(r.user)}` },
      {
        kind: 'label',
        key: 'verdict',
        at: [USER_AT[0], USER_AT[1] + VERDICT_DY, 0],
        text: r.aligned ? 'aligned with the fixed frame' : r.alignable ? 'can be aligned (same hand)' : 'cannot be aligned (opposite hand)',
        color: r.alignable ? 'ok' : 'bad',
      },
    ];
    return out;
  },

  formula(state, r) {
    const rows = r.axes.map((a) => snapVec(a, 1));
    const T3 = snapMatrix(r.T.slice(0, 3).map((row) => row.slice(0, 3)));
    const mirror = state.mirror ? 'M\\,' : '';
    const angles = `R_z(${deg(numOf(state, 'roll') * RAD)})\\,R_x(${deg(numOf(state, 'pitch') * RAD)})\\,R_y(${deg(numOf(state, 'yaw') * RAD)})`;
    const detOf = (h: Handedness) => (h.kind === 'degenerate' ? '0' : num(h.det));
    const verdict = r.aligned
      ? text('aligned: the two frames coincide')
      : r.alignable
        ? text('same hand: a rotation brings one onto the other')
        : text('opposite hands: no rotation can, only a mirror');
    const lines = [
      {
        symbolic: `[x'; y'; z'] = [x; y; z]\\,${mirror}R_z(\\text{roll})\\,R_x(\\text{pitch})\\,R_y(\\text{yaw})`,
        substituted: `${state.mirror ? 'M = \\mathrm{diag}(1, 1, -1),\\;' : ''}${angles}`,
        result: matrix(T3),
      },
      { symbolic: '\\det[x; y; z]', substituted: `\\det ${matrix(E)}`, result: `${detOf(r.fixed)} > 0 \\Rightarrow ${text(signWord(r.fixed))}` },
      {
        symbolic: "\\det[x'; y'; z']",
        substituted: `\\det ${matrix(rows)}`,
        result: `${detOf(r.user)} ${r.user.kind === 'left-handed' ? '< 0' : '> 0'} \\Rightarrow ${text(signWord(r.user))}`,
      },
      { symbolic: "\\operatorname{sign}\\det[x; y; z] = \\operatorname{sign}\\det[x'; y'; z'] ?", result: verdict },
    ];
    if (r.user.kind === 'degenerate') return { lines, tone: 'warn' as const, message: r.user.message };
    return { lines, tone: 'ok' as const };
  },

  readouts(_state, r) {
    return {
      'det[x;y;z]': r.fixed.kind === 'degenerate' ? null : r.fixed.det,
      "det[x';y';z']": r.user.kind === 'degenerate' ? null : r.user.det,
      "x'": r.axes[0],
      "y'": r.axes[1],
      "z'": r.axes[2],
    };
  },
});
