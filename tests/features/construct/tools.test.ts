// The tool bar and tool sessions: a tool per free type and per op row, grouped as the op table;
// a session picks its slots one by one (ids, places, numbers), refuses wrong types with a
// message, says what it waits for, and completes with the new objects (fresh ids).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { OPS, evaluate, type Construction } from '../../../src/construct';
import { cancel, finish, pick, start, toolById, toolGroups, type PickTarget, type ToolStep } from '../../../src/features/construct/tools';
import { build, MIXED } from './fixture';

const c = build(MIXED);

/** Runs a session: start, then each pick must be taken; the last step is returned. */
function session(k: Construction, tool: string, targets: readonly PickTarget[]): ToolStep {
  let step = start(k, tool);
  for (const t of targets) {
    if (step.kind !== 'waiting') throw new Error(`expected to wait, got ${step.kind}: ${'message' in step ? step.message : ''}`);
    step = pick(k, step.session, t);
  }
  return step;
}

function completed(step: ToolStep) {
  if (step.kind !== 'complete') throw new Error(`expected complete, got ${step.kind}: ${'message' in step ? step.message : ''}`);
  return step;
}

const added = (step: ToolStep) => {
  const s = completed(step);
  return s.added.map((id) => s.construction.objects.find((o) => o.id === id));
};

describe('toolGroups', () => {
  it('3D: new objects first, then every op row in its group, in the table’s order', () => {
    const groups = toolGroups(3);
    expect(groups[0].id).toBe('create');
    expect(groups[0].tools.map((t) => t.id)).toEqual(['free:point', 'free:vector', 'free:line', 'free:ray', 'free:segment', 'free:plane', 'free:sphere', 'free:polygon', 'free:scalar']);
    const ops = groups.slice(1).flatMap((g) => g.tools);
    expect(ops.map((t) => t.op)).toEqual(OPS.map((r) => r.name));
    expect(groups.slice(1).map((g) => g.id)).toEqual([...new Set(OPS.map((r) => r.group))]);
    for (const g of groups) for (const t of g.tools) expect(t.group).toBe(g.id);
  });

  it('2D: no 3D-only op, no free plane', () => {
    const ids = toolGroups(2).flatMap((g) => g.tools.map((t) => t.id));
    expect(ids).not.toContain('free:plane');
    expect(ids).not.toContain('op:cross');
    expect(ids).toContain('op:dot');
    expect(ids.length).toBe(9 - 1 + OPS.filter((r) => r.dimensions.includes(2)).length);
  });

  it('each op tool lists its arguments, with a short label', () => {
    const t = toolById('op:foot-on-plane')!;
    expect(t).toMatchObject({ label: 'foot on plane', kind: 'op', result: 'point', group: 'projection' });
    expect(t.slots.map((s) => [s.name, s.words, s.noun, s.ground])).toEqual([['p', 'a point', 'point', true], ['π', 'a plane', 'plane', false]]);
    expect(toolById('op:cross')!.slots[0]).toMatchObject({ words: 'a point or a vector', noun: 'point or vector' });
  });
});

