/**
 * A construction as a demo declaration (src/demos/types.ts), so that the lab's existing demo
 * machinery — handles, fields, URL state, keyboard nudging, undo, the formula and values
 * panels, tasks — shows any construction as if it were a demo.
 *
 * The demo's inputs are the construction's handles and sliders (handles.ts): a point handle is
 * a point input (its state value is its position), a tip handle a vector input drawn from its
 * base (its state value is its offset: a vector's value, a plane's normal, a sphere's radius
 * vector), a free scalar a scalar input with its range. `compute` writes the state's values into
 * the construction (setValue, so the graph is shared) and evaluates it incrementally.
 */
import { evaluate, formulaOf, isDerived, reevaluate, setValue, type Construction, type Evaluation, type FreeObject, type ObjectType, type Value } from '../../construct';
import type { Line, Plane, Sphere, Vec, Vec3 } from '../../core/types';
import type { DemoDefinition, DemoState, FormulaLine, FormulaView, InputSpec, Readout } from '../../demos/types';
import { constructionDrawables } from './drawables';
import { handleParts, handlesOf, handleValues, intoPlaneOf, sliderOf, valueFromHandles } from './handles';
import { objectColor, valueText } from './style';

/** A free object whose state the format refused: it keeps its construction's value. */
export interface RefusedValue {
  readonly id: string;
  readonly message: string;
}

/** What the adapter's `compute` gives: the construction in this state, evaluated. */
export interface ConstructionRun {
  readonly construction: Construction;
  readonly evaluation: Evaluation;
  readonly refused: readonly RefusedValue[];
}

/** Options of {@link constructionDemo}. */
export interface ConstructionDemoOptions {
  /** The demo's URL id (default "construction"). */
  readonly id?: string;
  readonly title?: string;
  readonly explanation?: string;
}

const toDim = (v: Vec3, dim: 2 | 3): Vec => (dim === 2 ? [v[0], v[1]] : v);

/** A state tuple as a 3D tuple, or null when it is not one. */
function tupleOf(v: unknown): Vec3 | null {
  if (!Array.isArray(v) || (v.length !== 2 && v.length !== 3) || !v.every((x) => typeof x === 'number' && Number.isFinite(x))) return null;
  return [v[0], v[1], v.length === 3 ? v[2] : 0];
}

const sameTuple = (a: Vec3, b: Vec3) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

/** The demo state of a construction: each handle's value and each slider's number (what the adapter's inputs default to). */
export function constructionState(e: Evaluation): DemoState {
  const dim = e.construction.dimension;
  const state: Record<string, number | readonly number[]> = {};
  for (const h of handlesOf(e)) state[h.name] = toDim(h.value, dim);
  for (const o of e.construction.objects) if (!isDerived(o) && o.type === 'scalar') state[o.id] = o.value;
  return state;
}

/**
 * `base` with the free values of `state` (see {@link constructionState}): an object whose
 * handles all keep their values keeps its value exactly; one the format refuses (a line's two
 * points together, a zero normal, a number out of its range) keeps its value too, and is listed
 * in `refused`. Missing or malformed state values count as unchanged. `changed`: the ids set.
 */
export function constructionFromState(base: Construction, state: DemoState): { construction: Construction; changed: readonly string[]; refused: readonly RefusedValue[] } {
  let c = base;
  const changed: string[] = [];
  const refused: RefusedValue[] = [];
  for (const o of base.objects) {
    if (isDerived(o)) continue;
    let next: unknown;
    if (o.type === 'scalar') {
      const x = state[o.id];
      if (typeof x !== 'number' || !Number.isFinite(x) || x === o.value) continue;
      next = x;
    } else {
      const values = handleValues(o).slice();
      let moved = false;
      handleParts(o).forEach((p, i) => {
        const v = tupleOf(state[p.name]);
        if (v && !sameTuple(v, values[i])) {
          // A polygon's vertex moves within its plane, as its handle does (handles.ts).
          values[i] = base.dimension === 2 ? [v[0], v[1], 0] : o.type === 'polygon' ? intoPlaneOf(o.value, v) : v;
          moved = true;
        }
      });
      if (!moved) continue;
      next = valueFromHandles(o, values);
    }
    const r = setValue(c, o.id, next);
    if (r.kind === 'ok') {
      c = r.construction;
      changed.push(o.id);
    } else refused.push({ id: o.id, message: r.errors[0]?.message ?? 'refused' });
  }
  return { construction: c, changed, refused };
}

