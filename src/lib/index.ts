/**
 * The library build's entry (dist/lib/index.js): put live demos into any page.
 *
 * ```html
 * <script type="module">
 *   import { mount } from './vector-lab/lib/index.js';
 *   const lab = mount(document.querySelector('#demo'), { demo: 'ray-sphere', state: { r: 2 } });
 *   lab.on('change', ({ state }) => console.log(state));
 * </script>
 * <vector-lab demo="dot-product" readonly></vector-lab>   <!-- defined by importing this module -->
 * ```
 *
 * Importing it defines `<vector-lab>` and, on the first mount, links its stylesheets (style.css
 * and katex/katex.min.css next to this file, KaTeX's fonts in katex/fonts/): nothing to add by hand.
 * The math core alone, without three.js, is `core.js`.
 */
import { defineVectorLabElement } from '../app/element';
import { demoList, mount as mountInPage } from '../app/mount';
import type { MountOptions, VectorLabInstance } from './types';

export type * from './types';

/** The stylesheets of the library, next to this module: the shell's, and KaTeX's (its fonts in katex/fonts/). */
const STYLESHEETS = ['style.css', 'katex/katex.min.css'];

/** Links the library's stylesheets (resolved relative to this module, not to the page) once per document. */
function ensureStylesheet(doc: Document): void {
  if (import.meta.env.DEV) return; // the dev server injects the CSS itself
  if (doc.querySelector('link[data-vector-lab-style]')) return;
  for (const file of STYLESHEETS) {
    const link = doc.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(file, import.meta.url).href;
    link.setAttribute('data-vector-lab-style', file);
    (doc.head ?? doc.documentElement).append(link);
  }
}

/**
 * Mounts a live demo into `element` (its content is replaced until destroy()). Bad options never
 * throw: the demo opens in its default state with a notice of what was ignored.
 */
export const mount: (element: HTMLElement, options: MountOptions) => VectorLabInstance = (element, options) => {
  if (element && element.ownerDocument) ensureStylesheet(element.ownerDocument);
  return mountInPage(element, options);
};

/** Defines the custom element under another name (importing this module already defines `<vector-lab>`). */
export const defineElement: (name?: string) => CustomElementConstructor | undefined = (name = 'vector-lab') =>
  defineVectorLabElement(name, { beforeMount: (el) => ensureStylesheet(el.ownerDocument) });

/** The demos that can be mounted: id (for `demo`), title and dimension, in the notes' order. */
export const demos: readonly { readonly id: string; readonly title: string; readonly dim: 2 | 3 }[] = demoList();

defineElement();
