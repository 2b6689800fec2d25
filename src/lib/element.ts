/**
 * The entry that defines `<vector-lab>` on import — `import 'vector-geometry-lab/element'` with a
 * bundler, `<script type="module" src="vector-lab/lib/element.js">` in the copied folder — and
 * re-exports everything of the library (`mount`, `defineVectorLab`, `demos`, the types).
 *
 * ```html
 * <script type="module" src="vector-lab/lib/element.js"></script>
 * <vector-lab demo="ray-sphere" state='{"r": 2}'></vector-lab>
 * ```
 *
 * This module's only side effect is that definition (package.json lists it in `sideEffects`).
 */
import { defineVectorLab } from './index';

export * from './index';

defineVectorLab();
