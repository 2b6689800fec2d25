/**
 * The player's page: the header (course title, progress bar, the steps as buttons), the step
 * (title, text, the demo's place, the task's standing) or the summary (score per step, total,
 * status), and the Previous / Next bar. Built once; `show*` functions fill it from plain data.
 */
import type { Course, CourseStep } from '../format';
import type { CourseProgress, CourseStanding, StepProgress } from '../progress';
import { el } from '../../util/el';
import { renderRichText } from './rich-text';

/** The page's parts the player fills and listens to. */
export interface PlayerView {
  readonly root: HTMLElement;
  readonly stepList: HTMLOListElement;
  readonly bar: HTMLElement;
  readonly count: HTMLElement;
  readonly main: HTMLElement;
  readonly prev: HTMLButtonElement;
  readonly next: HTMLButtonElement;
  readonly notice: HTMLElement;
  readonly announce: HTMLElement;
}

/** Builds the page's frame for `course` into `host` (its old content is replaced). */
export function buildView(host: HTMLElement, course: Course): PlayerView {
  const stepList = el('ol', { class: 'vgc-steps', 'aria-label': 'Steps' });
  course.steps.forEach((s, i) => {
    stepList.append(el('li', {}, [el('button', { type: 'button', class: 'vgc-step-dot', 'data-step': i, text: String(i + 1) })]));
  });
  stepList.append(el('li', {}, [el('button', { type: 'button', class: 'vgc-step-dot vgc-step-sum', 'data-step': course.steps.length, text: 'Σ', 'aria-label': 'Summary' })]));
  const bar = el('div', { class: 'vgc-bar-fill' });
  const progress = el('div', { class: 'vgc-bar', role: 'progressbar', 'aria-label': 'Course progress', 'aria-valuemin': 0, 'aria-valuemax': 100 }, [bar]);
  const count = el('p', { class: 'vgc-count' });
  const main = el('main', { class: 'vgc-main', id: 'vgc-main', tabindex: -1 });
  const prev = el('button', { type: 'button', class: 'vgc-prev', text: '← Previous' });
  const next = el('button', { type: 'button', class: 'vgc-next', text: 'Next →' });
  const notice = el('p', { class: 'vgc-notice', role: 'status', hidden: true });
  const announce = el('p', { class: 'vgc-sr', 'aria-live': 'polite' });
  const root = el('div', { class: 'vgc' }, [
    el('header', { class: 'vgc-head' }, [el('p', { class: 'vgc-course', text: course.title }), progress, el('nav', { 'aria-label': 'Course steps' }, [stepList]), count]),
    notice,
    main,
    el('nav', { class: 'vgc-nav', 'aria-label': 'Previous and next step' }, [prev, next]),
    announce,
  ]);
  host.replaceChildren(root);
  return { root, stepList, bar, count, main, prev, next, notice, announce };
}

function stepState(course: Course, s: StepProgress, i: number): string {
  const step = course.steps[i];
  if (!step.task) return s.visited ? 'seen' : 'not seen yet';
  if (s.passed) return 'task solved';
  if (s.checks > 0) return `task checked, score ${Math.round(s.score * 100)} %`;
  return s.visited ? 'task not checked yet' : 'not seen yet';
}

/** Updates the header and the bar: the current step, what each step stands at, the progress. */
export function showProgress(view: PlayerView, course: Course, progress: CourseProgress, st: CourseStanding): void {
  const n = course.steps.length;
  view.stepList.querySelectorAll<HTMLButtonElement>('button').forEach((b) => {
    const i = Number(b.dataset.step);
    const s = progress.steps[i];
    const here = i === progress.current;
    b.classList.toggle('is-current', here);
    b.classList.toggle('is-seen', !!s?.visited);
    b.classList.toggle('is-passed', !!s?.passed);
    b.classList.toggle('is-failed', !!s && !s.passed && s.checks > 0);
    if (here) b.setAttribute('aria-current', 'step');
    else b.removeAttribute('aria-current');
    if (s) b.setAttribute('aria-label', `Step ${i + 1}: ${course.steps[i].title} (${stepState(course, s, i)})`);
  });
  const percent = Math.round(st.progressMeasure * 100);
  view.bar.style.width = `${percent}%`;
  view.bar.parentElement!.setAttribute('aria-valuenow', String(percent));
  view.bar.parentElement!.setAttribute('aria-valuetext', `${percent} % done`);
  const where = progress.current < n ? `Step ${progress.current + 1} of ${n}` : 'Summary';
  view.count.textContent = st.tasks ? `${where} · ${st.tasksPassed} of ${st.tasks} tasks solved` : where;
  view.prev.disabled = progress.current === 0;
  view.next.textContent = progress.current >= n - 1 ? (progress.current >= n ? 'Summary' : 'Summary →') : 'Next →';
  view.next.disabled = progress.current >= n;
}

