/**
 * A construction task from outside: `task=<id or URI-encoded JSON>` in a link with no demo,
 * `<vector-lab task='…'>` without `demo`, `mount(el, { task })` — the id of a built-in
 * construction task, a spec as JSON text, or a spec object. Checked before anything runs;
 * never throws.
 */
import { MAX_ERRORS } from '../limits';
import { readSpecText } from '../param';
import { builtInConstructTask, CONSTRUCT_TASKS } from './builtins';
import { parseConstructTaskSpec } from './spec';
import type { ConstructTaskSpec } from './task';

export { CONSTRUCT_TASK_DEMO } from './task';

/**
 * The longest construction task given as text: larger than a demo task's limit, since its start
 * and reference are constructions (up to 500 objects each).
 */
export const MAX_CONSTRUCT_SPEC_TEXT = 200_000;

/** The outcome of {@link parseConstructTaskParam}: the spec (validated, frozen) and whether it named a built-in task, or the problems. */
export type ParsedConstructTaskParam =
  | { readonly kind: 'ok'; readonly spec: ConstructTaskSpec; readonly builtIn: boolean }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

const invalid = (message: string): ParsedConstructTaskParam => ({ kind: 'invalid', errors: [message] });

/** The first {@link MAX_ERRORS} problems, and how many more there are. */
function capped(errors: readonly string[]): string[] {
  if (errors.length <= MAX_ERRORS) return [...errors];
  return [...errors.slice(0, MAX_ERRORS), `and ${errors.length - MAX_ERRORS} more problems`];
}

function fromObject(json: unknown): ParsedConstructTaskParam {
  const p = parseConstructTaskSpec(json);
  return p.kind === 'ok' ? { kind: 'ok', spec: p.spec, builtIn: false } : { kind: 'invalid', errors: capped(p.errors) };
}

/**
 * Reads a construction task: text starting with `{` (or `%7B`, still URI-encoded) is a JSON
 * spec, other text the id of a built-in construction task; an object is a spec.
 */
export function parseConstructTaskParam(input: unknown): ParsedConstructTaskParam {
  if (input !== null && typeof input === 'object' && !Array.isArray(input)) return fromObject(input);
  if (typeof input !== 'string') return invalid('expected a construction task’s id, a JSON spec or a spec object');
  const read = readSpecText(input, MAX_CONSTRUCT_SPEC_TEXT);
  if (read.kind === 'invalid') return invalid(read.message);
  if (read.kind === 'json') return fromObject(read.json);
  const t = read.id;
  const spec = t ? builtInConstructTask(t) : undefined;
  if (spec) return { kind: 'ok', spec, builtIn: true };
  return invalid(`“${t.slice(0, 40)}” is not a construction task (the built-in ones: ${CONSTRUCT_TASKS.map((x) => x.id).join(', ')}; or give a JSON spec)`);
}
