/**
 * The camera's keys, while the scene itself has the keyboard focus (Tab to the view, or click
 * it): arrow keys orbit (3D; pan in 2D, where the view looks straight down), Shift + arrows pan,
 * + / − zoom, 0 or F frames everything (Fit view). They never clash with the handles' nudging
 * (a handle's own button has the focus then) nor with undo / redo (Ctrl / ⌘ + Z / Y).
 */
import type { CameraStep } from '../../scene/camera/camera-moves';

/** What a key does to the view: one camera step, a fit, or nothing. */
export type CameraCommand = CameraStep | { readonly kind: 'fit' };

/** The key scheme in words, for the help box and the view's accessible name. */
export function cameraKeysText(dim: 2 | 3): string {
  return dim === 3
    ? 'arrow keys orbit, Shift + arrow keys pan, + and − zoom, 0 or F fits the view'
    : 'arrow keys pan, + and − zoom, 0 or F fits the view';
}

const ARROWS: Readonly<Record<string, readonly [-1 | 0 | 1, -1 | 0 | 1]>> = {
  ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1],
};

/** The command of a key press in a view of dimension `dim`, or null when the key is not the camera's. */
export function cameraCommand(e: Pick<KeyboardEvent, 'key' | 'shiftKey' | 'ctrlKey' | 'metaKey' | 'altKey'>, dim: 2 | 3): CameraCommand | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  const arrow = ARROWS[e.key];
  if (arrow) return { kind: dim === 3 && !e.shiftKey ? 'orbit' : 'pan', dx: arrow[0], dy: arrow[1] };
  if (e.key === '+' || e.key === '=') return { kind: 'zoom', steps: 1 };
  if (e.key === '-' || e.key === '_' || e.key === '−') return { kind: 'zoom', steps: -1 };
  if (e.key === '0' || e.key === 'f' || e.key === 'F' || e.key === 'Home') return { kind: 'fit' };
  return null;
}

/** What a camera command did, in words for the live region ("Orbited left", "Zoomed in"). */
export function cameraCommandText(c: CameraCommand): string {
  if (c.kind === 'fit') return 'View framed to fit everything';
  if (c.kind === 'zoom') return c.steps > 0 ? 'Zoomed in' : 'Zoomed out';
  const dir = c.dx < 0 ? 'left' : c.dx > 0 ? 'right' : c.dy > 0 ? 'up' : 'down';
  return `${c.kind === 'orbit' ? 'Orbited' : 'Panned'} ${dir}`;
}
