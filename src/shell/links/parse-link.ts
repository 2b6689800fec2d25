/**
 * What a link can say besides the demo and its state (hash.ts): the saved camera, and for
 * embeds the layout options. Links look like
 *
 *   index.html#demo=ray-sphere&state={…}&camera=4.1,3.2,6.7,0,0,0
 *   embed.html#demo=ray-sphere&state={…}&panel=none&controls=none&readonly&camera=…&origin=https://…
 *   embed.html#demo=ray-sphere&task=graze&persist=lesson3-q1&lti=1          (a task)
 *   index.html#construct=<code>&camera=…                                    (a construction)
 *
 * Writing links (Share & export) is format-link.ts's job. Everything here is pure and never throws: each problem becomes a plain-text line for the
 * notice ("Ignored …"), and the option keeps its default.
 */
import { parseCamera, type CameraView } from '../../util/camera';
import { hashParams, parseHash, type ParsedHash } from './hash';

export { parseCamera, type CameraView };

/** Layout options of an embedded demo. */
export interface EmbedLayout {
  /** The side panel (formula, values and, with `controls`, the input fields). */
  readonly panel: boolean;
  /** The input fields (lil-gui) and the preset / reset buttons. */
  readonly controls: boolean;
  /** No dragging or editing by the user; the camera still moves. */
  readonly readonly: boolean;
  /**
   * The canvas keeps its drawing buffer between frames, for a page that reads the canvas itself
   * (toDataURL, drawImage). Off by default: keeping it costs the GPU about a fifth of its work per
   * frame, more on a phone's tile-based GPU, and the lab's own PNG (toPNG, Share & export) draws a
   * frame before it reads.
   */
  readonly preserveDrawingBuffer: boolean;
}

export const DEFAULT_LAYOUT: EmbedLayout = { panel: true, controls: true, readonly: false, preserveDrawingBuffer: false };

/** The largest coordinate a camera may have (anything bigger is a broken or hostile link). */

/** Shortens outside text for a notice (it is always inserted as text, never as HTML). */
export function clip(text: string, max = 60): string {
  const s = String(text);
  return s.length > max ? `${s.slice(0, max)}…` : s;
}

/** Everything a link (lab or embed) says, validated. */
export interface ParsedLink extends ParsedHash {
  readonly camera?: CameraView;
  /** Embed layout (defaults for the lab page). */
  readonly layout: EmbedLayout;
  /** embed.html only: the parent page's origin for postMessage (else any parent, with '*'). */
  readonly origin?: string;
  /** A task to pose: a built-in task's id or a spec's JSON text (checked against the demo later, by parseTaskParam). */
  readonly task?: string;
  /** embed.html only: keep the attempt in localStorage under this key (see {@link parsePersistKey}). */
  readonly persist?: string;
  /** embed.html only: also post Canvas' `lti.frameResize` message with the content height. */
  readonly lti: boolean;
  /** Plain-text descriptions of what was ignored (unknown keys, bad values), for the notice. */
  readonly problems: readonly string[];
}

const LAB_KEYS = ['demo', 'state', 'world', 'up', 'camera', 'task', 'construct'];
const EMBED_KEYS = [...LAB_KEYS, 'panel', 'controls', 'readonly', 'preserve-drawing-buffer', 'origin', 'persist', 'lti'];

/** What a persist key may be: short, plain (it becomes part of a localStorage key). */
const PERSIST_PATTERN = /^[A-Za-z0-9][A-Za-z0-9._:-]{0,63}$/;

/**
 * A persist key from a link, an attribute or mount options: 1 to 64 letters, digits, ".", "_",
 * "-", ":" (starting with a letter or digit), or a reason why not.
 */
export function parsePersistKey(value: unknown): { ok: true; value: string } | { ok: false; reason: string } {
  if (typeof value !== 'string') return { ok: false, reason: 'expected a short name such as lesson3-q1' };
  const v = value.trim();
  if (!PERSIST_PATTERN.test(v)) return { ok: false, reason: 'use 1 to 64 letters, digits, ".", "_", "-" or ":"' };
  return { ok: true, value: v };
}

