/**
 * The ray tracer's part of the lab's API and of Share & export: reaching the
 * traced-image companion (src/features/tracer/traced-image-panel.ts) once it has loaded, its image as base64
 * for `vectorLab.tracedImage()`, picking a pixel as a click does, and saving the image as a PNG.
 * Loaded with `import()` when one of them is asked for (api.ts, share-actions.ts): a deep link does not
 * wait for it.
 */
import { IMAGE_HEIGHT, IMAGE_WIDTH, PICK } from '../../demos/lib/tracer-scene';
import { download, fileName } from '../../shell/links/files';
import type { PanelSection } from '../../shell/panel/panel-section';
import { bytesToBase64, isTracedImageSection, TRACER_PANEL, type TracedImageSection } from './traced-image';
import type { LabCore } from '../../shell/lab/lab-types';
import { hasTracedImage } from './traced-demo';

/** How long to wait for the panel's module to load (it is fetched the first time the demo opens). */
const LOAD_MS = 30_000;

/** The traced-image panel of the current demo, once loaded; rejects on a demo without one. */
export async function tracedSection(lab: Pick<LabCore, 'currentDemo' | 'section'>): Promise<TracedImageSection> {
  const end = performance.now() + LOAD_MS;
  for (;;) {
    if (!hasTracedImage(lab)) throw new Error(`vectorLab.tracedImage: the demo ${lab.currentDemo ? `“${lab.currentDemo.id}”` : '(none: the home page)'} has no traced image; open ray-tracer`);
    const s = lab.section(TRACER_PANEL);
    if (isTracedImageSection(s)) return s;
    if (performance.now() > end) throw new Error('vectorLab.tracedImage: the traced-image panel did not load');
    await new Promise((r) => setTimeout(r, 20));
  }
}

/** The section's image, complete, with its bytes in base64. */
export async function tracedImageBase64(s: TracedImageSection): Promise<{ width: number; height: number; data: string }> {
  const img = await s.image();
  return { width: img.width, height: img.height, data: bytesToBase64(img.data) };
}

/** Picks pixel (x, y) of the traced image as a click does; false when there is none or it is outside. */
export function pickTracedPixel(lab: Pick<LabCore, 'currentDemo' | 'live'> & { setState(partial: Record<string, unknown>): unknown }, x: number, y: number): boolean {
  if (!hasTracedImage(lab)) return false;
  if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= IMAGE_WIDTH || y >= IMAGE_HEIGHT) return false;
  lab.setState({ [PICK.x]: x, [PICK.y]: y });
  lab.live.announce(`Picked pixel (${x}, ${y})`);
  return true;
}

/** Saves the traced image as `<demo>-traced.png`; returns what to tell the user. */
export async function exportTracedPng(lab: LabCore): Promise<string> {
  try {
    const s = await tracedSection(lab);
    const blob = await s.png();
    if (!blob) return 'The browser could not encode the traced image.';
    const name = fileName(lab.currentDemo?.id ?? 'ray-tracer', '-traced.png');
    download(blob, name);
    return `Saved ${name}.`;
  } catch (e) {
    return `There is no traced image to save: ${e instanceof Error ? e.message.replace(/^vectorLab\.tracedImage: /, '') : String(e)}.`;
  }
}
