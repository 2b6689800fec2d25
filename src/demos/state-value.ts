/** The values a demo's state holds (shared by the declaration types and the task specs). */

/** A value in a demo's state: plain JSON, so it round-trips through the URL hash. */
export type StateValue = number | boolean | string | readonly number[];

/** A demo's state: input name → value. */
export type DemoState = Readonly<Record<string, StateValue>>;
