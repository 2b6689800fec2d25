/**
 * A construction from outside, in any of the forms the lab takes — the JSON of the format (as
 * text or parsed), or a share link's code (link-codec.ts) — checked before anything is
 * evaluated, and its problems in one line for a notice. Never throws; nothing in the input runs.
 */
import { parseConstruction, type ConstructionError, type ParsedConstruction } from '../../construct';
import { LINK_VERSION, decodeConstruction } from './link-codec';

function invalid(message: string): ParsedConstruction {
  return { kind: 'invalid', errors: [{ path: '', message, text: message }] };
}

function kindOf(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  return typeof v === 'object' ? 'an object of another kind' : `a ${typeof v}`;
}

/**
 * Reads a construction: JSON text (it starts with "{"), a link's code (it starts with the format
 * letter, "1…"), or a plain object of the format. Everything else is `invalid`, with the reason.
 */
export function readConstructionInput(input: unknown): ParsedConstruction {
  if (typeof input === 'string') {
    const text = input.trim();
    if (text === '') return invalid('the construction is empty');
    if (text.startsWith('{')) return parseConstruction(text);
    if (text.startsWith(LINK_VERSION)) return decodeConstruction(text);
    return invalid(`expected a construction (its JSON, or a link's code), got text starting “${text.slice(0, 12)}”`);
  }
  if (input !== null && typeof input === 'object' && !Array.isArray(input)) {
    const proto = Object.getPrototypeOf(input);
    if (proto === Object.prototype || proto === null) return parseConstruction(input);
  }
  return invalid(`expected a construction (its JSON, or a link's code), got ${kindOf(input)}`);
}

/** The problems in one line, the first `max` of them ("objects[2] “n”: unknown op “crosss”; …, and 3 more"). */
export function problemsText(errors: readonly ConstructionError[], max = 3): string {
  const shown = errors.slice(0, max).map((e) => e.text);
  const rest = errors.length - shown.length;
  return `${shown.join('; ')}${rest > 0 ? `; and ${rest} more` : ''}`;
}
