/**
 * What the player says to an LMS, whichever it is (SCORM 1.2, SCORM 2004, cmi5, or none:
 * localStorage). Each runtime turns these reports into its own data model's calls.
 */
import type { CourseStanding } from '../progress';

/** The runtimes: which standard the LMS speaks, or none. */
export type LmsKind = 'standalone' | 'scorm12' | 'scorm2004' | 'cmi5';

/** The state of the course after a change: the saved progress text, the place, the standing. */
export interface LmsReport {
  /** The progress text (suspend.ts), within the session's `suspendLimit`. */
  readonly progress: string;
  /** The step shown, 0-based, as text (SCORM's lesson_location / location). */
  readonly location: string;
  readonly standing: CourseStanding;
}

/** One check of a task: what SCORM records as an interaction and cmi5 as an "answered" statement. */
export interface LmsCheck {
  readonly stepId: string;
  readonly stepIndex: number;
  readonly title: string;
  readonly passed: boolean;
  /** 0 to 1. */
  readonly score: number;
  /** The state checked, as JSON text. */
  readonly response: string;
  readonly at: Date;
}

/** A started session with an LMS (or with the browser alone). */
export interface LmsSession {
  readonly kind: LmsKind;
  /** The progress text the LMS kept from the last session, or null. */
  readonly saved: string | null;
  /** The LMS's passing score (0 to 1), which overrides the course file's, or null. */
  readonly masteryScore: number | null;
  /** The longest progress text the LMS keeps (SCORM 1.2: 4096). */
  readonly suspendLimit: number;
  /** False when the LMS launched the course to browse or review it: nothing is judged then. */
  readonly judges: boolean;
  /** Records the course's state (after a check, `check` too) and commits it. Never throws. */
  save(report: LmsReport, check?: LmsCheck): void;
  /**
   * Ends the session (on leaving the page): the last state, then terminate. Resolves to the
   * URL the LMS asks to return to, if any. Later calls do nothing.
   */
  finish(report: LmsReport): Promise<string | null>;
}

/** Called when the LMS refused or failed something, in words for the student. */
export type LmsProblem = (message: string) => void;
