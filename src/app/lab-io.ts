/**
 * Sharing, exporting and importing one lab (`LabCore`), over its public API: the share link and the
 * embed code (link-options.ts), the scene as a PNG and the state as a JSON file (ui/export.ts),
 * and restoring such a file — every value validated like a link's, a bad file only a notice.
 */
import { canvasToPng, download, fileName, makeStateFile, parseStateFile, pickFile, readFileText, type StateFile } from '../ui/export';
import type { ShareCallbacks } from '../ui/share';
import type { WorldOptions } from '../scene/world';
import type { LabCore } from './lab-types';
import { clip, formatLink, iframeSnippet, linkUrl, parseCamera, type EmbedLayout } from './link-options';
import { defaultState, describeRejections, validatePartial } from './state';
import { hasTracedImage } from './traced-demo';

/** The pages links point to: the lab and embed.html (by default, from `location`). */
export interface LinkPages {
  readonly lab: string;
  readonly embed: string;
}

export function pagesFromLocation(): LinkPages {
  const here = location.href.split('#')[0];
  return { lab: here, embed: new URL('embed.html', here).href };
}

function linkHash(lab: LabCore, layout?: Partial<EmbedLayout>): string | null {
  const demo = lab.currentDemo;
  if (!demo) return null;
  return formatLink({ demo: demo.id, state: lab.getState(), world: lab.getWorld(), camera: lab.getCamera(), layout, task: lab.taskLink });
}

/** The URL of the lab page showing the current demo, state, world and camera. */
export function shareLink(lab: LabCore, pages: LinkPages = pagesFromLocation()): string {
  const hash = linkHash(lab);
  return hash ? linkUrl(pages.lab, hash) : pages.lab;
}

/** The URL of embed.html for the current demo, state, world and camera, with `layout`. */
export function embedLink(lab: LabCore, pages: LinkPages = pagesFromLocation(), layout: Partial<EmbedLayout> = {}): string {
  const hash = linkHash(lab, layout);
  return hash ? linkUrl(pages.embed, hash) : pages.embed;
}

/** The iframe snippet that embeds the current demo in this state. */
export function embedCode(lab: LabCore, pages: LinkPages = pagesFromLocation()): string {
  const demo = lab.currentDemo;
  return iframeSnippet(embedLink(lab, pages), demo ? `${demo.title} — Vector Geometry Lab` : 'Vector Geometry Lab');
}

/** The scene as a PNG, exactly as drawn (labels included); null without a view. */
export async function scenePng(lab: LabCore): Promise<Blob | null> {
  const v = lab.sceneView;
  if (!v || !lab.currentDemo) return null;
  v.renderNow();
  return canvasToPng(v.canvas);
}

/** Saves the scene as `<demo>.png`; returns what to tell the user. */
export async function exportPng(lab: LabCore): Promise<string> {
  const blob = await scenePng(lab);
  const demo = lab.currentDemo;
  if (!blob || !demo) return 'There is no picture to save (the 3D view is not available).';
  const name = fileName(demo.id, '.png');
  download(blob, name);
  return `Saved ${name}.`;
}

/** The state file of the current demo (demo id, state, world, camera), or null on the home page. */
export function stateFile(lab: LabCore): StateFile | null {
  const demo = lab.currentDemo;
  const state = lab.getState();
  if (!demo || !state) return null;
  return makeStateFile(demo.id, state, { ...lab.getWorld() }, lab.getCamera());
}

/** Saves the state as `<demo>-state.json`; returns what to tell the user. */
export function exportJson(lab: LabCore): string {
  const file = stateFile(lab);
  if (!file) return '';
  const name = fileName(file.demo, '-state.json');
  download(new Blob([JSON.stringify(file, null, 2) + '\n'], { type: 'application/json' }), name);
  return `Saved ${name}.`;
}

/**
 * Restores a state file's text: its demo, state, world and camera. Returns whether a state was
 * loaded (else the lab's notice says why).
 */
export function importStateText(lab: LabCore, text: string, name = 'the file'): boolean {
  const label = clip(name, 60);
  const parsed = parseStateFile(text);
  if (!parsed.ok) {
    lab.notice.show(`Could not open ${label}: ${parsed.reason}.`);
    return false;
  }
  const f = parsed.file;
  if (!lab.demoList.some((d) => d.id === f.demo)) {
    lab.notice.show(`Could not open ${label}: it is for a demo called “${clip(f.demo, 60)}”, which does not exist.`);
    return false;
  }
  const current = lab.currentDemo;
  if (lab.options.readonly && current?.id !== f.demo) return false;
  const w = f.world as Partial<WorldOptions> | undefined;
  if (w && typeof w === 'object') lab.setWorld(w);
  const notes: string[] = [];
  const cam = f.camera === undefined ? null : parseCamera(f.camera);
  if (cam && !cam.ok) notes.push(`Ignored its camera (${cam.reason}).`);
  if (current?.id === f.demo) {
    // Like a link: the file's good values over the defaults (one undo entry).
    const { values, rejected, clamped } = validatePartial(current, f.state);
    lab.edit({ ...defaultState(current), ...values }, false);
    if (clamped.length) notes.unshift(`Clamped ${describeRejections(clamped, 'value')}.`);
    if (rejected.length) notes.unshift(`Ignored ${describeRejections(rejected)}.`);
    if (cam?.ok) lab.setCamera(cam.value);
    else lab.frameIfOutOfView();
    if (notes.length) lab.notice.show(`Opened ${label}. ${notes.join(' ')}`);
    else lab.notice.clear();
  } else {
    lab.show(f.demo, { state: f.state, push: true, camera: cam?.ok ? cam.value : undefined, notice: notes.join(' ') || undefined });
  }
  lab.live.announce(`Opened ${label}`);
  return true;
}

/** Reads a picked or dropped file and restores it; returns what to tell the user. */
export async function importStateFile(lab: LabCore, file: File): Promise<string> {
  const r = await readFileText(file);
  if (lab.isDisposed) return '';
  if (!r.ok) {
    lab.notice.show(`Could not open ${clip(file.name, 60)}: ${r.reason}.`);
    return '';
  }
  return importStateText(lab, r.text, file.name) ? `Opened ${clip(file.name, 60)}.` : '';
}

/**
 * The lab page's "Share & export" buttons over `lab`: links to `pages()`, files saved and
 * opened; `say` shows the outcome in the panel.
 */
export function shareCallbacks(lab: LabCore, pages: () => LinkPages, say: (text: string) => void): ShareCallbacks {
  const open = (f: File) => void importStateFile(lab, f).then((t) => {
    if (t) say(t);
  });
  return {
    link: () => shareLink(lab, pages()),
    embedCode: () => embedCode(lab, pages()),
    exportPng: () => void exportPng(lab).then(say),
    exportJson: () => say(exportJson(lab)),
    importFile: open,
    pickFile: () => pickFile(open),
    extraExports: () => (hasTracedImage(lab)
      ? [{ action: 'export-traced-png', text: 'Save traced image (PNG)', title: 'Save the ray-traced image (640 × 480) as a PNG file', run: () => void import('./traced-image-api').then((t) => t.exportTracedPng(lab)).then(say, () => say('The traced image could not be saved (a network problem?).')) }]
      : []),
  };
}
