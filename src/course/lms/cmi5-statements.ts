/**
 * The statements a cmi5 AU sends, built as the cmi5 specification says: the actor from the
 * launch, the AU's activityId as the object, the publisher's context template (LMS.LaunchData)
 * as the base of every context — added to, never overwritten — with the registration; for the
 * cmi5-defined verbs the cmi5 category, plus the moveon category where the result carries
 * success or completion; a score (scaled, raw, min, max) only on passed / failed, with the mastery
 * score as a context extension when one was given; a duration on completed, passed, failed and
 * terminated. "Answered" (one per check) is a cmi5-allowed statement: no cmi5 category.
 */
import type { Cmi5Launch } from './cmi5-launch';
import { isoDuration } from './duration';

/** The verbs used here. */
export const CMI5_VERBS = {
  initialized: 'http://adlnet.gov/expapi/verbs/initialized',
  completed: 'http://adlnet.gov/expapi/verbs/completed',
  passed: 'http://adlnet.gov/expapi/verbs/passed',
  failed: 'http://adlnet.gov/expapi/verbs/failed',
  terminated: 'http://adlnet.gov/expapi/verbs/terminated',
  answered: 'http://adlnet.gov/expapi/verbs/answered',
} as const;

/** The cmi5 IRIs of the context. */
export const CMI5_IRIS = {
  category: 'https://w3id.org/xapi/cmi5/context/categories/cmi5',
  moveOn: 'https://w3id.org/xapi/cmi5/context/categories/moveon',
  sessionId: 'https://w3id.org/xapi/cmi5/context/extensions/sessionid',
  masteryScore: 'https://w3id.org/xapi/cmi5/context/extensions/masteryscore',
  interaction: 'http://adlnet.gov/expapi/activities/cmi.interaction',
} as const;

export type Cmi5Verb = keyof typeof CMI5_VERBS;

/** A statement as sent (plain JSON). */
export type Statement = Record<string, unknown>;

/** What one statement says beyond the launch. */
export interface StatementInput {
  readonly verb: Cmi5Verb;
  readonly id: string;
  readonly timestamp: Date;
  /** Scaled score 0 to 1 (passed / failed; answered). */
  readonly scaled?: number;
  /** Seconds since initialized (completed, passed, failed, terminated). */
  readonly durationSeconds?: number;
  readonly masteryScore?: number | null;
  /** For "answered": the step, its title, passed or not, the response. */
  readonly answer?: { readonly stepId: string; readonly title: string; readonly passed: boolean; readonly response: string };
}

type Json = Record<string, unknown>;

function isObject(v: unknown): v is Json {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function list(v: unknown): unknown[] {
  return Array.isArray(v) ? v : [];
}

function hasActivity(items: unknown[], id: string): boolean {
  return items.some((a) => isObject(a) && a.id === id);
}

const DEFINED: ReadonlySet<Cmi5Verb> = new Set(['initialized', 'completed', 'passed', 'failed', 'terminated']);

/** The context of a statement: a copy of the template, with the registration and the categories it needs. */
function contextFor(template: Json, launch: Cmi5Launch, input: StatementInput, judged: boolean): Json {
  const copy = JSON.parse(JSON.stringify(template)) as Json;
  const activities: Json = isObject(copy.contextActivities) ? copy.contextActivities : {};
  const category = list(activities.category);
  if (DEFINED.has(input.verb)) {
    if (!hasActivity(category, CMI5_IRIS.category)) category.push({ id: CMI5_IRIS.category });
    if (judged && !hasActivity(category, CMI5_IRIS.moveOn)) category.push({ id: CMI5_IRIS.moveOn });
  }
  if (category.length) activities.category = category;
  if (input.verb === 'answered') {
    const parent = list(activities.parent);
    if (!hasActivity(parent, launch.activityId)) parent.push({ id: launch.activityId, objectType: 'Activity' });
    activities.parent = parent;
  }
  const extensions: Json = isObject(copy.extensions) ? copy.extensions : {};
  if ((input.verb === 'passed' || input.verb === 'failed') && typeof input.masteryScore === 'number' && !(CMI5_IRIS.masteryScore in extensions)) {
    extensions[CMI5_IRIS.masteryScore] = input.masteryScore;
  }
  return {
    ...copy,
    registration: launch.registration,
    contextActivities: activities,
    ...(Object.keys(extensions).length ? { extensions } : {}),
  };
}

/** One statement; see the module's doc. */
export function buildStatement(launch: Cmi5Launch, template: Json, input: StatementInput): Statement {
  const v = input.verb;
  const result: Json = {};
  if (v === 'passed' || v === 'failed') {
    const scaled = Math.min(1, Math.max(0, input.scaled ?? 0));
    result.score = { scaled, raw: Math.round(scaled * 100), min: 0, max: 100 };
    result.success = v === 'passed';
  }
  if (v === 'completed') result.completion = true;
  if (v === 'answered' && input.answer) {
    result.success = input.answer.passed;
    result.score = { scaled: Math.min(1, Math.max(0, input.scaled ?? 0)) };
    result.response = input.answer.response.slice(0, 4000);
  }
  if (input.durationSeconds !== undefined && v !== 'initialized' && v !== 'answered') result.duration = isoDuration(input.durationSeconds);
  const judged = 'success' in result || 'completion' in result;
  const object = v === 'answered' && input.answer
    ? {
      objectType: 'Activity',
      id: `${launch.activityId}/steps/${encodeURIComponent(input.answer.stepId)}`,
      definition: { type: CMI5_IRIS.interaction, interactionType: 'other', name: { 'en-US': input.answer.title } },
    }
    : { objectType: 'Activity', id: launch.activityId };
  return {
    id: input.id,
    actor: launch.actor,
    verb: { id: CMI5_VERBS[v], display: { 'en-US': v } },
    object,
    ...(Object.keys(result).length ? { result } : {}),
    context: contextFor(template, launch, input, judged && v !== 'answered'),
    timestamp: input.timestamp.toISOString(),
  };
}
