/**
 * What the lab shows after an update, in one object: the demo, its state and everything computed
 * from it, and where the lab stands (a drag going on, undo / redo, the task's locks, the world).
 * The lab publishes one per update ({@link Parts.publish}); every part reads what it shows from
 * it — the scene, the handles, the panel, the toolbar, the task bar, the address bar, the change
 * listeners — instead of being called one by one.
 */
import type { DemoDefinition, DemoState, FormulaView, InputSpec, Readout } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';
import type { WorldOptions } from '../../scene/world';

export interface Snapshot {
  readonly demo: DemoDefinition<any>;
  /** The live state: read it, never change it (edits go through the lab). */
  readonly state: DemoState;
  /** What the demo's `compute` returned (undefined when it threw). */
  readonly result: unknown;
  /** The demo's drawables, and what its companions add. */
  readonly drawables: readonly Drawable[];
  readonly formula: FormulaView | null;
  readonly readouts: Readonly<Record<string, Readout>>;
  /** The error to show in the panel (the demo threw, its code could not load), or null. */
  readonly error: string | null;
  /** A continuous edit is going on (a drag, a slider): what is out of sight may wait for its end. */
  readonly gesture: boolean;
  /** A new picture (a demo opened, a preset, Reset): frame it. */
  readonly fit: boolean;
  /** The state did not change (a companion asked for a new round): no change event, no address written. */
  readonly quiet: boolean;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** The inputs a task keeps fixed (no handle, no field; the session refuses edits of them). */
  readonly locked: ReadonlySet<string>;
  /** The point and vector inputs that have a handle now (active, not locked; none when read-only). */
  readonly handles: readonly InputSpec[];
  readonly world: WorldOptions;
}
