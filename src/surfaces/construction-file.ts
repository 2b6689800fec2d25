/**
 * `<vector-lab construction-src="figure.json">`: the construction file read as text (with fetch,
 * http(s) or file addresses only, at most the format's 500,000 characters), never run — the
 * lab reads it as any construction from outside. What went wrong is a sentence for the notice.
 */
import { clip } from '../shell/links/parse-link';

/** The longest construction file read (characters: the format's own limit). */
export const CONSTRUCTION_FILE_LIMIT = 500_000;

/** The text of the file at `src` (relative to `base`), or why it could not be read. */
export async function readConstructionFile(src: string, base: string): Promise<{ text: string } | { problem: string }> {
  try {
    const url = new URL(src, base);
    if (url.protocol !== 'https:' && url.protocol !== 'http:' && url.protocol !== 'file:') throw new Error(`a ${url.protocol} address is not read`);
    const response = await fetch(url, { credentials: 'same-origin' });
    if (!response.ok) throw new Error(`the server answered ${response.status}`);
    const text = await response.text();
    if (text.length > CONSTRUCTION_FILE_LIMIT) throw new Error(`it is ${text.length} characters long (the limit is ${CONSTRUCTION_FILE_LIMIT})`);
    return { text };
  } catch (e) {
    return { problem: `The construction file “${clip(src, 80)}” could not be read: ${clip(e instanceof Error ? e.message : String(e), 120)}.` };
  }
}
