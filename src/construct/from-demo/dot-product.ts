// The dot-product demo (SPEC topic 5) as a construction: u • v, |u|, |v| and the angle θ.
import { DEGREES, derived, free, type DemoConversion } from './types';

/** The dot-product demo as a construction. */
export const dotProduct: DemoConversion = {
  demoId: 'dot-product',
  defaults: { u: [3, 1, 0], v: [1, 2, 2] },
  readouts: { 'u•v': { id: 'uv' }, '|u|': { id: 'lu' }, '|v|': { id: 'lv' }, 'θ°': { id: 'θ', scale: DEGREES } },
  objects: (s) => [
    free('u', 'vector', s.u),
    free('v', 'vector', s.v, { color: 'input2' }),
    derived('uv', 'dot', ['u', 'v'], 'u • v'),
    derived('lu', 'length', ['u'], '|u|'),
    derived('lv', 'length', ['v'], '|v|'),
    derived('θ', 'angle', ['u', 'v'], 'θ'),
  ],
};
