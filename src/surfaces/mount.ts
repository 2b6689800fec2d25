/**
 * `mount(element, options)`: the library's way to put a live demo into any element of any page
 * (see create-lab.ts), with every demo of the registry.
 */
import { demos, partTitles } from '../demos/registry';
import type { MountOptions, VectorLabInstance } from './types';
import type { Catalogue } from '../shell/lab/catalogue';
import { createLab, type CreateExtras } from './create-lab';
import { staticModule } from '../shell/lab/module-source';
import * as stateIo from '../shell/links/lab-files';
import * as taskControl from '../features/tasks/task-control';
import * as constructEntry from '../features/construct/ui/entry';

/** Every demo of the registry, in the notes' order (what mount and <vector-lab> offer). */
export const registryCatalogue: Catalogue = { demos, partTitles };

/**
 * What the library's labs (mount, <vector-lab>) start with: every demo, the task machinery,
 * Construct mode and the state-file and PNG code at once — the library is one download, so its tasks open
 * synchronously, as a page expects (`mount(el, { task })` then `getTask()`), and so do
 * exportState and importState.
 */
export const LIBRARY_EXTRAS: CreateExtras = {
  catalogue: registryCatalogue, tasks: staticModule(taskControl), io: staticModule(stateIo), construct: staticModule(constructEntry),
};

/**
 * Mounts a demo into `element` (its content is replaced, and given back by destroy()).
 * Throws only when `element` is not an element; bad options show a notice instead.
 */
export function mount(element: HTMLElement, options: MountOptions): VectorLabInstance {
  return createLab(element, options, LIBRARY_EXTRAS).instance;
}

/** The demos available to mount: id, title and dimension, in the notes' order. */
export function demoList(): { id: string; title: string; dim: 2 | 3 }[] {
  return demos.map((d) => ({ id: d.id, title: d.title, dim: d.dim }));
}
