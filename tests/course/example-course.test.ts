import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { readCourseText } from '../../src/course/catalogue';

const file = resolve(import.meta.dirname, '../../public/courses/vector-geometry-basics.json');

describe('the example course shipped with the package', () => {
  it('parses, with 8 to 10 steps and a built-in task on most of them', async () => {
    const parsed = await readCourseText(readFileSync(file, 'utf8'));
    expect(parsed.kind === 'invalid' ? parsed.errors : []).toEqual([]);
    if (parsed.kind !== 'ok') return;
    const { course } = parsed;
    expect(course.steps.length).toBeGreaterThanOrEqual(8);
    expect(course.steps.length).toBeLessThanOrEqual(10);
    expect(course.steps.filter((s) => s.task?.kind === 'builtin').length).toBeGreaterThanOrEqual(8);
    expect(course.passingScore).toBe(0.7);
  });
});
