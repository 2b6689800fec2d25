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

/** One lab's actions: the table, with what a mode overrides. */
export class ActionTable {
  private readonly overrides = new Map<ActionName, (host: ActionHost) => void>();

  constructor(private readonly host: ActionHost) {}

  /** Runs `name` if it can run now; false when it cannot. */
  run(name: ActionName): boolean {
    const a = ACTIONS[name];
    if (!a.enabled(this.host) && !this.overrides.has(name)) return false;
    (this.overrides.get(name) ?? a.run)(this.host);
    return true;
  }

  /** The action a shortcut runs, or null. */
  forShortcut(shortcut: string): ActionName | null {
    for (const a of Object.values(ACTIONS)) if (a.keys.includes(shortcut)) return a.name;
    return null;
  }

  /** Runs `run` instead of the action `name` (until the returned function is called). */
  override(name: ActionName, run: (host: ActionHost) => void): () => void {
    this.overrides.set(name, run);
    return () => void this.overrides.delete(name);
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
