/**
 * The lab's commands in one table: what the toolbar's buttons, the panel's buttons and the
 * keyboard shortcuts run, each by name — undo, redo, fit, preset, reset. A button or a key names
 * the action; the table says whether it can run now and runs it. A mode that works differently
 * (a construction has its own history) replaces an action's `run` with {@link ActionTable.override}.
 */

/** The names of the lab's actions. */
export type ActionName = 'undo' | 'redo' | 'fit' | 'preset' | 'reset';

/** What the actions act on (the lab). */
export interface ActionHost {
  readonly session: { readonly current: { readonly preset?: unknown } | null; readonly canUndo: boolean; readonly canRedo: boolean };
  readonly options: { readonly readonly: boolean };
  undo(): boolean;
  redo(): boolean;
  readonly view: { fit(): void };
  readonly edits: { preset(): void; reset(): void };
}

/** One command. */
export interface LabAction {
  readonly name: ActionName;
  /** What it does, for a button's title. */
  readonly label: string;
  /** Keyboard shortcuts: `mod` is Ctrl (⌘ on a Mac), then `shift+`, then the key. */
  readonly keys: readonly string[];
  /** Whether it can run now. */
  enabled(host: ActionHost): boolean;
  run(host: ActionHost): void;
}

const editable = (h: ActionHost) => !!h.session.current && !h.options.readonly;

/** The lab's actions. */
export const ACTIONS: Readonly<Record<ActionName, LabAction>> = {
  undo: { name: 'undo', label: 'Undo (Ctrl+Z)', keys: ['mod+z'], enabled: (h) => editable(h) && h.session.canUndo, run: (h) => void h.undo() },
  redo: { name: 'redo', label: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', keys: ['mod+shift+z', 'mod+y'], enabled: (h) => editable(h) && h.session.canRedo, run: (h) => void h.redo() },
  fit: { name: 'fit', label: 'Frame everything in the view', keys: [], enabled: (h) => !!h.session.current, run: (h) => h.view.fit() },
  preset: { name: 'preset', label: 'Load the notes\' worked example', keys: [], enabled: (h) => editable(h) && !!h.session.current?.preset, run: (h) => h.edits.preset() },
  reset: { name: 'reset', label: 'Back to the defaults', keys: [], enabled: editable, run: (h) => h.edits.reset() },
};

/** A key press as a shortcut (`mod+shift+z`), or null when it has no Ctrl / ⌘ (or has Alt). */
export function shortcutOf(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'>): string | null {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return null;
  return `mod+${e.shiftKey ? 'shift+' : ''}${e.key.toLowerCase()}`;
}

/** What a mode runs instead of an action, and (optionally) when it can run. */
interface Override {
  readonly run: (host: ActionHost) => void;
  readonly enabled?: () => boolean;
}

/** One lab's actions: the table, with what a mode overrides. */
export class ActionTable {
  private readonly overrides = new Map<ActionName, Override>();

  constructor(private readonly host: ActionHost) {}

  /** Runs `name` if it can run now; false when it cannot. */
  run(name: ActionName): boolean {
    const o = this.overrides.get(name);
    if (o) {
      if (o.enabled && !o.enabled()) return false;
      o.run(this.host);
      return true;
    }
    const a = ACTIONS[name];
    if (!a.enabled(this.host)) return false;
    a.run(this.host);
    return true;
  }

  /** Whether `name` can run now as a mode overrides it; undefined when it is not overridden or says nothing. */
  overridden(name: ActionName): boolean | undefined {
    return this.overrides.get(name)?.enabled?.();
  }

  /** Whether a mode overrides `name` now. */
  isOverridden(name: ActionName): boolean {
    return this.overrides.has(name);
  }

  /** The action a shortcut runs, or null. */
  forShortcut(shortcut: string): ActionName | null {
    for (const a of Object.values(ACTIONS)) if (a.keys.includes(shortcut)) return a.name;
    return null;
  }

  /**
   * Runs `run` instead of the action `name` (until the returned function is called); `enabled`
   * says when it can run (the toolbar's buttons follow it), else it always can.
   */
  override(name: ActionName, run: (host: ActionHost) => void, enabled?: () => boolean): () => void {
    const o: Override = { run, enabled };
    this.overrides.set(name, o);
    return () => {
      if (this.overrides.get(name) === o) this.overrides.delete(name);
    };
  }

  /** Runs the actions of the shortcuts pressed on `target` (not while typing in a field). */
  listen(target: EventTarget, signal: AbortSignal): void {
    target.addEventListener('keydown', (ev) => {
      const e = ev as KeyboardEvent;
      if (e.defaultPrevented) return;
      const t = e.target as HTMLElement | null;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
      const shortcut = shortcutOf(e);
      const name = shortcut && this.forShortcut(shortcut);
      if (!name || !editable(this.host)) return;
      e.preventDefault();
      this.run(name);
    }, { signal });
  }
}
