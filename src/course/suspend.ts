/**
 * The progress as a short text an LMS keeps for the student (SCORM's suspend_data, a cmi5 State
 * API document, or localStorage standalone), and back. Within a limit of characters (SCORM 1.2
 * keeps only 4096): the demos' states and the constructions are dropped first, the step farthest
 * from the current one first, so that the scores and the place always fit. Reading back checks every field: bad or
 * foreign data (another course, a changed course) gives null, never an exception.
 */
import { parseConstruction } from '../construct';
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
 * The progress as text of at most `maxChars` characters:
 * `{"v":1,"f":…,"c":current,"s":[…],"d":{step: state},"k":{step: construction}}`. States and
 * constructions that do not fit are left out, the nearest steps' kept first; if even the scores
 * do not fit (a limit below a few characters per step) the text is empty.
 */
export function encodeProgress(course: Course, progress: CourseProgress, maxChars: number): string {
  const base = { v: VERSION, f: courseFingerprint(course), c: progress.current, s: progress.steps.map(tuple) };
  const kept = progress.steps
    .flatMap((s, i) => [
      ...(s.state !== null ? [{ i, key: 'd' as const, value: s.state as unknown }] : []),
      ...(s.construction ? [{ i, key: 'k' as const, value: s.construction as unknown }] : []),
    ])
    .sort((a, b) => Math.abs(a.i - progress.current) - Math.abs(b.i - progress.current));
  const extra: { d: Record<string, unknown>; k: Record<string, unknown> } = { d: {}, k: {} };
  const textOf = (): string => {
    const out: Record<string, unknown> = { ...base };
    if (Object.keys(extra.d).length) out.d = extra.d;
    if (Object.keys(extra.k).length) out.k = extra.k;
    return JSON.stringify(out);
  };
  let text = textOf();
  if (text.length > maxChars) return '';
  for (const { i, key, value } of kept) {
    extra[key][i] = value;
    const candidate = textOf();
    if (candidate.length <= maxChars) text = candidate;
    else delete extra[key][i];
  }
  return text;
}

/** A construction kept in the progress: its JSON when the construction model reads it, else null. */
function readConstruction(v: unknown): object | null {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return null;
  return parseConstruction(v).kind === 'ok' ? v : null;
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
  const d = data as { v?: unknown; f?: unknown; c?: unknown; s?: unknown; d?: unknown; k?: unknown };
  if (d.v !== VERSION || d.f !== courseFingerprint(course) || !Array.isArray(d.s) || d.s.length !== course.steps.length) return null;
  const n = course.steps.length;
  if (typeof d.c !== 'number' || !Number.isInteger(d.c) || d.c < 0 || d.c > n) return null;
  const states = typeof d.d === 'object' && d.d !== null && !Array.isArray(d.d) ? (d.d as Record<string, unknown>) : {};
  const constructions = typeof d.k === 'object' && d.k !== null && !Array.isArray(d.k) ? (d.k as Record<string, unknown>) : {};
  const steps: StepProgress[] = [];
  for (let i = 0; i < n; i++) {
    const t = d.s[i] as unknown;
    if (!Array.isArray(t) || t.length !== 3 || !t.every((x) => Number.isInteger(x) && x >= 0)) return null;
    const [flags, checks, milli] = t as number[];
    if (flags > 7 || milli > 1000 || checks > 10_000) return null;
    steps.push({
      visited: (flags & 1) !== 0, passed: (flags & 2) !== 0, finished: (flags & 4) !== 0, checks, score: milli / 1000,
      state: Object.hasOwn(states, String(i)) ? readState(states[String(i)]) : null,
      construction: Object.hasOwn(constructions, String(i)) ? readConstruction(constructions[String(i)]) : null,
    });
  }
  return { current: d.c, steps };
}
