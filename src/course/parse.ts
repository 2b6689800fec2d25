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
import { COURSE_FORMAT, COURSE_LIMITS, COURSE_VERSION, type Course, type CourseStep, type CourseTask, type StepContent } from './format';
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
const FORBIDDEN = new Set(['__proto__', 'constructor', 'prototype']);
const ID_PATTERN = /^[A-Za-z0-9][A-Za-z0-9._-]*$/;
/** C0 and C1 control characters, except tab and line breaks: nothing a title needs, and XML 1.0 cannot carry most of them. */
const CONTROL = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\u007F-\u009F\uFFFE\uFFFF]/;
/** Line breaks have no place in a title or an id. */
const LINE_BREAK = /[\r\n\u2028\u2029]/;
const CAMERA_PATTERN = /^-?\d+(\.\d+)?(,-?\d+(\.\d+)?){5}$/;
const MAX_ERRORS = 30;

/** Shortens outside text quoted in a message. */
function quote(text: string, max = 40): string {
  return `“${text.length > max ? `${text.slice(0, max)}…` : text}”`;
}

function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

class Problems {
  readonly list: string[] = [];
  add(where: string, message: string): void {
    this.list.push(where ? `${where}: ${message}` : message);
  }
}

/** Unknown and prototype keys of an object, as problems. */
function checkKeys(obj: Record<string, unknown>, allowed: readonly string[], where: string, p: Problems): void {
  for (const key of Object.keys(obj)) {
    if (FORBIDDEN.has(key)) p.add(where, `the key ${quote(key)} is not allowed`);
    else if (!allowed.includes(key)) p.add(where, `unknown key ${quote(key, 30)} (expected ${allowed.join(', ')})`);
  }
}

/** A text field: a string within `max` characters, no control characters (and, for a `line`, no line break). */
function readText(v: unknown, where: string, max: number, p: Problems, opts: { required: boolean; line: boolean }): string | null {
  if (v === undefined && !opts.required) return null;
  if (typeof v !== 'string') {
    p.add(where, v === undefined ? 'missing (expected a text)' : 'expected a text');
    return null;
  }
  if (v.length > max) p.add(where, `longer than ${max} characters (${v.length})`);
  else if (CONTROL.test(v)) p.add(where, 'contains a control character');
  else if (opts.line && LINE_BREAK.test(v)) p.add(where, 'contains a line break');
  else if (opts.required && !v.trim()) p.add(where, 'is empty');
  else return v.trim();
  return null;
}

function readId(v: unknown, where: string, p: Problems): string | null {
  if (typeof v !== 'string' || !ID_PATTERN.test(v) || v.length > COURSE_LIMITS.id) {
    p.add(where, `expected letters, digits, ".", "_" or "-" (at most ${COURSE_LIMITS.id}, starting with a letter or digit), got ${typeof v === 'string' ? quote(v, 20) : typeof v}`);
    return null;
  }
  return v;
}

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

function readContent(raw: Record<string, unknown>, where: string, opts: CourseParseOptions, p: Problems): { content: StepContent; def: DemoDefinition<any> } | null {
  if (raw.construction !== undefined) {
    p.add(`${where}: construction`, 'constructions are not supported yet (a later version of the lab will show them); use a demo');
    return null;
  }
  if (typeof raw.demo !== 'string') {
    p.add(`${where}: demo`, raw.demo === undefined ? 'missing (expected a demo id, e.g. "dot-product")' : 'expected a demo id (a text)');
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
  let camera: string | null = null;
  if (raw.camera !== undefined) {
    if (typeof raw.camera === 'string' && CAMERA_PATTERN.test(raw.camera)) camera = raw.camera;
    else p.add(`${where}: camera`, 'expected six numbers "px,py,pz,tx,ty,tz" (as in the lab\'s links)');
  }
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
  const content = readContent(raw, where, opts, p);
  const task = content && content.content.kind === 'demo' ? readTask(raw.task, content.def, `${where}: task`, p) : null;
  if (text === null || !content || (raw.task !== undefined && raw.task !== null && !task)) return null;
  return { index, id, title: title || content.def.title, text, content: content.content, task };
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

/** Checks a course file's JSON text (at most {@link COURSE_LIMITS}.fileChars characters); see the module's doc. */
export function parseCourse(text: unknown, opts: CourseParseOptions): ParsedCourse {
  if (typeof text !== 'string') return { kind: 'invalid', errors: ['the course file is not text'] };
  if (text.length > COURSE_LIMITS.fileChars) {
    return { kind: 'invalid', errors: [`the course file is too large (${text.length} characters; at most ${COURSE_LIMITS.fileChars})`] };
  }
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { kind: 'invalid', errors: [`the course file is not JSON: ${e instanceof Error ? e.message : String(e)}`] };
  }
  return parseCourseData(data, opts);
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

function deepFreeze<T>(v: T): T {
  if (typeof v === 'object' && v !== null && !Object.isFrozen(v)) {
    Object.freeze(v);
    for (const x of Object.values(v)) deepFreeze(x);
  }
  return v;
}
