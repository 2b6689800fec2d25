/**
 * The formula of an object for the formula panel, in TeX (KaTeX syntax): its op in symbols
 * ("n = u \\times v"), the same with the arguments' live values, and the result — or, for an
 * undefined object, the words of its reason.
 */
import type { Line, Plane, Sphere, Vec3 } from '../core/types';
import type { Evaluation } from './evaluate';
import { graphOf } from './graph';
import { texLine, texName, texNum, texPlane, texPoint, texPolygon, texSphere, texVec } from './tex';
import { isDerived, type ObjectType, type Value } from './types';

/** One object's formula: all TeX but `message` (plain text). */
export interface ObjectFormula {
  /** "n = u \\times v" (a free object: "u = \\langle 3, 1, 0 \\rangle"). */
  readonly symbolic: string;
  /** The op with the arguments' values; null for a free object or when an argument is undefined. */
  readonly substituted: string | null;
  /** The value, or \\text{undefined}. */
  readonly result: string;
  /** Why it is undefined (plain text), when it is. */
  readonly message?: string;
}

/** A value in TeX. */
export function texValue(type: ObjectType, value: Value): string {
  switch (type) {
    case 'scalar': return texNum(value as number);
    case 'point': return texPoint(value as Vec3);
    case 'vector': return texVec(value as Vec3);
    case 'line':
    case 'ray':
    case 'segment': return texLine(value as Line<Vec3>);
    case 'plane': return texPlane(value as Plane);
    case 'sphere': return texSphere(value as Sphere);
    case 'polygon': return texPolygon(value as readonly Vec3[]);
  }
}

/** The formula of the object `id` in this evaluation, or null when there is no such object. */
export function formulaOf(e: Evaluation, id: string): ObjectFormula | null {
  const g = graphOf(e.construction);
  const pos = g.index.get(id);
  if (pos === undefined) return null;
  const o = e.construction.objects[pos];
  const r = e.get(id)!;
  const result = r.kind === 'ok' ? texValue(r.type, r.value) : '\\text{undefined}';
  const name = texName(id);
  if (!isDerived(o)) return { symbolic: `${name} = ${result}`, substituted: null, result };
  const row = g.rows[pos]!;
  const args = o.args.map((a) => e.get(a)!);
  const substituted = args.every((a) => a.kind === 'ok') ? row.tex(args.map((a) => (a as { value: Value }).value)) : null;
  const base = { symbolic: `${name} = ${row.symbol(o.args.map(texName))}`, substituted, result };
  return r.kind === 'ok' ? base : { ...base, message: r.message };
}
