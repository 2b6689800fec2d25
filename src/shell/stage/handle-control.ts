/**
 * Handles and drags: every point / vector input the snapshot says has a handle becomes a handle
 * of the scene's {@link HandleLayer} and a keyboard button ({@link HandleKeys}); a drag or a nudge
 * becomes an edit of the lab (one undo entry per gesture), and the live region says the new
 * value. A handle is dragged in the plane z = 0 when its input is `planar` (the layer keeps it
 * under the pointer there); a nudge along z is then refused. A part of the lab: it shows each
 * snapshot's handles.
 */
import { Vector3 } from 'three';
import type { Vec } from '../../core/types';
import type { InputSpec } from '../../demos/types';
import { tidy } from '../../scene/drag';
import { HandleLayer, type HandleSpec } from '../../scene/handles';
import { colorHex } from '../../scene/palette';
import type { SceneView } from '../../scene/view';
import { cancelIdle, onIdle } from '../dom/idle';
import type { LabCore } from '../lab/lab-types';
import { isActive, isPlanar } from '../state/inputs';
import type { Part } from '../lab/parts';
import type { Snapshot } from '../lab/snapshot';
import { handlePosition, valueForHandle } from '../state/state';
import { formatTuple } from '../panel/format';
import { HandleKeys } from './handle-keys';

export class HandleControl implements Part {
  private layer: HandleLayer | null = null;
  /** The pending idle relabelling of the keyboard buttons (during a drag), or 0. */
  private keysIdle = 0;
  readonly keys: HandleKeys;

  constructor(private readonly lab: LabCore, keysHost: HTMLElement) {
    this.keys = new HandleKeys(keysHost, {
      nudge: (name, axis, steps) => this.nudge(name, axis, steps),
      focus: (name) => this.layer?.focus(name),
    });
    if (!lab.options.readonly) lab.stage.whenCreated((view) => this.attach(view));
  }

  /** The handle layer (null without a view or when read-only). */
  get handles(): HandleLayer | null {
    return this.layer;
  }

  /** Shows the snapshot's handles, in the scene and as keyboard buttons. */
  show(s: Snapshot): void {
    this.layer?.set(this.specs(s));
    // The keyboard buttons' texts (read by screen readers, not seen) follow a drag in idle time
    // and at its end: rewriting them on every move costs more than the move's picture.
    if (s.gesture) this.scheduleKeys();
    else this.syncKeys();
  }

  /** The home page: no handles. */
  close(): void {
    this.layer?.set([]);
    this.syncKeys();
  }

  /** The handles' positions of a snapshot, for framing. */
  points(s: Snapshot): Vector3[] {
    return this.specs(s).map((h) => new Vector3(h.position[0], h.position[1], h.position[2] ?? 0));
  }

  /**
   * Every handle's screen position (CSS pixels, relative to the viewport), then where the points
   * a task locks are drawn (`locked: true`: they have no handle).
   */
  screenPositions(): { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] {
    const out: { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] = this.layer?.screenPositions() ?? [];
    const s = this.lab.snapshot;
    const view = this.lab.stage.view;
    if (!s?.locked.size || !view) return out;
    for (const i of s.demo.inputs) {
      if (!s.locked.has(i.name) || (i.kind !== 'point' && i.kind !== 'vector') || !isActive(i, s.state)) continue;
      const p = handlePosition(s.demo, i, s.state);
      if (!p) continue;
      const c = view.toClient(new Vector3(p[0], p[1], p[2] ?? 0));
      out.push({ name: i.name, x: c.x, y: c.y, visible: c.visible, locked: true });
    }
    return out;
  }

  /** Says the value of `name` (and a vector's tip) in the live region. */
  announce(name: string): void {
    const { session } = this.lab;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    const v = session.state[name];
    const pos = handlePosition(demo, input, session.state);
    const what = Array.isArray(v) ? formatTuple(v) : String(v);
    const tip = input.kind === 'vector' && pos ? `, tip at ${formatTuple(pos)}` : '';
    this.lab.live.announce(`${name} (${input.description}) = ${what}${tip}`);
  }

  /** Removes the handles from the scene and their listeners. */
  dispose(): void {
    if (this.keysIdle) cancelIdle(this.keysIdle);
    this.keysIdle = 0;
    this.layer?.dispose();
    this.layer = null;
  }

  private attach(view: SceneView): void {
    const { session } = this.lab;
    this.layer = new HandleLayer(view, {
      start: () => session.beginGesture(),
      move: (name, p) => this.moveHandle(name, p),
      end: (name, cancelled) => {
        if (cancelled && session.cancelGesture()) {
          this.lab.refresh();
          this.lab.live.announce(`Drag of ${name} cancelled`);
        } else {
          this.lab.commit();
          this.syncKeys();
          this.announce(name);
        }
      },
    }, { mode: () => this.lab.stage.drag.mode, snap: () => this.lab.stage.drag.snap });
    const s = this.lab.snapshot;
    if (s) this.show(s);
  }

  /** The handles of a snapshot (what the layer shows). */
  private specs(s: Snapshot): HandleSpec[] {
    const specs: HandleSpec[] = [];
    for (const i of s.handles) {
      const p = handlePosition(s.demo, i, s.state);
      if (!p) continue;
      const color = i.kind === 'point' || i.kind === 'vector' ? i.color : undefined;
      const value = s.state[i.name];
      // A vector's drag label shows its value (v = ⟨…⟩), not its tip's position.
      const vector = i.kind === 'vector' && Array.isArray(value) ? (value as Vec) : undefined;
      specs.push({
        name: i.name, position: p, color: colorHex(color, 'input'), title: `${i.name} — ${i.description}`, vector,
        planar: isPlanar(s.demo, i, s.state),
      });
    }
    return specs;
  }

  /** The keyboard buttons of the handles, relabelled with their positions. */
  private syncKeys(): void {
    if (this.keysIdle) cancelIdle(this.keysIdle);
    this.keysIdle = 0;
    const s = this.lab.snapshot;
    const inputs: readonly InputSpec[] = s?.handles ?? [];
    this.keys.set(s ? inputs.map((i) => ({ name: i.name, description: i.description, position: handlePosition(s.demo, i, s.state) })) : [], s?.demo.dim ?? 3);
  }

  private scheduleKeys(): void {
    if (!this.keysIdle) this.keysIdle = onIdle(() => {
      this.keysIdle = 0;
      this.syncKeys();
    });
  }

  private moveHandle(name: string, p: Vector3): void {
    const { session } = this.lab;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    this.lab.edit({ [name]: valueForHandle(demo, input, session.state, [p.x, p.y, p.z], tidy) }, true);
  }

  private nudge(name: string, axis: 0 | 1 | 2, steps: number): void {
    const { session } = this.lab;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input || axis >= demo.dim) return;
    if (axis === 2 && isPlanar(demo, input, session.state)) {
      this.lab.live.announce(`${name} stays in the plane z = 0`);
      return;
    }
    const v = session.state[name];
    if (!Array.isArray(v)) return;
    const step = this.lab.stage.drag.snap > 0 ? this.lab.stage.drag.snap : 0.1;
    const next = [...v];
    next[axis] = tidy(next[axis] + steps * step);
    this.lab.edit({ [name]: next }, false);
    this.announce(name);
  }
}
