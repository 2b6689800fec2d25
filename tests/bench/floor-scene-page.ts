/**
 * The browser bench's scene floor, in the page (browser-cpu.ts bundles this file with esbuild
 * and serves it as a bare page): the lab's own 3D view (SceneView, src/scene) showing a demo's
 * drawables from the lab's camera, in a box of the lab's canvas size and place, and a panel of
 * N text nodes and K number fields. Each pointermove on the view rewrites those N texts and K
 * fields and asks the view for a frame — and nothing else: no math, no reconcile, no lab. It is
 * what a drag frame of that demo costs on this machine at the least.
 */
import { Vector3 } from 'three';
import { drawableBounds } from '../../src/scene/camera/bounds';
import type { Drawable } from '../../src/scene/drawables';
import { SceneView } from '../../src/scene/view';

/** What the floor copies from the lab: the picture, the camera, the canvas box, the numbers written per move. */
export interface FloorSetup {
  readonly drawables: readonly Drawable[];
  readonly dim: 2 | 3;
  readonly camera: { readonly position: readonly number[]; readonly target: readonly number[]; readonly up: readonly number[] };
  readonly canvas: { readonly x: number; readonly y: number; readonly width: number; readonly height: number };
  readonly texts: number;
  readonly fields: number;
}

/** The length unit the lab gives these drawables (the rule of the lab's stage: 1 for scenes of a few units, scaled otherwise). */
function unitOf(drawables: readonly Drawable[]): number {
  const box = drawableBounds(drawables);
  if (box.isEmpty()) return 1;
  const r = Math.max(box.max.length(), box.min.length(), box.max.distanceTo(box.min) / 2);
  if (!Number.isFinite(r) || (r >= 2.5 && r <= 9)) return 1;
  return r < 2.5 ? Math.max(0.3, r / 2.5) : r / 9;
}

/** Builds the floor page from `s` (once); resolves after its first frame. */
async function setup(s: FloorSetup): Promise<void> {
  document.body.style.cssText = 'margin:0;font:14px sans-serif';
  const pad = document.createElement('div');
  pad.id = 'pad';
  pad.style.cssText = `position:absolute;left:${s.canvas.x}px;top:${s.canvas.y}px;width:${s.canvas.width}px;height:${s.canvas.height}px;touch-action:none`;
  const panel = document.createElement('div');
  panel.id = 'panel';
  // Beside the view when there is room (a desktop), else below it (a phone), as in the lab.
  const right = s.canvas.x + s.canvas.width;
  panel.style.cssText = innerWidth - right >= 240
    ? `position:absolute;left:${right + 16}px;top:${s.canvas.y}px;width:${innerWidth - right - 32}px`
    : `position:absolute;left:8px;top:${s.canvas.y + s.canvas.height + 8}px;width:${innerWidth - 16}px`;
  panel.innerHTML = Array.from({ length: s.texts }, (_, i) => `<span>${i}.00</span> `).join('')
    + Array.from({ length: s.fields }, () => '<input type="number" value="1">').join('');
  document.body.append(pad, panel);
  const view = new SceneView(pad);
  // The pointer goes to the pad, not the view's orbit controls.
  view.canvas.style.pointerEvents = 'none';
  view.setMode(s.dim, { handedness: 'right', up: 'y' });
  view.setUnit(unitOf(s.drawables));
  view.sync(s.drawables);
  const [p, t, u] = [s.camera.position, s.camera.target, s.camera.up];
  view.controls.target.set(t[0], t[1], t[2]);
  view.camera.position.set(p[0], p[1], p[2]);
  view.camera.up.set(u[0], u[1], u[2]);
  const dist = view.camera.position.distanceTo(new Vector3(t[0], t[1], t[2]));
  view.camera.near = Math.max(dist / 500, 0.005);
  view.camera.far = dist * 20 + view.ctx.lineExtent * 4;
  view.camera.updateProjectionMatrix();
  view.controls.update();
  const nodes = [...panel.querySelectorAll('span')].map((x) => x.firstChild as Text);
  const inputs = [...panel.querySelectorAll('input')];
  pad.addEventListener('pointerdown', (e) => pad.setPointerCapture(e.pointerId));
  pad.addEventListener('pointermove', (e) => {
    const x = e.clientX / 100;
    for (let i = 0; i < nodes.length; i++) nodes[i].data = (x * (i + 1)).toFixed(2);
    for (let i = 0; i < inputs.length; i++) inputs[i].value = (x + i).toFixed(3);
    view.requestRender();
  });
  view.requestRender();
  await view.idle();
}

(window as unknown as { __floorScene: { setup: typeof setup } }).__floorScene = { setup };
