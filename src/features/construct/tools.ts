/**
 * A tool session, as a pure reducer: `start` a tool, then `pick` targets one by one — an
 * existing object by id (which is also the keyboard's way: no pointer needed), a place on the
 * ground (a new point is placed there first when the slot takes a point), or a number for a
 * slot that takes a scalar. A target of the wrong type is refused with a message; every step
 * says in words what the tool waits for next; the last pick returns the new construction with
 * the new objects (fresh ids). `cancel` (Escape) ends a session without changing anything.
 */
import { accepts, addDerived, addFree, evaluate, type Construction, type ObjectType } from '../../construct';
import type { Vec3 } from '../../core/types';
import { toolById, type Tool, type ToolSlot } from './tool-list';

export { toolById, toolGroups, type SlotKind, type Tool, type ToolGroup, type ToolGroupId, type ToolSlot } from './tool-list';

/** What a pick names: an object's id, a place on the ground [x, y, z], or a number (a new scalar). */
export type PickTarget = string | Vec3 | number;

/** One filled slot: an object (existing or new) or a place. */
export type Picked = { readonly id: string } | { readonly place: Vec3 };

/** A tool in use: the slots filled so far and the objects it will add (new points and numbers first). */
export interface ToolSession {
  readonly tool: Tool;
  readonly picks: readonly Picked[];
  /** New free objects made by picks (JSON for addFree), added with the result. */
  readonly pending: readonly Readonly<Record<string, unknown>>[];
}

/** Where a session stands after a step. */
export type ToolStep =
  | { readonly kind: 'waiting'; readonly session: ToolSession; readonly prompt: string }
  | { readonly kind: 'refused'; readonly session: ToolSession; readonly message: string; readonly prompt: string }
  | { readonly kind: 'complete'; readonly construction: Construction; readonly added: readonly string[]; readonly created: string; readonly message: string }
  | { readonly kind: 'cancelled'; readonly message: string };

/** The id prefix of a new object of each type ("P", "P1", "P2"…). */
const PREFIX: Readonly<Record<ObjectType, string>> = { scalar: 'k', point: 'P', vector: 'v', line: 'l', ray: 'r', segment: 's', plane: 'π', sphere: 'S', polygon: 'Q' };
const ORDINALS = ['first', 'second', 'third', 'fourth', 'fifth'];

type Json = Readonly<Record<string, unknown>>;

function slotAt(tool: Tool, i: number): ToolSlot | undefined {
  return tool.variadic ? tool.slots[Math.min(i, tool.slots.length - 1)] : tool.slots[i];
}

/** The words for what the session waits for ("cross: pick the second point or vector (b)"). */
export function promptOf(session: ToolSession): string {
  const { tool, picks } = session;
  const i = picks.length;
  const slot = slotAt(tool, i)!;
  const ground = slot.ground && slot.takes.kind === 'arg' ? ', or a place for a new point' : '';
  if (tool.variadic) {
    const done = i >= tool.variadic.min ? ', or finish' : '';
    // Only a polygon repeats its last slot: its vertices.
    return `${tool.label}: pick vertex ${i + 1} (${slot.words}${ground})${done}`;
  }
  const what = tool.slots.length > 1 ? `the ${ORDINALS[i] ?? 'next'} ${slot.noun}` : slot.words;
  return `${tool.label}: pick ${what} (${slot.name})${ground}`;
}

const waiting = (session: ToolSession): ToolStep => ({ kind: 'waiting', session, prompt: promptOf(session) });
const refuse = (session: ToolSession, message: string): ToolStep => ({ kind: 'refused', session, message: `${session.tool.label}: ${message}`, prompt: promptOf(session) });

/** An id not used by `c` nor by the session's new objects. */
function fresh(c: Construction, pending: readonly Json[], prefix: string): string {
  const used = new Set([...c.objects.map((o) => o.id), ...pending.map((o) => o.id as string)]);
  if (!used.has(prefix)) return prefix;
  for (let n = 1; ; n++) if (!used.has(`${prefix}${n}`)) return `${prefix}${n}`;
}