/** A value as a readout: a number, or its coordinates in one flat tuple (a line's origin then direction, a plane's normal then d…). */
export function readoutOf(type: ObjectType, value: Value, dimension: 2 | 3 = 3): Readout {
  const t = (v: Vec3) => v.slice(0, dimension);
  switch (type) {
    case 'scalar': return value as number;
    case 'point':
    case 'vector': return t(value as Vec3);
    case 'line':
    case 'ray':
    case 'segment': return [...t((value as Line<Vec3>).origin), ...t((value as Line<Vec3>).direction)];
    case 'plane': return [...(value as Plane).normal, (value as Plane).d];
    case 'sphere': return [...t((value as Sphere).center), (value as Sphere).radius];
    case 'polygon': return (value as readonly Vec3[]).flatMap(t);
  }
}

/** TeX-safe plain text inside \text{…}. */
function texText(s: string): string {
  return `\\text{${s.replace(/[\\{}_^#$%&~]/g, (ch) => (ch === '\\' ? '\\textbackslash{}' : ch === '^' ? '\\textasciicircum{}' : ch === '~' ? '\\textasciitilde{}' : `\\${ch}`))}}`;
}

/** The inputs of the construction's handles and sliders, in the construction's order. */
function inputsOf(e: Evaluation): InputSpec[] {
  const dim = e.construction.dimension;
  const handles = handlesOf(e);
  const inputs: InputSpec[] = [];
  for (const o of e.construction.objects) {
    if (isDerived(o)) continue;
    if (o.type === 'scalar') {
      const s = sliderOf(o);
      inputs.push({ kind: 'scalar', name: o.id, description: s.description, default: s.value, min: s.min, max: s.max, step: s.step });
      continue;
    }
    const color = objectColor(o, o.type).name;
    // A hidden object's handles are not shown; its fields stay.
    const hidden = o.hidden ? { inactive: () => true } : {};
    for (const h of handles.filter((x) => x.objectId === o.id)) {
      if (h.kind === 'point') inputs.push({ kind: 'point', name: h.name, description: h.description, default: toDim(h.value, dim), color, ...hidden });
      else {
        const base = h.base ?? [0, 0, 0];
        // A derived tail is where it is now: the shell's `from` is an input's name or a fixed point.
        const from = h.baseHandle ?? (sameTuple(base, [0, 0, 0]) ? undefined : toDim(base, dim));
        inputs.push({ kind: 'vector', name: h.name, description: h.description, default: toDim(h.value, dim), color, ...hidden, ...(from === undefined ? {} : { from }) });
      }
    }
  }
  return inputs;
}

function formulaView(run: ConstructionRun): FormulaView {
  const e = run.evaluation;
  const lines: FormulaLine[] = [];
  const problems: string[] = [];
  for (const o of e.construction.objects) {
    if (!isDerived(o)) continue;
    const f = formulaOf(e, o.id)!;
    const r = e.get(o.id)!;
    const result = r.kind === 'ok' ? f.result : texText(r.message);
    lines.push(f.substituted === null ? { symbolic: f.symbolic, result } : { symbolic: f.symbolic, substituted: f.substituted, result });
    if (r.kind !== 'ok' && r.root === o.id) problems.push(`${o.id} is undefined: ${r.words}`);
  }
  for (const x of run.refused) problems.push(`${x.id} stays where it was: ${x.message}`);
  if (problems.length > 0) return { lines, tone: 'warn', message: `${problems.join('. ')}.` };
  return lines.length > 0 ? { lines, tone: 'ok' } : { lines, tone: 'ok', message: 'Nothing is derived yet: pick a tool to build an object from these.' };
}

