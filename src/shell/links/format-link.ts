/**
 * Writing links: the hash of a lab or embed link for a demo in a state (the inverse of
 * parse-link.ts's parseLink), the page URL it opens and the iframe snippet a course author
 * pastes. Only Share & export (share-actions.ts) writes links, after the first frame; reading them is
 * parse-link.ts's job, which every page needs before it draws.
 */
import type { WorldOptions } from '../../scene/world';
import { taskHashPart, type CameraView, type EmbedLayout } from './parse-link';
import { formatHash } from './hash';

/** The link form of a camera: six numbers, 4 decimals (a tenth of a micro-unit is invisible). */
export function formatCamera(c: CameraView): string {
  const r = (x: number) => {
    const v = Math.round(x * 1e4) / 1e4;
    return String(v === 0 ? 0 : v);
  };
  return [...c.position, ...c.target].map(r).join(',');
}

/** What a link to a demo carries. */
export interface LinkSpec {
  readonly demo: string;
  readonly state: unknown;
  readonly world: WorldOptions;
  readonly camera?: CameraView | null;
  readonly layout?: Partial<EmbedLayout>;
  /** The task shown (its link form: a built-in id or a spec's JSON text), if any. */
  readonly task?: string | null;
  /** What stands for the demo and its state, for a demo that links itself (DemoDefinition.link). */
  readonly subject?: string;
}

/** The hash of a lab or embed link (default options are left out). */
export function formatLink(spec: LinkSpec): string {
  let h = formatHash(spec.demo, spec.state, spec.world, spec.subject);
  const l = spec.layout;
  if (l?.panel === false) h += '&panel=none';
  if (l?.controls === false) h += '&controls=none';
  if (l?.readonly === true) h += '&readonly';
  if (l?.preserveDrawingBuffer === true) h += '&preserve-drawing-buffer';
  if (spec.camera) h += `&camera=${formatCamera(spec.camera)}`;
  return h + taskHashPart(spec.task);
}

/** The page a link opens: `page` (a URL of the lab or embed page) without its hash, plus the hash. */
export function linkUrl(page: string, hash: string): string {
  const i = page.indexOf('#');
  return (i < 0 ? page : page.slice(0, i)) + hash;
}

/** Escapes text for an HTML attribute value in double or single quotes. */
export function escapeAttribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/'/g, '&#39;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/** The iframe snippet a course author pastes into a page. */
export function iframeSnippet(embedUrl: string, title: string): string {
  return `<iframe src="${escapeAttribute(embedUrl)}" title="${escapeAttribute(title)}" width="100%" height="480" `
    + `style="border: 0; max-width: 960px" loading="lazy" allow="clipboard-write"></iframe>`;
}
