/**
 * The demos that can be opened as a construction ("Edit as construction"): a small registry of
 * conversions, one file per demo, and `constructionFromDemo(demoId, state)`.
 */
import { parseConstruction, type ParsedConstruction } from '../parse';
import { crossProduct } from './cross-product';
import { distancePointPlane } from './distance-point-plane';
import { dotProduct } from './dot-product';
import { plane } from './plane';
import { projection } from './projection';
import { rayPolygon } from './ray-polygon';
import { raySphere } from './ray-sphere';
import { reflection } from './reflection';
import type { DemoConversion } from './types';

export type { DemoConversion, ReadoutLink } from './types';

const CONVERSIONS: ReadonlyMap<string, DemoConversion> = new Map(
  [dotProduct, projection, crossProduct, plane, distancePointPlane, reflection, raySphere, rayPolygon].map((c) => [c.demoId, c]),
);

/** The ids of the demos that have a conversion. */
export function demosWithConstructions(): readonly string[] {
  return [...CONVERSIONS.keys()];
}

/** The conversion of a demo, or undefined. */
export function demoConversion(demoId: string): DemoConversion | undefined {
  return CONVERSIONS.get(demoId);
}

/**
 * The demo `demoId` in the state `state` (the demo's state keys; missing keys take the demo's
 * defaults) as a construction whose values equal the demo's readouts (see each conversion's
 * `readouts`). A demo without a conversion, or a state the construction format refuses, is
 * `invalid`, with the reasons.
 */
export function constructionFromDemo(demoId: string, state: Readonly<Record<string, unknown>> = {}): ParsedConstruction {
  const conv = typeof demoId === 'string' ? CONVERSIONS.get(demoId) : undefined;
  if (!conv) {
    const message = `no construction for the demo “${String(demoId).slice(0, 40)}” (there is one for ${[...CONVERSIONS.keys()].join(', ')})`;
    return { kind: 'invalid', errors: [{ path: '', message, text: message }] };
  }
  const merged = { ...conv.defaults };
  for (const k of Object.keys(conv.defaults)) if (state && Object.prototype.hasOwnProperty.call(state, k) && state[k] !== undefined) merged[k] = state[k];
  return parseConstruction({ version: 1, dimension: 3, objects: conv.objects(merged) });
}
