/**
 * The URL hash: `#demo=<id>&state=<URI-encoded JSON of the full state>&world=left&up=z`, or for
 * a construction of the reader's own `#construct=<code>&world=…` (the code is Construct mode's:
 * the shell carries it as text and never reads it). Parsing never throws; everything is validated
 * later against the demo's inputs (a construction by Construct mode).
 */
import type { WorldOptions } from '../../scene/world';

export interface ParsedHash {
  /** The demo id, or null for the lab's home (no hash, or no `demo`). */
  readonly demo: string | null;
  /** The parsed `state` JSON, undefined when absent. */
  readonly state?: unknown;
  /** Why `state` could not be read, when it could not. */
  readonly stateError?: string;
  /** World options present in the hash. */
  readonly world: Partial<WorldOptions>;
  /** Problems with world options (unknown values). */
  readonly worldErrors: readonly string[];
  /** `construct=<code>`: a construction to open in Construct mode ('' for an empty one), as the link's text. */
  readonly construct?: string;
}

function decode(s: string): string | null {
  try {
    return decodeURIComponent(s);
  } catch {
    return null;
  }
}

/**
 * The `key=value` pairs of a hash (URI-decoded; a key without `=` has the value ''), and the raw
 * parts that could not be decoded. Never throws.
 */
export function hashParams(hash: string): { params: Map<string, string>; bad: string[] } {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  const params = new Map<string, string>();
  const bad: string[] = [];
  for (const part of text.split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const key = decode(eq < 0 ? part : part.slice(0, eq));
    const value = decode(eq < 0 ? '' : part.slice(eq + 1));
    if (key === null || value === null) {
      bad.push(part);
      continue;
    }
    params.set(key, value);
  }
  return { params, bad };
}

/** Reads a location hash (with or without the leading '#'). */
export function parseHash(hash: string): ParsedHash {
  const { params, bad } = hashParams(hash);
  const demo = params.get('demo') || null;
  const world: { handedness?: WorldOptions['handedness']; up?: WorldOptions['up'] } = {};
  const worldErrors: string[] = [];
  const w = params.get('world');
  if (w !== undefined) {
    if (w === 'left' || w === 'right') world.handedness = w;
    else worldErrors.push(`world=${w} (expected left or right)`);
  }
  const up = params.get('up');
  if (up !== undefined) {
    if (up === 'y' || up === 'z') world.up = up;
    else worldErrors.push(`up=${up} (expected y or z)`);
  }
  const raw = params.get('state');
  let state: unknown;
  let stateError: string | undefined;
  if (raw !== undefined) {
    try {
      state = JSON.parse(raw);
    } catch (e) {
      stateError = 'the state is not valid JSON';
    }
  } else if (bad.some((b) => b.startsWith('state='))) {
    stateError = 'the state is not correctly URI-encoded';
  }
  const construct = params.get('construct');
  return { demo, state, stateError, world, worldErrors, ...(construct === undefined ? {} : { construct }) };
}

/**
 * The hash for a demo, its full state and the world options (defaults are left out). `subject`,
 * when given, stands for the demo and its state: a demo that links itself otherwise
 * (DemoDefinition.link: a construction's `construct=<code>`).
 */
export function formatHash(demo: string | null, state: unknown, world: WorldOptions, subject?: string): string {
  if (!demo) return '';
  let h = subject ? `#${subject}` : `#demo=${encodeURIComponent(demo)}`;
  if (state !== undefined && !subject) h += `&state=${encodeURIComponent(JSON.stringify(state))}`;
  if (world.handedness !== 'right') h += `&world=${world.handedness}`;
  if (world.up !== 'y') h += `&up=${world.up}`;
  return h;
}
