/**
 * How an object of a construction looks, shared by the scene's drawables and the object list:
 * its label (its own, or its id), its colour (its own when it is a palette name or #rrggbb, else
 * the role's: a free object is an input, a derived one a result, an intersection point a hit)
 * and its value as plain text by the lab's display rule (src/core/display.ts).
 */
import type { ConstructObject, ObjectType, Value } from '../../construct';
import { isDerived, opRow } from '../../construct';
import { numberText, scaleOf } from '../../core/display';
import type { Line, Plane, Sphere, Vec3 } from '../../core/types';
import type { ColorName } from '../../scene/drawables';

/** The palette's names (src/scene/palette.ts), checked against the type below. */
const PALETTE_NAMES = ['input', 'input2', 'input3', 'result', 'helper', 'hit', 'ok', 'bad', 'x', 'y', 'z', 'surface'] as const satisfies readonly ColorName[];
// A name added to ColorName but not listed above fails to type-check here.
const everyName: Record<Exclude<ColorName, (typeof PALETTE_NAMES)[number]>, never> = {};
void everyName;

const NAMES: ReadonlySet<string> = new Set(PALETTE_NAMES);

/** True for a colour name of the lab's palette. */
export function isPaletteName(color: string): color is ColorName {
  return NAMES.has(color);
}

/** What an object is drawn in: a palette name, plus the object's own #rrggbb when it has one. */
export interface ObjectColor {
  /** The palette name to draw with (the object's own, or its role's when it has a #rrggbb or an unknown name). */
  readonly name: ColorName;
  /** The object's own "#rrggbb", when it has one. */
  readonly hex?: string;
}

const SURFACES: ReadonlySet<ObjectType> = new Set(['plane', 'sphere', 'polygon']);

/** The colour of a role: free inputs blue (surfaces light blue), derived results green, intersection points red. */
export function roleColor(o: ConstructObject, type: ObjectType): ColorName {
  if (!isDerived(o)) return SURFACES.has(type) ? 'surface' : 'input';
  return type === 'point' && opRow(o.op)?.group === 'intersection' ? 'hit' : 'result';
}

/** The colour an object is shown in (see {@link ObjectColor}). */
export function objectColor(o: ConstructObject, type: ObjectType): ObjectColor {
  const own = o.color;
  if (own !== undefined && isPaletteName(own)) return { name: own };
  const name = roleColor(o, type);
  return own !== undefined && own.startsWith('#') ? { name, hex: own.toLowerCase() } : { name };
}

/** The text an object is shown by: its label, or its id. */
export function objectLabel(o: ConstructObject): string {
  return o.label ?? o.id;
}

function tuple(v: Vec3, dimension: 2 | 3, open: string, close: string): string {
  const s = scaleOf(v);
  return `${open}${v.slice(0, dimension).map((x) => numberText(x, s)).join(', ')}${close}`;
}

/** A point as text: "(1, 2, 3)" ("(1, 2)" in 2D). */
export const pointText = (p: Vec3, dimension: 2 | 3 = 3) => tuple(p, dimension, '(', ')');
/** A vector as text: "⟨1, 2, 3⟩" (the notes' brackets; a screen reader would read "<" as "less than"). */
export const vectorText = (v: Vec3, dimension: 2 | 3 = 3) => tuple(v, dimension, '⟨', '⟩');

/**
 * A value as plain text by the display rule: "2.5", "(1, 2, 3)", "⟨1, 2, 3⟩",
 * "(0, 0, 0) + t ⟨1, 1, 0⟩, t ≥ 0", "⟨0, 0, 1⟩ • P = 1", "centre (0, 0, 0), radius 2",
 * "(0, 0, 1) → (1, 0, 1) → …". A 2D construction's tuples have two entries.
 */
export function valueText(type: ObjectType, value: Value, dimension: 2 | 3 = 3): string {
  switch (type) {
    case 'scalar': return numberText(value as number);
    case 'point': return pointText(value as Vec3, dimension);
    case 'vector': return vectorText(value as Vec3, dimension);
    case 'line':
    case 'ray':
    case 'segment': {
      const l = value as Line<Vec3>;
      const range = type === 'ray' ? ', t ≥ 0' : type === 'segment' ? ', 0 ≤ t ≤ 1' : '';
      return `${pointText(l.origin, dimension)} + t ${vectorText(l.direction, dimension)}${range}`;
    }
    case 'plane': {
      const p = value as Plane;
      return `${vectorText(p.normal)} • P = ${numberText(p.d)}`;
    }
    case 'sphere': {
      const s = value as Sphere;
      return `centre ${pointText(s.center, dimension)}, radius ${numberText(s.radius)}`;
    }
    case 'polygon': return (value as readonly Vec3[]).map((p) => pointText(p, dimension)).join(' → ');
  }
}
