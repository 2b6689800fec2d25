/**
 * The library's entry: put live demos into any page. Importing it has no global effect (no
 * custom element is defined, no stylesheet linked, no listener added): `mount` and
 * `defineVectorLab` do their work when called.
 *
 * ```ts
 * import { mount, defineVectorLab } from 'vector-geometry-lab';  // a bundler (npm package)
 * import 'vector-geometry-lab/style.css';
 * const lab = mount(document.querySelector('#demo'), { demo: 'ray-sphere', state: { r: 2 } });
 * lab.on('change', ({ state }) => console.log(state));
 * defineVectorLab();  // now <vector-lab demo="dot-product" readonly></vector-lab> works too
 * ```
 *
 * It is built twice (vite.config.ts):
 * - `--mode npm` (dist/npm/index.js, the package's `.`): three.js, lil-gui and KaTeX stay
 *   imports (the site's bundler shares one copy of each), and the page imports the stylesheet;
 * - `--mode lib` (dist/lib/index.js, the copied folder): self-contained, three.js and all
 *   bundled, and it links its own stylesheet (style.css next to it, which imports KaTeX's
 *   katex/katex.min.css, fonts in katex/fonts/) on the first mount.
 * `element.ts` is the entry that defines `<vector-lab>` on import. The math core alone, without
 * three.js, is `core.ts`.
 * May import: anything (the package's entries re-export the rooms).
 */
import { defineVectorLabElement } from '../surfaces/element';
import { demoList, mount as mountInPage } from '../surfaces/mount';
import type { MountOptions, VectorLabElementClass, VectorLabInstance } from './types';

export type * from './types';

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
