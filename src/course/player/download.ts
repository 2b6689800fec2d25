/**
 * "Download for your LMS": the course as a zip, made in the browser from the site it is served
 * from — the player's files (course-files.json lists them), the course file, the manifest —
 * exactly as the CLI makes it from the package's dist/.
 */
import type { Course } from '../format';
import { FORMAT_NAMES, type PackFormat } from '../package/manifests';
import { readSiteList, SITE_LIST_FILE } from '../package/site-files';
import { zipCourse } from '../package/zip';
import { el } from '../../util/el';

/** Fetches the site's player files relative to `base` and zips them with the course. */
async function packInBrowser(course: Course, courseJson: string, format: PackFormat, base: string, fetchFn: typeof fetch): Promise<Uint8Array> {
  const listRes = await fetchFn(new URL(SITE_LIST_FILE, base).href);
  const list = listRes.ok ? readSiteList(await listRes.json()) : null;
  if (!list) throw new Error(`the site has no readable ${SITE_LIST_FILE} (is this the built site?)`);
  const files = new Map<string, Uint8Array>();
  await Promise.all(list.files.map(async (path) => {
    const res = await fetchFn(new URL(path, base).href);
    if (!res.ok) throw new Error(`${path} could not be loaded (HTTP ${res.status})`);
    files.set(path, new Uint8Array(await res.arrayBuffer()));
  }));
  const ordered = new Map(list.files.map((p) => [p, files.get(p)!] as const));
  return zipCourse(course, courseJson, ordered, format);
}

/** The summary's "Download for your LMS" controls: a format choice and a button that saves the zip. */
export function downloadControls(course: Course, courseJson: string): HTMLElement {
  const select = el('select', { id: 'vgc-format' });
  for (const [value, name] of Object.entries(FORMAT_NAMES)) select.append(el('option', { value, text: name }));
  const button = el('button', { type: 'button', class: 'vgc-download', text: 'Download for your LMS' });
  const status = el('span', { class: 'vgc-download-status', role: 'status' });
  button.addEventListener('click', async () => {
    const format = select.value as PackFormat;
    button.disabled = true;
    status.textContent = 'Packing…';
    try {
      const bytes = await packInBrowser(course, courseJson, format, document.baseURI, fetch.bind(window));
      const url = URL.createObjectURL(new Blob([bytes as BlobPart], { type: 'application/zip' }));
      const a = el('a', { href: url, download: `${course.id}-${format}.zip` });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 60_000);
      status.textContent = `Saved ${course.id}-${format}.zip (${(bytes.length / 1e6).toFixed(1)} MB): import it in your LMS as a ${FORMAT_NAMES[format]} package.`;
    } catch (e) {
      status.textContent = `Could not pack the course: ${e instanceof Error ? e.message : String(e)}`;
    } finally {
      button.disabled = false;
    }
  });
  return el('div', { class: 'vgc-pack' }, [
    el('h2', { text: 'Use this course in your LMS' }),
    el('p', { text: 'Moodle, Canvas, Blackboard, Brightspace and others import the course as a package; its gradebook then records each student\'s score and status.' }),
    el('p', { class: 'vgc-pack-row' }, [el('label', { for: 'vgc-format', text: 'Format ' }), select, ' ', button]),
    status,
  ]);
}
