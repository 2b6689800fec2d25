/**
 * The lab page's Share & export over one lab (`LabCore`, its public API): the share link and the
 * embed code (parse-link.ts), the scene saved as a PNG and the state as a JSON file, such a
 * file opened (picked or dropped: lab-files.ts restores it). In Construct mode the links carry
 * the construction, and the JSON file is the construction's (a construction file picked or
 * dropped opens in Construct mode). Loaded with the share panel, after
 * the first frame (lab.ts): nobody shares before the picture is there.
 */
import { download, fileName, pickFile, readFileText } from '../../shell/links/files';
import type { ShareCallbacks } from '../../shell/links/share-panel';
import type { LabCore } from '../../shell/lab/lab-types';
import { formatLink, iframeSnippet, linkUrl } from '../../shell/links/format-link';
import { clip, type EmbedLayout } from '../../shell/links/parse-link';
import { importStateText, scenePng, stateFile } from '../../shell/links/lab-files';
import { hasTracedImage } from '../../features/tracer/traced-demo';
import { lazyConstruct } from '../lazy-construct';
import { constructionOf } from '../lab-queries';

/** Files dropped on the lab open like picked ones (lab.ts starts listening with the share panel). */
export { acceptDrops } from '../../shell/links/files';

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
  const state = lab.getState();
  if (!demo || !state) return null;
  // A construction links itself (construct=<code>): the same link opens it in the lab and in embed.html.
  const subject = demo.link?.(state);
  return formatLink({ demo: demo.id, state, world: lab.view.world, camera: lab.view.getCamera(), layout, task: lab.taskLink, subject });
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

/** Saves the scene as `<demo>.png`; returns what to tell the user. */
export async function exportPng(lab: LabCore): Promise<string> {
  const blob = await scenePng(lab);
  const demo = lab.currentDemo;
  if (!blob || !demo) return 'There is no picture to save (the 3D view is not available).';
  const name = fileName(demo.id, '.png');
  download(blob, name);
  return `Saved ${name}.`;
}

/** Saves the state as `<demo>-state.json` (a construction as `construction.json`); returns what to tell the user. */
export function exportJson(lab: LabCore): string {
  const construction = constructionOf(lab);
  if (construction) {
    download(new Blob([JSON.stringify(construction, null, 2) + '\n'], { type: 'application/json' }), 'construction.json');
    return 'Saved construction.json.';
  }
  const file = stateFile(lab);
  if (!file) return '';
  const name = fileName(file.demo, '-state.json');
  download(new Blob([JSON.stringify(file, null, 2) + '\n'], { type: 'application/json' }), name);
  return `Saved ${name}.`;
}

/** Reads a picked or dropped file and restores it; returns what to tell the user. */
export async function importStateFile(lab: LabCore, file: File): Promise<string> {
  const r = await readFileText(file);
  if (lab.isDisposed) return '';
  if (!r.ok) {
    lab.notice.show(`Could not open ${clip(file.name, 60)}: ${r.reason}.`);
    return '';
  }
  if (isConstructionText(r.text)) {
    const m = await lazyConstruct.load().catch(() => null);
    if (lab.isDisposed) return '';
    if (!m) {
      lab.notice.show('Construct mode could not be loaded (a network problem?). Reload the page to try again.');
      return '';
    }
    const opened = m.openConstruction(lab, r.text, { push: true, what: clip(file.name, 60) });
    return opened.ok ? `Opened ${clip(file.name, 60)}.` : '';
  }
  return importStateText(lab, r.text, file.name) ? `Opened ${clip(file.name, 60)}.` : '';
}

/** Whether a file's text is a construction (the JSON of src/construct: no state file's `format`, but `version` or `objects`). */
export function isConstructionText(text: string): boolean {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return false;
  }
  if (data === null || typeof data !== 'object' || Array.isArray(data)) return false;
  return !('format' in data) && ('objects' in data || 'version' in data);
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
    jsonWords: () => (lab.currentDemo?.link
      ? { save: 'Save construction (JSON)', open: 'Open construction…', saveTitle: 'Save the construction as a file you can open again later (or drop on the lab)' }
      : null),
    extraExports: () => (hasTracedImage(lab)
      ? [{ action: 'export-traced-png', text: 'Save traced image (PNG)', title: 'Save the ray-traced image (640 × 480) as a PNG file', run: () => void import('../../features/tracer/traced-image-api').then((t) => t.exportTracedPng(lab)).then(say, () => say('The traced image could not be saved (a network problem?).')) }]
      : []),
  };
}
