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
 * Its only side effect is that definition (src/surfaces/define-element.ts; package.json lists both in
 * `sideEffects`).
 */
import '../surfaces/define-element';

export * from './index';
