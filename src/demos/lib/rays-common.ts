/**
 * Small glue shared by the ray-intersection demos (SPEC part IV): reading tuples from the state,
 * the ray's own drawables (P0, v, the ray), hit markers and the warn view. No math of its own:
 * every point is made with core `add` / `pointAt` / `scale`.
 */
import { add, isNegligible, length, pointAt, scale, type Miss, type Ray, type RaySphereHit, type Vec, type Vec3 } from '../../core';
import type { Drawable, ColorName } from '../../scene/drawables';
import type { DemoState, FormulaLine, FormulaView } from '../types';
import { num, numText, ptText, vecText } from '../format';

/** A 3D point or vector from the state. */
export function v3(state: DemoState, name: string): Vec3 {
  return state[name] as unknown as Vec3;
}

/** A scalar from the state. */
export function scalar(state: DemoState, name: string): number {
  return state[name] as number;
}

/** True for the zero vector (exactly: that is what the core treats as no direction). */
export function isZero(v: Vec): boolean {
  return length(v) === 0;
}

/** The ray `P0 + t v` of the state. */
export function rayOf(state: DemoState, origin = 'P0', direction = 'v'): Ray {
  return { origin: v3(state, origin), direction: v3(state, direction) };
}

export interface RayDrawOptions {
  readonly originName?: string;
  readonly directionName?: string;
  readonly color?: ColorName;
  /** Draw the whole line (not just t ≥ 0). */
  readonly line?: boolean;
  /** Also draw the part behind the origin (t < 0), dashed and dim. */
  readonly showBehind?: boolean;
  readonly keyPrefix?: string;
}

/**
 * The ray's inputs: the origin point, the direction arrow (when v ≠ 0) and the ray itself
 * (when v ≠ 0), labelled with the input names.
 */
export function rayDrawables(origin: Vec, direction: Vec, options: RayDrawOptions = {}): Drawable[] {
  const p = options.originName ?? 'P0';
  const d = options.directionName ?? 'v';
  const color = options.color ?? 'input';
  const k = options.keyPrefix ?? '';
  const out: Drawable[] = [{ kind: 'point', key: `${k}${p}`, at: origin, color, label: p }];
  if (!isZero(direction)) {
    out.push({ kind: 'line', key: `${k}ray`, origin, direction, ray: !options.line, color: 'helper' });
    if (options.showBehind && !options.line) {
      out.push({ kind: 'line', key: `${k}ray-behind`, origin, direction, color: 'helper', dashed: true, opacity: 0.35 });
    }
    out.push({ kind: 'arrow', key: `${k}${d}`, from: origin, to: add(origin, direction), color, label: d });
  }
  return out;
}

/** `P0 + t v` with the core. */
export function at(ray: Ray, t: number): Vec3 {
  return pointAt(ray, t);
}

/** A hit marker. */
export function hitPoint(key: string, point: Vec, label: string, color: ColorName = 'hit'): Drawable {
  return { kind: 'point', key, at: point, color, label, size: 1.4 };
}

/** A would-be hit (t < 0, behind the origin): dim and dashed. */
export function behindPoint(key: string, point: Vec, t: number, what = 'behind P0'): Drawable {
  return { kind: 'point', key, at: point, color: 'hit', label: `t = ${numText(t)} (${what})`, opacity: 0.4, dashed: true };
}

/** Optional look of a drawable. */
export interface Style {
  readonly opacity?: number;
  readonly dashed?: boolean;
}

/** An arrow, or nothing when it would have zero length; an empty label is left out. */
export function arrowIf(key: string, from: Vec, vector: Vec, color: ColorName, label: string, style: Style = {}): Drawable[] {
  if (isZero(vector)) return [];
  const to = add(from, vector);
  return [label ? { kind: 'arrow', key, from, to, color, label, ...style } : { kind: 'arrow', key, from, to, color, ...style }];
}

