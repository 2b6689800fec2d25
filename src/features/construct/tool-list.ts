/**
 * The tool bar's tools: one per free object type (a point, a vector, a free line… placed with
 * clicks on the ground) and one per row of the op table (cross, foot on plane, intersect ray
 * sphere… built from picked objects), grouped as the op table groups them. Each tool lists the
 * slots it fills, in order, which the tool session (tools.ts) asks for one by one.
 */
import { OPS, slotWords, type ArgType, type ObjectType, type OpGroup, type OpRow } from '../../construct';

/**
 * What a slot takes: `place` — a place on the ground, or a point (its position, copied);
 * `tail` — a point (kept as the vector's tail), or a place, which makes a new point there;
 * `arg` — an object of the op's argument type; a place makes a new point when the type takes
 * points, a number a new scalar when it takes scalars.
 */
export type SlotKind = { readonly kind: 'place' } | { readonly kind: 'tail' } | { readonly kind: 'arg'; readonly type: ArgType };

/** One slot of a tool: its name in the formula ("u", "P"), what it takes, and that in words. */
export interface ToolSlot {
  readonly name: string;
  readonly takes: SlotKind;
  /** What it takes: "a point or a vector", "a place or a point". */
  readonly words: string;
  /** The same without articles, after an ordinal: "point or vector", "place or point". */
  readonly noun: string;
  /** True when a click on the ground fills it (a new point, or a place). */
  readonly ground: boolean;
}

/** The groups of the tool bar: new free objects, then the op table's groups. */
export type ToolGroupId = 'create' | OpGroup;

/** One tool. */
export interface Tool {
  /** "free:point", "op:cross". */
  readonly id: string;
  readonly kind: 'free' | 'op';
  /** Short label for the button ("cross", "free segment"). */
  readonly label: string;
  /** What it makes, in words (the op's title). */
  readonly title: string;
  readonly group: ToolGroupId;
  readonly slots: readonly ToolSlot[];
  /** The last slot repeats, min to max times in all (a polygon's vertices): finish when enough. */
  readonly variadic?: { readonly min: number; readonly max: number };
  /** The type of the object it makes. */
  readonly result: ObjectType;
  /** The op it adds (op tools). */
  readonly op?: string;
  /** The dimensions it is offered in. */
  readonly dimensions: readonly (2 | 3)[];
}

/** A group of the tool bar. */
export interface ToolGroup {
  readonly id: ToolGroupId;
  readonly label: string;
  readonly tools: readonly Tool[];
}

const GROUP_LABELS: Readonly<Record<ToolGroupId, string>> = {
  create: 'New objects', build: 'Build', arithmetic: 'Arithmetic', measure: 'Measure', projection: 'Project',
  reflection: 'Reflect', distance: 'Distance', intersection: 'Intersect', orientation: 'Orientation',
};

const PLACE: SlotKind = { kind: 'place' };
const place = (name: string): ToolSlot => ({ name, takes: PLACE, words: 'a place or a point', noun: 'place or point', ground: true });
const BOTH: readonly (2 | 3)[] = [2, 3];

function free(type: ObjectType, label: string, title: string, slots: readonly ToolSlot[], extra: Partial<Tool> = {}): Tool {
  return { id: `free:${type}`, kind: 'free', label, title, group: 'create', slots, result: type, dimensions: BOTH, ...extra };
}

/** The tools that make free objects (their values are their own; drag their handles). */
const FREE_TOOLS: readonly Tool[] = [
  free('point', 'point', 'a free point: click a place', [place('P')]),
  free('vector', 'vector', 'a free vector: pick its tail (a point, or a place for a new one), then its tip', [
    { name: 'tail', takes: { kind: 'tail' }, words: 'a point or a place', noun: 'point or place', ground: true }, place('tip'),
  ]),
  free('line', 'free line', 'a free line through two places', [place('p'), place('q')]),
  free('ray', 'free ray', 'a free ray from a place through another', [place('p'), place('q')]),
  free('segment', 'free segment', 'a free segment between two places', [place('p'), place('q')]),
  free('plane', 'free plane', 'a free plane through three places', [place('a'), place('b'), place('c')], { dimensions: [3] }),
  free('sphere', 'free sphere', 'a free sphere: its centre, then a place on its surface', [place('C'), place('surface')]),
  free('polygon', 'free polygon', 'a free polygon: its vertices in order, then finish (or pick the first vertex again)', [place('vertex')], { variadic: { min: 3, max: 64 } }),
  free('scalar', 'number', 'a number with a slider', []),
];

function slotOfArg(a: { readonly name: string; readonly type: ArgType }): ToolSlot {
  const points = a.type === 'point' || a.type === 'vec';
  const noun = a.type === 'vec' ? 'point or vector' : a.type === 'linear' ? 'line, ray or segment' : a.type;
  return { name: a.name, takes: { kind: 'arg', type: a.type }, words: slotWords(a.type), noun, ground: points };
}

function opTool(row: OpRow): Tool {
  const tool: Tool = {
    id: `op:${row.name}`, kind: 'op', label: row.name.replace(/-/g, ' '), title: row.title, group: row.group,
    slots: row.args.map(slotOfArg), result: row.result, op: row.name, dimensions: row.dimensions,
  };
  return row.variadic ? { ...tool, variadic: row.variadic } : tool;
}

const ALL_TOOLS: readonly Tool[] = [...FREE_TOOLS, ...OPS.map(opTool)];
const BY_ID: ReadonlyMap<string, Tool> = new Map(ALL_TOOLS.map((t) => [t.id, t]));

/** Every tool offered in a construction of this dimension, grouped (new objects first, then the op table's groups in its order). */
export function toolGroups(dimension: 2 | 3): readonly ToolGroup[] {
  const groups = new Map<ToolGroupId, Tool[]>();
  for (const t of ALL_TOOLS) {
    if (!t.dimensions.includes(dimension)) continue;
    const list = groups.get(t.group) ?? [];
    list.push(t);
    groups.set(t.group, list);
  }
  return [...groups].map(([id, tools]) => ({ id, label: GROUP_LABELS[id], tools }));
}

/** The tool with this id ("free:point", "op:cross"), or undefined. */
export function toolById(id: string): Tool | undefined {
  return BY_ID.get(id);
}