describe('a session', () => {
  it('cross: says what it waits for, refuses a plane, completes with a fresh id', () => {
    let step = start(c, 'op:cross');
    expect(step).toMatchObject({ kind: 'waiting', prompt: 'cross: pick the first point or vector (a), or a place for a new point' });
    if (step.kind !== 'waiting') return;
    step = pick(c, step.session, 'u');
    expect(step).toMatchObject({ kind: 'waiting', prompt: 'cross: pick the second point or vector (b), or a place for a new point' });
    if (step.kind !== 'waiting') return;
    const refused = pick(c, step.session, 'π');
    expect(refused).toMatchObject({ kind: 'refused', message: 'cross: b must be a point or a vector; π is a plane', prompt: step.prompt });
    if (refused.kind !== 'refused') return;
    const none = pick(c, refused.session, 'nope');
    expect(none).toMatchObject({ kind: 'refused', message: 'cross: there is no object “nope”' });
    const done = completed(pick(c, refused.session, 'w'));
    expect(done.created).toBe('v1');
    expect(done.added).toEqual(['v1']);
    expect(done.message).toBe('added v1 = cross(u, w)');
    expect(evaluate(done.construction).get('v1')!.kind).toBe('ok');
  });

  it('a place on the ground in a point slot places a new point first', () => {
    const objs = added(session(c, 'op:line-through', [[1, 1, 1], 'P']));
    expect(objs).toEqual([{ id: 'P1', type: 'point', value: [1, 1, 1] }, { id: 'l1', op: 'line-through', args: ['P1', 'P'] }]);
    const two = added(session(c, 'op:segment', [[0, 0, 5], [0, 1, 5]]));
    expect(two.map((o) => o!.id)).toEqual(['P1', 'P2', 's']);
  });

  it('a place where no point goes, and a number where no scalar goes, are refused; a number makes a scalar', () => {
    const s = start(c, 'op:normalize');
    if (s.kind !== 'waiting') throw new Error('not waiting');
    expect(pick(c, s.session, [1, 2, 3])).toMatchObject({ kind: 'refused', message: 'normalize: v must be a vector, not a place' });
    expect(pick(c, s.session, 2)).toMatchObject({ kind: 'refused', message: 'normalize: v must be a vector, not a number' });
    const objs = added(session(c, 'op:scale', ['u', 3]));
    expect(objs).toEqual([{ id: 'k1', type: 'scalar', value: 3, min: -10, max: 10, step: 0.1 }, { id: 'v1', op: 'scale', args: ['u', 'k1'] }]);
  });

  it('Escape cancels: nothing is added', () => {
    const s = start(c, 'op:dot');
    if (s.kind !== 'waiting') throw new Error('not waiting');
    const p = pick(c, s.session, 'u');
    if (p.kind !== 'waiting') throw new Error('not waiting');
    expect(cancel(p.session)).toEqual({ kind: 'cancelled', message: 'dot cancelled' });
  });

  it('an unknown tool, or a 3D tool in 2D, does not start', () => {
    expect(start(c, 'op:crosss')).toMatchObject({ kind: 'cancelled' });
    expect(start(build([], 2), 'op:cross')).toEqual({ kind: 'cancelled', message: 'cross: only in a 3D construction' });
  });

  it('free tools: a point, a vector from a new point, a free segment, a sphere, a number', () => {
    expect(added(session(c, 'free:point', [[1, 0, 0]]))).toEqual([{ id: 'P1', type: 'point', value: [1, 0, 0] }]);
    expect(added(session(c, 'free:vector', [[1, 1, 1], [2, 3, 4]]))).toEqual([
      { id: 'P1', type: 'point', value: [1, 1, 1] }, { id: 'v1', type: 'vector', value: [1, 2, 3], tail: 'P1' },
    ]);
    expect(added(session(c, 'free:vector', ['P', 'Q']))).toEqual([{ id: 'v1', type: 'vector', value: [3, -2, -4], tail: 'P' }]);
    expect(added(session(c, 'free:segment', ['P', [0, 0, 0]]))).toEqual([{ id: 's', type: 'segment', value: { origin: [1, 2, 3], direction: [-1, -2, -3] } }]);
    expect(added(session(c, 'free:sphere', [[0, 0, 0], [0, 3, 4]]))).toEqual([{ id: 'S1', type: 'sphere', value: { center: [0, 0, 0], radius: 5 } }]);
    expect(added(start(c, 'free:scalar'))).toEqual([{ id: 'k1', type: 'scalar', value: 1, min: -10, max: 10, step: 0.1 }]);
    expect(session(c, 'free:point', ['π'])).toMatchObject({ kind: 'refused', message: 'point: P must be a place or a point; π is a plane' });
  });

  it('a free plane through three places on one line is refused at the last pick, which can be picked again', () => {
    const last = session(c, 'free:plane', [[0, 0, 0], [1, 0, 0], [2, 0, 0]]);
    expect(last).toMatchObject({ kind: 'refused', prompt: 'free plane: pick the third place or point (c)' });
    if (last.kind !== 'refused') return;
    expect(last.session.picks).toHaveLength(2);
    expect(added(pick(c, last.session, [0, 1, 0]))[0]).toMatchObject({ id: 'π1', type: 'plane' });
  });

  it('polygons: finish, or pick the first vertex again; too few is refused', () => {
    const three = session(c, 'free:polygon', [[0, 0, 0], [1, 0, 0], [1, 1, 0]]);
    if (three.kind !== 'waiting') throw new Error('not waiting');
    expect(three.prompt).toBe('free polygon: pick vertex 4 (a place or a point), or finish');
    expect(added(finish(c, three.session))[0]).toMatchObject({ id: 'Q1', type: 'polygon' });
    expect(added(pick(c, three.session, [0, 0, 0]))[0]).toMatchObject({ id: 'Q1', type: 'polygon', value: [[0, 0, 0], [1, 0, 0], [1, 1, 0]] });
    const op = session(c, 'op:polygon', ['P', 'Q', [0, 0, 0]]);
    if (op.kind !== 'waiting') throw new Error('not waiting');
    expect(op.prompt).toBe('polygon: pick vertex 4 (a point, or a place for a new point), or finish');
    expect(added(pick(c, op.session, 'P')).at(-1)).toEqual({ id: 'Q1', op: 'polygon', args: ['P', 'Q', 'P1'] });
    const two = session(c, 'op:polygon', ['P', 'Q']);
    if (two.kind !== 'waiting') throw new Error('not waiting');
    expect(finish(c, two.session)).toMatchObject({ kind: 'refused', message: 'polygon: at least 3 picks are needed, 2 so far' });
  });

  it('2D: places are put in z = 0', () => {
    const k = build([], 2);
    expect(added(session(k, 'free:point', [[1, 2, 3]]))).toEqual([{ id: 'P', type: 'point', value: [1, 2, 0] }]);
  });

  it('property (keyboard): every op tool completes from ids alone, with args of the slots’ types', () => {
    const rows = OPS.filter((r) => r.dimensions.includes(3));
    fc.assert(fc.property(fc.constantFrom(...rows), fc.array(fc.nat(), { minLength: 8, maxLength: 8 }), (row, choices) => {
      let step = start(c, `op:${row.name}`);
      const picked: string[] = [];
      const e = evaluate(c);
      for (let i = 0; step.kind === 'waiting'; i++) {
        const slot = step.session.tool.slots[Math.min(i, step.session.tool.slots.length - 1)];
        const fits = c.objects.filter((o) => slot.takes.kind === 'arg' && (slot.takes.type === e.get(o.id)!.type || (slot.takes.type === 'vec' && ['point', 'vector'].includes(e.get(o.id)!.type)) || (slot.takes.type === 'linear' && ['line', 'ray', 'segment'].includes(e.get(o.id)!.type))));
        expect(fits.length, `${row.name} ${slot.name}`).toBeGreaterThan(0);
        const id = fits[choices[i % choices.length] % fits.length].id;
        picked.push(id);
        step = pick(c, step.session, id);
        if (step.kind === 'waiting' && row.variadic && picked.length >= row.variadic.min) step = finish(c, step.session);
      }
      const done = completed(step);
      expect(done.construction.objects.at(-1)).toEqual({ id: done.created, op: row.name, args: picked });
    }), { numRuns: 200 });
  });
});
