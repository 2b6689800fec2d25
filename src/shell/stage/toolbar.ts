/**
 * The scene's toolbar (fit view, drag constraint, snapping, undo / redo, world options, camera
 * buttons) and the short help text that documents the drag and keyboard scheme.
 *
 * Where the stage is narrow (a phone, a small embed) the toolbar keeps to one row: the less used
 * tools — snap, undo / redo, the world's handedness and up axis — move into a "⋯" menu (CSS
 * container query on the stage; the same elements either way). The camera buttons (orbit, zoom:
 * the camera keys for touch screens and screen readers) show on coarse pointers and in that
 * menu. The drag tools and the help
 * show only while the demo has a handle to drag; the help can be folded away, and the choice
 * is remembered (localStorage, where the page allows it).
 */
import type { DragMode } from '../../scene/drag';
import type { WorldOptions } from '../../scene/world';
import type { CameraCommand } from './camera-keys';
import { el, uid } from '../dom/dom';
import type { Part } from '../lab/parts';
import type { Snapshot } from '../lab/snapshot';

/** What the toolbar acts on: the lab's actions and world, the stage's drag settings, the camera. */
export interface ToolbarHost {
  run(action: 'fit' | 'undo' | 'redo'): boolean;
  setWorld(w: Partial<WorldOptions>): WorldOptions;
  readonly stage: { readonly drag: { mode: DragMode; snap: number } };
  /** A camera button (orbit / pan / zoom) was pressed. */
  camera(c: CameraCommand): void;
}

/** The camera buttons (touch screens, screen readers: the camera keys as buttons); labels per dimension in {@link Toolbar.setDim}. */
const CAMERA: readonly { id: string; text: string; dx?: -1 | 0 | 1; dy?: -1 | 0 | 1; zoom?: number }[] = [
  { id: 'left', text: '←', dx: -1, dy: 0 },
  { id: 'right', text: '→', dx: 1, dy: 0 },
  { id: 'up', text: '↑', dx: 0, dy: 1 },
  { id: 'down', text: '↓', dx: 0, dy: -1 },
  { id: 'in', text: '+', zoom: 1 },
  { id: 'out', text: '−', zoom: -1 },
];

const MODES: readonly { mode: DragMode; label: string; title: string; only3d?: boolean }[] = [
  { mode: 'view', label: 'Free', title: 'Drag in the plane facing you' },
  { mode: 'ground', label: 'Flat', title: 'Drag in the horizontal plane (keeps the height; or hold Shift)', only3d: true },
  { mode: 'x', label: 'X', title: 'Drag along the x axis only (or hold X while dragging)' },
  { mode: 'y', label: 'Y', title: 'Drag along the y axis only (or hold Y while dragging)' },
  { mode: 'z', label: 'Z', title: 'Drag along the z axis only (or hold Z while dragging)', only3d: true },
];

const SNAPS = [0, 0.1, 0.25, 0.5, 1];

/** The localStorage key of the help box's folded state. */
export const HELP_FOLDED_KEY = 'vector-geometry-lab:help-folded';

function readFolded(): boolean {
  try {
    return localStorage.getItem(HELP_FOLDED_KEY) === '1';
  } catch {
    return false; // storage refused (a sandboxed frame, privacy settings)
  }
}

function writeFolded(folded: boolean): void {
  try {
    if (folded) localStorage.setItem(HELP_FOLDED_KEY, '1');
    else localStorage.removeItem(HELP_FOLDED_KEY);
  } catch {
    /* not remembered, still folded */
  }
}

/** The toolbar and the help: a part of the lab that shows the demo's dimension, the world, undo / redo and whether it has handles. */
export class Toolbar implements Part {
  readonly element: HTMLElement;
  readonly help: HTMLElement;
  private readonly modeButtons: HTMLButtonElement[] = [];
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly worldGroup: HTMLElement;
  private readonly dragGroup: HTMLElement;
  private readonly handed: HTMLSelectElement;
  private readonly up: HTMLSelectElement;
  private readonly moreButton: HTMLButtonElement;
  private readonly more: HTMLElement;
  private readonly helpToggle: HTMLButtonElement;
  private readonly helpBody: HTMLElement;
  private readonly cameraButtons: HTMLButtonElement[] = [];
  private hasHandles = true;
  private dim: 2 | 3 | null = null;

