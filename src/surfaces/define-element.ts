/**
 * Defines `<vector-lab>` in this page, on import: the one side effect of the library's element
 * entry (src/lib/element.ts; package.json lists the built module in `sideEffects`).
 */
import { defineVectorLab } from './library';

defineVectorLab();
