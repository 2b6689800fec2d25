import { describe, expect, it } from 'vitest';
import { findDemo } from '../../src/demos/registry';
import type { Course } from '../../src/course/format';
import { parseCourseData } from '../../src/course/parse';
import { goTo, keepWork, recordCheck, standing, startProgress } from '../../src/course/progress';
import { courseFingerprint, decodeProgress, encodeProgress } from '../../src/course/suspend';

function makeCourse(steps: number, withTasks = true): Course {
  const r = parseCourseData({
    format: 'vector-geometry-lab-course', version: 1, id: 'c', title: 'C',
    steps: Array.from({ length: steps }, (_, i) => ({ text: `Step ${i}`, demo: 'ray-sphere', ...(withTasks && i < steps - 1 ? { task: 'graze' } : {}) })),
  }, { findDemo });
  if (r.kind !== 'ok') throw new Error(r.errors.join('\n'));
  return r.course;
}

const ok = { passed: true, score: 1, finished: true, state: { v: [0, -2, 0] } };
const wrong = { passed: false, score: 0, finished: false, state: { v: [1, 0, 0] } };

describe('standing', () => {
  it('is completed once every step is seen and every task checked; the score is the mean of the best scores', () => {
    const course = makeCourse(3);
    let p = goTo(startProgress(course), 0);
    p = recordCheck(p, 0, ok);
    expect(standing(course, p, 0.7)).toMatchObject({ completed: false, success: 'unknown', tasksChecked: 1, scaled: 0.5, raw: 50 });
    p = recordCheck(goTo(p, 1), 1, wrong);
    expect(standing(course, p, 0.7).completed).toBe(false); // step 3 not seen
    p = goTo(p, 2);
    expect(standing(course, p, 0.7)).toMatchObject({ completed: true, success: 'failed', scaled: 0.5, raw: 50, progressMeasure: 1 });
    expect(standing(course, p, 0.5).success).toBe('passed');
    expect(standing(course, p, null).success).toBe('unknown');
    p = recordCheck(p, 1, ok);
    p = recordCheck(p, 1, wrong); // a worse check keeps the best
    expect(standing(course, p, 0.7)).toMatchObject({ success: 'passed', scaled: 1, tasksPassed: 2 });
    expect(p.steps[1]).toMatchObject({ checks: 3, passed: true, finished: true, score: 1 });
  });

  it('scores a course without tasks 1 once every step is seen', () => {
    const course = makeCourse(2, false);
    expect(standing(course, goTo(startProgress(course), 0), null)).toMatchObject({ completed: false, scaled: 0 });
    expect(standing(course, goTo(goTo(startProgress(course), 0), 1), null)).toMatchObject({ completed: true, scaled: 1, raw: 100 });
  });
});

describe('the progress text (suspend_data)', () => {
  it('reads back what it wrote: the place, the checks, the scores, the states', () => {
    const course = makeCourse(4);
    let p = recordCheck(goTo(startProgress(course), 0), 0, ok);
    p = keepWork(goTo(p, 2), 1, { state: { v: [1, 2, 3], r: 2 } });
    const text = encodeProgress(course, p, 4096);
    expect(decodeProgress(course, text)).toEqual(p);
  });

  it('keeps a construction step\'s construction, reads it back, and drops one the construction model refuses', () => {
    const r = parseCourseData({
      format: 'vector-geometry-lab-course', version: 1, id: 'k', title: 'K',
      steps: [{ text: 'Build it.', task: 'plane-normal' }, { text: 'A demo.', demo: 'ray-sphere' }],
    }, { findDemo });
    if (r.kind !== 'ok') throw new Error(r.errors.join('\n'));
    const course = r.course;
    const built = { version: 1, dimension: 3, objects: [{ id: 'A', type: 'point', value: [1, 1, 1] }, { id: 'B', type: 'point', value: [1, 0, 1] }, { id: 'C', type: 'point', value: [2, 1, 2] }, { id: 'e1', op: 'vector-between', args: ['A', 'B'] }, { id: 'e2', op: 'vector-between', args: ['A', 'C'] }, { id: 'N', op: 'cross', args: ['e1', 'e2'] }], answer: 'N' };
    let p = recordCheck(goTo(startProgress(course), 0), 0, { ...ok, state: null, construction: built });
    p = keepWork(goTo(p, 1), 0, { construction: built });
    const text = encodeProgress(course, p, 4096);
    expect(JSON.parse(text).k).toEqual({ 0: built });
    expect(decodeProgress(course, text)).toEqual(p);
    const broken = text.replace('"cross"', '"rm -rf"');
    expect(decodeProgress(course, broken)?.steps[0].construction).toBeNull();
    expect(encodeProgress(course, p, JSON.stringify(JSON.parse(text), (k, v) => (k === 'k' ? undefined : v)).length)).not.toContain('"k"');
  });

  it('fits SCORM 1.2\'s 4096 characters by leaving out the states farthest from the current step', () => {
    const course = makeCourse(40);
    let p = startProgress(course);
    for (let i = 0; i < 40; i++) p = keepWork(recordCheck(goTo(p, i), i, wrong), i, { state: { v: [Math.PI * i, Math.E, Math.SQRT2], P0: [-Math.PI, Math.LN2 * i, Math.LN10], C: [1 / 3, 2 / 3, 10 / 7], r: Math.SQRT1_2 } });
    p = goTo(p, 20);
    const full = encodeProgress(course, p, 1e6);
    expect(full.length).toBeGreaterThan(4096);
    const text = encodeProgress(course, p, 4096);
    expect(text.length).toBeLessThanOrEqual(4096);
    const back = decodeProgress(course, text)!;
    expect(back.current).toBe(20);
    expect(back.steps.map((s) => s.checks)).toEqual(p.steps.map((s) => s.checks));
    expect(back.steps[20].state).toEqual(p.steps[20].state);
    const kept = back.steps.map((s, i) => (s.state ? i : -1)).filter((i) => i >= 0);
    expect(kept.length).toBeGreaterThan(5);
    expect(kept.length).toBeLessThan(40);
    expect(Math.max(...kept.map((i) => Math.abs(i - 20)))).toBeLessThan(20);
    expect(encodeProgress(course, p, 10)).toBe('');
  });

  it('gives null for bad or foreign data, never an exception', () => {
    const course = makeCourse(3);
    const other = makeCourse(4);
    const text = encodeProgress(course, goTo(startProgress(course), 1), 4096);
    expect(decodeProgress(other, text)).toBeNull();
    expect(courseFingerprint(course)).not.toBe(courseFingerprint(other));
    for (const bad of [null, '', 'not json', '[]', '{"v":1}', text.replace('"c":1', '"c":9'), text.replace('"c":1', '"c":-1'),
      text.replace(/"s":\[\[[^\]]*\]/, '"s":[[9,0,0]'), '{"__proto__":{"x":1}}', 'x'.repeat(200_000)]) {
      expect(decodeProgress(course, bad), String(bad).slice(0, 40)).toBeNull();
    }
    const withBadState = JSON.parse(text);
    withBadState.d = { 0: { v: 'x'.repeat(100) } };
    expect(decodeProgress(course, JSON.stringify(withBadState))!.steps[0].state).toBeNull();
  });
});
