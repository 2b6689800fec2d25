/**
 * cmi5's launch: the five parameters the LMS adds to the content's URL (endpoint, fetch, actor,
 * registration, activityId), read and checked, and the LMS.LaunchData document it keeps in the
 * LRS (the context template, launch mode, mastery score, moveOn, return URL), read and checked.
 */

/** An xAPI Agent with an account, as cmi5 requires of the actor. */
export interface Cmi5Actor {
  readonly objectType: 'Agent';
  readonly name?: string;
  readonly account: { readonly homePage: string; readonly name: string };
}

/** The launch parameters, checked. */
export interface Cmi5Launch {
  /** The LRS endpoint, ending in "/". */
  readonly endpoint: string;
  readonly fetch: string;
  readonly actor: Cmi5Actor;
  readonly registration: string;
  readonly activityId: string;
}

/** The outcome of {@link readCmi5Launch}: no cmi5 launch (none of the parameters), a launch, or a broken one. */
export type Cmi5LaunchResult =
  | { readonly kind: 'none' }
  | { readonly kind: 'ok'; readonly launch: Cmi5Launch }
  | { readonly kind: 'invalid'; readonly message: string };

const PARAMS = ['endpoint', 'fetch', 'actor', 'registration', 'activityId'] as const;
const UUID = /^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$/i;

function httpUrl(v: string): URL | null {
  try {
    const u = new URL(v);
    return u.protocol === 'http:' || u.protocol === 'https:' ? u : null;
  } catch {
    return null;
  }
}

function readActor(text: string): Cmi5Actor | null {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof v !== 'object' || v === null) return null;
  const a = v as { objectType?: unknown; name?: unknown; account?: { homePage?: unknown; name?: unknown } };
  if (a.objectType !== undefined && a.objectType !== 'Agent') return null;
  if (typeof a.account !== 'object' || a.account === null || typeof a.account.homePage !== 'string' || typeof a.account.name !== 'string') return null;
  return {
    objectType: 'Agent',
    ...(typeof a.name === 'string' ? { name: a.name } : {}),
    account: { homePage: a.account.homePage, name: a.account.name },
  };
}

/** Reads the launch parameters from a URL's query string (`location.search`). */
export function readCmi5Launch(search: string): Cmi5LaunchResult {
  const q = new URLSearchParams(search);
  const present = PARAMS.filter((p) => q.has(p));
  if (present.length === 0) return { kind: 'none' };
  const missing = PARAMS.filter((p) => !q.get(p));
  if (missing.length) return { kind: 'invalid', message: `the cmi5 launch lacks ${missing.join(', ')}` };
  const endpoint = httpUrl(q.get('endpoint')!);
  const fetchUrl = httpUrl(q.get('fetch')!);
  const actor = readActor(q.get('actor')!);
  const registration = q.get('registration')!;
  const activityId = q.get('activityId')!;
  if (!endpoint) return { kind: 'invalid', message: 'the cmi5 endpoint is not an http(s) URL' };
  if (!fetchUrl) return { kind: 'invalid', message: 'the cmi5 fetch URL is not an http(s) URL' };
  if (!actor) return { kind: 'invalid', message: 'the cmi5 actor is not an Agent with an account' };
  if (!UUID.test(registration)) return { kind: 'invalid', message: 'the cmi5 registration is not a UUID' };
  if (activityId.length > 2000 || !/^[A-Za-z][A-Za-z0-9+.-]*:\S+$/.test(activityId)) return { kind: 'invalid', message: 'the cmi5 activityId is not an IRI' };
  const base = endpoint.href.endsWith('/') ? endpoint.href : `${endpoint.href}/`;
  return { kind: 'ok', launch: { endpoint: base, fetch: fetchUrl.href, actor, registration, activityId } };
}

/** The launch modes: only Normal records completion and success. */
export type Cmi5LaunchMode = 'Normal' | 'Browse' | 'Review';

/** The LMS.LaunchData document, checked (unknown values are ignored). */
export interface Cmi5LaunchData {
  readonly contextTemplate: Record<string, unknown>;
  readonly launchMode: Cmi5LaunchMode;
  readonly masteryScore: number | null;
  readonly moveOn: string | null;
  /** Where the LMS asks the content to go when it is exited, or null. */
  readonly returnURL: string | null;
}

/** Reads LMS.LaunchData; null when it is not an object with a context template. */
export function readLaunchData(v: unknown): Cmi5LaunchData | null {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return null;
  const d = v as Record<string, unknown>;
  const template = d.contextTemplate;
  if (typeof template !== 'object' || template === null || Array.isArray(template)) return null;
  const mode = d.launchMode === 'Browse' || d.launchMode === 'Review' ? d.launchMode : 'Normal';
  const mastery = typeof d.masteryScore === 'number' && d.masteryScore >= 0 && d.masteryScore <= 1 ? d.masteryScore : null;
  const ret = typeof d.returnURL === 'string' && httpUrl(d.returnURL) ? d.returnURL : null;
  return {
    contextTemplate: template as Record<string, unknown>,
    launchMode: mode,
    masteryScore: mastery,
    moveOn: typeof d.moveOn === 'string' ? d.moveOn : null,
    returnURL: ret,
  };
}
