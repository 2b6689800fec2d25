/**
 * The camera without a mouse: keys on the focused view (see src/shell/stage/camera-keys.ts)
 * and the toolbar's camera buttons both run a {@link CameraCommand} here — one orbit, pan or
 * zoom step of the scene's camera (src/scene/camera/camera-moves.ts), or a fit — and the live region
 * says what happened. The view becomes focusable (Tab reaches it) and is named after the demo,
 * with the keys in its name and the scene's sentence as its description.
 */
import { moveCamera } from '../../scene/camera/camera-moves';
import type { SceneView } from '../../scene/view';
import type { LabCore } from '../lab/lab-types';
import type { Part } from '../lab/parts';
import { cameraCommand, cameraCommandText, cameraKeysText, type CameraCommand } from './camera-keys';

/** What the camera control sees of the open demo. */
type Shown = { readonly dim: 2 | 3; readonly title: string };

export class CameraControl implements Part {
  constructor(private readonly lab: LabCore, describedBy: string, signal: AbortSignal) {
    lab.stage.whenCreated((view) => this.attach(view, describedBy, signal));
  }

  /** Names the view after the demo shown. */
  show(): void {
    this.label();
  }

  /** Runs one command; false when nothing moved (a limit reached, no view, the home page). */
  run(c: CameraCommand): boolean {
    const shown = this.shown();
    const view = this.lab.stage.view;
    if (!shown || !view) return false;
    // The 2D view looks straight down: its "orbit" is a pan.
    const cmd: CameraCommand = c.kind === 'orbit' && shown.dim === 2 ? { ...c, kind: 'pan' } : c;
    let moved = true;
    if (cmd.kind === 'fit') this.lab.run('fit');
    else moved = moveCamera(view.camera, view.controls, cmd);
    this.lab.live.announce(moved ? cameraCommandText(cmd) : 'The view is at its limit');
    return moved;
  }

  private shown(): Shown | null {
    const demo = this.lab.currentDemo;
    return demo && { dim: demo.dim, title: demo.title };
  }

  /** Names the view after the demo shown (its dimension and the camera keys). */
  private label(): void {
    const view = this.lab.stage.view;
    const shown = this.shown();
    if (!view || !shown) return;
    const label = `${shown.title}: the ${shown.dim}D view (${cameraKeysText(shown.dim)})`;
    if (view.canvas.getAttribute('aria-label') !== label) view.canvas.setAttribute('aria-label', label);
  }

  private attach(view: SceneView, describedBy: string, signal: AbortSignal): void {
    const canvas = view.canvas;
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-describedby', describedBy);
    this.label();
    canvas.addEventListener('keydown', (e) => {
      const shown = this.shown();
      const c = shown ? cameraCommand(e, shown.dim) : null;
      if (!c) return;
      e.preventDefault();
      this.run(c);
    }, { signal });
  }
}
