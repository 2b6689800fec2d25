/**
 * One run of a demo's declaration for a state: compute → draw → formula → readouts, each call
 * guarded, so a throwing demo gives an error message (shown in the panel) and whatever the other
 * calls produced, never an exception into the page.
 */
import type { DemoDefinition, DemoState, FormulaView, Readout } from '../../demos/types';
import type { Drawable } from '../../scene/drawables';

/** What a demo produced for one state. */
export interface DemoOutputs {
  /** What `compute` returned (undefined when it threw). */
  readonly result: unknown;
  readonly drawables: readonly Drawable[];
  readonly formula: FormulaView | null;
  readonly readouts: Readonly<Record<string, Readout>>;
  /** The error to show in the panel, or null. */
  readonly error: string | null;
}

export const NO_OUTPUTS: DemoOutputs = { result: undefined, drawables: [], formula: null, readouts: {}, error: null };

/** An error's message for people (its name when it has no message). */
export function errorText(e: unknown): string {
  if (e instanceof Error) return e.message || e.name;
  return String(e);
}

function logDemoError(demo: DemoDefinition<any>, where: string, e: unknown): void {
  // Shown in the panel; in development also in the console, with its stack.
  if (import.meta.env?.DEV) console.error(`[${demo.id}] ${where}() threw`, e);
}

/** Runs `demo` for `state`. Never throws. */
export function runDemo(demo: DemoDefinition<any>, state: DemoState): DemoOutputs {
  let result: unknown;
  try {
    result = demo.compute(state);
  } catch (e) {
    logDemoError(demo, 'compute', e);
    return { ...NO_OUTPUTS, error: `This demo failed to compute its result: ${errorText(e)}` };
  }
  const errors: string[] = [];
  const guarded = <T>(where: string, f: () => T, fallback: T): T => {
    try {
      return f();
    } catch (e) {
      errors.push(`${where}: ${errorText(e)}`);
      logDemoError(demo, where, e);
      return fallback;
    }
  };
  const d = guarded('draw', () => demo.draw(state, result), []);
  const f = guarded<FormulaView | null>('formula', () => demo.formula(state, result), null);
  const r = guarded('readouts', () => demo.readouts(state, result), {});
  return {
    result,
    drawables: Array.isArray(d) ? d : [],
    formula: f === null ? null : f && Array.isArray(f.lines) ? f : { lines: [] },
    readouts: r && typeof r === 'object' ? r : {},
    error: errors.length ? `This demo raised an error (${errors.join('; ')}).` : null,
  };
}

/** Readouts as plain JSON data (copies; numbers stay numbers, even NaN; undefined → null). */
export function plainReadouts(readouts: Readonly<Record<string, Readout>>): Record<string, number | number[] | null> {
  const out: Record<string, number | number[] | null> = {};
  for (const [k, v] of Object.entries(readouts)) out[k] = v === null || v === undefined ? null : typeof v === 'number' ? v : [...v];
  return out;
}
