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
 * three.js, is `core.ts`; the task checker `tasks.ts`; the construction model `construct.ts`.
 * The entries re-export the rooms (src/surfaces/library.ts does the work).
 * May import: anything (the package's entries re-export the rooms).
 */
export { defineVectorLab, demos, mount } from '../surfaces/library';
export type * from './types';
