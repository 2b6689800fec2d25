/**
 * The lab page's entry: mounts one lab on #app and exposes it as `window.vectorLab`.
 *
 * The lab itself (three.js, the scene, lil-gui: most of the JavaScript) is a lazy chunk, so the
 * home page is small: without a demo in the URL this entry first draws the picker — the same
 * markup the lab draws — and the lab chunk loads in the background, then takes over the page
 * (and `window.vectorLab` appears). A card clicked before that is a plain `#demo=` link the lab
 * opens when it starts. With a demo in the URL (a deep link) the lab loads at once.
 */
import { demos, partTitles } from '../demos/registry';
import { el } from '../ui/dom';
import { buildPicker } from '../ui/picker';
import '../ui/styles.css';
import type { VectorLabApi } from './api';

declare global {
  interface Window {
    vectorLab: VectorLabApi;
  }
}

const root = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));

/** The home page as the lab draws it (header, picker), until the lab is loaded. */
function drawHome(): void {
  root.classList.add('vgl', 'vgl-fill');
  root.replaceChildren();
  const brand = el('a', { class: 'vgl-brand', href: '#', text: 'Vector Geometry Lab' });
  const header = el('header', { class: 'vgl-header' }, [brand, el('span', { class: 'vgl-crumb' })]);
  const home = el('section', { class: 'vgl-home', 'aria-label': 'Demos' });
  buildPicker(home, {
    demos,
    partTitles,
    onPick: (id) => {
      root.setAttribute('aria-busy', 'true');
      location.hash = `demo=${encodeURIComponent(id)}`;
    },
  });
  root.append(header, el('div', { class: 'vgl-main' }, [el('div', { class: 'vgl-notice-host' }), home]));
  document.title = 'Vector Geometry Lab';
}

async function startLab(): Promise<void> {
  const [{ Lab }, { createApi }] = await Promise.all([import('./lab'), import('./api')]);
  // Keep keyboard focus and the scroll position of the picker across the swap.
  const focused = (document.activeElement as HTMLElement | null)?.closest?.('[data-demo]')?.getAttribute('data-demo');
  const scrolled = root.querySelector('.vgl-home')?.scrollTop ?? 0;
  root.removeAttribute('aria-busy');
  const lab = new Lab(root, { demos, partTitles });
  window.vectorLab = createApi(lab);
  lab.start();
  if (!lab.demoId) {
    const home = root.querySelector('.vgl-home');
    if (home && scrolled) home.scrollTop = scrolled;
    if (focused) root.querySelector<HTMLElement>(`.vgl-card[data-demo="${CSS.escape(focused)}"]`)?.focus({ preventScroll: true });
  }
}

const hash = location.hash;
if (hash === '' || hash === '#') drawHome();
startLab().catch((e: unknown) => {
  console.error('Vector Geometry Lab: the lab could not be loaded', e);
  root.removeAttribute('aria-busy');
  root.prepend(el('p', {
    class: 'vgl-error',
    role: 'alert',
    text: 'The lab could not be loaded (a network problem?). Reload the page to try again.',
  }));
});
