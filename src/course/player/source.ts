/**
 * Where the player's course comes from, read from its URL: `#course=<URI-encoded JSON>` (a
 * course in the link itself), `?src=<path>` (a course file on the same site), or, with neither
 * (as an LMS launches a package), course.json beside the page. A `src` on another origin, or
 * not http(s), is refused: the course file is data, and it comes from where the page is.
 */
import { COURSE_LIMITS } from '../format';

/** The course file's text and where it came from, or why it could not be had. */
export type CourseSource =
  | { readonly kind: 'ok'; readonly text: string; readonly from: string }
  | { readonly kind: 'error'; readonly message: string };

/** The URL parts read (a Location, or a test's stand-in). */
export interface PageUrl {
  readonly href: string;
  readonly hash: string;
  readonly search: string;
}

/** The course file's URL for `?src=` (or the default), or an error message. */
function courseFileUrl(page: PageUrl): { url: string } | { error: string } {
  const src = new URLSearchParams(page.search).get('src');
  let url: URL;
  try {
    url = new URL(src ?? 'course.json', page.href);
  } catch {
    return { error: 'the course address (src=) is not a valid URL' };
  }
  const here = new URL(page.href);
  if ((url.protocol !== 'http:' && url.protocol !== 'https:') || url.origin !== here.origin) {
    return { error: 'the course file (src=) must be on the same site as this page' };
  }
  return { url: url.href };
}

/** Reads the course's text from the link or fetches the file (at most COURSE_LIMITS.fileChars). Never rejects. */
export async function loadCourseSource(page: PageUrl, fetchFn: typeof fetch): Promise<CourseSource> {
  const hash = new URLSearchParams(page.hash.replace(/^#/, ''));
  const inline = hash.get('course');
  if (inline !== null) {
    if (inline.length > COURSE_LIMITS.fileChars) return { kind: 'error', message: 'the course in the link is too large' };
    return { kind: 'ok', text: inline, from: 'the link' };
  }
  const where = courseFileUrl(page);
  if ('error' in where) return { kind: 'error', message: where.error };
  try {
    const res = await fetchFn(where.url, { credentials: 'same-origin' });
    if (!res.ok) return { kind: 'error', message: `the course file could not be loaded (HTTP ${res.status})` };
    // A server that answers every path with its home page (a single-page app's fallback) gives HTML.
    if ((res.headers.get('content-type') ?? '').includes('text/html')) {
      return { kind: 'error', message: 'the course address gives a web page, not a course file (is the path right?)' };
    }
    const length = Number(res.headers.get('content-length'));
    if (Number.isFinite(length) && length > COURSE_LIMITS.fileChars * 4) return { kind: 'error', message: 'the course file is too large' };
    const text = await res.text();
    return { kind: 'ok', text, from: new URL(where.url).pathname.split('/').pop() || 'course.json' };
  } catch {
    return { kind: 'error', message: 'the course file could not be loaded (no connection?)' };
  }
}
