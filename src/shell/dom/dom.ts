/** The DOM builder (src/util/el.ts), here for the shell's files. */
export { el } from '../../util/el';

let counter = 0;
/** A unique id for aria-* references (unique per page, across every mounted lab). */
export function uid(prefix: string): string {
  counter++;
  return `${prefix}-${counter}`;
}

/**
 * Runs `f` once the next frame has been drawn (a task after the next animation frame): code
 * and typesetting that can wait for the picture (KaTeX, lil-gui) start loading only then.
 */
export function afterNextFrame(f: () => void): void {
  requestAnimationFrame(() => setTimeout(f, 0));
}
