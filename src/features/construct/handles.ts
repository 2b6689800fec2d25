/**
 * Which free objects can be dragged, and how: a point by its position, a vector by its tip
 * (its tail + its value), a line, ray or segment by its two defining points, a plane by a point
 * on it and the tip of its normal, a sphere by its centre and a point on its surface, a polygon
 * by its vertices. A scalar has no handle: it is a slider. Derived objects have none: they
 * follow their arguments.
 *
 * Each handle has a value: a `point` handle's is its position; a `tip` handle's is its offset
 * from its base (a vector's value from its tail, a plane's normal from its point, the radius
 * vector from a sphere's centre), so that moving the base carries the tip along. `apply` moves
 * one handle with `setValue`, the other handles of the object staying where they are, so a drag
 * changes only free values (and `reevaluate` recomputes only what depends on them).
 */
import { setValue, type Construction, type Evaluation, type FreeObject, type FreeScalar } from '../../construct';
import { add, closestPointOnPlane, length, planeFromPointNormal, polygonNormal, sub } from '../../core';
import type { Plane, Vec3 } from '../../core/types';

/** What a handle moves. */
export type HandleRole = 'position' | 'tip' | 'start' | 'end' | 'point' | 'normal' | 'center' | 'surface' | 'vertex';

/** One draggable place of a free object. */
export interface Handle {
  /** Unique among an evaluation's handles and sliders: the object's id, or id.role ("l.start", "π.normal", "Q.2"). */
  readonly name: string;
  readonly objectId: string;
  readonly role: HandleRole;
  /** What it moves, in words ("end of segment g"), for a field label and a screen reader. */
  readonly description: string;
  /** 'point': `value` is its position; 'tip': `value` is its offset from `base`. */
  readonly kind: 'point' | 'tip';
  /** Where it is drawn (math coordinates; z = 0 in 2D). */
  readonly position: Vec3;
  readonly value: Vec3;
  /** A tip's base point (a vector's tail, the origin when it has none). */
  readonly base?: Vec3;
  /** The name of the handle at a tip's base, when that is a handle (a plane's point; a vector's tail that is a free point). */
  readonly baseHandle?: string;
  /** True when its object is hidden: the scene shows no handle for it (its value can still be typed). */
  readonly hidden: boolean;
  /**
   * `c` with this handle moved to `position` (z set to 0 in 2D), the object's other handles
   * staying put (a plane's normal turns about the point this handle was made at). A move the format refuses (two points of a line on top of each other, a zero
   * normal, a polygon bent out of its plane) returns `c` itself.
   */
  apply(c: Construction, position: Vec3): Construction;
}

/** A free scalar's slider. */
export interface Slider {
  readonly id: string;
  readonly description: string;
  readonly value: number;
  readonly min: number;
  readonly max: number;
  readonly step: number;
}

/** A handle of a free object before it is placed: what {@link handleParts} lists. */
export interface HandlePart {
  readonly name: string;
  readonly role: HandleRole;
  readonly kind: 'point' | 'tip';
  readonly description: string;
}

const ORIGIN: Vec3 = [0, 0, 0];
const flat = (p: Vec3, dim: 2 | 3): Vec3 => (dim === 2 ? [p[0], p[1], 0] : p);
const planePoint = (p: Plane): Vec3 => { const f = closestPointOnPlane(ORIGIN, p); return f.kind === 'ok' ? f.value : ORIGIN; };

/**
 * The handles of a free object, in order (none for a scalar): the names and roles that
 * {@link handlesOf} places and a demo's inputs take (construction-demo.ts).
 */
export function handleParts(o: FreeObject): readonly HandlePart[] {
  const part = (role: HandleRole, kind: 'point' | 'tip', suffix: string, description: string): HandlePart =>
    ({ name: suffix ? `${o.id}.${suffix}` : o.id, role, kind, description });
  const t = o.type;
  switch (t) {
    case 'point': return [part('position', 'point', '', `point ${o.id}`)];
    case 'vector': return [part('tip', 'tip', '', `tip of vector ${o.id}`)];
    case 'line':
    case 'ray':
    case 'segment': return [
      part('start', 'point', 'start', `${t === 'line' ? 'first point' : 'start'} of ${t} ${o.id}`),
      part('end', 'point', 'end', `${t === 'line' ? 'second point' : t === 'ray' ? 'a point on' : 'end'} of ${t} ${o.id}`),
    ];
    case 'plane': return [part('point', 'point', 'point', `a point of plane ${o.id}`), part('normal', 'tip', 'normal', `tip of the normal of plane ${o.id}`)];
    case 'sphere': return [part('center', 'point', 'center', `centre of sphere ${o.id}`), part('surface', 'tip', 'surface', `a point on sphere ${o.id} (its radius)`)];
    case 'polygon': return o.value.map((_, i) => part('vertex', 'point', String(i + 1), `vertex ${i + 1} of polygon ${o.id}`));
    case 'scalar': return [];
  }
}

/**
 * The handle values of a free object (see the module's note): positions for `point` parts,
 * offsets for `tip` parts. A sphere's surface handle sits along +x from its centre.
 */
export function handleValues(o: FreeObject): readonly Vec3[] {
  switch (o.type) {
    case 'point':
    case 'vector': return [o.value];
    case 'line':
    case 'ray':
    case 'segment': return [o.value.origin, add(o.value.origin, o.value.direction)];
    case 'plane': return [planePoint(o.value), o.value.normal];
    case 'sphere': return [o.value.center, [o.value.radius, 0, 0]];
    case 'polygon': return o.value;
    case 'scalar': return [];
  }
}

