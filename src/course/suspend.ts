/**
 * The progress as a short text an LMS keeps for the student (SCORM's suspend_data, a cmi5 State
 * API document, or localStorage standalone), and back. Within a limit of characters (SCORM 1.2
 * keeps only 4096): the demos' states are dropped first, the step farthest from the current one
 * first, so that the scores and the place always fit. Reading back checks every field: bad or
 * foreign data (another course, a changed course) gives null, never an exception.
 */
import type { DemoState, StateValue } from '../demos/state-value';
import type { Course } from './format';
import type { CourseProgress, StepProgress } from './progress';

const VERSION = 1;

/**
 * A fingerprint of a course's structure (its id, steps and tasks): progress saved for one
 * course is not applied to another, nor to the same course after its steps changed.
 */
export function courseFingerprint(course: Course): string {
  const text = [course.id, ...course.steps.map((s) => `${s.id}/${s.content.kind === 'demo' ? s.content.demo : 'c'}/${s.task?.spec.id ?? ''}`)].join('|');
  // FNV-1a, 32 bits: short and stable; not for security, only to tell courses apart.
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(36);
}

/** A step as a tuple: flags (1 visited, 2 passed, 4 finished), checks, score in thousandths. */
type StepTuple = [number, number, number];

function tuple(s: StepProgress): StepTuple {
  return [(s.visited ? 1 : 0) | (s.passed ? 2 : 0) | (s.finished ? 4 : 0), s.checks, Math.round(s.score * 1000)];
}

/**
 * The progress as text of at most `maxChars` characters: `{"v":1,"f":…,"c":current,"s":[…],"d":{step: state}}`.
 * States that do not fit are left out; if even the scores do not fit (a limit below a few
 * characters per step) the text is empty.
 */
export function encodeProgress(course: Course, progress: CourseProgress, maxChars: number): string {
  const base = { v: VERSION, f: courseFingerprint(course), c: progress.current, s: progress.steps.map(tuple) };
  const withStates = progress.steps
    .map((s, i) => ({ i, state: s.state }))
    .filter((x): x is { i: number; state: DemoState } => x.state !== null)
    .sort((a, b) => Math.abs(a.i - progress.current) - Math.abs(b.i - progress.current));
  const states: Record<string, DemoState> = {};
  let text = JSON.stringify(base);
  if (text.length > maxChars) return '';
  for (const { i, state } of withStates) {
    states[i] = state;
    const candidate = JSON.stringify({ ...base, d: states });
    if (candidate.length <= maxChars) text = candidate;
    else delete states[i];
  }
  return text;
}

function isStateValue(v: unknown): v is StateValue {
  if (typeof v === 'number') return Number.isFinite(v);
  if (typeof v === 'boolean') return true;
  if (typeof v === 'string') return v.length <= 64;
  return Array.isArray(v) && v.length <= 16 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

function readState(v: unknown): DemoState | null {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return null;
  const out: Record<string, StateValue> = {};
  for (const [k, x] of Object.entries(v)) {
    if (k === '__proto__' || k.length > 64 || !isStateValue(x)) return null;
    out[k] = x;
  }
  return out;
}

/** Reads {@link encodeProgress}'s text back for `course`; null for empty, bad or another course's data. */
export function decodeProgress(course: Course, text: unknown): CourseProgress | null {
  if (typeof text !== 'string' || !text || text.length > 100_000) return null;
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof data !== 'object' || data === null) return null;
  const d = data as { v?: unknown; f?: unknown; c?: unknown; s?: unknown; d?: unknown };
  if (d.v !== VERSION || d.f !== courseFingerprint(course) || !Array.isArray(d.s) || d.s.length !== course.steps.length) return null;
  const n = course.steps.length;
  if (typeof d.c !== 'number' || !Number.isInteger(d.c) || d.c < 0 || d.c > n) return null;
  const states = typeof d.d === 'object' && d.d !== null && !Array.isArray(d.d) ? (d.d as Record<string, unknown>) : {};
  const steps: StepProgress[] = [];
  for (let i = 0; i < n; i++) {
    const t = d.s[i] as unknown;
    if (!Array.isArray(t) || t.length !== 3 || !t.every((x) => Number.isInteger(x) && x >= 0)) return null;
    const [flags, checks, milli] = t as number[];
    if (flags > 7 || milli > 1000 || checks > 10_000) return null;
    steps.push({
      visited: (flags & 1) !== 0, passed: (flags & 2) !== 0, finished: (flags & 4) !== 0, checks, score: milli / 1000,
      state: Object.hasOwn(states, String(i)) ? readState(states[String(i)]) : null,
    });
  }
  return { current: d.c, steps };
}
