/**
 * `task=<id or URI-encoded JSON>` in a link or hash, `<vector-lab task='…'>`, `mount(el, { task })`:
 * a built-in task's id, or a spec as JSON text. Never throws.
 */
import { lookupDemo as findDemo } from './demo-lookup';
import type { TaskSpec } from '../demos/task-spec';
import type { DemoDefinition } from '../demos/types';
import { findBuiltInTask } from './builtins';
import { MAX_SPEC_TEXT } from './limits';
import { parseTaskSpec } from './spec';

/** The outcome of {@link parseTaskParam}: the spec (validated, frozen) and whether it was a built-in id, or the problems. */
export type ParsedTaskParam =
  | { readonly kind: 'ok'; readonly spec: TaskSpec; /** It named one of the demo's built-in tasks. */ readonly builtIn: boolean }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

function invalid(message: string): ParsedTaskParam {
  return { kind: 'invalid', errors: [message] };
}

/** Task text read: a JSON spec (parsed, not yet checked), an id (trimmed), or why it cannot be read. */
export type SpecText =
  | { readonly kind: 'json'; readonly json: unknown }
  | { readonly kind: 'id'; readonly id: string }
  | { readonly kind: 'invalid'; readonly message: string };

/**
 * Reads task text — a demo task's or a construction task's parameter: trimmed, at most `max`
 * characters; text starting with `{` (or its URI encoding `%7B`, when it reached us still
 * encoded) is JSON, parsed; anything else an id. The message of an invalid one has no prefix:
 * each caller names its own parameter.
 */
export function readSpecText(text: string, max: number): SpecText {
  let t = text.trim();
  if (t.length > max) return { kind: 'invalid', message: `too long (${t.length} characters, at most ${max})` };
  if (/^%7b/i.test(t)) {
    try {
      t = decodeURIComponent(t);
    } catch {
      return { kind: 'invalid', message: 'not correctly URI-encoded' };
    }
  }
  if (!t.startsWith('{')) return { kind: 'id', id: t };
  try {
    return { kind: 'json', json: JSON.parse(t) };
  } catch (e) {
    return { kind: 'invalid', message: `not valid JSON (${e instanceof Error ? e.message.slice(0, 80) : 'syntax error'})` };
  }
}

/**
 * Reads a task parameter for a demo: text starting with `{` (or `%7B`, still URI-encoded) is a
 * JSON spec, checked by parseTaskSpec; anything else is the id of one of the demo's built-in tasks.
 */
export function parseTaskParam(text: unknown, demo: DemoDefinition<any> | string): ParsedTaskParam {
  const def = typeof demo === 'string' ? findDemo(demo) : demo;
  if (!def) return invalid(`task: “${String(demo).slice(0, 40)}” is not a demo of the lab`);
  if (typeof text !== 'string') return invalid('task: expected a task id or a JSON spec');
  const read = readSpecText(text, MAX_SPEC_TEXT);
  if (read.kind === 'invalid') return invalid(`task: ${read.message}`);
  if (read.kind === 'json') {
    const parsed = parseTaskSpec(read.json, def);
    return parsed.kind === 'ok' ? { kind: 'ok', spec: parsed.spec, builtIn: false } : parsed;
  }
  const t = read.id;
  const spec = t ? findBuiltInTask(def, t) : undefined;
  if (spec) return { kind: 'ok', spec, builtIn: true };
  const ids = (def.tasks ?? []).map((x) => x.id).join(', ') || 'none';
  return invalid(`task: “${t.slice(0, 40)}” is not a task of ${def.id} (its tasks: ${ids}; or give a JSON spec)`);
}
