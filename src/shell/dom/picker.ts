/** The lab's home page: every demo as a card, grouped by the notes' four parts. */
import type { DemoDefinition, Part } from '../../demos/types';
import { el } from './dom';

export interface PickerOptions {
  readonly demos: readonly DemoDefinition<any>[];
  readonly partTitles: Readonly<Partial<Record<Part, string>>>;
  /** Called on a plain click on a card (the card is also a real link to `#demo=<id>`). */
  readonly onPick: (id: string) => void;
  /** Construct mode, when the lab has it: the intro's Construct entry (also a real link to `#construct=`) opens it. */
  readonly onConstruct?: () => void;
}

/** A plain click (not a new tab, not a modified click): the page handles it. */
const plainClick = (e: MouseEvent) => e.button === 0 && !e.metaKey && !e.ctrlKey && !e.shiftKey && !e.altKey;

export function buildPicker(host: HTMLElement, opts: PickerOptions): void {
  host.replaceChildren();
  host.append(
    el('div', { class: 'vgl-home-intro' }, [
      el('h1', { text: 'Vector Geometry Lab' }),
      el('p', {
        text: 'The vector geometry under computer graphics, live: points and vectors, dot and cross products, '
          + 'planes, normals and ray intersections. Pick a topic, drag the handles and watch the formulas follow.',
      }),
      el('p', {}, [el('a', { class: 'vgl-home-course', href: './course.html?src=courses/vector-geometry-basics.json', text: 'Or take the course: ten steps from vectors to rays, each with a task →' })]),
    ]),
  );
  const construct = opts.onConstruct;
  if (construct) {
    const link = el('a', { class: 'vgl-home-construct', href: '#construct=', 'data-construct': '' }, [
      el('span', { class: 'vgl-card-title', text: 'Construct' }),
      el('span', { class: 'vgl-card-text', text: 'A figure of your own: place points and vectors, build cross products, planes, projections and intersections with the notes’ operations, and drag everything live.' }),
    ]);
    link.addEventListener('click', (e) => {
      if (!plainClick(e)) return;
      e.preventDefault();
      construct();
    });
    host.firstElementChild!.append(link);
  }
  for (const part of [1, 2, 3, 4] as const) {
    const demos = opts.demos.filter((d) => d.part === part);
    if (demos.length === 0) continue;
    const grid = el('ul', { class: 'vgl-cards', role: 'list' });
    for (const d of demos) {
      const link = el('a', { class: 'vgl-card', href: `#demo=${encodeURIComponent(d.id)}`, 'data-demo': d.id }, [
        el('span', { class: 'vgl-card-meta' }, [
          el('span', { text: d.topics.length > 1 ? `Topics ${d.topics.join(', ')}` : `Topic ${d.topics.join('')}` }),
          el('span', { class: 'vgl-badge', text: d.dim === 2 ? '2D' : '3D' }),
        ]),
        el('span', { class: 'vgl-card-title', text: d.title }),
        el('span', { class: 'vgl-card-text', text: d.explanation }),
      ]);
      link.addEventListener('click', (e) => {
        if (!plainClick(e)) return;
        e.preventDefault();
        opts.onPick(d.id);
      });
      grid.append(el('li', {}, [link]));
    }
    host.append(el('section', { class: 'vgl-part', 'data-part': part }, [el('h2', { text: opts.partTitles[part] ?? `Part ${part}` }), grid]));
  }
}