function flag(value: string, key: string, problems: string[], onWord: string, offWord: string): boolean | undefined {
  const v = value.toLowerCase();
  if (v === offWord || v === 'false' || v === '0' || v === 'off') return false;
  if (v === '' || v === onWord || v === 'true' || v === '1' || v === 'on') return true;
  problems.push(`${clip(key, 32)}=${clip(value, 40)} (expected ${key}=${offWord} or ${key}=${onWord})`);
  return undefined;
}

/** Reads the options of a layout from `(key, value)` pairs (a hash or a custom element's attributes). */
export function parseLayout(get: (key: string) => string | null | undefined, problems: string[]): EmbedLayout {
  const panelText = get('panel');
  const controlsText = get('controls');
  const readonlyText = get('readonly');
  const panel = panelText == null ? true : flag(panelText, 'panel', problems, 'formula', 'none') ?? true;
  const controls = controlsText == null ? true : flag(controlsText, 'controls', problems, 'gui', 'none') ?? true;
  const readonly = readonlyText == null ? false : flag(readonlyText, 'readonly', problems, 'true', 'false') ?? false;
  const keepText = get('preserve-drawing-buffer');
  const preserveDrawingBuffer = keepText == null ? false : flag(keepText, 'preserve-drawing-buffer', problems, 'true', 'false') ?? false;
  return { panel, controls, readonly, preserveDrawingBuffer };
}

/** A web origin (`https://host[:port]`) or null. */
export function parseOrigin(text: string): string | null {
  try {
    const u = new URL(text);
    if ((u.protocol === 'https:' || u.protocol === 'http:') && u.origin !== 'null' && text.replace(/\/$/, '') === u.origin) return u.origin;
  } catch {
    /* not a URL */
  }
  return null;
}

/** Parses the hash of the lab page (`kind: 'lab'`) or of embed.html (`'embed'`). Never throws. */
export function parseLink(hash: string, kind: 'lab' | 'embed'): ParsedLink {
  const base = parseHash(hash);
  const { params, bad } = hashParams(hash);
  const problems: string[] = [];
  const known = kind === 'embed' ? EMBED_KEYS : LAB_KEYS;
  for (const key of params.keys()) {
    if (!known.includes(key)) problems.push(`the unknown option “${clip(key, 40)}”`);
  }
  for (const part of bad) {
    if (!part.startsWith('state=')) problems.push(`“${clip(part, 40)}” (not correctly URI-encoded)`);
  }
  let camera: CameraView | undefined;
  const cam = params.get('camera');
  if (cam !== undefined) {
    const c = parseCamera(cam);
    if (c.ok) camera = c.value;
    else problems.push(`camera=${clip(cam, 60)} (${c.reason})`);
  }
  const layout = kind === 'embed' ? parseLayout((k) => params.get(k), problems) : DEFAULT_LAYOUT;
  let origin: string | undefined;
  const o = params.get('origin');
  if (kind === 'embed' && o !== undefined) {
    const parsed = parseOrigin(o);
    if (parsed) origin = parsed;
    else problems.push(`origin=${clip(o, 60)} (expected an origin such as https://example.org)`);
  }
  const task = params.get('task');
  if (task !== undefined && task.trim() === '') problems.push('an empty task (expected task=<id> or task=<JSON spec>)');
  let persist: string | undefined;
  const ps = params.get('persist');
  if (kind === 'embed' && ps !== undefined) {
    const parsed = parsePersistKey(ps);
    if (parsed.ok) persist = parsed.value;
    else problems.push(`persist=${clip(ps, 40)} (${parsed.reason})`);
  }
  const ltiText = params.get('lti');
  const lti = kind === 'embed' && ltiText !== undefined ? flag(ltiText, 'lti', problems, '1', '0') ?? false : false;
  return { ...base, camera, layout, origin, problems, lti, ...(task?.trim() ? { task: task.trim() } : {}), ...(persist ? { persist } : {}) };
}

/** The `&task=…` part of a link for a task parameter (a built-in id or a spec's JSON text); '' for none. */
export function taskHashPart(task: string | null | undefined): string {
  return task ? `&task=${encodeURIComponent(task)}` : '';
}
