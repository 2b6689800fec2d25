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

/**
 * Reads a task parameter for a demo: text starting with `{` (or its URI encoding `%7B`, when it
 * reached us still encoded) is a JSON spec, checked by parseTaskSpec; anything else is the id of
 * one of the demo's built-in tasks.
 */
export function parseTaskParam(text: unknown, demo: DemoDefinition<any> | string): ParsedTaskParam {
  const def = typeof demo === 'string' ? findDemo(demo) : demo;
  if (!def) return invalid(`task: “${String(demo).slice(0, 40)}” is not a demo of the lab`);
  if (typeof text !== 'string') return invalid('task: expected a task id or a JSON spec');
  let t = text.trim();
  if (t.length > MAX_SPEC_TEXT) return invalid(`task: too long (${t.length} characters, at most ${MAX_SPEC_TEXT})`);
  if (/^%7b/i.test(t)) {
    try {
      t = decodeURIComponent(t);
    } catch {
      return invalid('task: not correctly URI-encoded');
    }
  }
  if (t.startsWith('{')) {
    let json: unknown;
    try {
      json = JSON.parse(t);
    } catch (e) {
      return invalid(`task: not valid JSON (${e instanceof Error ? e.message.slice(0, 80) : 'syntax error'})`);
    }
    const parsed = parseTaskSpec(json, def);
    return parsed.kind === 'ok' ? { kind: 'ok', spec: parsed.spec, builtIn: false } : parsed;
  }
  const spec = t ? findBuiltInTask(def, t) : undefined;
  if (spec) return { kind: 'ok', spec, builtIn: true };
  const ids = (def.tasks ?? []).map((x) => x.id).join(', ') || 'none';
  return invalid(`task: “${t.slice(0, 40)}” is not a task of ${def.id} (its tasks: ${ids}; or give a JSON spec)`);
}
