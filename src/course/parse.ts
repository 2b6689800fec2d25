/**
 * `parseCourse`: a course file from outside (its JSON text, or parsed JSON) checked before
 * anything of it is shown or run. Wrong types, unknown or prototype keys, control characters,
 * too-long texts, too many steps, an unclosed or unreadable formula, an unknown demo, a state
 * the demo refuses, and a task that is not one of the demo's or whose spec does not fit it are
 * refused with plain-text messages that name the step and the problem
 * ("step 3 (“perp”): task: “perpendicualr” is not a task of dot-product (its tasks: …)").
 * Never throws. Pure: the demos are looked up through the function given (catalogue.ts gives
 * the registry's), and TeX is checked by the optional `checkTex` (the player's and the CLI's
 * use KaTeX).
 */
import { validatePartial } from '../demos/state';
import type { DemoState } from '../demos/state-value';
import type { DemoDefinition } from '../demos/types';
import { builtInTasks, findBuiltInTask, parseTaskSpec } from '../tasks/api';
import { deepFreeze } from '../tasks/spec-common';
import { COURSE_FORMAT, COURSE_LIMITS, COURSE_VERSION, type Course, type CourseStep, type CourseTask, type StepContent } from './format';
import { isConstructTask, readConstructionStep } from './parse-construction';
import { checkKeys, FORBIDDEN, isPlainObject, Problems, quote, readCamera, readId, readText } from './parse-common';
import { formulas, splitText } from './text';

/** The outcome of {@link parseCourse}: the validated course (deeply frozen), or every problem found. */
export type ParsedCourse =
  | { readonly kind: 'ok'; readonly course: Course }
  | { readonly kind: 'invalid'; readonly errors: readonly string[] };

/** How the parser finds demos, and (optionally) checks a formula: an error message, or null when KaTeX reads it. */
export interface CourseParseOptions {
  readonly findDemo: (id: string) => DemoDefinition<any> | undefined;
  readonly checkTex?: (tex: string) => string | null;
}

const COURSE_KEYS = ['format', 'version', 'id', 'title', 'description', 'passingScore', 'steps'];
const STEP_KEYS = ['id', 'title', 'text', 'demo', 'state', 'camera', 'panel', 'task', 'construction'];
const MAX_ERRORS = 30;

/** The text with its formulas checked (split by text.ts, each formula by `checkTex`). */
function readStepText(v: unknown, where: string, opts: CourseParseOptions, p: Problems): string | null {
  const text = readText(v, where, COURSE_LIMITS.text, p, { required: true, line: false });
  if (text === null) return null;
  const split = splitText(text, COURSE_LIMITS.tex);
  if (split.kind === 'invalid') {
    p.add(where, split.message);
    return null;
  }
  for (const tex of formulas(split.paragraphs)) {
    const problem = opts.checkTex?.(tex);
    if (problem) p.add(where, `the formula ${quote(tex, 30)} cannot be typeset: ${problem}`);
  }
  return text;
}

function readTask(v: unknown, def: DemoDefinition<any>, where: string, p: Problems): CourseTask | null {
  if (v === undefined || v === null) return null;
  if (typeof v === 'string') {
    const spec = findBuiltInTask(def, v);
    if (spec) return { kind: 'builtin', id: v, spec };
    const ids = builtInTasks(def).map((t) => t.id);
    p.add(where, `${quote(v, 30)} is not a task of ${def.id} (its tasks: ${ids.join(', ') || 'none'})`);
    return null;
  }
  if (!isPlainObject(v)) {
    p.add(where, 'expected the id of one of the demo\'s tasks, or a task spec (an object)');
    return null;
  }
  const parsed = parseTaskSpec(v, def);
  if (parsed.kind === 'invalid') {
    for (const e of parsed.errors) p.add(where, e);
    return null;
  }
  return { kind: 'spec', spec: parsed.spec };
}

