/**
 * `persist=<key>`: the student's attempt — the state and, with a task, its session
 * (checks used, hints shown, status, score) — kept in this browser's localStorage so that a
 * reload resumes it. One entry per key, demo and task, under a namespaced storage key; what is
 * read back is only a suggestion: the state is validated like a link's (locked inputs at their
 * task values) and the session by restoreTaskSession, so bad or stale data is simply ignored.
 * Storage that is missing or refuses (a sandboxed frame, a full quota, private mode) makes
 * persist a no-op, never an error.
 */

/** Every key this module writes starts with this. */
export const PERSIST_NAMESPACE = 'vector-lab:persist:';

/** The largest entry read back (anything bigger is not ours). */
const MAX_STORED = 50_000;

/** The format version of an entry. */
const VERSION = 1;

/** What is stored: the demo, the task's id (null without a task), the state and the saved session. */
export interface PersistedAttempt {
  readonly demo: string;
  readonly task: string | null;
  readonly state: unknown;
  readonly session: unknown;
}

/** The storage key of an attempt: namespace, the page's key, the demo and the task. */
export function storageKey(key: string, demo: string, task: string | null): string {
  return `${PERSIST_NAMESPACE}${key}:${demo}:${task ?? '-'}`;
}

/** The text stored for an attempt. */
export function formatPersisted(a: PersistedAttempt): string {
  return JSON.stringify({ v: VERSION, demo: a.demo, task: a.task, state: a.state, session: a.session });
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/**
 * Reads stored text back for `demo` and `task`: null for anything that is not an entry of this
 * version for exactly them (missing, too long, broken JSON, another demo or task). Never throws.
 */
export function parsePersisted(text: string | null, demo: string, task: string | null): PersistedAttempt | null {
  if (typeof text !== 'string' || text.length > MAX_STORED) return null;
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return null;
  }
  if (!isRecord(data) || data.v !== VERSION || data.demo !== demo || data.task !== task) return null;
  return { demo, task, state: isRecord(data.state) ? data.state : undefined, session: isRecord(data.session) ? data.session : null };
}

/** The page's localStorage, or null when it cannot be used. */
function storage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null; // e.g. a sandboxed frame without allow-same-origin throws on access
  }
}

/** The attempt stored under `key` for `demo` and `task`, or null. */
export function readAttempt(key: string, demo: string, task: string | null): PersistedAttempt | null {
  try {
    return parsePersisted(storage()?.getItem(storageKey(key, demo, task)) ?? null, demo, task);
  } catch {
    return null;
  }
}

/** Stores an attempt; false when the storage refused. */
export function writeAttempt(key: string, attempt: PersistedAttempt): boolean {
  const s = storage();
  if (!s) return false;
  try {
    s.setItem(storageKey(key, attempt.demo, attempt.task), formatPersisted(attempt));
    return true;
  } catch {
    return false;
  }
}