/** The step's page: its title, text, the figure's element (returned, for mount) and the task line. */
export function showStep(view: PlayerView, step: CourseStep, s: StepProgress): { figure: HTMLElement; result: HTMLElement } {
  const text = el('div', { class: 'vgc-text' });
  renderRichText(text, step.text);
  const figure = el('div', { class: 'vgc-figure' });
  const result = el('p', { class: 'vgc-result' });
  showTaskLine(result, step, s);
  const body: HTMLElement[] = [el('h1', { class: 'vgc-step-title', id: 'vgc-step-title', text: step.title }), text];
  body.push(figure, result);
  view.main.replaceChildren(el('section', { class: 'vgc-step', 'aria-labelledby': 'vgc-step-title', 'data-step-id': step.id }, body));
  return { figure, result };
}

/** The task line under the figure: solved, the best score so far, or what to do. */
export function showTaskLine(line: HTMLElement, step: CourseStep, s: StepProgress): void {
  line.classList.toggle('is-passed', s.passed);
  if (!step.task) line.textContent = 'No task here: explore the figure, then go on.';
  else if (s.passed) line.textContent = `Solved ✓ (${s.checks} ${s.checks === 1 ? 'check' : 'checks'})`;
  else if (s.checks > 0) line.textContent = `Not solved yet: best score ${Math.round(s.score * 100)} % after ${s.checks} ${s.checks === 1 ? 'check' : 'checks'}${s.finished ? ' (task closed)' : ''}.`;
  else line.textContent = 'Task: do what the prompt above the figure asks, then press Check.';
}

/** The summary: one row per step, the total and the status in words; `extra` goes below (the buttons). */
export function showSummary(view: PlayerView, course: Course, progress: CourseProgress, st: CourseStanding, passing: number | null, extra: HTMLElement[]): void {
  const rows = course.steps.map((step, i) => {
    const s = progress.steps[i];
    const score = step.task ? (s.checks ? `${Math.round(s.score * 100)} %` : '—') : '';
    return el('tr', { class: s.passed ? 'is-passed' : '' }, [
      el('td', { text: String(i + 1) }),
      el('th', { scope: 'row' }, [el('button', { type: 'button', class: 'vgc-link', 'data-step': i, text: step.title })]),
      el('td', { text: step.task ? (s.passed ? 'solved' : s.checks ? 'not solved' : 'not checked') : s.visited ? 'seen' : 'not seen' }),
      el('td', { class: 'vgc-num', text: score }),
    ]);
  });
  const table = el('table', { class: 'vgc-summary' }, [
    el('caption', { text: 'Your results' }),
    el('thead', {}, [el('tr', {}, [el('th', { scope: 'col', text: '#' }), el('th', { scope: 'col', text: 'Step' }), el('th', { scope: 'col', text: 'Task' }), el('th', { scope: 'col', class: 'vgc-num', text: 'Score' })])]),
    el('tbody', {}, rows),
    el('tfoot', {}, [el('tr', {}, [el('td'), el('th', { scope: 'row', text: 'Total' }), el('td', { text: `${st.tasksPassed} of ${st.tasks} solved` }), el('td', { class: 'vgc-num', 'data-total': st.raw, text: `${st.raw} %` })])]),
  ]);
  const status = !st.completed
    ? `Not completed yet: ${st.tasks - st.tasksChecked} ${st.tasks - st.tasksChecked === 1 ? 'task' : 'tasks'} to check, ${progress.steps.filter((s) => !s.visited).length} steps to see.`
    : st.success === 'passed' ? `Completed and passed (${st.raw} %; ${Math.round((passing ?? 0) * 100)} % passes).`
      : st.success === 'failed' ? `Completed, not passed (${st.raw} %; ${Math.round((passing ?? 0) * 100)} % passes). You can go back and try the open tasks again.`
        : `Completed (${st.raw} %).`;
  view.main.replaceChildren(el('section', { class: 'vgc-step vgc-summary-page', 'aria-labelledby': 'vgc-step-title' }, [
    el('h1', { class: 'vgc-step-title', id: 'vgc-step-title', text: 'Summary' }),
    el('p', { class: 'vgc-status', 'data-success': st.success, 'data-completed': String(st.completed), text: status }),
    table,
    ...extra,
  ]));
}
