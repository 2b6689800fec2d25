/**
 * The lab's page structure, built once per lab: the header (the lab page only: brand link and
 * breadcrumb), the notice banner, the home view (the picker) and the demo view (the stage with
 * the scene, and the place of the panel).
 */
import { el } from './dom';

export interface Skeleton {
  readonly crumb: HTMLElement;
  /** Below the header: the home or the demo view (on a phone it scrolls, scene and panel together). */
  readonly main: HTMLElement;
  readonly noticeHost: HTMLElement;
  readonly homeView: HTMLElement;
  readonly demoView: HTMLElement;
  /** The scene's area: the canvas host, the toolbar, the help, overlays. */
  readonly stage: HTMLElement;
  /** Where the SceneView puts its canvas. */
  readonly canvasHost: HTMLElement;
}

/** Fills `root` with the skeleton; `onHome` runs on a plain click on the brand link. */
export function buildSkeleton(root: HTMLElement, embedded: boolean, onHome: () => void): Skeleton {
  root.replaceChildren();
  const brand = el('a', { class: 'vgl-brand', href: '#', text: 'Vector Geometry Lab' });
  brand.addEventListener('click', (e) => {
    if (e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey) return;
    e.preventDefault();
    onHome();
  });
  const crumb = el('span', { class: 'vgl-crumb' });
  const header = el('header', { class: 'vgl-header' }, [brand, crumb]);
  const noticeHost = el('div', { class: 'vgl-notice-host' });
  const homeView = el('section', { class: 'vgl-home', 'aria-label': 'Demos' });
  const canvasHost = el('div', { class: 'vgl-canvas-host' });
  const stage = el('div', { class: 'vgl-stage' }, [canvasHost]);
  const demoView = el('section', { class: 'vgl-demo', hidden: true }, [stage]);
  const main = el('div', { class: 'vgl-main' }, [noticeHost, homeView, demoView]);
  if (embedded) root.append(main);
  else root.append(header, main);
  return { crumb, main, noticeHost, homeView, demoView, stage, canvasHost };
}

/** Undo / redo keys (Ctrl / ⌘ + Z, Ctrl + Shift + Z, Ctrl + Y) on `target`, except while typing. */
export function listenHistoryKeys(target: EventTarget, enabled: () => boolean, undo: () => void, redo: () => void, signal: AbortSignal): void {
  target.addEventListener('keydown', (ev) => {
    const e = ev as KeyboardEvent;
    if (!enabled() || e.defaultPrevented) return;
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const k = e.key.toLowerCase();
    if (k === 'z' && !e.shiftKey) {
      e.preventDefault();
      undo();
    } else if ((k === 'z' && e.shiftKey) || (k === 'y' && !e.shiftKey)) {
      e.preventDefault();
      redo();
    }
  }, { signal });
}
