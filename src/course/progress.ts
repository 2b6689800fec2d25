/**
 * A student's progress through a course: the step they are on, and per step whether they saw
 * it, the checks of its task, its best score and whether the task is over (solved, out of
 * checks, or its solution shown), with the demo's state (or the construction) when they left it. Pure functions that
 * return new objects; standing() turns it into what an LMS records (score, completion, success).
 */
import type { DemoState } from '../demos/state-value';
import type { Course } from './format';

/** One step's progress. */
export interface StepProgress {
  readonly visited: boolean;
  /** Checks of the step's task (0 without a task). */
  readonly checks: number;
  /** The task was solved at some check. */
  readonly passed: boolean;
  /** The best score of its checks (0 to 1). */
  readonly score: number;
  /** The task is over: solved, out of checks, or its solution shown. */
  readonly finished: boolean;
  /** The demo's state when the student left the step (to resume there), or null. */
  readonly state: DemoState | null;
  /** A construction step's construction (its JSON) when the student left it, or null. */
  readonly construction: object | null;
}

/** Where a student stands in a course. */
export interface CourseProgress {
  /** The step shown (0-based), or `steps.length` for the summary. */
  readonly current: number;
  readonly steps: readonly StepProgress[];
}

/** The result of one check, as the player hears it from the demo's `task` event. */
export interface CheckOutcome {
  readonly passed: boolean;
  readonly score: number;
  /** Solved, out of checks, or the solution shown. */
  readonly finished: boolean;
  readonly state: DemoState | null;
  /** A construction step's construction as checked, or omitted. */
  readonly construction?: object | null;
}

const EMPTY_STEP: StepProgress = { visited: false, checks: 0, passed: false, score: 0, finished: false, state: null, construction: null };

/** A course not started: on its first step, nothing visited. */
export function startProgress(course: Course): CourseProgress {
  return { current: 0, steps: course.steps.map(() => EMPTY_STEP) };
}

/** Moves to step `index` (clamped; `steps.length` is the summary) and marks it visited. */
export function goTo(progress: CourseProgress, index: number): CourseProgress {
  const current = Math.max(0, Math.min(progress.steps.length, Math.trunc(index)));
  const steps = progress.steps.map((s, i) => (i === current && !s.visited ? { ...s, visited: true } : s));
  return { current, steps };
}

/** Keeps what the student left on step `index` (when they leave it): a demo's state, or a construction step's construction. */
export function keepWork(progress: CourseProgress, index: number, work: { readonly state: DemoState | null } | { readonly construction: object | null }): CourseProgress {
  if (!progress.steps[index]) return progress;
  return { ...progress, steps: progress.steps.map((s, i) => (i === index ? { ...s, ...work } : s)) };
}

/** Records a check of step `index`'s task: one more check, the best score kept, solved and over once they were. */
export function recordCheck(progress: CourseProgress, index: number, outcome: CheckOutcome): CourseProgress {
  const step = progress.steps[index];
  if (!step) return progress;
  const score = Math.max(step.score, Math.min(1, Math.max(0, outcome.score)));
  const next: StepProgress = {
    visited: true,
    checks: step.checks + 1,
    passed: step.passed || outcome.passed,
    score,
    finished: step.finished || outcome.finished || outcome.passed,
    state: outcome.state ?? step.state,
    construction: outcome.construction ?? step.construction,
  };
  return { ...progress, steps: progress.steps.map((s, i) => (i === index ? next : s)) };
}

/** What an LMS records of a course: see {@link standing}. */
export interface CourseStanding {
  /** Steps with a task. */
  readonly tasks: number;
  /** Tasks checked at least once. */
  readonly tasksChecked: number;
  readonly tasksPassed: number;
  /** The mean of the tasks' best scores, 0 to 1 (1 for a course without tasks once completed, else 0). */
  readonly scaled: number;
  /** `scaled` as a whole percentage (0 to 100): the raw score SCORM and cmi5 report, over min 0 and max 100. */
  readonly raw: number;
  /** Every step seen and every task checked at least once. */
  readonly completed: boolean;
  /** Share of that done (0 to 1): seen steps and checked tasks over all of them. */
  readonly progressMeasure: number;
  /** Passed or failed once completed, against the passing score; unknown before, or without a passing score. */
  readonly success: 'passed' | 'failed' | 'unknown';
}

/**
 * The course's standing: the score is the mean of the tasks' best scores; the course is
 * completed when every step has been seen and every task checked at least once; then, with a
 * passing score (the LMS's, or the course file's), it is passed when the score reaches it.
 */
export function standing(course: Course, progress: CourseProgress, passingScore: number | null): CourseStanding {
  const withTask = course.steps.filter((s) => s.task !== null).map((s) => progress.steps[s.index] ?? EMPTY_STEP);
  const tasksChecked = withTask.filter((s) => s.checks > 0).length;
  const tasksPassed = withTask.filter((s) => s.passed).length;
  const visited = progress.steps.filter((s) => s.visited).length;
  const completed = visited === course.steps.length && tasksChecked === withTask.length;
  const scaled = withTask.length ? round4(withTask.reduce((sum, s) => sum + s.score, 0) / withTask.length) : completed ? 1 : 0;
  const total = course.steps.length + withTask.length;
  const success = !completed || passingScore === null ? 'unknown' : scaled + 1e-9 >= passingScore ? 'passed' : 'failed';
  return {
    tasks: withTask.length, tasksChecked, tasksPassed, scaled, raw: Math.round(scaled * 100), completed,
    progressMeasure: round4((visited + tasksChecked) / total), success,
  };
}

function round4(x: number): number {
  return Math.round(x * 10_000) / 10_000;
}
