/**
 * Handles and drags: every active point / vector input of the open demo becomes a handle of the
 * scene's {@link HandleLayer} and a keyboard button ({@link HandleKeys}); a drag or a nudge
 * becomes an edit of the session (one undo entry per gesture), and the live region says the
 * new value. Inputs declared `planar` stay in z = 0 here too: a drag goes to the point of that
 * plane under the pointer, a nudge along z is ignored.
 */
import { Ray, Vector3 } from 'three';
import type { Vec } from '../../core/types';
import type { InputSpec } from '../../demos/types';
import { tidy } from '../../scene/drag';
import { HandleLayer, type HandleSpec } from '../../scene/handles';
import { colorHex } from '../../scene/palette';
import type { SceneView } from '../../scene/view';
import { formatTuple } from '../panel/format';
import { HandleKeys } from './handle-keys';
import { cancelIdle, onIdle } from '../dom/idle';
import type { LiveRegion } from '../dom/live-region';
import type { ToolbarSlot } from './toolbar-slot';
import type { DemoSession } from '../lab/session';
import { isActive, isPlanar } from '../lab/inputs';
import { handlePosition, valueForHandle, type MutableState } from '../lab/state';
import type { Stage } from './stage';

export interface HandleControlHost {
  readonly session: DemoSession;
  readonly stage: Stage;
  /** The drag mode and snap step the user picked. */
  readonly toolbar: Pick<ToolbarSlot, 'mode' | 'snap'>;
  readonly live: LiveRegion;
  /** No dragging, no nudging (an embed's `readonly`). */
  readonly readonly: boolean;
  /** A user edit of the session (then the lab redraws). */
  edit(values: MutableState, continuous: boolean): void;
  /** Ends the continuous edit (one undo entry). */
  commit(): void;
  /** Redraws after the state was put back (a cancelled drag). */
  refresh(): void;
  /** A drag began or ended (the embed activation re-applies its rules after it). */
  dragged?(phase: 'start' | 'end'): void;
  /** Inputs a task locks: they get no handle, so they cannot be dragged or nudged. */
  locked?(): ReadonlySet<string>;
}

export class HandleControl {
  private layer: HandleLayer | null = null;
  /** The pending idle relabelling of the keyboard buttons (during a drag), or 0. */
  private keysIdle = 0;
  readonly keys: HandleKeys;

  constructor(private readonly host: HandleControlHost, keysHost: HTMLElement) {
    this.keys = new HandleKeys(keysHost, {
      nudge: (name, axis, steps) => this.nudge(name, axis, steps),
      focus: (name) => this.layer?.focus(name),
    });
    if (!host.readonly) host.stage.whenCreated((view) => this.attach(view));
  }

  /** The handle layer (null without a view or when read-only). */
  get handles(): HandleLayer | null {
    return this.layer;
  }

  private attach(view: SceneView): void {
    const { session } = this.host;
    this.layer = new HandleLayer(view, {
      start: () => {
        session.beginGesture();
        this.host.dragged?.('start');
      },
      move: (name, p) => this.moveHandle(name, p),
      end: (name, cancelled) => {
        if (cancelled && session.cancelGesture()) {
          this.host.refresh();
          this.host.live.announce(`Drag of ${name} cancelled`);
        } else {
          this.host.commit();
          this.syncKeys();
          this.announce(name);
        }
        this.host.dragged?.('end');
      },
    }, { mode: () => this.host.toolbar.mode, snap: () => this.host.toolbar.snap });
  }

  /** The inputs that have a handle in the current state (points and vectors that are not inactive, nor locked by a task). */
  inputs(): InputSpec[] {
    const locked = this.host.locked?.();
    return this.pointInputs().filter((i) => !locked?.has(i.name));
  }

  /** The point and vector inputs that are not inactive in the current state. */
  private pointInputs(): InputSpec[] {
    const demo = this.host.session.current;
    const state = this.host.session.state;
    return demo ? demo.inputs.filter((i) => (i.kind === 'point' || i.kind === 'vector') && isActive(i, state)) : [];
  }

  /** The handles of the current state (what the layer shows). */
  specs(): HandleSpec[] {
    const { session } = this.host;
    const demo = session.current;
    if (!demo || this.host.readonly) return [];
    const specs: HandleSpec[] = [];
    for (const i of this.inputs()) {
      const p = handlePosition(demo, i, session.state);
      if (!p) continue;
      const color = i.kind === 'point' || i.kind === 'vector' ? i.color : undefined;
      const value = session.state[i.name];
      // A vector's drag label shows its value (v = ⟨…⟩), not its tip's position.
      const vector = i.kind === 'vector' && Array.isArray(value) ? (value as Vec) : undefined;
      specs.push({ name: i.name, position: p, color: colorHex(color, 'input'), title: `${i.name} — ${i.description}`, vector });
    }
    return specs;
  }

