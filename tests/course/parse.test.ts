import { describe, expect, it } from 'vitest';
import { findDemo } from '../../src/demos/registry';
import { COURSE_LIMITS } from '../../src/course/format';
import { parseCourse, parseCourseData } from '../../src/course/parse';
import katex from 'katex';
import { checkTex, COURSE_KATEX_OPTIONS } from '../../src/course/tex-check';

const opts = { findDemo, checkTex };
const step = (extra: Record<string, unknown> = {}) => ({ text: 'Make $u \\cdot v = 0$.', demo: 'dot-product', ...extra });
const course = (extra: Record<string, unknown> = {}, steps: unknown[] = [step({ task: 'perpendicular' })]) => ({
  format: 'vector-geometry-lab-course', version: 1, title: 'A course', steps, ...extra,
});
const errors = (input: unknown): readonly string[] => {
  const r = parseCourseData(input, opts);
  return r.kind === 'invalid' ? r.errors : [];
};

describe('parseCourse', () => {
  it('accepts a small course: ids given or made, titles from the demo, built-in and own tasks validated', () => {
    const own = { id: 'obtuse-2', prompt: 'Make the angle obtuse.', goals: [{ readout: 'u•v', max: -0.5 }] };
    const r = parseCourseData(course({ id: 'c-1', passingScore: 0.5 }, [step({ task: 'perpendicular', id: 'perp' }), step({ task: own, title: 'Obtuse', state: { v: [1, 1, 1] } })]), opts);
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    expect(r.course.id).toBe('c-1');
    expect(r.course.steps.map((s) => [s.id, s.title, s.task?.kind])).toEqual([['perp', 'The dot product', 'builtin'], ['step-2', 'Obtuse', 'spec']]);
    expect(r.course.steps[1].content).toEqual({ kind: 'demo', demo: 'dot-product', state: { v: [1, 1, 1] }, camera: null, panel: true });
    expect(Object.isFrozen(r.course.steps[1].content)).toBe(true);
    expect(r.course.passingScore).toBe(0.5);
  });

  it('names the step and the problem', () => {
    expect(errors(course({}, [step(), step({ demo: 'dott' }), step({ task: 'perpendicualr' }), step({ state: { v: [1, 2] }, tsak: 1 })]))).toEqual([
      'step 2: demo: “dott” is not a demo of the lab (the ids are the #demo= of the lab\'s links)',
      'step 3: task: “perpendicualr” is not a task of dot-product (its tasks: perpendicular, obtuse, sixty)',
      'step 4: unknown key “tsak” (expected id, title, text, demo, state, camera, panel, task, construction)',
      'step 4: state.v: expected 3 numbers, got 2',
    ]);
    expect(errors(course({}, [step({ id: 'a', task: { prompt: 'x', goals: [{ readout: 'radius', equals: 1 }] } })]))[0]).toMatch(/^step 1 \(“a”\): task: /);
    expect(errors(course({}, [step({ text: 'Unclosed $x' })]))).toEqual(['step 1: text: a $ opens a formula that is never closed (write \\$ for a dollar sign)']);
    expect(errors(course({}, [step({ text: 'Bad $\\frac{1}{$ TeX' })]))[0]).toMatch(/^step 1: text: the formula “\\frac\{1\}\{” cannot be typeset: /);
    expect(errors(course({}, [step({ id: 'x' }), step({ id: 'x' })]))).toEqual(['step 2 (“x”): id: “x” is used by an earlier step']);
  });

  const crossFigure = { version: 1, dimension: 3, objects: [{ id: 'u', type: 'vector', value: [3, 1, 0] }, { id: 'v', type: 'vector', value: [1, 2, 2] }, { id: 'n', op: 'cross', args: ['u', 'v'] }] };

  it('accepts a construction step: the construction as its JSON, titled "Construction", no task', () => {
    const r = parseCourseData(course({}, [{ text: 'Drag u.', construction: crossFigure, camera: '4,3,5,0,0,0' }]), opts);
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    const s = r.course.steps[0];
    expect(s.title).toBe('Construction');
    expect(s.task).toBeNull();
    expect(s.content).toEqual({ kind: 'construction', construction: crossFigure, camera: '4,3,5,0,0,0' });
    expect(Object.isFrozen(s.content)).toBe(true);
  });

  it('accepts a construction task by a built-in id or as a spec: its start is the construction shown', () => {
    const own = {
      kind: 'construct', id: 'my-normal', prompt: 'Build u × v.', start: { version: 1, dimension: 3, objects: crossFigure.objects.slice(0, 2) },
      reference: [{ id: 'r', op: 'cross', args: ['u', 'v'] }], answer: 'r',
    };
    const r = parseCourseData(course({}, [{ text: 'Build it.', task: 'projection-dot-scale' }, { text: 'And this.', task: own, title: 'Normal' }]), opts);
    expect(r.kind).toBe('ok');
    if (r.kind !== 'ok') return;
    const [a, b] = r.course.steps;
    expect([a.title, a.task?.kind, a.task?.kind === 'construct' && a.task.builtIn, a.task?.spec.id]).toEqual(['Construction task', 'construct', true, 'projection-dot-scale']);
    expect(a.content.kind === 'construction' && (a.content.construction as { objects: { id: string }[] }).objects.map((o) => o.id)).toEqual(['u', 'v']);
    expect([b.title, b.task?.kind === 'construct' && b.task.builtIn, b.task?.spec.id]).toEqual(['Normal', false, 'my-normal']);
  });

  it('names the problem of a construction step: the construction\'s own errors by object, what does not belong, a wrong task', () => {
    const bad = { version: 1, dimension: 3, objects: [{ id: 'u', type: 'vector', value: [1, 0, 0] }, { id: 'n', op: 'cross', args: ['u', 'w'] }] };
    expect(errors(course({}, [{ text: 'x', construction: bad }]))[0]).toMatch(/^step 1: construction: .*“w”/);
    expect(errors(course({}, [{ text: 'x', construction: 'u × v' }]))).toEqual(['step 1: construction: expected a construction (an object with "version", "dimension" and "objects")']);
    expect(errors(course({}, [{ text: 'x', construction: crossFigure, state: { u: [1, 0, 0] }, panel: false }]))).toEqual([
      'step 1: state: a construction step has no state (the construction\'s objects hold its values, and its panel lists them)',
      'step 1: panel: a construction step has no panel (the construction\'s objects hold its values, and its panel lists them)',
    ]);
    expect(errors(course({}, [{ text: 'x', demo: 'dot-product', construction: crossFigure }]))).toEqual(['step 1: construction: a step shows a demo or a construction, not both']);
    expect(errors(course({}, [{ text: 'x', construction: crossFigure, task: 'plane-normal' }]))).toEqual([
      'step 1: construction: a construction task starts from its own "start": leave out "construction", or put it in the task\'s start',
    ]);
    expect(errors(course({}, [{ text: 'x', demo: 'dot-product', task: { kind: 'construct', id: 'x' } }]))).toEqual([
      'step 1: task: a construction task goes on a step without a demo (its start is the construction shown)',
    ]);
    expect(errors(course({}, [{ text: 'x', demo: 'dot-product', task: 'plane-normal' }]))).toEqual([
      'step 1: task: a construction task goes on a step without a demo (its start is the construction shown)',
    ]);
    expect(errors(course({}, [{ text: 'x', task: 'perpendicular' }]))[0]).toMatch(/^step 1: task: “perpendicular” is not a construction task of the lab \(its construction tasks: projection-dot-scale, /);
    expect(errors(course({}, [{ text: 'x', task: { kind: 'construct', id: 'x', prompt: 'p', start: {}, reference: [], answer: 'r' } }]))[0]).toMatch(/^step 1: task: /);
    expect(errors(course({}, [{ text: 'Nothing to show.' }]))).toEqual([
      'step 1: expected a "demo" (a demo id, e.g. "dot-product"), a "construction" (an object), or a construction task as "task" (e.g. "projection-dot-scale")',
    ]);
  });

  it('reads a step\'s camera as the lab reads its links\' (one parser): exponents accepted, a position at the target refused with the reason', () => {
    const r = parseCourseData(course({}, [step({ camera: '1e1,4,.5,0,0,0' })]), opts);
    expect(r.kind === 'ok' && r.course.steps[0].content).toMatchObject({ camera: '1e1,4,.5,0,0,0' });
    expect(errors(course({}, [step({ camera: '1,1,1,1,1,1' })]))).toEqual(['step 1: camera: expected six numbers "px,py,pz,tx,ty,tz" (as in the lab\'s links): the position equals the target']);
    expect(errors(course({}, [step({ camera: [1, 2, 3] })]))).toEqual(['step 1: camera: expected six numbers "px,py,pz,tx,ty,tz" (as in the lab\'s links)']);
  });

  it('refuses the wrong format or version, and says when a file is newer than the lab', () => {
    expect(errors(course({ format: 'scorm' }))).toEqual(['format: expected "vector-geometry-lab-course"']);
    expect(errors(course({ version: 2 }))).toEqual(['version: version 2 is newer than this lab reads (1): update the lab']);
    expect(errors(course({ passingScore: 80 }))).toEqual(['passingScore: expected a number from 0 to 1 (the share of the tasks to get right)']);
    expect(errors(course({}, []))).toEqual(['steps: expected a list of at least one step']);
    expect(errors([])).toEqual(['a course file is a JSON object with "format", "version", "title" and "steps"']);
  });

  it('refuses hostile input with a clear message: script-like ids, control characters, prototype keys, huge files', () => {
    expect(errors(course({ id: '<script>alert(1)</script>' }))[0]).toMatch(/^id: expected letters, digits/);
    expect(errors(course({}, [step({ id: 'a"><img src=x onerror=alert(1)>' })]))[0]).toMatch(/^step 1: id: expected letters, digits/);
    expect(errors(course({ title: 'Nice\u0007title' }))).toEqual(['title: contains a control character']);
    expect(errors(course({ title: 'Two\nlines' }))).toEqual(['title: contains a line break']);
    expect(errors(JSON.parse('{"format":"vector-geometry-lab-course","version":1,"title":"t","steps":[{"text":"x","demo":"dot-product","__proto__":{"polluted":1}}]}'))).toEqual([
      'step 1: the key “__proto__” is not allowed',
    ]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(errors(course({}, [step({ demo: '__proto__' })]))[0]).toMatch(/“__proto__” is not a demo/);
    const huge = JSON.stringify(course({ description: 'x'.repeat(COURSE_LIMITS.fileChars) }));
    const r = parseCourse(huge, opts);
    expect(r.kind === 'invalid' && r.errors).toEqual([`the course file is too large (${huge.length} characters; at most ${COURSE_LIMITS.fileChars})`]);
    expect(errors(course({}, Array.from({ length: 41 }, () => step())))).toEqual(['steps: 41 steps; a course has at most 40']);
    expect(errors(course({ title: 'x'.repeat(121) }))).toEqual(['title: longer than 120 characters (121)']);
    const thrower = { get format() { throw new Error('boom'); } };
    expect(errors(thrower)).toEqual(['the course could not be read (expected plain JSON data)']);
    expect(parseCourse('{"format": ', opts).kind).toBe('invalid');
    const bad = parseCourse('{"format": ', opts);
    expect(bad.kind === 'invalid' && bad.errors[0]).toMatch(/^the course file is not JSON: /);
  });

  it('keeps a title with script or XML characters as plain text (the player and the manifests never parse it)', () => {
    const r = parseCourseData(course({ title: '<script>alert("x")</script> & <b>' }), opts);
    expect(r.kind === 'ok' && r.course.title).toBe('<script>alert("x")</script> & <b>');
  });

  it('typesets no link, class or style from a formula (KaTeX\'s trust is off: such commands show as plain red text)', () => {
    for (const tex of ['\\href{javascript:alert(1)}{x}', '\\url{javascript:alert(1)}', '\\htmlClass{x}{y}', '\\htmlStyle{position:fixed}{y}', '\\includegraphics{x.png}']) {
      const html = katex.renderToString(tex, { ...COURSE_KATEX_OPTIONS, displayMode: false });
      expect(html, tex).not.toMatch(/<a |href=|<img|style="[^"]*position/);
    }
  });
});
