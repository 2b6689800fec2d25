/**
 * The library (`vector-geometry-lab`, dist/lib/index.js): `mount`, `defineVectorLab` and the list
 * of demos, with the copied folder's own stylesheet linked on the first mount. Importing it has
 * no global effect. src/lib/index.ts is its entry.
 */
import { defineVectorLabElement } from './element';
import { demoList, mount as mountInPage } from './mount';
import type { MountOptions, VectorLabElementClass, VectorLabInstance } from './types';

/**
 * Whether this build links its own stylesheet: only the self-contained copied-folder build
 * (`--mode lib`). Under a bundler the module's URL is not the package's folder (the page imports
 * `vector-geometry-lab/style.css` instead), and the dev server injects the CSS itself.
 */
const LINKS_ITS_STYLESHEET = import.meta.env.MODE === 'lib';

/** The library's stylesheet, next to this module: the shell's rules; it @imports KaTeX's (katex/katex.min.css). */
const STYLESHEET = 'style.css';

/** Links the library's stylesheet (resolved relative to this module, not to the page) once per document. */
function ensureStylesheet(doc: Document): void {
  if (!LINKS_ITS_STYLESHEET) return;
  if (doc.querySelector('link[data-vector-lab-style]')) return;
  const link = doc.createElement('link');
  link.rel = 'stylesheet';
  link.href = new URL(STYLESHEET, import.meta.url).href;
  link.setAttribute('data-vector-lab-style', STYLESHEET);
  (doc.head ?? doc.documentElement).append(link);
}

/**
 * Mounts a live demo into `element` (its content is replaced until destroy()). Bad options never
 * throw: the demo opens in its default state with a notice of what was ignored.
 */
export const mount: (element: HTMLElement, options: MountOptions) => VectorLabInstance = (element, options) => {
  if (element && element.ownerDocument) ensureStylesheet(element.ownerDocument);
  return mountInPage(element, options);
};

/**
 * Defines the custom element `<vector-lab>` (or `<name>`) in this page, once: returns its class,
 * or the one already defined under that name; undefined where there are no custom elements (in
 * Node, e.g. server-side rendering). `import 'vector-geometry-lab/element'` calls it for you.
 */
export const defineVectorLab: (name?: string) => VectorLabElementClass | undefined = (name = 'vector-lab') =>
  defineVectorLabElement(name, { beforeMount: (el) => ensureStylesheet(el.ownerDocument) }) as VectorLabElementClass | undefined;

/** The demos that can be mounted: id (for `demo`), title and dimension, in the notes' order. */
export const demos: readonly { readonly id: string; readonly title: string; readonly dim: 2 | 3 }[] = demoList();
