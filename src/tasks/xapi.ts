/**
 * An xAPI statement for a task check, for a host page to forward to its LRS: verb
 * "answered" (or "completed" once the task is solved or out of checks), `result.score.scaled`,
 * `result.success`, and the checked state as `result.response`. Pure: the host adds what only it
 * knows (the actor, usually; its own activity IRI, a timestamp).
 */
import type { TaskResult } from './check';

const VERBS = {
  answered: 'http://adlnet.gov/expapi/verbs/answered',
  completed: 'http://adlnet.gov/expapi/verbs/completed',
} as const;

/** Extension IRIs of the lab's statements. */
export const XAPI_EXTENSIONS = {
  attempts: 'urn:vector-lab:xapi:attempts',
  hintsShown: 'urn:vector-lab:xapi:hints-shown',
  solutionShown: 'urn:vector-lab:xapi:solution-shown',
  goals: 'urn:vector-lab:xapi:goals',
} as const;

/** What the host adds to or overrides in the statement. */
export interface XapiOptions {
  /** The demo's id (default: the result's). */
  readonly demo?: string;
  /** The task's id (default: the result's). */
  readonly taskId?: string;
  /** The task's prompt, as the activity's description. */
  readonly prompt?: string;
  /** The activity's IRI (default `urn:vector-lab:task:<demo>:<taskId>`): a host usually gives its own page's. */
  readonly objectId?: string;
  /** The learner, when the host knows it (an xAPI Agent). */
  readonly actor?: Readonly<Record<string, unknown>>;
  /** ISO 8601 time of the check (omitted when not given: the LRS stamps it). */
  readonly timestamp?: string;
  /** Default: "completed" when solved or no checks are left, else "answered". */
  readonly verb?: keyof typeof VERBS;
  /** Language tag of the names and descriptions (default "en"). */
  readonly language?: string;
}

/** The statement (plain JSON): what xAPI 1.0.3 calls a Statement, without `id` and `stored`, which the LRS assigns. */
export interface XapiStatement {
  readonly actor?: Readonly<Record<string, unknown>>;
  readonly verb: { readonly id: string; readonly display: Readonly<Record<string, string>> };
  readonly object: {
    readonly objectType: 'Activity';
    readonly id: string;
    readonly definition: {
      readonly type: string;
      readonly interactionType: 'other';
      readonly name: Readonly<Record<string, string>>;
      readonly description?: Readonly<Record<string, string>>;
    };
  };
  readonly result: {
    readonly score: { readonly scaled: number; readonly raw: number; readonly min: number; readonly max: number };
    readonly success: boolean;
    readonly completion: boolean;
    /** The checked state, as JSON text. */
    readonly response: string;
    readonly extensions: Readonly<Record<string, unknown>>;
  };
  readonly context: {
    readonly contextActivities: { readonly parent: readonly { readonly objectType: 'Activity'; readonly id: string }[] };
  };
  readonly timestamp?: string;
}

/** What a statement is built from: a demo task's result or a construction task's (any `state` JSON). */
export type XapiTaskResult = Pick<TaskResult, 'demo' | 'taskId' | 'passed' | 'score' | 'maxScore' | 'attempts' | 'attemptsLeft' | 'hintsShown' | 'solutionShown' | 'goals'> & {
  readonly state: unknown;
};

/** The xAPI statement for one check's result. */
export function buildXapiStatement(result: XapiTaskResult, options: XapiOptions = {}): XapiStatement {
  const demo = options.demo ?? result.demo;
  const taskId = options.taskId ?? result.taskId;
  const lang = options.language ?? 'en';
  const finished = result.passed || result.attemptsLeft === 0;
  const verb = options.verb ?? (finished ? 'completed' : 'answered');
  return {
    ...(options.actor ? { actor: options.actor } : {}),
    verb: { id: VERBS[verb], display: { [lang]: verb } },
    object: {
      objectType: 'Activity',
      id: options.objectId ?? `urn:vector-lab:task:${demo}:${taskId}`,
      definition: {
        type: 'http://adlnet.gov/expapi/activities/cmi.interaction',
        interactionType: 'other',
        name: { [lang]: `${demo}: ${taskId}` },
        ...(options.prompt ? { description: { [lang]: options.prompt } } : {}),
      },
    },
    result: {
      score: { scaled: result.maxScore > 0 ? result.score / result.maxScore : 0, raw: result.score, min: 0, max: result.maxScore },
      success: result.passed,
      completion: finished,
      response: JSON.stringify(result.state),
      extensions: {
        [XAPI_EXTENSIONS.attempts]: result.attempts,
        [XAPI_EXTENSIONS.hintsShown]: result.hintsShown,
        [XAPI_EXTENSIONS.solutionShown]: result.solutionShown,
        [XAPI_EXTENSIONS.goals]: result.goals.map((g) => g.passed),
      },
    },
    context: { contextActivities: { parent: [{ objectType: 'Activity', id: `urn:vector-lab:demo:${demo}` }] } },
    ...(options.timestamp ? { timestamp: options.timestamp } : {}),
  };
}
