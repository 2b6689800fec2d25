/**
 * One lab's state file and picture (`LabCore`, over its public API): the scene as a PNG, the
 * state as a state file (demo, state, world, camera), and restoring such a file's text — every
 * value validated like a link's, a bad file only a notice. What the instances of mount, the
 * <vector-lab> element and embed.html offer (toPNG, exportState, importState), and what the lab
 * page's Share & export (share-actions.ts) saves and opens.
 */
import type { WorldOptions } from '../../scene/world';
import { canvasToPng, makeStateFile, parseStateFile, type StateFile } from './files';
import type { LabCore } from '../lab/lab-types';
import { clip, parseCamera } from './parse-link';
import { defaultState, describeRejections, validatePartial } from '../state/state';

/** The scene as a PNG, exactly as drawn (labels included); null without a view. */
export async function scenePng(lab: LabCore): Promise<Blob | null> {
  const v = lab.stage.view;
  if (!v || !lab.currentDemo) return null;
  v.renderNow();
  return canvasToPng(v.canvas);
}

/** The state file of the current demo (demo id, state, world, camera), or null on the home page. */
export function stateFile(lab: LabCore): StateFile | null {
  const demo = lab.currentDemo;
  const state = lab.getState();
  if (!demo || !state) return null;
  return makeStateFile(demo.id, state, { ...lab.view.world }, lab.view.getCamera());
}

/**
 * Restores a state file's text: its demo, state, world and camera. Returns whether a state was
 * loaded (else the lab's notice says why).
 */
export function importStateText(lab: LabCore, text: string, name = 'the file'): boolean {
  const label = clip(name, 60);
  const parsed = parseStateFile(text);
  if (!parsed.ok) {
    lab.notice.show(`Could not open ${label}: ${parsed.reason}.`);
    return false;
  }
  const f = parsed.file;
  if (!lab.catalogue.all.some((d) => d.id === f.demo)) {
    lab.notice.show(`Could not open ${label}: it is for a demo called “${clip(f.demo, 60)}”, which does not exist.`);
    return false;
  }
  const current = lab.currentDemo;
  if (lab.options.readonly && current?.id !== f.demo) return false;
  const w = f.world as Partial<WorldOptions> | undefined;
  if (w && typeof w === 'object') lab.view.setWorld(w);
  const notes: string[] = [];
  const cam = f.camera === undefined ? null : parseCamera(f.camera);
  if (cam && !cam.ok) notes.push(`Ignored its camera (${cam.reason}).`);
  if (current?.id === f.demo) {
    // Like a link: the file's good values over the defaults (one undo entry).
    const { values, rejected, clamped } = validatePartial(current, f.state);
    lab.edit({ ...defaultState(current), ...values }, false);
    if (clamped.length) notes.unshift(`Clamped ${describeRejections(clamped, 'value')}.`);
    if (rejected.length) notes.unshift(`Ignored ${describeRejections(rejected)}.`);
    if (cam?.ok) lab.view.setCamera(cam.value);
    else lab.view.frameIfOutOfView();
    if (notes.length) lab.notice.show(`Opened ${label}. ${notes.join(' ')}`);
    else lab.notice.clear();
  } else {
    lab.show(f.demo, { state: f.state, push: true, camera: cam?.ok ? cam.value : undefined, notice: notes.join(' ') || undefined });
  }
  lab.live.announce(`Opened ${label}`);
  return true;
}
