/**
 * The one tolerance module of the core. Every "is this zero / parallel / on the boundary"
 * decision goes through here, relative to the scale of the inputs, so that a scene measured
 * in millimetres and one measured in light years behave the same.
 *
 * Sign convention: a quantity `x` computed from inputs of magnitude `scale` is treated as
 * zero when `|x| ≤ RELATIVE_TOLERANCE · scale`. `scale` must be the magnitude that `x` would
 * have if nothing cancelled (for a dot product `|a| |b|`, for a cross product `|a| |b|`).
 */

/**
 * Relative tolerance: about 4500 ulps of 1. Large enough to absorb the rounding of a few
 * dozen floating-point operations, small enough that a visibly tilted ray is never called
 * parallel.
 */
export const RELATIVE_TOLERANCE = 1e-12;

/**
 * True when `value` is zero relative to `scale` (see the module comment). A zero `scale`
 * means every input was zero, so only an exact zero counts.
 */
export function isNegligible(value: number, scale: number): boolean {
  return Math.abs(value) <= RELATIVE_TOLERANCE * Math.abs(scale);
}

/** True when `value ≤ limit` up to the tolerance relative to `scale` (boundary counts). */
export function isAtMost(value: number, limit: number, scale: number): boolean {
  return value - limit <= RELATIVE_TOLERANCE * Math.abs(scale);
}

/**
 * The rounding allowance of a short computation: 32 ulps of 1 (≈ 7.1e-15). A value computed by
 * a dozen or so floating-point operations from inputs of magnitude `scale` lies within about
 * `ROUNDING_TOLERANCE · scale` of the exact value. Decisions that must not depend on where a
 * shape sits use {@link RELATIVE_TOLERANCE} times the shape's own size, plus this times the
 * size of the quantities actually rounded (e.g. how far a ray starts from the polygon it tests:
 * SPEC topic 22).
 */
export const ROUNDING_TOLERANCE = 32 * Number.EPSILON;
