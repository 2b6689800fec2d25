// The task bar's pure helper (src/features/tasks/task-panel.ts): how it names the inputs a task locks.
import { describe, expect, it } from 'vitest';
import { listText } from '../../../src/features/tasks/task-panel';

describe('the task bar', () => {
  it('names the locked inputs in plain English', () => {
    expect(listText([])).toBe('');
    expect(listText(['u'])).toBe('u');
    expect(listText(['P', 'Q'])).toBe('P and Q');
    expect(listText(['P0', 'C', 'r'])).toBe('P0, C and r');
  });
});
