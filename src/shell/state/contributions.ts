/**
 * Merging what companion panels contribute (src/shell/panel/panel-section.ts, `PanelSection.contribute`)
 * into a demo's outputs: their drawables after the demo's own, their readouts after the demo's
 * own (a demo's readout of the same name wins, so a companion can never change what the demo
 * says). Pure: the Lab calls it in every update, before the scene and the panel are shown.
 */
import type { Readout } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';
import type { PanelContribution } from '../panel/panel-section';
import type { DemoOutputs } from './run-demo';

/** `out` with the contributions merged in (`out` itself when there are none). */
export function withContributions(out: DemoOutputs, contributions: readonly PanelContribution[]): DemoOutputs {
  if (contributions.length === 0) return out;
  const drawables: Drawable[] = [...out.drawables];
  const readouts: Record<string, Readout> = { ...out.readouts };
  for (const c of contributions) {
    if (Array.isArray(c.drawables)) drawables.push(...c.drawables);
    for (const [name, value] of Object.entries(c.readouts ?? {})) if (!(name in readouts)) readouts[name] = value;
  }
  return { ...out, drawables, readouts };
}