  /**
   * Builds the toolbar and the help for the stage `host`; the caller puts {@link element} and
   * {@link help} on it, in their place among its children.
   */
  constructor(host: HTMLElement, private readonly lab: ToolbarHost) {
    const drag = lab.stage.drag;
    const fit = el('button', { type: 'button', class: 'vgl-tool', title: 'Frame everything in the view', text: 'Fit view', 'data-action': 'fit' });
    fit.addEventListener('click', () => void lab.run('fit'));
    const modes = el('div', { class: 'vgl-segmented', role: 'group', 'aria-label': 'Drag constraint' });
    for (const m of MODES) {
      const b = el('button', { type: 'button', class: 'vgl-tool', title: m.title, text: m.label, 'data-mode': m.mode, 'aria-pressed': 'false' });
      b.addEventListener('click', () => {
        drag.mode = m.mode;
        this.syncButtons();
      });
      this.modeButtons.push(b);
      modes.append(b);
    }
    const snap = el('select', { class: 'vgl-select', 'aria-label': 'Snap to grid', title: 'Snap dragged coordinates to a grid step' });
    for (const s of SNAPS) snap.append(el('option', { value: String(s), text: s === 0 ? 'Snap: off' : `Snap: ${s}` }));
    snap.addEventListener('change', () => {
      drag.snap = Number(snap.value);
    });
    this.undoButton = el('button', { type: 'button', class: 'vgl-tool', title: 'Undo (Ctrl+Z)', 'aria-label': 'Undo', text: '↶', 'data-action': 'undo' });
    this.redoButton = el('button', { type: 'button', class: 'vgl-tool', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', 'aria-label': 'Redo', text: '↷', 'data-action': 'redo' });
    this.undoButton.addEventListener('click', () => void lab.run('undo'));
    this.redoButton.addEventListener('click', () => void lab.run('redo'));
    this.handed = el('select', { class: 'vgl-select', 'aria-label': 'Handedness of the world', title: 'Show the world right- or left-handed' });
    this.handed.append(el('option', { value: 'right', text: 'Right-handed' }), el('option', { value: 'left', text: 'Left-handed' }));
    this.up = el('select', { class: 'vgl-select', 'aria-label': 'Up axis', title: 'Which math axis points up on screen' });
    this.up.append(el('option', { value: 'y', text: 'y up' }), el('option', { value: 'z', text: 'z up' }));
    this.handed.addEventListener('change', () => void lab.setWorld({ handedness: this.handed.value as WorldOptions['handedness'] }));
    this.up.addEventListener('change', () => void lab.setWorld({ up: this.up.value as WorldOptions['up'] }));
    this.worldGroup = el('div', { class: 'vgl-toolgroup', role: 'group', 'aria-label': 'World', 'data-group': 'world' }, [this.handed, this.up]);
    this.dragGroup = el('div', { class: 'vgl-toolgroup', 'data-group': 'drag' }, [el('span', { class: 'vgl-tool-label', text: 'Drag' }), modes]);

    // The camera as buttons: shown where the pointer is coarse (touch) and in the narrow stage's menu.
    const camera = el('div', { class: 'vgl-toolgroup', role: 'group', 'aria-label': 'Camera', 'data-group': 'camera' });
    for (const c of CAMERA) {
      const b = el('button', { type: 'button', class: 'vgl-tool vgl-camera-button', text: c.text, 'data-camera': c.id });
      b.addEventListener('click', () => lab.camera(c.zoom
        ? { kind: 'zoom', steps: c.zoom }
        : { kind: this.dim === 3 ? 'orbit' : 'pan', dx: c.dx ?? 0, dy: c.dy ?? 0 }));
      this.cameraButtons.push(b);
      camera.append(b);
    }

    // The less used tools: inline on a wide stage, in the "⋯" menu on a narrow one.
    const moreId = uid('vgl-more');
    this.more = el('div', { class: 'vgl-toolbar-more', id: moreId }, [
      el('div', { class: 'vgl-toolgroup', 'data-group': 'snap' }, [snap]),
      el('div', { class: 'vgl-toolgroup', 'data-group': 'history' }, [this.undoButton, this.redoButton]),
      this.worldGroup,
      camera,
    ]);
    this.moreButton = el('button', {
      type: 'button', class: 'vgl-tool vgl-more-button', text: '⋯', title: 'More tools: snap, undo / redo, world, camera',
      'aria-label': 'More tools', 'aria-expanded': 'false', 'aria-controls': moreId, 'data-action': 'more',
    });
    this.moreButton.addEventListener('click', () => this.setMenu(!this.more.classList.contains('vgl-open')));
    this.more.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        this.setMenu(false);
        this.moreButton.focus();
      }
    });
    host.addEventListener('pointerdown', (e) => {
      if (!this.element.contains(e.target as Node)) this.setMenu(false);
    }, { capture: true });

    // data-group: embeds hide some groups by CSS (snap and world; drag and history when read-only).
    this.element = el('div', { class: 'vgl-toolbar', role: 'toolbar', 'aria-label': 'View tools' }, [
      el('div', { class: 'vgl-toolgroup', 'data-group': 'fit' }, [fit]),
      this.dragGroup,
      el('div', { class: 'vgl-toolgroup vgl-more-group', 'data-group': 'more' }, [this.moreButton]),
      this.more,
    ]);

