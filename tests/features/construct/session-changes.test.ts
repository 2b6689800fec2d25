// What ConstructSession.onChange says changed (src/features/construct/ui/session.ts): `rulesBegan`
// only when rules not in force before are set — a task began, and the panel unfolds its tools
// then, not on every render — never for the same rules again, nor when they are taken away.
import { describe, expect, it } from 'vitest';
import type { LabCore } from '../../../src/shell/lab/lab-types';
import { ConstructSession, type ConstructRules, type SessionChange } from '../../../src/features/construct/ui/session';

const rules = (answer: string): ConstructRules => ({ given: new Set(), locked: new Set(), tools: new Set(['dot']), answer });

describe('ConstructSession.onChange', () => {
  it('rulesBegan for new rules only; each setRules is told', () => {
    // Not shown (no demo of its own in the lab): setting rules redefines nothing.
    const session = new ConstructSession({ currentDemo: null } as unknown as LabCore);
    const seen: SessionChange[] = [];
    const off = session.onChange((c) => seen.push(c));
    const a = rules('p'), b = rules('q');
    session.setRules(a);
    session.setRules(a);
    session.setRules(b);
    session.setRules(null);
    session.setRules(null);
    session.setRules(b);
    expect(seen.map((c) => c.rulesBegan)).toEqual([true, false, true, false, false, true]);
    expect(session.rules).toBe(b);
    off();
    session.setRules(a);
    expect(seen).toHaveLength(6);
  });
});
