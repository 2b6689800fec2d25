/**
 * The lab's page structure, built once per lab: the header (the lab page only: brand link and
 * breadcrumb), the notice banner, the home view (the picker) and the demo view (the scene's area with
 * the canvas, and the place of the panel).
 */
import { el } from './dom';

/**
 * One lab's page: its structure, and which view it shows (the home page's cards, or a demo with
 * its breadcrumb, the document's title and, in an embed, the region's name).
 */
export class LabPage {
  readonly crumb: HTMLElement;
  /** Below the header: the home or the demo view (on a phone it scrolls, scene and panel together). */
  readonly main: HTMLElement;
  readonly noticeHost: HTMLElement;
  readonly homeView: HTMLElement;
  readonly demoView: HTMLElement;
  /** The scene's area (.vgl-stage): the canvas host, the toolbar, the help, overlays. */
  readonly sceneArea: HTMLElement;
  /** Where the SceneView puts its canvas. */
  readonly canvasHost: HTMLElement;

  /** `setTitle`: the lab owns the document's title (the lab page). */
  constructor(private readonly root: HTMLElement, private readonly embedded: boolean, private readonly setTitle: boolean, onHome: () => void) {
    root.replaceChildren();
    // `onHome` runs on a plain click on the brand link.
    const brand = el('a', { class: 'vgl-brand', href: '#', text: 'Vector Geometry Lab' });
    brand.addEventListener('click', (e) => {
      if (e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey) return;
      e.preventDefault();
      onHome();
    });
    this.crumb = el('span', { class: 'vgl-crumb' });
    this.noticeHost = el('div', { class: 'vgl-notice-host' });
    this.homeView = el('section', { class: 'vgl-home', 'aria-label': 'Demos' });
    this.canvasHost = el('div', { class: 'vgl-canvas-host' });
    this.sceneArea = el('div', { class: 'vgl-stage' }, [this.canvasHost]);
    this.demoView = el('section', { class: 'vgl-demo', hidden: true }, [this.sceneArea]);
    this.main = el('div', { class: 'vgl-main' }, [this.noticeHost, this.homeView, this.demoView]);
    if (embedded) root.append(this.main);
    else root.append(el('header', { class: 'vgl-header' }, [brand, this.crumb]), this.main);
  }

  /** Shows the demo view for `demo` (`part`: its part of the notes, '' while unknown); `switching` to another demo starts at the top. */
  showDemo(demo: { readonly id: string; readonly title: string }, part: string, switching: boolean): void {
    this.homeView.hidden = true;
    this.demoView.hidden = false;
    this.root.dataset.view = 'demo';
    this.root.dataset.demo = demo.id;
    this.crumb.textContent = part ? `${part} › ${demo.title}` : demo.title;
    if (this.setTitle) document.title = `${demo.title} — Vector Geometry Lab`;
    if (this.embedded) {
      this.root.setAttribute('role', 'region');
      this.root.setAttribute('aria-label', `${demo.title} — Vector Geometry Lab`);
    }
    // A new demo starts at the top of the page (on a phone the main column scrolls).
    if (switching) this.main.scrollTop = 0;
  }

  /** The breadcrumb again (the parts' titles arrived after the demo opened). */
  retitle(demo: { readonly title: string }, part: string): void {
    this.crumb.textContent = part ? `${part} › ${demo.title}` : demo.title;
  }

  /** Shows the home page. */
  showHome(): void {
    this.homeView.hidden = false;
    this.demoView.hidden = true;
    this.root.dataset.view = 'home';
    delete this.root.dataset.demo;
    this.crumb.textContent = '';
    if (this.setTitle) document.title = 'Vector Geometry Lab';
  }
}
