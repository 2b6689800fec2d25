/**
 * Finds the SCORM API object an LMS puts in one of the windows around the content: the standard
 * search walks up `window.parent` (at most 7 levels, as ADL's sample code does), then does the
 * same from `window.opener`. A window of another origin cannot be read: it is passed over.
 */

/** The parts of a window the search reads (a real Window, or a test's stand-in). */
export interface WindowLike {
  readonly parent?: WindowLike | null;
  readonly opener?: WindowLike | null;
  readonly [name: string]: unknown;
}

/** How many parents up the search goes, from the content's window and from its opener's. */
export const MAX_PARENT_LEVELS = 7;

/** A property of a window, or undefined when it cannot be read (another origin). */
function read(win: WindowLike, name: string): unknown {
  try {
    return win[name];
  } catch {
    return undefined;
  }
}

function hasMethods(api: unknown, methods: readonly string[]): boolean {
  if ((typeof api !== 'object' && typeof api !== 'function') || api === null) return false;
  try {
    return methods.every((m) => typeof (api as Record<string, unknown>)[m] === 'function');
  } catch {
    return false;
  }
}

function searchUp(start: WindowLike, name: string, methods: readonly string[]): unknown {
  let win: WindowLike | undefined = start;
  for (let level = 0; win && level <= MAX_PARENT_LEVELS; level++) {
    const api = read(win, name);
    if (hasMethods(api, methods)) return api;
    const parent = read(win, 'parent') as WindowLike | null | undefined;
    if (!parent || parent === win) break;
    win = parent;
  }
  return undefined;
}

/** The API object named `name` (with all of `methods`) in `win`, its parents, or its opener's; undefined when there is none. */
export function findScormApi(win: WindowLike, name: 'API' | 'API_1484_11', methods: readonly string[]): unknown {
  const own = searchUp(win, name, methods);
  if (own) return own;
  const opener = read(win, 'opener') as WindowLike | null | undefined;
  return opener ? searchUp(opener, name, methods) : undefined;
}