/** Shown values in the sentence for screen readers (the rest are counted). */
const DESCRIBED = 8;

function describeRun(run: ConstructionRun): string {
  const e = run.evaluation;
  const c = e.construction;
  const dim = c.dimension;
  const free = c.objects.filter((o) => !isDerived(o)).length;
  const count = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;
  const head = `A ${dim}D construction of ${count(c.objects.length, 'object')}: ${free} free, ${c.objects.length - free} derived.`;
  if (c.objects.length === 0) return `${head} It is empty.`;
  const values = c.objects.slice(0, DESCRIBED).map((o) => {
    const r = e.get(o.id)!;
    const name = o.label && o.label !== o.id ? `${o.id} (${o.label})` : o.id;
    return `${name} = ${r.kind === 'ok' ? valueText(r.type, r.value, dim) : 'undefined'}`;
  });
  const rest = c.objects.length > DESCRIBED ? `, and ${c.objects.length - DESCRIBED} more` : '';
  const roots = c.objects.filter((o) => { const r = e.get(o.id)!; return r.kind !== 'ok' && r.root === o.id; });
  const why = roots.slice(0, 3).map((o) => { const r = e.get(o.id)!; return `${o.id} is undefined: ${r.kind === 'ok' ? '' : r.words}`; });
  return `${head} ${values.join('; ')}${rest}.${why.length ? ` ${why.join('. ')}.` : ''}`;
}

/**
 * The construction `c` as a demo: inputs for its handles and sliders (defaulting to its values),
 * compute = its evaluation in the state, draw = its drawables (drawables.ts), formula = one line
 * per derived object (an undefined one's line says why), readouts = every object's value by id
 * (null where undefined), describe = the construction in words. Structural edits make a new
 * construction: build a new demo for it (the inputs change).
 */
export function constructionDemo(c: Construction, options: ConstructionDemoOptions = {}): DemoDefinition<ConstructionRun> {
  const first = evaluate(c);
  // The last run's evaluation: the next state is evaluated incrementally from it.
  let last = first;
  const view = c.camera?.position && c.camera.target ? c.camera.position.map((x, i) => x - c.camera!.target![i]) : undefined;
  return {
    id: options.id ?? 'construction',
    title: options.title ?? 'Construction',
    part: 1,
    topics: [],
    explanation: options.explanation
      ?? 'A figure of your own: drag the free objects (or type their values) and everything built from them follows. Each derived object is one operation of the notes, shown with its formula and live numbers.',
    dim: c.dimension,
    inputs: inputsOf(first),
    ...(view && view.some((x) => x !== 0) ? { view } : {}),
    compute(state): ConstructionRun {
      const { construction, refused } = constructionFromState(c, state);
      // setValue keeps every object's place and stores a new value only for the objects it sets.
      const before = last.construction.objects;
      const changed = construction.objects.filter((o, i) => !isDerived(o) && (before[i] as FreeObject).value !== o.value).map((o) => o.id);
      last = reevaluate(last, construction, changed);
      return { construction, evaluation: last, refused };
    },
    draw: (_state, run) => constructionDrawables(run.evaluation),
    formula: (_state, run) => formulaView(run),
    readouts(_state, run) {
      const out: Record<string, Readout> = {};
      for (const o of run.construction.objects) {
        const r = run.evaluation.get(o.id)!;
        out[o.id] = r.kind === 'ok' ? readoutOf(r.type, r.value, c.dimension) : null;
      }
      return out;
    },
    describe: (_state, run) => describeRun(run),
  };
}
