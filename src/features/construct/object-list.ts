/**
 * The object list's model: one row per object of an evaluated construction — its id, label,
 * type, value as text (the lab's display rule), shown or hidden, colour, free or derived (and
 * by which op, from which objects), and for an undefined object the reason in words — and the
 * plan of a delete (what goes with the object), for the confirm dialog.
 */
import { dependentsOf, isDerived, opRow, type Construction, type Evaluation, type ObjectType } from '../../construct';
import { objectColor, objectLabel, valueText, type ObjectColor } from './style';

/** One row of the object list. */
export interface ObjectRow {
  readonly id: string;
  /** Its label, or its id. */
  readonly label: string;
  readonly type: ObjectType;
  /** Its value as text ("⟨3, 1, 0⟩", "2.5"), or null when it is undefined. */
  readonly value: string | null;
  /** Why it is undefined, in words (null when it has a value). */
  readonly reason: string | null;
  /** The object it is undefined because of (itself, or an argument upstream); null when it has a value. */
  readonly root: string | null;
  readonly shown: boolean;
  readonly color: ObjectColor;
  readonly free: boolean;
  /** A derived object's op, its title in words, and its arguments' ids. */
  readonly op?: { readonly name: string; readonly title: string; readonly args: readonly string[] };
  /** True for the construction's answer (a task's). */
  readonly answer: boolean;
}

/** The rows, in the construction's order. */
export function objectRows(e: Evaluation): readonly ObjectRow[] {
  const c = e.construction;
  return c.objects.map((o): ObjectRow => {
    const r = e.get(o.id)!;
    const base = {
      id: o.id, label: objectLabel(o), type: r.type,
      value: r.kind === 'ok' ? valueText(r.type, r.value, c.dimension) : null,
      reason: r.kind === 'ok' ? null : r.message,
      root: r.kind === 'ok' ? null : r.root,
      shown: !o.hidden, color: objectColor(o, r.type), free: !isDerived(o), answer: c.answer === o.id,
    };
    return isDerived(o) ? { ...base, op: { name: o.op, title: opRow(o.op)?.title ?? o.op, args: o.args } } : base;
  });
}

/** What deleting an object takes along. */
export interface DeletePlan {
  readonly id: string;
  /** The objects that depend on it, in evaluation order: deleted with it. */
  readonly dependents: readonly string[];
  /** The confirm dialog's question ("Delete u and the 2 objects built from it: n, a?"). */
  readonly message: string;
}

/** The plan for deleting `id` (no dependents: just it); null when there is no such object. */
export function deletePlan(c: Construction, id: string): DeletePlan | null {
  if (!c.objects.some((o) => o.id === id)) return null;
  const dependents = dependentsOf(c, id);
  const n = dependents.length;
  const message = n === 0 ? `Delete ${id}?` : `Delete ${id} and the ${n === 1 ? 'object' : `${n} objects`} built from it: ${dependents.join(', ')}?`;
  return { id, dependents, message };
}