/** The value (in a form `setValue` reads) of a free object of `o`'s type with these handle values. */
export function valueFromHandles(o: FreeObject, values: readonly Vec3[]): unknown {
  switch (o.type) {
    case 'point':
    case 'vector': return values[0];
    case 'line':
    case 'ray':
    case 'segment': return { points: [values[0], values[1]] };
    case 'plane': return { point: values[0], normal: values[1] };
    case 'sphere': return { center: values[0], radius: length(values[1]) };
    case 'polygon': return values;
    case 'scalar': return o.value;
  }
}

/** The base of tip part `i` of `o` with handle values `values`; `tail` gives a vector's tail point. */
function baseOf(o: FreeObject, values: readonly Vec3[], tail: () => Vec3): Vec3 {
  return o.type === 'vector' ? tail() : values[0];
}

/** `p` moved into the plane of the polygon `vertices` (3D), so that a dragged vertex keeps it flat. */
export function intoPlaneOf(vertices: readonly Vec3[], p: Vec3): Vec3 {
  const n = polygonNormal(vertices);
  if (n.kind !== 'ok') return p;
  const plane = planeFromPointNormal(vertices[0], n.value);
  if (plane.kind !== 'ok') return p;
  const f = closestPointOnPlane(p, plane.value);
  return f.kind === 'ok' ? f.value : p;
}

function freeIn(c: Construction, id: string): FreeObject | undefined {
  const o = c.objects.find((x) => x.id === id);
  return o && !('op' in o) ? o : undefined;
}

/** The handle of part `i` of `o`, in the evaluation `e`. */
function handleOf(e: Evaluation, o: FreeObject, parts: readonly HandlePart[], i: number): Handle {
  const dim = e.construction.dimension;
  const part = parts[i];
  const tailId = o.type === 'vector' ? o.tail : undefined;
  const tailNow = (): Vec3 => {
    const r = tailId === undefined ? undefined : e.get(tailId);
    return r?.kind === 'ok' ? (r.value as Vec3) : ORIGIN;
  };
  const values = handleValues(o);
  const base = part.kind === 'tip' ? baseOf(o, values, tailNow) : undefined;
  const position = base ? add(base, values[i]) : values[i];
  const baseHandle = part.kind !== 'tip' ? undefined
    : o.type === 'vector' ? (tailId !== undefined && freeIn(e.construction, tailId) ? tailId : undefined)
      : parts[0].name;
  const apply = (c: Construction, to: Vec3): Construction => {
    const cur = freeIn(c, o.id);
    if (!cur || cur.type !== o.type || handleParts(cur).length !== parts.length) return c;
    const vals = handleValues(cur).slice();
    let p = flat(to, c.dimension);
    if (cur.type === 'polygon' && c.dimension === 3) p = intoPlaneOf(vals, p);
    if (part.kind === 'tip' && cur.type === 'plane') {
      // A plane stores no point of its own, and the point its handle shows (the one nearest the
      // origin) slides when the plane turns: the normal turns about the point this handle was
      // made at (a drag's start), else each move of a drag would start from another point.
      vals[0] = base!;
      p = flat(sub(p, base!), c.dimension);
    } else if (part.kind === 'tip') {
      // A vector's tail is read in `c` when it is a free point there (it may have moved); a derived tail is the one of `e`.
      const tail = () => (tailId !== undefined ? (freeIn(c, tailId)?.value as Vec3 | undefined) : undefined) ?? tailNow();
      p = flat(sub(p, baseOf(cur, vals, tail)), c.dimension);
    }
    vals[i] = p;
    const r = setValue(c, o.id, valueFromHandles(cur, vals));
    return r.kind === 'ok' ? r.construction : c;
  };
  return {
    name: part.name, objectId: o.id, role: part.role, description: part.description, kind: part.kind, hidden: o.hidden === true,
    position: flat(position, dim), value: values[i], ...(base ? { base } : {}), ...(baseHandle ? { baseHandle } : {}), apply,
  };
}

/** Every handle of the construction's free objects, in the construction's order (a plane's point before its normal). */
export function handlesOf(e: Evaluation): readonly Handle[] {
  const out: Handle[] = [];
  for (const o of e.construction.objects) {
    if ('op' in o) continue;
    const parts = handleParts(o);
    for (let i = 0; i < parts.length; i++) out.push(handleOf(e, o, parts, i));
  }
  return out;
}

/** The slider of a free scalar: its own range, or (when it has none) one around its value, at least ±10; step 0.1 by default. */
export function sliderOf(o: FreeScalar): Slider {
  const span = Math.max(10, 2 * Math.abs(o.value));
  const min = o.min ?? Math.min(-span, o.value, o.max ?? Infinity);
  const max = o.max ?? Math.max(span, o.value, o.min ?? -Infinity);
  return { id: o.id, description: o.label ? `number ${o.id} (${o.label})` : `number ${o.id}`, value: o.value, min, max, step: o.step ?? 0.1 };
}

/** The sliders of the construction's free scalars, in its order. */
export function slidersOf(c: Construction): readonly Slider[] {
  return c.objects.flatMap((o) => ('op' in o || o.type !== 'scalar' ? [] : [sliderOf(o)]));
}