/** Adds the objects in order; the construction, or the first problem. */
function addAll(c: Construction, objects: readonly Json[]): { construction: Construction } | { message: string } {
  let out = c;
  for (const o of objects) {
    const r = o.op === undefined ? addFree(out, o) : addDerived(out, o);
    if (r.kind !== 'ok') return { message: r.errors[0]?.message ?? 'refused' };
    out = r.construction;
  }
  return { construction: out };
}

/** Starts a tool (by id or as listed). A tool without slots (a number) completes at once. */
export function start(c: Construction, tool: Tool | string): ToolStep {
  const t = typeof tool === 'string' ? toolById(tool) : tool;
  if (!t) return { kind: 'cancelled', message: `there is no tool “${String(tool).slice(0, 40)}”` };
  if (!t.dimensions.includes(c.dimension)) return { kind: 'cancelled', message: `${t.label}: only in a 3D construction` };
  const session: ToolSession = { tool: t, picks: [], pending: [] };
  return t.slots.length === 0 ? complete(c, session) : waiting(session);
}

/** Ends a session (Escape): nothing is added. */
export function cancel(session: ToolSession): ToolStep {
  return { kind: 'cancelled', message: `${session.tool.label} cancelled` };
}

/** A difference of places rounded to 1e-9: a vector between two typed or clicked places keeps their short decimals. */
function tidy(x: number): number {
  const r = Math.round(x * 1e9) / 1e9;
  return r === 0 ? 0 : r;
}

/** The free value a free tool's places make (a vector's is its tip minus its tail). */
function freeValue(c: Construction, s: ToolSession, places: readonly Vec3[], ids: readonly string[]): unknown {
  switch (s.tool.result) {
    case 'point': return places[0];
    case 'vector': { const tail = pointValue(c, s, ids[0]); return places[1].map((x, i) => tidy(x - tail[i])); }
    case 'line':
    case 'ray':
    case 'segment':
    case 'plane': return { points: places };
    case 'sphere': return { center: places[0], radius: Math.hypot(...places[1].map((x, i) => x - places[0][i])) };
    case 'polygon': return places;
    case 'scalar': return 1;
  }
}

/** The objects a complete session makes (its new points and numbers, then the result), and the result's id. */
function resultObjects(c: Construction, s: ToolSession): { objects: Json[]; id: string } {
  const { tool, picks } = s;
  const id = fresh(c, s.pending, PREFIX[tool.result]);
  const ids = picks.map((p) => ('id' in p ? p.id : ''));
  const places = picks.map((p) => ('place' in p ? p.place : ([0, 0, 0] as Vec3)));
  if (tool.kind === 'op') return { objects: [...s.pending, { id, op: tool.op, args: ids }], id };
  const extra = tool.result === 'scalar' ? { min: -10, max: 10, step: 0.1 } : tool.result === 'vector' ? { tail: ids[0] } : {};
  return { objects: [...s.pending, { id, type: tool.result, value: freeValue(c, s, places, ids), ...extra }], id };
}

/** The position of the point `id`: a new one's value, or an existing one's evaluated value (the origin when undefined). */
function pointValue(c: Construction, s: ToolSession, id: string): Vec3 {
  const made = s.pending.find((o) => o.id === id);
  if (made) return made.value as Vec3;
  const r = evaluate(c).get(id);
  return r?.kind === 'ok' && r.type === 'point' ? (r.value as Vec3) : [0, 0, 0];
}

/**
 * Adds the session's objects. When the format refuses them (three places on one line for a
 * plane, a polygon bent out of its plane), the session stays open: without its last pick when
 * that pick completed it (`dropLast`), as it was when finishing did.
 */
function complete(c: Construction, s: ToolSession, dropLast = false): ToolStep {
  const { objects, id } = resultObjects(c, s);
  const r = addAll(c, objects);
  if ('message' in r) {
    if (s.picks.length === 0) return { kind: 'cancelled', message: `${s.tool.label}: ${r.message}` };
    return refuse(dropLast ? { ...s, picks: s.picks.slice(0, -1), pending: trimPending(s) } : s, r.message);
  }
  const made = s.tool.kind === 'op' ? `${id} = ${s.tool.op}(${(objects.at(-1)!.args as string[]).join(', ')})` : `${s.tool.label.replace(/^free /, '')} ${id}`;
  return { kind: 'complete', construction: r.construction, added: objects.map((o) => o.id as string), created: id, message: `added ${made}` };
}

