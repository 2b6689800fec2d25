/**
 * Which picture of the progressive tracer may go on screen: a pass of an older scene never
 * replaces one of a newer scene, nor an earlier pass a later one of the same scene; a new
 * scene's pass shows only once complete (the screen never mixes two scenes), while a later pass
 * of the scene on screen may show band by band over the earlier one (it refines the picture).
 * Pure, so the rule is tested on its own and the page only asks it.
 */

/** A pass's picture: its render's generation (newer scenes have higher ones), its index, and whether all its bands are in. */
export interface PassPicture {
  readonly generation: number;
  readonly pass: number;
  readonly complete: boolean;
}

/** True when `incoming` may be drawn over what is on screen (`shown`: null when nothing is). */
export function mayShow(shown: PassPicture | null, incoming: PassPicture): boolean {
  if (shown === null || incoming.generation > shown.generation) return incoming.complete;
  if (incoming.generation < shown.generation) return false;
  // The same scene: its later passes refine it, the pass on screen gets its remaining bands.
  return incoming.pass >= shown.pass;
}