  /** The handles' positions, for framing (none when read-only). */
  points(): Vector3[] {
    return this.specs().map((s) => new Vector3(s.position[0], s.position[1], s.position[2] ?? 0));
  }

  /** Shows the handles of the current state, in the scene and as keyboard buttons; returns how many there are. */
  sync(): number {
    const demo = this.host.session.current;
    const specs = this.specs();
    this.layer?.set(specs);
    // The keyboard buttons' texts (read by screen readers, not seen) follow a drag in idle time
    // and at its end: rewriting them on every move costs more than the move's picture.
    if (this.host.session.inGesture) this.scheduleKeys();
    else this.syncKeys();
    return specs.length;
  }

  /** The keyboard buttons of the handles, relabelled with their positions. */
  private syncKeys(): void {
    if (this.keysIdle) cancelIdle(this.keysIdle);
    this.keysIdle = 0;
    const demo = this.host.session.current;
    const state = this.host.session.state;
    this.keys.set(!demo || this.host.readonly ? [] : this.inputs().map((i) => ({
      name: i.name, description: i.description, position: handlePosition(demo, i, state),
    })), demo?.dim ?? 3);
  }

  private scheduleKeys(): void {
    if (!this.keysIdle) this.keysIdle = onIdle(() => {
      this.keysIdle = 0;
      this.syncKeys();
    });
  }

  /**
   * Every handle's screen position (CSS pixels, relative to the viewport), then where the points
   * a task locks are drawn (`locked: true`: they have no handle).
   */
  screenPositions(): { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] {
    const out: { name: string; x: number; y: number; visible: boolean; locked?: boolean }[] = this.layer?.screenPositions() ?? [];
    const locked = this.host.locked?.();
    const demo = this.host.session.current;
    const view = this.host.stage.view;
    if (!locked?.size || !demo || !view) return out;
    for (const i of this.pointInputs()) {
      if (!locked.has(i.name)) continue;
      const p = handlePosition(demo, i, this.host.session.state);
      if (!p) continue;
      const c = view.toClient(new Vector3(p[0], p[1], p[2] ?? 0));
      out.push({ name: i.name, x: c.x, y: c.y, visible: c.visible, locked: true });
    }
    return out;
  }

  private moveHandle(name: string, p: Vector3): void {
    const { session } = this.host;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    let target: Vec = [p.x, p.y, p.z];
    if (isPlanar(demo, input, session.state)) target = this.ontoGround(p);
    this.host.edit({ [name]: valueForHandle(demo, input, session.state, target, tidy) }, true);
  }

  /**
   * The point of the plane z = 0 that is seen where `p` is (through the eye), so a planar
   * handle stays under the pointer; `p` with z = 0 when that plane is seen edge-on.
   */
  private ontoGround(p: Vector3): Vec {
    if (p.z === 0) return [p.x, p.y, 0];
    const view = this.host.stage.view;
    if (view) {
      const screen = view.toClient(p);
      const ray = view.rayFromClient(screen.x, screen.y, new Ray());
      const dz = ray.direction.z;
      if (Math.abs(dz) > 1e-3) {
        const t = -ray.origin.z / dz;
        if (t > 0 && Number.isFinite(t)) {
          const q = ray.at(t, new Vector3());
          return [q.x, q.y, 0];
        }
      }
    }
    return [p.x, p.y, 0];
  }

  private nudge(name: string, axis: 0 | 1 | 2, steps: number): void {
    const { session } = this.host;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input || axis >= demo.dim) return;
    if (axis === 2 && isPlanar(demo, input, session.state)) {
      this.host.live.announce(`${name} stays in the plane z = 0`);
      return;
    }
    const v = session.state[name];
    if (!Array.isArray(v)) return;
    const step = this.host.toolbar.snap > 0 ? this.host.toolbar.snap : 0.1;
    const next = [...v];
    next[axis] = tidy(next[axis] + steps * step);
    this.host.edit({ [name]: next }, false);
    this.announce(name);
  }

  /** Says the value of `name` (and a vector's tip) in the live region. */
  announce(name: string): void {
    const { session } = this.host;
    const demo = session.current;
    const input = demo?.inputs.find((i) => i.name === name);
    if (!demo || !input) return;
    const v = session.state[name];
    const pos = handlePosition(demo, input, session.state);
    const what = Array.isArray(v) ? formatTuple(v) : String(v);
    const tip = input.kind === 'vector' && pos ? `, tip at ${formatTuple(pos)}` : '';
    this.host.live.announce(`${name} (${input.description}) = ${what}${tip}`);
  }

  /** Removes the handles from the scene and their listeners. */
  dispose(): void {
    if (this.keysIdle) cancelIdle(this.keysIdle);
    this.keysIdle = 0;
    this.layer?.dispose();
    this.layer = null;
  }
}
