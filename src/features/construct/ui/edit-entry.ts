/**
 * "Edit as construction": a companion panel of the lab page's demos that the construction model
 * can express (src/construct/from-demo): one button that opens the demo's figure, in its current
 * state and from the same camera, as a construction to build on in Construct mode.
 */
import { el } from '../../../shell/dom/dom';
import type { LabCore, PanelFactory } from '../../../shell/lab/lab-types';
import type { PanelSection } from '../../../shell/panel/panel-section';
import { editAsConstruction } from './open';

function section(lab: LabCore): PanelSection {
  const button = el('button', {
    type: 'button', class: 'vgl-button', text: 'Edit as construction', 'data-action': 'edit-construction',
    title: 'Open this figure as a construction of your own: add objects with the tools, drag everything, share it',
  });
  button.addEventListener('click', () => void editAsConstruction(lab));
  const element = el('section', { class: 'vgl-section vgl-construct-entry', role: 'group', 'aria-label': 'Construct' }, [
    el('div', { class: 'vgl-buttons' }, [button]),
  ]);
  return { element };
}

/** The companion panel's factory (src/surfaces/features.ts names it `construct-entry`). */
export const createPanel: PanelFactory = section;
