/**
 * The lab page's entry: mounts one lab on #app and exposes it as `window.vectorLab`.
 *
 * The lab itself (three.js, the scene: most of the JavaScript) is a lazy chunk, and so are the
 * demos (catalogue.ts). Without a demo in the URL this entry first draws the picker — the same
 * markup the lab draws — while the lab chunk loads in the background, then the lab takes over the
 * page (and, once it has drawn, `window.vectorLab` appears); a card clicked before that is a plain `#demo=` link the
 * lab opens when it starts. With a demo in the URL (a deep link) it loads the lab and that one
 * demo's module, draws it, and only then the other demos (KaTeX and lil-gui also wait for the
 * first frame: shell/panel/formula-panel.ts, shell/panel/inputs-section.ts). A construction link
 * (`#construct=…`) loads the lab and Construct mode, draws the construction, then the demos.
 */
import { afterNextFrame, el } from '../../shell/dom/dom';
import { buildPicker } from '../../shell/dom/picker';
import '../../shell/dom/styles.css';
import type { VectorLabApi } from './api';
import { loadCatalogue, loadDemo, type Catalogue } from '../../shell/lab/catalogue';
import { lazyConstruct } from '../lazy-construct';
import { lazyTasks } from '../lazy-tasks';
import { labFeatures } from '../features';
import { nextFrame } from '../../shell/lab/parts';
import type { LabCore } from '../../shell/lab/lab-types';
import type { ShareSection } from '../../shell/panel/panels';
import { hashParams, parseHash } from '../../shell/links/hash';

declare global {
  interface Window {
    vectorLab: VectorLabApi;
  }
}

const root = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));

/** The home page as the lab draws it (header, picker), until the lab is loaded. */
function drawHome(catalogue: Catalogue): void {
  if (root.dataset.view) return; // the lab came first
  root.classList.add('vgl', 'vgl-fill');
  root.replaceChildren();
  const brand = el('a', { class: 'vgl-brand', href: '#', text: 'Vector Geometry Lab' });
  const header = el('header', { class: 'vgl-header' }, [brand, el('span', { class: 'vgl-crumb' })]);
  const home = el('section', { class: 'vgl-home', 'aria-label': 'Demos' });
  buildPicker(home, {
    demos: catalogue.demos,
    partTitles: catalogue.partTitles,
    onPick: (id) => {
      root.setAttribute('aria-busy', 'true');
      location.hash = `demo=${encodeURIComponent(id)}`;
    },
    onConstruct: () => {
      root.setAttribute('aria-busy', 'true');
      location.hash = 'construct=';
    },
  });
  root.append(header, el('div', { class: 'vgl-main' }, [el('div', { class: 'vgl-notice-host' }), home]));
  document.title = 'Vector Geometry Lab';
}

async function startLab(first: string | null, construct: boolean): Promise<void> {
  const demo = first ? loadDemo(first) : Promise.resolve(null);
  // A task link needs the task machinery for its first frame (the bar, the start state): loaded beside the lab;
  // a construction link, Construct mode.
  const tasks = hashParams(location.hash).params.has('task') ? lazyTasks.load().catch(() => null) : null;
  const constructMode = construct ? lazyConstruct.load().catch(() => null) : null;
  const [{ Lab }, linked] = await Promise.all([import('../../shell/lab/lab'), demo, tasks, constructMode]);
  // A deep link to a known demo starts with that demo alone, a construction with none; everything else with all of them.
  const catalogue: Catalogue = linked ? { demos: [linked], partTitles: {} } : construct ? { demos: [], partTitles: {} } : await loadCatalogue();
  // Keep keyboard focus and the scroll position of the picker across the swap.
  const focused = (document.activeElement as HTMLElement | null)?.closest?.('[data-demo]')?.getAttribute('data-demo');
  const scrolled = root.querySelector('.vgl-home')?.scrollTop ?? 0;
  root.removeAttribute('aria-busy');
  const lab = new Lab(root, {
    demos: catalogue.demos,
    partTitles: catalogue.partTitles,
    features: labFeatures(lazyTasks, lazyConstruct, {
      everyDemo: ['task', 'construct-entry'],
      // Share & export loads with its section, after the first frame; files dropped on the lab open from then on.
      share: (l) => import('./share-actions').then((io) => io.shareCallbacks(l, io.pagesFromLocation, (t) => say(l, t))),
      drops: (l, signal) => void nextFrame().then(() => import('./share-actions')).then((io) => {
        if (!signal.aborted) io.acceptDrops(l.root, (f) => void io.importStateFile(l, f).then((t) => t && say(l, t)), signal);
      }),
    }),
  });
  if (linked || construct) lab.parts.track(lab.catalogue.complete(nextFrame().then(loadCatalogue), () => !lab.isDisposed));
  lab.start();
  // The Tasks section (loaded after the first frame) opens what it is asked at once when the task machinery is there.
  afterNextFrame(() => void lazyTasks.load().catch(() => undefined));
  // The automation API (scripts, tests) is not needed to draw: `window.vectorLab` appears just after the first frame.
  afterNextFrame(() => void import('./api').then(({ createApi }) => {
    window.vectorLab = createApi(lab);
  }, (e: unknown) => console.error('Vector Geometry Lab: window.vectorLab could not be loaded', e)));
  if (!lab.demoId) {
    const home = root.querySelector('.vgl-home');
    if (home && scrolled) home.scrollTop = scrolled;
    if (focused) root.querySelector<HTMLElement>(`.vgl-card[data-demo="${CSS.escape(focused)}"]`)?.focus({ preventScroll: true });
  }
}

const link = parseHash(location.hash);
const first = link.construct === undefined ? link.demo : null;
if (!first && link.construct === undefined) void loadCatalogue().then(drawHome, () => undefined);
startLab(first, link.construct !== undefined).catch((e: unknown) => {
  console.error('Vector Geometry Lab: the lab could not be loaded', e);
  root.removeAttribute('aria-busy');
  root.prepend(el('p', {
    class: 'vgl-error',
    role: 'alert',
    text: 'The lab could not be loaded (a network problem?). Reload the page to try again.',
  }));
});

/** Says the outcome of a share or export in the Share & export section. */
function say(lab: LabCore, text: string): void {
  lab.section<ShareSection>('share')?.panel.say(text);
}
