/**
 * A construction in a share link: its JSON, deflated (fflate, raw DEFLATE at the highest
 * level) and written in base64url (A–Z a–z 0–9 - _, no padding), behind a one-letter format
 * version ("1"). Decoding never throws: a link that is not one, cut short, or that inflates
 * beyond {@link MAX_LINK_JSON} bytes (a zip bomb) is an `invalid` result with a clear message.
 * The inflation runs in small steps and stops as soon as the limit is passed, so a hostile link
 * costs neither the memory nor the time of its full expansion.
 */
import { Inflate, deflateSync } from 'fflate';
import { parseConstruction, serialize, type Construction, type ConstructionError, type ParsedConstruction } from '../../construct';

/** The format version letter every encoded construction starts with. */
export const LINK_VERSION = '1';
/** The longest encoded text decoded (longer is refused unread). */
export const MAX_LINK_TEXT = 200_000;
/** The most bytes of JSON a link may inflate to (parseConstruction then applies its own limits). */
export const MAX_LINK_JSON = 1_000_000;
/** Compressed bytes fed to the inflater per step: one step inflates to at most ~1032× that. */
const STEP = 256;

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const DECODE = new Int16Array(128).fill(-1);
for (let i = 0; i < ALPHABET.length; i++) DECODE[ALPHABET.charCodeAt(i)] = i;

function toBase64url(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i] << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const chars = Math.min(4, Math.ceil(((bytes.length - i) * 8) / 6));
    for (let k = 0; k < chars; k++) out += ALPHABET[(n >> (18 - 6 * k)) & 63];
  }
  return out;
}

/** The bytes of base64url text, or null when it has a character outside the alphabet or an impossible length. */
function fromBase64url(text: string): Uint8Array | null {
  if (text.length % 4 === 1) return null;
  const out = new Uint8Array(Math.floor((text.length * 6) / 8));
  let bits = 0, acc = 0, j = 0;
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    const v = code < 128 ? DECODE[code] : -1;
    if (v < 0) return null;
    acc = ((acc << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[j++] = (acc >> bits) & 0xff;
    }
  }
  return out;
}

/** The construction as link text ("1" + base64url of its deflated JSON). */
export function encodeConstruction(c: Construction): string {
  const json = new TextEncoder().encode(JSON.stringify(serialize(c)));
  return LINK_VERSION + toBase64url(deflateSync(json, { level: 9 }));
}

function invalid(message: string): ParsedConstruction {
  const error: ConstructionError = { path: '', message, text: message };
  return { kind: 'invalid', errors: [error] };
}

/** Inflates `data`, or says why not (corrupt, cut short, beyond `limit` bytes). */
function inflateLimited(data: Uint8Array, limit: number): { bytes: Uint8Array } | { message: string } {
  const chunks: Uint8Array[] = [];
  let size = 0, ended = false, over = false;
  const inflater = new Inflate((chunk, final) => {
    size += chunk.length;
    if (size > limit) over = true;
    else chunks.push(chunk);
    if (final) ended = true;
  });
  try {
    for (let i = 0; i < data.length && !over; i += STEP) inflater.push(data.subarray(i, i + STEP), i + STEP >= data.length);
  } catch (e) {
    const why = e instanceof Error ? e.message : 'unreadable';
    return { message: /EOF/.test(why) ? 'the link is cut short: its data ends too early' : `the link's data is damaged (${why})` };
  }
  if (over) return { message: `the link's construction is larger than ${limit / 1e6} MB once unpacked` };
  if (!ended) return { message: 'the link is cut short: its data ends too early' };
  const bytes = new Uint8Array(size);
  let at = 0;
  for (const ch of chunks) {
    bytes.set(ch, at);
    at += ch.length;
  }
  return { bytes };
}

/**
 * The construction of link text from {@link encodeConstruction}, checked like a file
 * (parseConstruction); anything else is `invalid` with the reason. Never throws.
 */
export function decodeConstruction(text: unknown): ParsedConstruction {
  if (typeof text !== 'string' || text.length === 0) return invalid('the link holds no construction');
  if (text.length > MAX_LINK_TEXT) return invalid(`the link's construction is ${text.length} characters long (the limit is ${MAX_LINK_TEXT})`);
  if (text[0] !== LINK_VERSION) return invalid(`the link's construction is in an unknown format (“${text.slice(0, 1)}”; this lab reads “${LINK_VERSION}”)`);
  const data = fromBase64url(text.slice(1));
  if (!data) return invalid('the link\'s construction is not base64url text: it was changed or cut when copied');
  const inflated = inflateLimited(data, MAX_LINK_JSON);
  if ('message' in inflated) return invalid(inflated.message);
  let json: string;
  try {
    json = new TextDecoder('utf-8', { fatal: true }).decode(inflated.bytes);
  } catch {
    return invalid('the link\'s data is not text');
  }
  const parsed = parseConstruction(json);
  return parsed.kind === 'ok' ? parsed : { kind: 'invalid', errors: parsed.errors };
}
