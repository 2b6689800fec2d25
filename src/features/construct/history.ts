/**
 * Undo and redo for Construct mode: a stack of immutable constructions (every construction of
 * src/construct is frozen, so a snapshot is the construction itself). The moves of one drag are
 * one step: commits that carry the same `merge` key one after another replace the newest entry
 * instead of adding one, so undo takes the whole drag back; any other commit, an undo or a redo
 * ends the merging.
 */
import type { Construction } from '../../construct';

/** One step of the history: a construction and what made it ("move P", "add n = cross(u, v)"). */
export interface HistoryEntry {
  readonly construction: Construction;
  readonly label: string;
}

/** The history: past entries (oldest first), the present, and the entries undo took back (next first). */
export interface History {
  readonly past: readonly HistoryEntry[];
  readonly present: HistoryEntry;
  readonly future: readonly HistoryEntry[];
  /** The merge key of the present entry's commit, while further commits with it merge into it. */
  readonly merging: string | null;
  /** The most past entries kept (the oldest go first). */
  readonly limit: number;
}

/** Options of a {@link commit}. */
export interface CommitOptions {
  /** What the step did, for "Undo move P". */
  readonly label?: string;
  /** Commits with this key in a row are one step (e.g. one drag: a key made at its start). */
  readonly merge?: string;
}

/** A history holding only `c` (at most `limit` undo steps, default 200). */
export function createHistory(c: Construction, limit = 200): History {
  if (!Number.isInteger(limit) || limit < 1) throw new Error(`createHistory: limit must be a positive integer, got ${limit}`);
  return { past: [], present: { construction: c, label: 'start' }, future: [], merging: null, limit };
}

/**
 * `c` as the new present: a new undo step, or — when `merge` is the key of the commit that made
 * the present — the present replaced (the step keeps its label and its past). Redo's entries are
 * dropped. Committing the present construction itself changes nothing.
 */
export function commit(h: History, c: Construction, options: CommitOptions = {}): History {
  const merge = options.merge ?? null;
  if (c === h.present.construction) return merge !== null && merge === h.merging ? h : { ...h, merging: merge };
  if (merge !== null && merge === h.merging) return { ...h, present: { ...h.present, construction: c }, future: [] };
  const past = [...h.past, h.present];
  return { ...h, past: past.length > h.limit ? past.slice(past.length - h.limit) : past, present: { construction: c, label: options.label ?? 'edit' }, future: [], merging: merge };
}

/** Ends a merge (a drag ended): the next commit is a step of its own even with the same key. */
export function seal(h: History): History {
  return h.merging === null ? h : { ...h, merging: null };
}

/** True when there is a step to undo. */
export const canUndo = (h: History): boolean => h.past.length > 0;
/** True when there is a step to redo. */
export const canRedo = (h: History): boolean => h.future.length > 0;

/** The label of the step undo would take back, or null ("Undo move P"). */
export const undoLabel = (h: History): string | null => (canUndo(h) ? h.present.label : null);
/** The label of the step redo would bring back, or null. */
export const redoLabel = (h: History): string | null => (canRedo(h) ? h.future[0].label : null);

/** One step back (unchanged when there is none). */
export function undo(h: History): History {
  if (!canUndo(h)) return h;
  return { ...h, past: h.past.slice(0, -1), present: h.past[h.past.length - 1], future: [h.present, ...h.future], merging: null };
}

/** One step forward again (unchanged when there is none). */
export function redo(h: History): History {
  if (!canRedo(h)) return h;
  return { ...h, past: [...h.past, h.present], present: h.future[0], future: h.future.slice(1), merging: null };
}
