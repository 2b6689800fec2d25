/**
 * The precision lens's declaration in a demo: the `lens` toggle — an ordinary input, so
 * links, undo and the fields treat it as any other — and the companion panel it opens. While it
 * is on, the state's numbers may reach ±1e15 (far scenes are the lens's point; see valueLimit in
 * src/demos/state.ts). The lens itself (src/lens, src/features/lens/lens-panel.ts) loads only once it is on.
 */
import { LENS_VALUE_LIMIT } from '../state';
import type { ToggleInput } from '../types';

/** The `lens` toggle: add it last in a demo's inputs. */
export const LENS_INPUT: ToggleInput = {
  kind: 'toggle',
  name: 'lens',
  description: 'precision lens: each method’s error (values up to ±1e15)',
  default: false,
  valueLimit: LENS_VALUE_LIMIT,
};

/** The demo's `panels`: the lens's companion panel (src/surfaces/companions.ts shows it while `lens` is on). */
export const LENS_PANELS: readonly string[] = ['lens'];
