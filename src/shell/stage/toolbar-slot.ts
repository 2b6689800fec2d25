/**
 * The scene's toolbar and help (toolbar.ts) are not needed to draw a demo's first frame, so they load
 * just after it (the first-frame budget: see src/shell/lab/module-source.ts).
 * Until then this stand-in keeps what the lab tells the toolbar (the dimension, the world, the
 * undo state, whether there are handles) and hands it over when the toolbar arrives; the drag
 * mode and the snap step are the toolbar's defaults (free drag, no snap) until the user picks
 * others. A comment node keeps the toolbar's place among the stage's children, so the Tab order
 * is the same as when it was built at once.
 */
import type { DragMode } from '../../scene/drag';
import type { WorldOptions } from '../../scene/world';
import type { Toolbar, ToolbarCallbacks } from './toolbar';

export class ToolbarSlot {
  private real: Toolbar | null = null;
  private dim: 2 | 3 | null = null;
  private world: WorldOptions | null = null;
  private undo: readonly [boolean, boolean] = [false, false];
  private handles: boolean | null = null;
  private readonly anchor = document.createComment('vgl-toolbar');
  private loading: Promise<Toolbar | null> | null = null;

  constructor(private readonly host: HTMLElement, private readonly callbacks: ToolbarCallbacks) {
    host.append(this.anchor);
  }

  /**
   * Loads the toolbar (once) and puts it in its place; resolves with it, or with null when its
   * chunk could not be loaded (the lab works on without its buttons: keys and drags still do).
   */
  load(): Promise<Toolbar | null> {
    this.loading ??= import('./toolbar').then(({ Toolbar }) => {
      const t = new Toolbar(this.host, this.callbacks);
      this.anchor.replaceWith(t.element, t.help);
      if (this.dim !== null) t.setDim(this.dim);
      if (this.world) t.setWorld(this.world);
      t.setUndo(...this.undo);
      if (this.handles !== null) t.setHandles(this.handles);
      this.real = t;
      return t;
    }, (e: unknown) => {
      console.error('Vector Geometry Lab: the toolbar could not be loaded', e);
      return null;
    });
    return this.loading;
  }

  /** The drag constraint picked in the toolbar ('view': free, in the plane facing the viewer). */
  get mode(): DragMode {
    return this.real?.mode ?? 'view';
  }

  /** The grid step drags snap to (0: none). */
  get snap(): number {
    return this.real?.snap ?? 0;
  }

  setDim(dim: 2 | 3): void {
    this.dim = dim;
    this.real?.setDim(dim);
  }

  setWorld(w: WorldOptions): void {
    this.world = w;
    this.real?.setWorld(w);
  }

  setUndo(canUndo: boolean, canRedo: boolean): void {
    this.undo = [canUndo, canRedo];
    this.real?.setUndo(canUndo, canRedo);
  }

  setHandles(any: boolean): void {
    this.handles = any;
    this.real?.setHandles(any);
  }

  /** What the toolbar and the help cover (none before they are there). */
  get occluders(): HTMLElement[] {
    return this.real?.occluders ?? [];
  }
}