/** A segment, or nothing when its ends coincide. */
export function segmentIf(key: string, from: Vec, to: Vec, color: ColorName, label: string, style: Style = {}): Drawable[] {
  if (from.every((x, i) => x === to[i])) return [];
  return [label ? { kind: 'segment', key, from, to, color, label, ...style } : { kind: 'segment', key, from, to, color, ...style }];
}

/** `+ 9` / `- 20`, for writing a polynomial's terms. */
export function signed(x: number): string {
  return x < 0 && num(x) !== '0' ? `- ${num(-x)}` : `+ ${num(x)}`;
}

/** The formula panel of a miss or a degenerate state. */
export function warn(lines: readonly FormulaLine[], message: string): FormulaView {
  return { lines, message, tone: 'warn' };
}

/** A quadric's result: the sphere's and the ellipsoid's share this shape. */
export type QuadricResult = RaySphereHit | Miss<'no-real-roots' | 'behind-origin' | 'degenerate'>;

/**
 * Both roots t1 ≤ t2 of a ray–sphere / ray–ellipsoid quadratic, negative ones too: from the hit,
 * or, when both lie behind P0, from the core run on the reversed ray `P0 − t v` (its roots are
 * −t2 and −t1). Null when the roots are not real or v = 0.
 */
export function sortedRoots(ray: Ray, result: QuadricResult, solve: (ray: Ray) => QuadricResult): readonly [number, number] | null {
  if (result.kind === 'hit') return result.inside ? [result.other.t, result.t] : [result.t, result.other.t];
  if (result.reason !== 'behind-origin') return null;
  const back = solve({ origin: ray.origin, direction: scale(ray.direction, -1) });
  if (back.kind !== 'hit') return null;
  const a = -back.t, b = -back.other.t;
  return a <= b ? [a, b] : [b, a];
}

/** Equal up to rounding (for "is the far root the same point as the near one"). */
export function sameT(a: number, b: number): boolean {
  return Math.abs(a - b) <= 1e-9 * (1 + Math.abs(a) + Math.abs(b));
}

/** The ray's line touching a quadric (SPEC topics 18–20 name it): the double root t and its point. */
export interface Tangent {
  readonly t: number;
  readonly point: Vec3;
}

/**
 * The tangent case of a ray–quadric quadratic `a t² + b t + c = 0`: Δ = 0 within the core
 * tolerance (`isNegligible(disc, discScale)`, `discScale` the size Δ's terms would have), so the
 * two roots coincide at `t = tDouble`. Null otherwise (or when that point is not finite).
 */
export function tangentOf(ray: Ray, disc: number, discScale: number, tDouble: number): Tangent | null {
  if (!(discScale > 0) || !Number.isFinite(disc) || !isNegligible(disc, discScale) || !Number.isFinite(tDouble)) return null;
  const point = pointAt(ray, tDouble + 0);
  return point.every(Number.isFinite) ? { t: tDouble + 0, point } : null;
}

/**
 * The formula message of a tangent ray, for `what` ("sphere", "ellipsoid"): where it grazes, or
 * that it grazes behind P0; `coreMissed` when rounding made the core find no real root.
 */
export function tangentMessage(tangent: Tangent, what: string, result: QuadricResult): string {
  if (result.kind === 'hit') {
    return `The ray grazes the ${what}: Δ = 0, so the two roots coincide at t = ${numText(result.t)} and the ray touches the ${what} at the single point P = ${ptText(result.point)}.`;
  }
  if (result.reason === 'no-real-roots') {
    return `${result.message} — only by a rounding error: Δ = 0 within the tolerance, so the ray's line just grazes the ${what} at t = ${numText(tangent.t)}.`;
  }
  return `The ray's line grazes the ${what} behind P0: Δ = 0 and the double root t = ${numText(tangent.t)} is negative, so there is no hit.`;
}

