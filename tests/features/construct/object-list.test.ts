// The object list's rows and the delete plan.
import { describe, expect, it } from 'vitest';
import { evaluate, removeWithDependents, setAnswer } from '../../../src/construct';
import { deletePlan, objectRows } from '../../../src/features/construct/object-list';
import { build, MIXED, MIXED_2D, ok } from './fixture';

const c = ok(setAnswer(build(MIXED), 'n'));
const rows = new Map(objectRows(evaluate(c)).map((r) => [r.id, r]));

describe('objectRows', () => {
  it('one row per object, in order', () => {
    expect([...rows.keys()]).toEqual(c.objects.map((o) => o.id));
  });

  it('a free object: its value as text by the display rule, its colour, no op', () => {
    expect(rows.get('Q')).toEqual({
      id: 'Q', label: 'Q', type: 'point', value: '(4, 0, −1)', reason: null, root: null, shown: true, color: { name: 'input2' }, free: true, answer: false,
    });
    expect(rows.get('k')!.value).toBe('2.5');
    expect(rows.get('r')!.value).toBe('(0.2, 0.1, 5) + t ⟨0, 0, −1⟩, t ≥ 0');
    expect(rows.get('g')).toMatchObject({ value: '(0, 0, 0) + t ⟨2, 0, 0⟩, 0 ≤ t ≤ 1', color: { name: 'input', hex: '#ff8800' } });
    expect(rows.get('π')!.value).toBe('⟨0, 0, 1⟩ • P = 1');
    expect(rows.get('S')!.value).toBe('centre (0, 0, 0), radius 2');
    expect(rows.get('T')!.value).toBe('(−1, −1, 1) → (1, −1, 1) → (1, 1, 1) → (−1, 1, 1)');
  });

  it('a derived object: its op, title and arguments; results coloured as results; the answer marked', () => {
    expect(rows.get('n')).toMatchObject({
      label: 'u × v', type: 'vector', value: '⟨2, −6, 5⟩', free: false, answer: true, color: { name: 'result' },
      op: { name: 'cross', title: 'cross product a × b', args: ['u', 'v'] },
    });
    expect(rows.get('d')!.value).toBe('2');
    expect(rows.get('H')!.color).toEqual({ name: 'hit' });
    expect(rows.get('hidden')!.shown).toBe(false);
  });

  it('an undefined object: no value, the reason in words and its root', () => {
    expect(rows.get('none')).toMatchObject({ value: null, root: 'none', reason: 'z is the zero vector: it has no direction, so no unit vector' });
  });

  it('2D values have two coordinates; rounding noise is not shown', () => {
    const two = new Map(objectRows(evaluate(build([...MIXED_2D, { id: 'tenth', type: 'scalar', value: 0.1 }, { id: 'h', op: 'sum', args: ['u', 'u'] }], 2))).map((r) => [r.id, r]));
    expect(two.get('P')!.value).toBe('(1, 2)');
    expect(two.get('h')!.value).toBe('⟨6, 2⟩');
    const noisy = objectRows(evaluate(build([{ id: 'a', type: 'vector', value: [0.1, 0.2, 0] }, { id: 'b', type: 'vector', value: [0.2, 0, 0] }, { id: 's', op: 'sum', args: ['a', 'b'] }])));
    expect(noisy[2].value).toBe('⟨0.3, 0.2, 0⟩');
  });
});

describe('deletePlan', () => {
  it('lists what goes with an object, as removeWithDependents removes it', () => {
    const plan = deletePlan(c, 'u')!;
    expect(plan.dependents).toEqual(['n', 'ku', 'hidden']);
    expect(plan.message).toBe('Delete u and the 3 objects built from it: n, ku, hidden?');
    expect([...removeWithDependents(c, 'u').removed].sort()).toEqual(['u', ...plan.dependents].sort());
    expect(deletePlan(c, 'S')!.message).toBe('Delete S and the object built from it: H?');
    expect(deletePlan(c, 'n')!.message).toBe('Delete n?');
    expect(deletePlan(c, 'nope')).toBeNull();
  });
});
