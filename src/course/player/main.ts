/**
 * course.html's script: reads the course (source.ts), checks it (catalogue.ts, KaTeX), connects
 * to the LMS that launched it (or none), then starts the player. A course that cannot be read
 * shows every problem as text and runs nothing of it.
 */
import './course.css';
import { readCourseText } from '../catalogue';
import { connectLms } from '../lms/connect';
import { el } from '../../util/el';
import { loadCourseSource } from './source';
import { showNotice, startPlayer, type CoursePlayer } from './player';

declare global {
  interface Window {
    /** The running player (for scripts and tests), once the course is open. */
    vectorCourse?: CoursePlayer;
  }
}

/** A random UUID (v4); crypto.randomUUID exists only on https pages, and an LMS may serve over http. */
function uuid(): string {
  const b = crypto.getRandomValues(new Uint8Array(16));
  b[6] = (b[6] & 0x0f) | 0x40;
  b[8] = (b[8] & 0x3f) | 0x80;
  const h = [...b].map((x) => x.toString(16).padStart(2, '0')).join('');
  return `${h.slice(0, 8)}-${h.slice(8, 12)}-${h.slice(12, 16)}-${h.slice(16, 20)}-${h.slice(20)}`;
}

function showErrors(host: HTMLElement, title: string, errors: readonly string[]): void {
  document.title = 'Course not available — Vector Geometry Lab';
  host.replaceChildren(el('div', { class: 'vgc vgc-error', role: 'alert' }, [
    el('h1', { text: title }),
    el('ul', {}, errors.map((e) => el('li', { text: e }))),
    el('p', {}, [el('a', { href: './', text: 'Open the lab' })]),
  ]));
  host.dataset.state = 'error';
}

/**
 * The summary's "Finish" for a course in an LMS: ends the session and goes where the LMS asks
 * (cmi5's returnURL), or says the window can be closed.
 */
function finishControls(finish: () => Promise<string | null>): HTMLElement {
  const button = el('button', { type: 'button', class: 'vgc-finish', text: 'Finish the course' });
  const status = el('span', { class: 'vgc-download-status', role: 'status' });
  button.addEventListener('click', async () => {
    button.disabled = true;
    const url = await finish();
    if (url) location.assign(url);
    else status.textContent = 'Your results are recorded: you can close this window now.';
  });
  return el('p', { class: 'vgc-pack-row' }, [button, ' ', status]);
}

async function main(): Promise<void> {
  const host = document.getElementById('course')!;
  // The lab's code (three.js and the shell) starts loading at once, beside the course file.
  const modules = Promise.all([import('./lab-port'), import('./download')]);
  modules.catch(() => {});
  const source = await loadCourseSource(location, fetch.bind(window));
  if (source.kind === 'error') return showErrors(host, 'This course cannot be opened', [source.message]);
  const parsed = await readCourseText(source.text);
  if (parsed.kind === 'invalid') return showErrors(host, `This course file (${source.from}) has problems`, parsed.errors);
  const { course } = parsed;
  document.title = `${course.title} — Vector Geometry Lab`;
  const problems: string[] = [];
  let player: CoursePlayer | null = null;
  const problem = (m: string): void => {
    if (player) showNotice(player.view, m);
    else problems.push(m);
  };
  let storage: Storage | null = null;
  try {
    storage = window.localStorage;
  } catch {
    storage = null;
  }
  const session = await connectLms(course.id, {
    window: window as unknown as import('../lms/scorm-find').WindowLike,
    search: location.search, fetch: fetch.bind(window), storage, now: () => new Date(), uuid, problem,
  });
  let loaded: Awaited<typeof modules>;
  try {
    loaded = await modules;
  } catch {
    return showErrors(host, 'This course cannot be opened', ['the lab\'s code could not be loaded (no connection?)']);
  }
  const [{ mount }, { downloadControls }] = loaded;
  player = startPlayer(host, {
    course, courseJson: source.text, session, mount,
    summaryExtras: () => (session.kind === 'standalone' ? [downloadControls(course, source.text)] : [finishControls(() => player!.finish())]),
  });
  for (const m of problems) showNotice(player.view, m);
  host.dataset.state = 'ready';
  host.dataset.lms = session.kind;
  window.vectorCourse = player;
}

void main();