/** A demo step's content and its demo (for the task and the default title). */
function readDemoContent(raw: Record<string, unknown>, where: string, opts: CourseParseOptions, p: Problems): { content: StepContent; def: DemoDefinition<any> } | null {
  if (raw.construction !== undefined) {
    p.add(`${where}: construction`, 'a step shows a demo or a construction, not both');
    return null;
  }
  if (typeof raw.demo !== 'string') {
    p.add(`${where}: demo`, 'expected a demo id (a text)');
    return null;
  }
  const def = raw.demo.length <= COURSE_LIMITS.id && !FORBIDDEN.has(raw.demo) ? opts.findDemo(raw.demo) : undefined;
  if (!def) {
    p.add(`${where}: demo`, `${quote(raw.demo, 30)} is not a demo of the lab (the ids are the #demo= of the lab's links)`);
    return null;
  }
  let state: DemoState = {};
  if (raw.state !== undefined) {
    const checked = validatePartial(def, raw.state);
    for (const r of checked.rejected) p.add(`${where}: state${r.name === '(state)' ? '' : `.${r.name}`}`, r.reason);
    for (const c of checked.clamped) p.add(`${where}: state.${c.name}`, c.reason.replace(/^clamped to .*?, /, 'out of range: '));
    state = checked.values;
  }
  const camera = readCamera(raw.camera, `${where}: camera`, p);
  if (raw.panel !== undefined && raw.panel !== 'none' && raw.panel !== true && raw.panel !== false) {
    p.add(`${where}: panel`, 'expected "none", true or false');
  }
  const panel = !(raw.panel === 'none' || raw.panel === false);
  return { content: { kind: 'demo', demo: def.id, state, camera, panel }, def };
}

function readStep(raw: unknown, index: number, opts: CourseParseOptions, ids: Set<string>, p: Problems): CourseStep | null {
  const label = `step ${index + 1}`;
  if (!isPlainObject(raw)) {
    p.add(label, 'expected an object with a text and a demo');
    return null;
  }
  const given = raw.id === undefined ? null : readId(raw.id, `${label}: id`, p);
  const where = given ? `${label} (${quote(given)})` : label;
  checkKeys(raw, STEP_KEYS, where, p);
  const id = given ?? `step-${index + 1}`;
  if (ids.has(id)) p.add(`${where}: id`, `${quote(id)} is used by an earlier step`);
  ids.add(id);
  const title = readText(raw.title, `${where}: title`, COURSE_LIMITS.title, p, { required: false, line: true });
  const text = readStepText(raw.text, `${where}: text`, opts, p);
  if (raw.demo === undefined && raw.construction === undefined && (raw.task === undefined || raw.task === null)) {
    p.add(where, 'expected a "demo" (a demo id, e.g. "dot-product"), a "construction" (an object), or a construction task as "task" (e.g. "projection-dot-scale")');
    return null;
  }
  let shown: { content: StepContent; task: CourseTask | null; title: string } | null = null;
  if (raw.demo === undefined) shown = readConstructionStep(raw, where, p);
  else {
    const demo = readDemoContent(raw, where, opts, p);
    // A construction task's id or spec on a demo step (a demo's own task of that id comes first).
    if (demo && isConstructTask(raw.task) && !(typeof raw.task === 'string' && findBuiltInTask(demo.def, raw.task))) {
      p.add(`${where}: task`, 'a construction task goes on a step without a demo (its start is the construction shown)');
    } else if (demo) {
      const task = readTask(raw.task, demo.def, `${where}: task`, p);
      if (raw.task === undefined || raw.task === null || task) shown = { content: demo.content, task, title: demo.def.title };
    }
  }
  if (text === null || !shown) return null;
  return { index, id, title: title || shown.title, text, content: shown.content, task: shown.task };
}

