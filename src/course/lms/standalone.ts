/**
 * The course without an LMS: the progress is kept in this browser's localStorage (when it can
 * be), under a key of the course, so that a reload resumes where the student left off.
 */
import type { LmsSession } from './types';

/** The parts of Storage used (localStorage, or a test's map). */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** The localStorage key of a course's progress. */
function progressKey(courseId: string): string {
  return `vector-geometry-lab:course:${courseId}`;
}

/** A session that keeps the progress in `storage` (or nowhere, when there is none or it refuses). */
export function startStandalone(courseId: string, storage: StorageLike | null): LmsSession {
  const key = progressKey(courseId);
  let saved: string | null = null;
  try {
    saved = storage?.getItem(key) ?? null;
  } catch {
    saved = null;
  }
  const write = (text: string): void => {
    try {
      storage?.setItem(key, text);
    } catch {
      // Private browsing or a full quota: the course still runs, it only forgets on reload.
    }
  };
  return {
    kind: 'standalone',
    saved,
    masteryScore: null,
    suspendLimit: 64_000,
    judges: true,
    save: (report) => write(report.progress),
    finish: (report) => {
      write(report.progress);
      return Promise.resolve(null);
    },
  };
}
