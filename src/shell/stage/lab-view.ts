/**
 * How one lab's picture is seen: the world's display options (right- / left-handed, y / z up:
 * the math does not change), the camera (saved and restored, as links carry it) and the framing
 * (Fit view; a state set from outside that left the view is framed again).
 */
import type { WorldOptions } from '../../scene/world';
import type { Snapshot } from '../lab/snapshot';
import type { CameraView } from '../links/parse-link';
import type { Vector3 } from 'three';
import type { Stage } from './stage';

/** What the view needs of its lab. */
export interface ViewHost {
  readonly stage: Stage;
  readonly handles: { points(s: Snapshot): Vector3[] };
  readonly snapshot: Snapshot | null;
  /** Shows the same state again (the world changed). */
  refresh(): void;
  /** The world is part of the lab page's address. */
  readonly address: { write(mode: 'push' | 'replace'): void };
}

export class LabView {
  constructor(private readonly lab: ViewHost) {}

  get world(): WorldOptions {
    return this.lab.stage.world;
  }

  /** Shows the world right- / left-handed and y- / z-up; the picture is framed again. */
  setWorld(w: Partial<WorldOptions>): WorldOptions {
    const { stage, snapshot: s } = this.lab;
    if (stage.setWorld(w, s ? { dim: s.demo.dim, drawables: s.drawables, points: this.lab.handles.points(s) } : null)) {
      this.lab.refresh();
      this.lab.address.write('replace');
    }
    return stage.world;
  }

  /** Frames every drawable and handle (the Fit view button). */
  fit(): void {
    const s = this.lab.snapshot;
    if (s) this.lab.stage.fit(s.drawables, this.lab.handles.points(s));
  }

  /**
   * After a state set from outside (setState, postMessage, a state file): when the picture no
   * longer fits the canvas, frame it again, from the same direction. The user's own drags and
   * fields never move the camera.
   */
  frameIfOutOfView(): void {
    const s = this.lab.snapshot;
    if (!s) return;
    const points = this.lab.handles.points(s);
    if (!this.lab.stage.contentInView(s.drawables, points)) this.lab.stage.fit(s.drawables, points);
  }

  /** The camera: position and orbit target (display coordinates), or null without a demo or a view. */
  getCamera(): CameraView | null {
    return this.lab.snapshot ? this.lab.stage.getCamera() : null;
  }

  /** Puts the camera at a saved view (validated; false when refused or without a view). */
  setCamera(camera: unknown): boolean {
    return !!this.lab.snapshot && this.lab.stage.setCamera(camera);
  }
}
