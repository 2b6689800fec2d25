/**
 * The construction model's data: a construction is a list of objects — free ones, which hold a
 * value the user sets (a point, a vector, a number with a slider…), and derived ones, each one
 * operation of the op table over other objects (`n = cross(u, v)`). Plain, immutable data (every
 * construction this module returns is deeply frozen), so an undo stack is a list of snapshots.
 * Values are always 3D tuples; a 2D construction keeps every z at 0.
 */
import type { Line, Plane, Sphere, Vec3 } from '../core/types';

/** The kinds of object a construction holds. */
export type ObjectType = 'scalar' | 'point' | 'vector' | 'line' | 'ray' | 'segment' | 'plane' | 'sphere' | 'polygon';

/** Every object type, in the order a menu lists them. */
export const OBJECT_TYPES: readonly ObjectType[] = ['scalar', 'point', 'vector', 'line', 'ray', 'segment', 'plane', 'sphere', 'polygon'];

/**
 * The value of each type. A line, ray and segment are `origin + t · direction` (every t; t ≥ 0;
 * 0 ≤ t ≤ 1, so a segment runs from origin to origin + direction). A plane is `normal • P = d`.
 * A polygon is its vertices in order (three or more, in one plane).
 */
export interface ValueOf {
  readonly scalar: number;
  readonly point: Vec3;
  readonly vector: Vec3;
  readonly line: Line<Vec3>;
  readonly ray: Line<Vec3>;
  readonly segment: Line<Vec3>;
  readonly plane: Plane;
  readonly sphere: Sphere;
  readonly polygon: readonly Vec3[];
}

/** A value of any type. */
export type Value = ValueOf[ObjectType];

/** What the UI shows of an object; all optional. */
export interface Display {
  /** Plain text shown next to the object and in the list ("u × v"); never markup. */
  readonly label?: string;
  /** A colour name of the lab's palette ("result", "input2") or "#rrggbb". */
  readonly color?: string;
  /** Not drawn (still evaluated, still listed). */
  readonly hidden?: boolean;
}

interface FreeOf<T extends ObjectType> extends Display {
  readonly id: string;
  readonly type: T;
  readonly value: ValueOf[T];
}

/** A free scalar: a number, with an optional slider range (min ≤ value ≤ max) and step. */
export interface FreeScalar extends FreeOf<'scalar'> {
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
}

/** A free vector, optionally drawn from a point (`tail`, a point's id; display only). */
export interface FreeVector extends FreeOf<'vector'> {
  readonly tail?: string;
}

/** An object that holds its own value. */
export type FreeObject =
  | FreeScalar | FreeOf<'point'> | FreeVector | FreeOf<'line'> | FreeOf<'ray'> | FreeOf<'segment'>
  | FreeOf<'plane'> | FreeOf<'sphere'> | FreeOf<'polygon'>;

/** An object computed by one operation (a row of the op table) from other objects, by id. */
export interface DerivedObject extends Display {
  readonly id: string;
  readonly op: string;
  readonly args: readonly string[];
}

/** One object of a construction. */
export type ConstructObject = FreeObject | DerivedObject;

/** The view the construction was saved with (all optional). */
export interface Camera {
  readonly position?: Vec3;
  readonly target?: Vec3;
}

/** A construction (format version 1). */
export interface Construction {
  readonly version: 1;
  readonly dimension: 2 | 3;
  readonly objects: readonly ConstructObject[];
  readonly camera?: Camera;
  /** The object marked as the answer (a task's submission names it here). */
  readonly answer?: string;
}

/** True for a derived object. */
export function isDerived(o: ConstructObject): o is DerivedObject {
  return 'op' in o;
}

/** An object's value, computed. */
export interface DefinedResult {
  readonly kind: 'ok';
  readonly type: ObjectType;
  readonly value: Value;
}

/**
 * An object without a value in this state: a miss, parallel lines, a zero vector… — its own
 * (`root` is its id) or one of the objects it depends on (`root` names that one).
 */
export interface UndefinedResult {
  readonly kind: 'undefined';
  readonly type: ObjectType;
  /** The object where it failed. */
  readonly root: string;
  /** The machine-readable reason at the root: the core's ('parallel', 'zero-vector', …) or 'overflow'. */
  readonly reason: string;
  /** The op table's words for that reason at the root, with the root's argument ids. */
  readonly words: string;
  /** The sentence for this object: the words at the root, "undefined because n is undefined: …" elsewhere. */
  readonly message: string;
  /** The core's own message at the root, when the core gave one. */
  readonly detail?: string;
}

/** What evaluating one object gives. */
export type ObjectResult = DefinedResult | UndefinedResult;
