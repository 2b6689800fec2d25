/**
 * The scene's toolbar (fit view, drag constraint, snapping, undo / redo, world options) and the
 * short help text that documents the drag and keyboard scheme.
 */
import type { DragMode } from '../scene/drag';
import type { WorldOptions } from '../scene/world';
import { el } from './dom';

export interface ToolbarCallbacks {
  fit(): void;
  undo(): void;
  redo(): void;
  world(w: Partial<WorldOptions>): void;
  changed(): void;
}

const MODES: readonly { mode: DragMode; label: string; title: string; only3d?: boolean }[] = [
  { mode: 'view', label: 'Free', title: 'Drag in the plane facing you' },
  { mode: 'ground', label: 'Flat', title: 'Drag in the horizontal plane (keeps the height; or hold Shift)', only3d: true },
  { mode: 'x', label: 'X', title: 'Drag along the x axis only (or hold X while dragging)' },
  { mode: 'y', label: 'Y', title: 'Drag along the y axis only (or hold Y while dragging)' },
  { mode: 'z', label: 'Z', title: 'Drag along the z axis only (or hold Z while dragging)', only3d: true },
];

const SNAPS = [0, 0.1, 0.25, 0.5, 1];

export class Toolbar {
  readonly element: HTMLElement;
  readonly help: HTMLElement;
  mode: DragMode = 'view';
  snap = 0;
  private readonly modeButtons: HTMLButtonElement[] = [];
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly worldGroup: HTMLElement;
  private readonly handed: HTMLSelectElement;
  private readonly up: HTMLSelectElement;
  private dim: 2 | 3 = 3;

  constructor(host: HTMLElement, private readonly cb: ToolbarCallbacks) {
    const fit = el('button', { type: 'button', class: 'vgl-tool', title: 'Frame everything in the view', text: 'Fit view', 'data-action': 'fit' });
    fit.addEventListener('click', () => cb.fit());
    const modes = el('div', { class: 'vgl-segmented', role: 'group', 'aria-label': 'Drag constraint' });
    for (const m of MODES) {
      const b = el('button', { type: 'button', class: 'vgl-tool', title: m.title, text: m.label, 'data-mode': m.mode, 'aria-pressed': 'false' });
      b.addEventListener('click', () => {
        this.mode = m.mode;
        this.syncButtons();
        cb.changed();
      });
      this.modeButtons.push(b);
      modes.append(b);
    }
    const snap = el('select', { class: 'vgl-select', 'aria-label': 'Snap to grid', title: 'Snap dragged coordinates to a grid step' });
    for (const s of SNAPS) snap.append(el('option', { value: String(s), text: s === 0 ? 'Snap: off' : `Snap: ${s}` }));
    snap.addEventListener('change', () => {
      this.snap = Number(snap.value);
      cb.changed();
    });
    this.undoButton = el('button', { type: 'button', class: 'vgl-tool', title: 'Undo (Ctrl+Z)', 'aria-label': 'Undo', text: '↶', 'data-action': 'undo' });
    this.redoButton = el('button', { type: 'button', class: 'vgl-tool', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', 'aria-label': 'Redo', text: '↷', 'data-action': 'redo' });
    this.undoButton.addEventListener('click', () => cb.undo());
    this.redoButton.addEventListener('click', () => cb.redo());
    this.handed = el('select', { class: 'vgl-select', 'aria-label': 'Handedness of the world', title: 'Show the world right- or left-handed' });
    this.handed.append(el('option', { value: 'right', text: 'Right-handed' }), el('option', { value: 'left', text: 'Left-handed' }));
    this.up = el('select', { class: 'vgl-select', 'aria-label': 'Up axis', title: 'Which math axis points up on screen' });
    this.up.append(el('option', { value: 'y', text: 'y up' }), el('option', { value: 'z', text: 'z up' }));
    this.handed.addEventListener('change', () => cb.world({ handedness: this.handed.value as WorldOptions['handedness'] }));
    this.up.addEventListener('change', () => cb.world({ up: this.up.value as WorldOptions['up'] }));
    this.worldGroup = el('div', { class: 'vgl-toolgroup', role: 'group', 'aria-label': 'World', 'data-group': 'world' }, [this.handed, this.up]);
    // data-group: embeds hide some groups by CSS (snap and world; drag and history when read-only).
    this.element = el('div', { class: 'vgl-toolbar', role: 'toolbar', 'aria-label': 'View tools' }, [
      el('div', { class: 'vgl-toolgroup', 'data-group': 'fit' }, [fit]),
      el('div', { class: 'vgl-toolgroup', 'data-group': 'drag' }, [el('span', { class: 'vgl-tool-label', text: 'Drag' }), modes]),
      el('div', { class: 'vgl-toolgroup', 'data-group': 'snap' }, [snap]),
      el('div', { class: 'vgl-toolgroup', 'data-group': 'history' }, [this.undoButton, this.redoButton]),
      this.worldGroup,
    ]);
    this.help = el('div', { class: 'vgl-help' });
    host.append(this.element, this.help);
    this.syncButtons();
    this.setUndo(false, false);
  }

  setDim(dim: 2 | 3): void {
    this.dim = dim;
    if (dim === 2 && (this.mode === 'ground' || this.mode === 'z')) this.mode = 'view';
    this.modeButtons.forEach((b, i) => (b.hidden = dim === 2 && !!MODES[i].only3d));
    this.worldGroup.hidden = dim === 2;
    this.syncButtons();
    this.help.replaceChildren(
      ...(dim === 3
        ? [
          line('Drag a handle', 'moves it in the plane facing you'),
          line('Shift + drag', 'horizontal (keeps its height)'),
          line('Hold X / Y / Z + drag', 'along that axis only'),
          line('Drag the background', 'orbit · right-drag: pan · wheel: zoom'),
          line('Tab to a handle', 'arrow keys: x, y · Page Up / Down: z · Shift: ×10'),
          line('Ctrl+Z / Ctrl+Shift+Z', 'undo / redo · Esc cancels a drag'),
        ]
        : [
          line('Drag a handle', 'moves it in the plane'),
          line('Hold X / Y + drag', 'along that axis only'),
          line('Drag the background', 'pan · wheel: zoom'),
          line('Tab to a handle', 'arrow keys move it · Shift: ×10'),
          line('Ctrl+Z / Ctrl+Shift+Z', 'undo / redo · Esc cancels a drag'),
        ]),
    );
  }

  setWorld(w: WorldOptions): void {
    this.handed.value = w.handedness;
    this.up.value = w.up;
  }

  setUndo(canUndo: boolean, canRedo: boolean): void {
    this.undoButton.disabled = !canUndo;
    this.redoButton.disabled = !canRedo;
  }

  private syncButtons(): void {
    this.modeButtons.forEach((b, i) => b.setAttribute('aria-pressed', String(MODES[i].mode === this.mode)));
  }
}

function line(keys: string, what: string): HTMLElement {
  return el('div', {}, [el('kbd', { text: keys }), document.createTextNode(` ${what}`)]);
}