/**
 * The hit markers of a quadric: the near root (or the exit point when P0 is inside, with the
 * other root behind P0 dimmed), the far root, or both would-be roots dimmed when behind P0. A
 * tangent ray has one touching point, labelled so.
 */
export function quadricHitDrawables(ray: Ray, result: QuadricResult, roots: readonly [number, number] | null, tangent: Tangent | null = null): Drawable[] {
  if (tangent) {
    if (result.kind === 'hit') return [hitPoint('hit', result.point, `grazes: touches at t = ${numText(result.t)}`)];
    if (tangent.t < 0) return [behindPoint('behind-1', tangent.point, tangent.t, 'grazes, behind P0')];
    return [{ kind: 'point', key: 'graze', at: tangent.point, color: 'hit', opacity: 0.6, label: `grazes at t = ${numText(tangent.t)}` }];
  }
  if (result.kind === 'hit') {
    if (result.inside) {
      return [hitPoint('hit', result.point, `exit t = ${numText(result.t)} (P0 inside)`), behindPoint('other', result.other.point, result.other.t)];
    }
    const out = [hitPoint('hit', result.point, `hit t = ${numText(result.t)}`)];
    if (!sameT(result.other.t, result.t)) {
      out.push({ kind: 'point', key: 'other', at: result.other.point, color: 'hit', opacity: 0.55, label: `far root t = ${numText(result.other.t)}` });
    }
    return out;
  }
  if (result.reason === 'behind-origin' && roots) {
    return [behindPoint('behind-1', at(ray, roots[0]), roots[0]), behindPoint('behind-2', at(ray, roots[1]), roots[1])];
  }
  return [];
}

/**
 * The picture of a ray–quadric demo in words (its describe()): where the ray from P0 enters and
 * leaves `what` ("the sphere of centre C (1, 0, 0) and radius 5"), or grazes it, or why it misses.
 * `passBy` says, for a line that misses, how far it passes (e.g. "at distance 5.4 from C, more than r = 5").
 */
export function describeQuadricHit(ray: Ray, what: string, result: QuadricResult, roots: readonly [number, number] | null, tangent: Tangent | null, passBy: string): string {
  const from = `the ray from P0 ${ptText(ray.origin)} along v = ${vecText(ray.direction)}`;
  const From = What(from);
  if (result.kind === 'miss' && result.reason === 'degenerate') return `${From} meets nothing: ${result.message}.`;
  if (tangent && result.kind === 'hit') return `${From} grazes ${what}: it touches it at the single point P = ${ptText(result.point)}, t = ${numText(result.t)}.`;
  if (tangent) {
    const why = tangent.t < 0 ? 'behind P0, so the ray itself misses it' : 'where rounding leaves no real root, so no hit is reported';
    return `The line of ${from} grazes ${what} at t = ${numText(tangent.t)}, ${why}.`;
  }
  if (result.kind === 'hit' && result.inside) {
    return `${From} starts inside ${what} and leaves it at t = ${numText(result.t)}, P = ${ptText(result.point)}; the other root, t = ${numText(result.other.t)}, lies behind P0.`;
  }
  if (result.kind === 'hit') {
    return `${From} enters ${what} at t = ${numText(result.t)}, P = ${ptText(result.point)}, and leaves at t = ${numText(result.other.t)}.`;
  }
  if (result.reason === 'behind-origin' && roots) {
    return `${What(what)} lies behind ${from}: both roots, t = ${numText(roots[0])} and t = ${numText(roots[1])}, are negative, so there is no hit.`;
  }
  return `${From} misses ${what}: its line passes ${passBy}.`;
}

function What(text: string): string {
  return text[0].toUpperCase() + text.slice(1);
}

/** True when every number is finite (display values of nearly flat shapes may overflow). */
export function allFinite(...xs: readonly (number | readonly number[])[]): boolean {
  return xs.every((x) => (typeof x === 'number' ? Number.isFinite(x) : x.every(Number.isFinite)));
}
