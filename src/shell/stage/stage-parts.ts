/**
 * The stage's parts of a lab: the scene itself (drawn from each snapshot), and what loads just
 * after the first frame — the toolbar with its help, the camera keys and buttons, and an embed's
 * activation (a figure in a course page leaves the page's scrolling alone until it is used).
 */
import type { LabCore } from '../lab/lab-types';
import type { Part } from '../lab/parts';
import type { Snapshot } from '../lab/snapshot';
import type { CameraView } from '../links/parse-link';
import type { CameraControl } from './camera-control';
import type { HandleControl } from './handle-control';
import type { Stage } from './stage';

/** The scene as a part: each snapshot's drawables, framed (with the handles) when the picture is new. */
export function scenePart(stage: Stage, handles: HandleControl): Part {
  return {
    show: (s: Snapshot) => stage.sync(s.drawables, s.fit ? handles.points(s) : false),
    close: () => stage.view?.clear(),
  };
}

/** What the late stage parts need besides the lab. */
export interface StagePartsHost {
  readonly lab: LabCore;
  /** The stage element (the toolbar goes at `toolbarPlace` in it), and the root the activation watches. */
  readonly stageElement: HTMLElement;
  readonly toolbarPlace: ChildNode;
  readonly root: HTMLElement;
  /** The id of the scene's description (the canvas is described by it). */
  readonly describedBy: string;
  readonly activateOnClick: boolean;
  /** The camera as the framing of the demo last opened left it (null before one opened). */
  framedCamera(): CameraView | null;
  /** Whether a press at this client position grabs a handle. */
  handleAt(x: number, y: number): boolean;
  readonly signal: AbortSignal;
}

/** Loads the toolbar, the camera control and the activation just after the first frame. */
export function loadStageParts(h: StagePartsHost): void {
  const { lab } = h;
  void lab.parts.later('camera keys', () => import('./camera-control').then(({ CameraControl }) => new CameraControl(lab, h.describedBy, h.signal)));
  void lab.parts.later('toolbar', () => import('./toolbar').then(({ Toolbar }) => {
    const t = new Toolbar(h.stageElement, {
      run: (a) => lab.run(a),
      setWorld: (w) => lab.view.setWorld(w),
      stage: lab.stage,
      camera: (c) => void lab.parts.get<CameraControl>('camera keys')?.run(c),
    });
    h.toolbarPlace.replaceWith(t.element, t.help);
    // The labels keep clear of the toolbar now; a phone's toolbar row may cover the top of the
    // picture: framed again if so, unless the camera was moved or set (a link's camera).
    lab.stage.cover(t.occluders);
    const framed = h.framedCamera();
    if (framed && sameCamera(framed, lab.view.getCamera())) lab.view.frameIfOutOfView();
    return t;
  }));
  void lab.parts.later('activation', () => import('./activation').then(({ Activation }) => {
    const a = new Activation(h.root, h.stageElement, h.activateOnClick, { handleAt: h.handleAt }, h.signal);
    lab.stage.cover([a.doneButton]);
    lab.stage.whenCreated((view) => a.attach(view));
    return a;
  }));
}

/** Whether two cameras are the same (position and orbit target). */
function sameCamera(a: CameraView, b: CameraView | null): boolean {
  return !!b && a.position.every((x, i) => x === b.position[i]) && a.target.every((x, i) => x === b.target[i]);
}
