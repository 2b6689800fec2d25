/**
 * The course player: one step at a time (its text, its demo or construction mounted through
 * lab-port.ts, its task), Previous / Next and the step buttons, each check's result kept, the progress saved to
 * the LMS session (connect.ts) after every check and step, and a summary at the end. Leaving the
 * page (pagehide) ends the LMS session.
 */
import type { Course } from '../format';
import type { LmsCheck, LmsReport, LmsSession } from '../lms/types';
import { goTo, keepWork, recordCheck, standing, startProgress, type CourseProgress } from '../progress';
import { decodeProgress, encodeProgress } from '../suspend';
import { el } from '../../util/el';
import type { TaskResultJSON, VectorLabInstance } from './lab-port';
import { buildView, showProgress, showStep, showSummary, showTaskLine, type PlayerView } from './view';

/** What the player is given: the course, its file's text (for the download), the LMS session, the lab's mount. */
export interface PlayerOptions {
  readonly course: Course;
  readonly courseJson: string;
  readonly session: LmsSession;
  readonly mount: (element: HTMLElement, options: import('./lab-port').MountOptions) => VectorLabInstance;
  /** The summary's extra controls (the download button, standalone), built on demand. */
  readonly summaryExtras?: () => HTMLElement[];
}

/** A running player (for tests and the page's script). */
export interface CoursePlayer {
  readonly view: PlayerView;
  progress(): CourseProgress;
  show(index: number): void;
  /** The demo shown now, or null (summary). */
  lab(): VectorLabInstance | null;
  /** Ends the LMS session now (as leaving the page does): resolves to the URL the LMS asks to return to, or null. */
  finish(): Promise<string | null>;
}

/** Starts the player in `host`, at the step the saved progress left off (or the first). */
export function startPlayer(host: HTMLElement, opts: PlayerOptions): CoursePlayer {
  const { course, session } = opts;
  const passing = session.masteryScore ?? course.passingScore;
  const view = buildView(host, course);
  const resumed = decodeProgress(course, session.saved) ?? startProgress(course);
  let progress = goTo(resumed, resumed.current);
  let lab: VectorLabInstance | null = null;
  const n = course.steps.length;

  const report = (): LmsReport => ({
    progress: encodeProgress(course, progress, session.suspendLimit),
    location: String(progress.current),
    standing: standing(course, progress, passing),
  });

  /** Keeps what the student left on the step shown: the demo's state, or the construction. */
  const keepShown = (): void => {
    if (!lab || progress.current >= n) return;
    const construction = course.steps[progress.current].content.kind === 'construction';
    progress = keepWork(progress, progress.current, construction ? { construction: lab.getConstruction() } : { state: lab.getState() });
  };

  const leaveStep = (): void => {
    if (!lab) return;
    keepShown();
    lab.destroy();
    lab = null;
  };

  const onTask = (index: number, line: HTMLElement) => (r: TaskResultJSON): void => {
    if (r.refused) return;
    const step = course.steps[index];
    const finished = r.passed || r.attemptsLeft === 0 || r.solutionShown;
    // A construction task's result (it has positions) is kept as the construction; a demo task's as its state.
    const construction = step.content.kind === 'construction' ? lab?.getConstruction() ?? null : null;
    progress = recordCheck(progress, index, { passed: r.passed, score: r.score, finished, state: 'positions' in r ? null : r.state, construction });
    const response = JSON.stringify(construction ?? r.state);
    const check: LmsCheck = { stepId: step.id, stepIndex: index, title: step.title, passed: r.passed, score: r.score, response, at: new Date() };
    if (session.judges) session.save(report(), check);
    else session.save(report());
    showTaskLine(line, step, progress.steps[index]);
    refresh();
    view.announce.textContent = r.passed ? `Step ${index + 1} solved.` : `Step ${index + 1}: best score ${Math.round(progress.steps[index].score * 100)} %.`;
  };

  const refresh = (): void => showProgress(view, course, progress, standing(course, progress, passing));

  const show = (index: number): void => {
    leaveStep();
    progress = goTo(progress, index);
    refresh();
    if (progress.current >= n) {
      showSummary(view, course, progress, standing(course, progress, passing), passing, opts.summaryExtras?.() ?? []);
    } else {
      const step = course.steps[progress.current];
      const { figure, result } = showStep(view, step, progress.steps[progress.current]);
      const saved = progress.steps[progress.current];
      if (step.content.kind === 'demo') {
        lab = opts.mount(figure, {
          demo: step.content.demo,
          state: { ...step.content.state, ...(saved.state ?? {}) },
          ...(step.content.camera ? { camera: step.content.camera } : {}),
          ...(step.content.panel ? {} : { panel: 'none' as const }),
          ...(step.task ? { task: step.task.spec } : {}),
        });
      } else {
        // A construction task opens its own start; the student's construction, once kept, over it.
        const construction = (saved.construction ?? (step.task ? undefined : step.content.construction)) as Record<string, unknown> | undefined;
        lab = opts.mount(figure, {
          ...(construction ? { construction } : {}),
          ...(step.content.camera ? { camera: step.content.camera } : {}),
          ...(step.task ? { task: step.task.spec } : {}),
        });
      }
      lab.on('task', onTask(progress.current, result));
    }
    session.save(report());
    view.announce.textContent = progress.current < n ? `Step ${progress.current + 1} of ${n}: ${course.steps[progress.current].title}` : 'Summary';
  };

  view.prev.addEventListener('click', () => show(progress.current - 1));
  view.next.addEventListener('click', () => show(progress.current + 1));
  const jump = (e: Event): void => {
    const b = (e.target as HTMLElement).closest<HTMLElement>('[data-step]');
    if (b && b.tagName === 'BUTTON') show(Number(b.dataset.step));
  };
  view.stepList.addEventListener('click', jump);
  view.main.addEventListener('click', (e) => {
    if ((e.target as HTMLElement).closest('.vgc-summary')) jump(e);
  });

  let ended: Promise<string | null> | null = null;
  const finish = (): Promise<string | null> => {
    if (ended) return ended;
    keepShown();
    ended = session.finish(report());
    return ended;
  };
  const end = (): void => void finish();
  // pagehide, not unload: it fires in every current browser (an LMS frame closing included) and
  // keeps the page eligible for the back-forward cache.
  window.addEventListener('pagehide', end);
  // Back from the back-forward cache the session is over: a fresh load starts a new one.
  window.addEventListener('pageshow', (e) => {
    if (e.persisted && ended) location.reload();
  });

  show(progress.current);
  return { view, progress: () => progress, show, lab: () => lab, finish };
}

/** The notice line above the step (what the LMS refused, or that progress stays in this browser). */
export function showNotice(view: PlayerView, message: string): void {
  view.notice.hidden = false;
  view.notice.replaceChildren(el('span', { text: message }));
}
