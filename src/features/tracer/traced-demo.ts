/**
 * Whether the open demo shows a ray-traced image — the one question about the ray
 * tracer the always-loaded shell asks (Share & export's "Save traced image"). What acts on the
 * image (traced-image-api.ts) is loaded only when asked for, so a deep link to another demo
 * never downloads it before its first frame.
 */
import { TRACER_PANEL } from './traced-image';
import type { LabCore } from '../../shell/lab/lab-types';

/** True when the current demo shows a traced image (it asks for the tracer companion panel). */
export function hasTracedImage(lab: Pick<LabCore, 'currentDemo'>): boolean {
  return !!lab.currentDemo?.panels?.includes(TRACER_PANEL);
}
