/**
 * The camera without a mouse: keys on the focused view (see src/shell/stage/camera-keys.ts)
 * and the toolbar's camera buttons both run a {@link CameraCommand} here — one orbit, pan or
 * zoom step of the scene's camera (src/scene/camera-moves.ts), or a fit — and the live region
 * says what happened. The view becomes focusable (Tab reaches it) and is named after the demo,
 * with the keys in its name and the scene's sentence as its description.
 */
import { moveCamera } from '../../scene/camera-moves';
import type { SceneView } from '../../scene/view';
import { cameraCommand, cameraCommandText, cameraKeysText, type CameraCommand } from './camera-keys';
import type { LiveRegion } from '../dom/live-region';
import type { Stage } from './stage';

export interface CameraControlHost {
  readonly stage: Stage;
  readonly live: LiveRegion;
  /** The open demo's dimension and title, or null on the home page. */
  shown(): { dim: 2 | 3; title: string } | null;
  /** Frames everything (the Fit view button). */
  fit(): void;
}

export class CameraControl {
  constructor(private readonly host: CameraControlHost, describedBy: string, signal: AbortSignal) {
    host.stage.whenCreated((view) => this.attach(view, describedBy, signal));
  }

  /** Runs one command; false when nothing moved (a limit reached, no view, the home page). */
  run(c: CameraCommand): boolean {
    const shown = this.host.shown();
    const view = this.host.stage.view;
    if (!shown || !view) return false;
    // The 2D view looks straight down: its "orbit" is a pan.
    const cmd: CameraCommand = c.kind === 'orbit' && shown.dim === 2 ? { ...c, kind: 'pan' } : c;
    let moved = true;
    if (cmd.kind === 'fit') this.host.fit();
    else moved = moveCamera(view.camera, view.controls, cmd);
    this.host.live.announce(moved ? cameraCommandText(cmd) : 'The view is at its limit');
    return moved;
  }

  /** Names the view after the demo shown (its dimension and the camera keys). */
  label(): void {
    const view = this.host.stage.view;
    const shown = this.host.shown();
    if (!view || !shown) return;
    view.canvas.setAttribute('aria-label', `${shown.title}: the ${shown.dim}D view (${cameraKeysText(shown.dim)})`);
  }

  private attach(view: SceneView, describedBy: string, signal: AbortSignal): void {
    const canvas = view.canvas;
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-describedby', describedBy);
    this.label();
    canvas.addEventListener('keydown', (e) => {
      const shown = this.host.shown();
      const c = shown ? cameraCommand(e, shown.dim) : null;
      if (!c) return;
      e.preventDefault();
      this.run(c);
    }, { signal });
  }
}