    const helpId = uid('vgl-help');
    this.helpToggle = el('button', { type: 'button', class: 'vgl-help-toggle', 'aria-controls': helpId, 'data-action': 'help' });
    this.helpToggle.addEventListener('click', () => this.setHelpFolded(!this.help.classList.contains('vgl-folded'), true));
    this.helpBody = el('div', { class: 'vgl-help-body', id: helpId });
    this.help = el('div', { class: 'vgl-help' }, [this.helpToggle, this.helpBody]);
    this.setHelpFolded(readFolded(), false);
    this.syncButtons();
    this.labelCamera();
    this.setUndo(false, false);
    this.setDim(3);
  }

  /** Shows where the lab stands: the demo's dimension, the world, undo / redo, whether there are handles. */
  show(s: Snapshot): void {
    if (s.demo.dim !== this.dim) this.setDim(s.demo.dim);
    this.setWorld(s.world);
    this.setUndo(s.canUndo, s.canRedo);
    this.setHandles(s.handles.length > 0);
  }

  private setDim(dim: 2 | 3): void {
    this.dim = dim;
    const drag = this.lab.stage.drag;
    if (dim === 2 && (drag.mode === 'ground' || drag.mode === 'z')) drag.mode = 'view';
    this.modeButtons.forEach((b, i) => (b.hidden = dim === 2 && !!MODES[i].only3d));
    this.worldGroup.hidden = dim === 2;
    this.syncButtons();
    this.labelCamera();
    this.helpBody.replaceChildren(
      ...(dim === 3
        ? [
          line('Drag a handle', 'moves it in the plane facing you'),
          line('Shift + drag', 'horizontal (keeps its height)'),
          line('Hold X / Y / Z + drag', 'along that axis only'),
          line('Drag the background', 'orbit · right-drag: pan · wheel: zoom'),
          line('Tab to a handle', 'arrow keys: x, y · Page Up / Down: z · Shift: ×10'),
          line('Tab to the view', 'arrow keys: orbit · Shift + arrows: pan · + / −: zoom · 0 or F: fit'),
          line('Ctrl+Z / Ctrl+Shift+Z', 'undo / redo · Esc cancels a drag'),
        ]
        : [
          line('Drag a handle', 'moves it in the plane'),
          line('Hold X / Y + drag', 'along that axis only'),
          line('Drag the background', 'pan · wheel: zoom'),
          line('Tab to a handle', 'arrow keys move it · Shift: ×10'),
          line('Tab to the view', 'arrow keys: pan · + / −: zoom · 0 or F: fit'),
          line('Ctrl+Z / Ctrl+Shift+Z', 'undo / redo · Esc cancels a drag'),
        ]),
    );
  }

  /** Whether the demo has a handle now: the drag tools and the help show only then. */
  private setHandles(any: boolean): void {
    if (any === this.hasHandles) return;
    this.hasHandles = any;
    this.dragGroup.hidden = !any;
    this.help.hidden = !any;
  }

  private setWorld(w: WorldOptions): void {
    if (this.handed.value !== w.handedness) this.handed.value = w.handedness;
    if (this.up.value !== w.up) this.up.value = w.up;
  }

  private setUndo(canUndo: boolean, canRedo: boolean): void {
    // Called on every update (each move of a drag): the buttons are written only when they change.
    if (this.undoButton.disabled === canUndo) this.undoButton.disabled = !canUndo;
    if (this.redoButton.disabled === canRedo) this.redoButton.disabled = !canRedo;
  }

  /** The parts of the stage the toolbar and the help cover (for the scene's label layout). */
  get occluders(): HTMLElement[] {
    return [...this.element.querySelectorAll<HTMLElement>(':scope > .vgl-toolgroup, :scope > .vgl-toolbar-more > .vgl-toolgroup'), this.help];
  }

  private setMenu(open: boolean): void {
    this.more.classList.toggle('vgl-open', open);
    this.moreButton.setAttribute('aria-expanded', String(open));
  }

  private setHelpFolded(folded: boolean, remember: boolean): void {
    this.help.classList.toggle('vgl-folded', folded);
    this.helpBody.hidden = folded;
    this.helpToggle.textContent = folded ? '? Help' : 'Hide help';
    this.helpToggle.title = folded ? 'Show how to drag, orbit and use the keyboard' : 'Fold the help away';
    this.helpToggle.setAttribute('aria-expanded', String(!folded));
    if (remember) writeFolded(folded);
  }

  /** The camera buttons orbit in 3D and pan in 2D; their names say which. */
  private labelCamera(): void {
    CAMERA.forEach((c, i) => {
      const label = c.zoom ? (c.zoom > 0 ? 'Zoom in' : 'Zoom out') : `${this.dim === 3 ? 'Orbit' : 'Pan'} ${c.id}`;
      this.cameraButtons[i].setAttribute('aria-label', label);
      this.cameraButtons[i].title = c.zoom ? `${label} (+ / − with the view focused)` : `${label} (arrow keys with the view focused)`;
    });
  }

  private syncButtons(): void {
    const mode = this.lab.stage.drag.mode;
    this.modeButtons.forEach((b, i) => b.setAttribute('aria-pressed', String(MODES[i].mode === mode)));
  }
}

function line(keys: string, what: string): HTMLElement {
  return el('div', {}, [el('kbd', { text: keys }), document.createTextNode(` ${what}`)]);
}
