/**
 * Constructions for the Construct mode browser test (construct.test.ts; not a test file): a
 * 50-object one as a user builds it, hostile and malformed ones for links, files, attributes and
 * messages (each with the text its error must name), and small helpers.
 */
import { deflateSync } from 'fflate';
import { FIFTY_OBJECTS } from '../features/construct/fixture';

/** A construction of these objects (3D). */
export function construction(objects: readonly object[], extra: object = {}): Record<string, unknown> {
  return { version: 1, dimension: 3, objects, ...extra };
}

/** a × b. */
export function cross(a: readonly number[], b: readonly number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** The numbers of a TeX value ("\\langle 0, -13.8, 2 \\rangle" → [0, -13.8, 2]). */
export function texNumbers(tex: string): number[] {
  return [...tex.replace(/\\[a-z]+/gi, ' ').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
}

/** JSON as a link's code ("1" + base64url of its raw DEFLATE), whatever it holds: what a hostile link can carry. */
export function codeOf(json: unknown): string {
  const bytes = deflateSync(new TextEncoder().encode(JSON.stringify(json)), { level: 9 });
  return `1${Buffer.from(bytes).toString('base64url')}`;
}

/** The 50 objects of the share link's size claim (tests/features/construct/fixture.ts). */
export const FIFTY = construction(FIFTY_OBJECTS);

const MARKUP = '<img src=x onerror=window.__pwned=1>';

/** Hostile and malformed constructions, and what their errors must say. */
export const HOSTILE = {
  /** Lab links: the hash, and a text its notice must contain (the object named). */
  links: [
    [`#construct=${codeOf(construction([{ id: 'u', type: 'vector', value: [1, 0, 0] }, { id: 'n', op: 'cross', args: ['u', 'w'] }]))}`, 'objects[1].args[1] “n”: “w” is not an object of this construction'],
    [`#construct=${encodeURIComponent(JSON.stringify(construction([{ id: 'p', type: 'point', value: [0, 0, '<script>window.__pwned=1</script>'] }])))}`, 'objects[0].value “p”'],
    [`#construct=${codeOf(construction([{ id: 'a', type: 'point', value: [0, 0, 0] }, { id: 'b', op: 'length', args: ['a'] }, { id: 'c', op: 'sum', args: ['c', 'a'] }]))}`, '“c”'],
    ['#construct=1AAAA', 'The link’s construction could not be opened: the link'],
  ] as const,
  /** A file whose op is markup. */
  file: JSON.stringify(construction([{ id: 'n', op: MARKUP, args: [] }])),
  /** A valid construction whose label is markup: shown as text. */
  labelled: construction([{ id: 'u', type: 'vector', value: [1, 0, 0], label: MARKUP }]),
  /** For an attribute or a message: a wrong argument type, named. */
  wrongType: construction([{ id: 'P', type: 'point', value: [1, 2, 3] }, { id: 'π', type: 'plane', value: { normal: [0, 0, 1], d: 0 } }, { id: 'n', op: 'cross', args: ['P', 'π'] }]),
  wrongTypeText: 'objects[2].args[1] “n”: cross\'s b must be a point or a vector; “π” is a plane',
  markup: MARKUP,
};