/** Checks a parsed course file; see the module's doc. */
export function parseCourseData(input: unknown, opts: CourseParseOptions): ParsedCourse {
  const p = new Problems();
  let course: Course | null = null;
  try {
    course = readCourse(input, opts, p);
  } catch {
    // A hostile object (a getter that throws, a proxy) from a script: refused as a whole.
    return { kind: 'invalid', errors: ['the course could not be read (expected plain JSON data)'] };
  }
  if (!course || p.list.length) {
    const errors = p.list.slice(0, MAX_ERRORS);
    if (p.list.length > MAX_ERRORS) errors.push(`and ${p.list.length - MAX_ERRORS} more problems`);
    return { kind: 'invalid', errors: errors.length ? errors : ['the course is not valid'] };
  }
  return { kind: 'ok', course: deepFreeze(course) };
}

/**
 * A course file's text read as JSON, within {@link COURSE_LIMITS}.fileChars characters: the data,
 * or why not (parseCourse's first step, and catalogue.ts's, which loads demos between the two).
 */
export function readCourseJson(text: unknown): { readonly kind: 'ok'; readonly data: unknown } | { readonly kind: 'invalid'; readonly errors: readonly string[] } {
  if (typeof text !== 'string') return { kind: 'invalid', errors: ['the course file is not text'] };
  if (text.length > COURSE_LIMITS.fileChars) {
    return { kind: 'invalid', errors: [`the course file is too large (${text.length} characters; at most ${COURSE_LIMITS.fileChars})`] };
  }
  try {
    return { kind: 'ok', data: JSON.parse(text) };
  } catch (e) {
    return { kind: 'invalid', errors: [`the course file is not JSON: ${e instanceof Error ? e.message : String(e)}`] };
  }
}

/** Checks a course file's JSON text (at most {@link COURSE_LIMITS}.fileChars characters); see the module's doc. */
export function parseCourse(text: unknown, opts: CourseParseOptions): ParsedCourse {
  const json = readCourseJson(text);
  return json.kind === 'ok' ? parseCourseData(json.data, opts) : json;
}

function readCourse(input: unknown, opts: CourseParseOptions, p: Problems): Course | null {
  if (!isPlainObject(input)) {
    p.add('', 'a course file is a JSON object with "format", "version", "title" and "steps"');
    return null;
  }
  checkKeys(input, COURSE_KEYS, 'course', p);
  if (input.format !== COURSE_FORMAT) p.add('format', `expected "${COURSE_FORMAT}"`);
  if (input.version !== COURSE_VERSION) {
    p.add('version', typeof input.version === 'number' && input.version > COURSE_VERSION
      ? `version ${input.version} is newer than this lab reads (${COURSE_VERSION}): update the lab`
      : `expected ${COURSE_VERSION}`);
  }
  const title = readText(input.title, 'title', COURSE_LIMITS.title, p, { required: true, line: true });
  const description = readText(input.description, 'description', COURSE_LIMITS.description, p, { required: false, line: false }) ?? '';
  const id = input.id === undefined ? (title ? slug(title) : null) : readId(input.id, 'id', p);
  let passingScore: number | null = null;
  if (input.passingScore !== undefined && input.passingScore !== null) {
    if (typeof input.passingScore === 'number' && input.passingScore >= 0 && input.passingScore <= 1) passingScore = input.passingScore;
    else p.add('passingScore', 'expected a number from 0 to 1 (the share of the tasks to get right)');
  }
  if (!Array.isArray(input.steps) || input.steps.length === 0) {
    p.add('steps', 'expected a list of at least one step');
    return null;
  }
  if (input.steps.length > COURSE_LIMITS.steps) {
    p.add('steps', `${input.steps.length} steps; a course has at most ${COURSE_LIMITS.steps}`);
    return null;
  }
  const ids = new Set<string>();
  const steps = input.steps.map((s, i) => readStep(s, i, opts, ids, p));
  if (!title || !id || steps.some((s) => s === null)) return null;
  return { format: COURSE_FORMAT, version: COURSE_VERSION, id, title, description, passingScore, steps: steps as CourseStep[] };
}

/** An id from a title ("The dot product" → "the-dot-product"), for a course file without one. */
function slug(title: string): string {
  const s = title.normalize('NFKD').toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-+|-+$/g, '').slice(0, COURSE_LIMITS.id);
  return s || 'course';
}
