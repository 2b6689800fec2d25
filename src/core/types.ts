/**
 * Shared value types of the math core.
 *
 * Conventions (SPEC.md, "Conventions"): vectors and points are readonly number tuples,
 * written `<2, 4, -1>` in the notes and `[2, 4, -1]` here. A point and a vector share one
 * representation; only the interpretation differs (SPEC topic 2). Nothing in the core assumes
 * `|v| = 1`.
 */

/** A vector or point of any dimension. */
export type Vec = readonly number[];
/** A 2D vector or point `[x, y]`. */
export type Vec2 = readonly [number, number];
/** A 3D vector or point `[x, y, z]`. */
export type Vec3 = readonly [number, number, number];

/** A matrix as an array of rows; `m[i][j]` is row i, column j (SPEC topic 3). */
export type Matrix = readonly (readonly number[])[];

/**
 * A parametric line `P = origin + t · direction`, any dimension (SPEC topic 9).
 * As a ray only `t ≥ 0` counts. `direction` need not be a unit vector.
 */
export interface Line<V extends Vec = Vec> {
  readonly origin: V;
  readonly direction: V;
}

/** A ray `P = origin + t · direction`, `t ≥ 0` (SPEC part IV). Same shape as {@link Line}. */
export type Ray<V extends Vec = Vec3> = Line<V>;

/** The plane `normal • P = d` (SPEC topic 10). The normal is not assumed to be a unit vector. */
export interface Plane {
  readonly normal: Vec3;
  readonly d: number;
}

/** A sphere with centre `center` and radius `radius ≥ 0` (SPEC topics 18, 19). */
export interface Sphere {
  readonly center: Vec3;
  readonly radius: number;
}

/** An axis-aligned ellipsoid: centre and half-axes `[a, b, c]` along x, y, z (SPEC topic 20). */
export interface Ellipsoid {
  readonly center: Vec3;
  readonly radii: Vec3;
}

/**
 * A convex polygon as its vertices in order, counter-clockwise seen from the tip of its
 * normal (SPEC topics 11, 15). 2D polygons are read as lying in the plane z = 0, seen from +z.
 */
export type Polygon<V extends Vec = Vec3> = readonly V[];

/**
 * A polyhedron: its vertices and its faces, each face a list of vertex indices
 * counter-clockwise seen from outside (SPEC topics 11, 16, 24).
 */
export interface Polyhedron {
  readonly vertices: readonly Vec3[];
  readonly faces: readonly (readonly number[])[];
}

/**
 * A result that can fail: the failure branch says why, as a short machine-readable `reason`
 * and a `message` a person can read.
 */
export interface Failure<K extends string, R extends string> {
  readonly kind: K;
  readonly reason: R;
  readonly message: string;
}

/** A builder's degenerate input (collinear points, zero normal, up ∥ view direction…). */
export type Degenerate<R extends string = DegenerateReason> = Failure<'degenerate', R>;

/** An intersection that does not happen, with the reason. */
export type Miss<R extends string = MissReason> = Failure<'miss', R>;

/** A builder's successful value. */
export interface Ok<T> {
  readonly kind: 'ok';
  readonly value: T;
}

/** Either a value or the degenerate case that prevented it. */
export type Built<T, R extends string = DegenerateReason> = Ok<T> | Degenerate<R>;

/** Every reason a builder can report. */
export type DegenerateReason =
  | 'zero-vector'
  | 'coincident'
  | 'collinear'
  | 'coplanar'
  | 'parallel'
  | 'too-few-vertices'
  | 'zero-radius'
  | 'zero-divisor';

/** Every reason an intersection can miss. */
export type MissReason =
  | 'parallel'
  | 'in-plane'
  | 'behind-origin'
  | 'no-real-roots'
  | 'outside'
  | 'skew'
  | 'coincident'
  | 'degenerate';