/** The pending objects without the one the last pick made (when it made one). */
function trimPending(s: ToolSession): readonly Json[] {
  const last = s.picks.at(-1);
  return last && 'id' in last && s.pending.at(-1)?.id === last.id ? s.pending.slice(0, -1) : s.pending;
}

/** The next step once `picked` (and any new object it made) fills the next slot. */
function advance(c: Construction, s: ToolSession, picked: Picked, made?: Json): ToolStep {
  const next: ToolSession = { ...s, picks: [...s.picks, picked], pending: made ? [...s.pending, made] : s.pending };
  const n = next.picks.length;
  const max = s.tool.variadic ? s.tool.variadic.max : s.tool.slots.length;
  return n >= max ? complete(c, next, true) : waiting(next);
}

const isPlace = (t: PickTarget): t is Vec3 => Array.isArray(t);

/** Fills the session's next slot with `target` (see {@link PickTarget}); refuses a target the slot does not take. */
export function pick(c: Construction, session: ToolSession, target: PickTarget): ToolStep {
  const slot = slotAt(session.tool, session.picks.length);
  if (!slot) return complete(c, session);
  const dim = c.dimension;
  if (isPlace(target) && (target.length !== 3 || !target.every(Number.isFinite))) return refuse(session, 'a place has three finite coordinates');
  const at = (p: Vec3): Vec3 => (dim === 2 ? [p[0], p[1], 0] : [p[0], p[1], p[2]]);
  const newPoint = (p: Vec3): Json => ({ id: fresh(c, session.pending, 'P'), type: 'point', value: at(p) });
  const typeOf = (id: string): ObjectType | undefined => {
    const made = session.pending.find((o) => o.id === id);
    if (made) return made.type as ObjectType;
    return evaluate(c).get(id)?.type;
  };
  if (typeof target === 'number') {
    if (slot.takes.kind !== 'arg' || slot.takes.type !== 'scalar' || !Number.isFinite(target)) return refuse(session, `${slot.name} must be ${slot.words}, not a number`);
    const span = Math.max(10, 2 * Math.abs(target));
    const made = { id: fresh(c, session.pending, 'k'), type: 'scalar', value: target, min: -span, max: span, step: 0.1 };
    return advance(c, session, { id: made.id }, made);
  }
  if (isPlace(target)) {
    if (slot.takes.kind === 'place') return placeOrClose(c, session, at(target));
    if (!slot.ground) return refuse(session, `${slot.name} must be ${slot.words}, not a place`);
    const made = newPoint(target);
    return advance(c, session, { id: made.id as string }, made);
  }
  const type = typeOf(target);
  if (type === undefined) return refuse(session, `there is no object “${target.slice(0, 40)}”`);
  if (slot.takes.kind === 'arg') {
    if (!accepts(slot.takes.type, type)) return refuse(session, `${slot.name} must be ${slot.words}; ${target} is a ${type}`);
    if (session.tool.variadic && session.picks.length >= session.tool.variadic.min && 'id' in session.picks[0] && session.picks[0].id === target) return complete(c, session);
    return advance(c, session, { id: target });
  }
  if (type !== 'point') return refuse(session, `${slot.name} must be ${slot.words}; ${target} is a ${type}`);
  if (slot.takes.kind === 'tail') return advance(c, session, { id: target });
  return placeOrClose(c, session, pointValue(c, session, target));
}

/** A place fills a place slot; in a polygon, the first vertex's place again closes it. */
function placeOrClose(c: Construction, s: ToolSession, p: Vec3): ToolStep {
  const first = s.picks[0];
  if (s.tool.variadic && s.picks.length >= s.tool.variadic.min && first && 'place' in first && first.place.every((x, i) => x === p[i])) return complete(c, s);
  return advance(c, s, { place: p });
}

/** Completes a variadic tool (a polygon) with the slots filled so far, when there are enough. */
export function finish(c: Construction, session: ToolSession): ToolStep {
  const v = session.tool.variadic;
  const n = session.picks.length;
  if (!v) return n >= session.tool.slots.length ? complete(c, session) : refuse(session, `${session.tool.slots.length - n} more to pick`);
  return n >= v.min ? complete(c, session) : refuse(session, `at least ${v.min} picks are needed, ${n} so far`);
}
