/**
 * A course step that shows a construction, checked: the author's own construction
 * (`"construction": {…}`, checked by the construction model's parser, every problem named by its
 * object), or a construction task (`"task"`: a built-in construction task's id, or a spec with
 * `"kind": "construct"`), whose start is the construction shown. A construction task brings its
 * own start, so a step gives one or the other; a demo's `state` and `panel` have no place here.
 */
import { parseConstruction, serialize } from '../construct';
import { builtInConstructTask, CONSTRUCT_TASKS, constructTaskStart, parseConstructTaskSpec } from '../tasks/api';
import type { ConstructionStepContent, CourseTask } from './format';
import { isPlainObject, type Problems, quote, readCamera } from './parse-common';

/** What a construction step is made of, once checked. */
export interface ConstructionStep {
  readonly content: ConstructionStepContent;
  readonly task: CourseTask | null;
  /** The title a step without one gets. */
  readonly title: string;
}

/** The most problems of one construction listed (the rest are counted). */
const MAX_CONSTRUCTION_ERRORS = 8;

/** True when `task` is meant as a construction task: a built-in one's id, or a spec of kind "construct". */
export function isConstructTask(task: unknown): boolean {
  if (typeof task === 'string') return builtInConstructTask(task) !== undefined;
  return isPlainObject(task) && task.kind === 'construct';
}

function readTask(v: unknown, where: string, p: Problems): Extract<CourseTask, { kind: 'construct' }> | null {
  if (typeof v === 'string') {
    const spec = builtInConstructTask(v);
    if (spec) return { kind: 'construct', builtIn: true, spec };
    p.add(where, `${quote(v, 30)} is not a construction task of the lab (its construction tasks: ${CONSTRUCT_TASKS.map((t) => t.id).join(', ')}); a demo's task needs its "demo"`);
    return null;
  }
  const parsed = parseConstructTaskSpec(v);
  if (parsed.kind === 'invalid') {
    for (const e of parsed.errors.slice(0, MAX_CONSTRUCTION_ERRORS)) p.add(where, e);
    return null;
  }
  return { kind: 'construct', builtIn: false, spec: parsed.spec };
}

function readConstruction(v: unknown, where: string, p: Problems): Readonly<Record<string, unknown>> | null {
  if (!isPlainObject(v)) {
    p.add(where, 'expected a construction (an object with "version", "dimension" and "objects")');
    return null;
  }
  const parsed = parseConstruction(v);
  if (parsed.kind === 'invalid') {
    for (const e of parsed.errors.slice(0, MAX_CONSTRUCTION_ERRORS)) p.add(where, e.text);
    if (parsed.errors.length > MAX_CONSTRUCTION_ERRORS) p.add(where, `and ${parsed.errors.length - MAX_CONSTRUCTION_ERRORS} more problems`);
    return null;
  }
  return serialize(parsed.construction);
}

/** Checks a step without a demo: a construction, or a construction task, as the module's doc says. */
export function readConstructionStep(raw: Record<string, unknown>, where: string, p: Problems): ConstructionStep | null {
  for (const key of ['state', 'panel'] as const) {
    if (raw[key] !== undefined) p.add(`${where}: ${key}`, `a construction step has no ${key} (the construction's objects hold its values, and its panel lists them)`);
  }
  const camera = readCamera(raw.camera, `${where}: camera`, p);
  const hasTask = raw.task !== undefined && raw.task !== null;
  if (hasTask && raw.construction !== undefined) {
    p.add(`${where}: construction`, 'a construction task starts from its own "start": leave out "construction", or put it in the task\'s start');
    return null;
  }
  if (hasTask) {
    const task = readTask(raw.task, `${where}: task`, p);
    if (!task) return null;
    const construction = serialize(constructTaskStart(task.spec));
    return { content: { kind: 'construction', construction, camera }, task, title: 'Construction task' };
  }
  const construction = readConstruction(raw.construction, `${where}: construction`, p);
  if (!construction) return null;
  return { content: { kind: 'construction', construction, camera }, task: null, title: 'Construction' };
}
