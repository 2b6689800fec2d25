/**
 * Export and import: the scene as a PNG (the canvas as drawn, labels included — they are drawn
 * into the WebGL canvas; the view draws a frame just before it is read), the demo's state as a small JSON file,
 * and reading such a file back from a file picker or a drop. Files from outside are only ever
 * parsed with JSON.parse and validated afterwards (the lab checks every value against the demo's
 * inputs); nothing is evaluated or inserted as HTML.
 */
import type { WorldOptions } from '../../scene/world';
import { el } from '../dom/dom';

export type { CameraView } from '../../util/camera';
import type { CameraView } from '../../util/camera';

/** The `format` field of a state file. */
export const STATE_FILE_FORMAT = 'vector-geometry-lab-state';
/** Bigger files are not read (a state file is a few hundred bytes). */
export const STATE_FILE_LIMIT = 1_000_000;

/** What a state file holds. */
export interface StateFile {
  readonly format: typeof STATE_FILE_FORMAT;
  readonly version: 1;
  readonly demo: string;
  readonly state: Readonly<Record<string, unknown>>;
  readonly world?: WorldOptions;
  readonly camera?: CameraView;
}

/** A state file read back: the demo id and the raw parts, still to be validated by the lab. */
export interface ParsedStateFile {
  readonly demo: string;
  readonly state: unknown;
  readonly world?: unknown;
  readonly camera?: unknown;
}

export function makeStateFile(demo: string, state: Readonly<Record<string, unknown>>, world: WorldOptions, camera: CameraView | null): StateFile {
  const file: StateFile = { format: STATE_FILE_FORMAT, version: 1, demo, state, world, ...(camera ? { camera } : {}) };
  return file;
}

/** Reads the text of a state file. Never throws. */
export function parseStateFile(text: string): { ok: true; file: ParsedStateFile } | { ok: false; reason: string } {
  if (text.length > STATE_FILE_LIMIT) return { ok: false, reason: 'the file is too big for a state file' };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return { ok: false, reason: 'the file is not valid JSON' };
  }
  if (data === null || typeof data !== 'object' || Array.isArray(data)) return { ok: false, reason: 'the file is not a Vector Geometry Lab state file' };
  const d = data as Record<string, unknown>;
  if (d.format !== STATE_FILE_FORMAT) return { ok: false, reason: 'the file is not a Vector Geometry Lab state file' };
  if (d.version !== 1) return { ok: false, reason: 'the file was written by a newer version of the lab' };
  if (typeof d.demo !== 'string' || d.demo === '') return { ok: false, reason: 'the file names no demo' };
  return { ok: true, file: { demo: d.demo, state: d.state, world: d.world, camera: d.camera } };
}

/** A file name made from a demo id (letters, digits, dashes only). */
export function fileName(id: string, suffix: string): string {
  const base = id.replace(/[^a-z0-9-]+/gi, '-').replace(/^-+|-+$/g, '').slice(0, 60) || 'vector-lab';
  return `${base}${suffix}`;
}

/** Saves a blob as a download. */
export function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: name, hidden: true });
  document.body.append(a);
  a.click();
  a.remove();
  // Revoked later: Chromium reads the blob after click() returns.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** The canvas as a PNG blob (null when the browser cannot encode it). */
export function canvasToPng(canvas: HTMLCanvasElement): Promise<Blob | null> {
  return new Promise((resolve) => {
    try {
      canvas.toBlob((b) => resolve(b), 'image/png');
    } catch {
      resolve(null); // a tainted canvas; cannot happen here, nothing is cross-origin
    }
  });
}

/** Asks the user for a JSON file (a hidden file input; nothing is kept in the page afterwards). */
export function pickFile(onFile: (file: File) => void): HTMLInputElement {
  const input = el('input', { type: 'file', accept: '.json,application/json', hidden: true, class: 'vgl-file-input' });
  input.addEventListener('change', () => {
    const f = input.files?.[0];
    input.remove();
    if (f) onFile(f);
  });
  input.addEventListener('cancel', () => input.remove());
  document.body.append(input);
  input.click();
  return input;
}

/**
 * Lets `target` take a dropped file: while a file is dragged over it, it is outlined (class
 * `vgl-drop-target`); the first dropped file goes to `onFile`. Listeners end with `signal`.
 */
export function acceptDrops(target: HTMLElement, onFile: (file: File) => void, signal: AbortSignal): void {
  let depth = 0;
  const hasFiles = (e: DragEvent) => !!e.dataTransfer && [...e.dataTransfer.types].includes('Files');
  const set = (on: boolean) => target.classList.toggle('vgl-drop-target', on);
  target.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    depth++;
    set(true);
  }, { signal });
  target.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer!.dropEffect = 'copy';
  }, { signal });
  target.addEventListener('dragleave', (e) => {
    if (!hasFiles(e)) return;
    depth = Math.max(0, depth - 1);
    if (depth === 0) set(false);
  }, { signal });
  target.addEventListener('drop', (e) => {
    depth = 0;
    set(false);
    const f = e.dataTransfer?.files?.[0];
    if (!f) return;
    e.preventDefault();
    onFile(f);
  }, { signal });
}

/** Reads a dropped or picked file as text (refusing big ones). */
export async function readFileText(file: File): Promise<{ ok: true; text: string } | { ok: false; reason: string }> {
  if (file.size > STATE_FILE_LIMIT) return { ok: false, reason: 'the file is too big for a state file' };
  try {
    return { ok: true, text: await file.text() };
  } catch {
    return { ok: false, reason: 'the file could not be read' };
  }
}
