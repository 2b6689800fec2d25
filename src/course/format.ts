/**
 * The course file: a title and an ordered list of steps, each a short text (inline TeX between
 * `$`…`$`), a demo in a given state or a construction, and optionally a task. Plain JSON,
 * versioned by `format` and `version`; parse.ts checks a file from outside and gives this
 * validated, frozen form. Types only: nothing here runs.
 *
 * ```json
 * { "format": "vector-geometry-lab-course", "version": 1, "id": "dot-basics",
 *   "title": "The dot product", "passingScore": 0.7,
 *   "steps": [
 *     { "title": "Perpendicular", "text": "$u \\cdot v = 0$ when …",
 *       "demo": "dot-product", "state": { "u": [3, 1, 0] }, "task": "perpendicular" } ] }
 * ```
 */
import type { TaskSpec } from '../demos/task-spec';
import type { ConstructTaskSpec } from '../tasks/api';
import type { DemoState } from '../demos/state-value';

/** The `format` value of every course file. */
export const COURSE_FORMAT = 'vector-geometry-lab-course';

/** The version of the course format this code reads and writes. */
export const COURSE_VERSION = 1;

/** A step that shows a demo: its id (the `#demo=` of the lab's links) and the state to start from. */
export interface DemoStepContent {
  readonly kind: 'demo';
  readonly demo: string;
  /** Values over the demo's defaults (validated against its inputs). */
  readonly state: DemoState;
  /** A saved camera, in the link form "px,py,pz,tx,ty,tz". */
  readonly camera: string | null;
  /** False: the demo is shown without its formula panel. */
  readonly panel: boolean;
}

/**
 * A step that shows a construction in Construct mode: the author's own (`"construction": {…}`,
 * to explore and build on) or a construction task's start (a step whose task is a construction
 * task, `{ "kind": "construct", … }` or a built-in one's id, and no demo).
 */
export interface ConstructionStepContent {
  readonly kind: 'construction';
  /** The construction's JSON (checked by parseConstruction), as Construct mode reads it. */
  readonly construction: Readonly<Record<string, unknown>>;
  /** A saved camera, in the link form "px,py,pz,tx,ty,tz". */
  readonly camera: string | null;
}

/** What a step shows. */
export type StepContent = DemoStepContent | ConstructionStepContent;

/**
 * A step's task, validated: one of the demo's built-in tasks by id, or the author's own spec; or,
 * on a construction step, a construction task (built in, by id, or the author's spec).
 */
export type CourseTask =
  | { readonly kind: 'builtin'; readonly id: string; readonly spec: TaskSpec }
  | { readonly kind: 'spec'; readonly spec: TaskSpec }
  | { readonly kind: 'construct'; readonly builtIn: boolean; readonly spec: ConstructTaskSpec };

/** One step of a course, validated. */
export interface CourseStep {
  /** 0-based position in the course. */
  readonly index: number;
  /** Unique in the course (given, or `step-<n>`): the interaction id the LMS records. */
  readonly id: string;
  /** A short title (given, or the demo's title, or "Construction"). */
  readonly title: string;
  /** The text: paragraphs separated by a blank line, inline TeX between `$` and `$` (`\$` is a dollar sign). */
  readonly text: string;
  readonly content: StepContent;
  readonly task: CourseTask | null;
}

/** A validated course (deeply frozen). */
export interface Course {
  readonly format: typeof COURSE_FORMAT;
  readonly version: typeof COURSE_VERSION;
  /** Letters, digits, ".", "_", "-" (at most 64): where progress is kept, and the package's identifiers. */
  readonly id: string;
  readonly title: string;
  readonly description: string;
  /** The scaled score (0 to 1) that passes the course, or null: no pass / fail, only completion. */
  readonly passingScore: number | null;
  readonly steps: readonly CourseStep[];
}

/** The limits of a course file: anything beyond them is refused with a message. */
export const COURSE_LIMITS = {
  /** Characters of the course file's JSON text. */
  fileChars: 262_144,
  steps: 40,
  title: 120,
  description: 600,
  text: 2_000,
  /** Characters of one inline TeX formula. */
  tex: 400,
  id: 64,
} as const;
