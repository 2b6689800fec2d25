/**
 * The list of the built site's files the course player needs (course.html and everything it
 * loads), which the site build writes to dist/course-files.json (vite.config.ts,
 * courseFileList) and the CLI and the player's download button zip: its name, its shape, and
 * the check of a list read back.
 */

/** The list file's name in the built site. */
export const SITE_LIST_FILE = 'course-files.json';

/** The list file's content. */
export interface SiteFileList {
  readonly format: 'vector-geometry-lab-course-files';
  readonly version: 1;
  readonly files: readonly string[];
}

/** A relative path of plain names: no "..", no leading "/", no backslash. */
const SAFE_PATH = /^(?!.*(?:^|\/)\.\.?(?:\/|$))[A-Za-z0-9_][A-Za-z0-9._-]*(?:\/[A-Za-z0-9_][A-Za-z0-9._-]*)*$/;

/** True for a relative path that stays inside the package (see SAFE_PATH). */
export function isSafePath(path: string): boolean {
  return path.length <= 200 && SAFE_PATH.test(path);
}

/** Reads a list file's JSON (from the build, or fetched); null unless every path is a safe relative path. */
export function readSiteList(v: unknown): SiteFileList | null {
  if (typeof v !== 'object' || v === null) return null;
  const d = v as Record<string, unknown>;
  if (d.format !== 'vector-geometry-lab-course-files' || d.version !== 1 || !Array.isArray(d.files)) return null;
  if (d.files.length > 2000 || !d.files.every((f) => typeof f === 'string' && isSafePath(f))) return null;
  return { format: 'vector-geometry-lab-course-files', version: 1, files: d.files as string[] };
}
