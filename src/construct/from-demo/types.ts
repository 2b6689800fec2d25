/**
 * A demo written as a construction: what the lab's "Edit as construction" offers. Pure data
 * about the demo (its id, the state keys it reads with the demo's defaults, which object shows
 * which readout), never the demo module itself: this room imports only src/core. A test keeps
 * the defaults in step with the demo and checks the values against its readouts.
 */

/** One object of a construction, as JSON. */
export type ObjectJson = Readonly<Record<string, unknown>>;

/** Which object shows a demo readout, and the factor from its value to the readout's (radians → degrees). */
export interface ReadoutLink {
  readonly id: string;
  readonly scale?: number;
}

/** A conversion from one demo's state to a construction. */
export interface DemoConversion {
  readonly demoId: string;
  /** The demo's state keys this conversion reads, with the demo's defaults. */
  readonly defaults: Readonly<Record<string, unknown>>;
  /** The demo's readouts, by name, and the object that has each (absent from a construction: null in that state). */
  readonly readouts: Readonly<Record<string, ReadoutLink>>;
  /** What of the demo the construction leaves out, in words (e.g. a choice of method). */
  readonly leavesOut?: string;
  /** The objects, from the demo's state (merged over `defaults`). */
  objects(state: Readonly<Record<string, unknown>>): readonly ObjectJson[];
}

/** A free object. */
export function free(id: string, type: string, value: unknown, extra: ObjectJson = {}): ObjectJson {
  return { id, type, value, ...extra };
}

/** A derived object. */
export function derived(id: string, op: string, args: readonly string[], label?: string): ObjectJson {
  return label === undefined ? { id, op, args } : { id, op, args, label };
}

/** Radians → degrees, for the demos' θ° readouts. */
export const DEGREES = 180 / Math.PI;
