/**
 * The demos one lab offers, in order, and the home page that shows them as cards. A lab may
 * start with part of them (a deep link: just the linked demo) and take the whole catalogue when
 * it arrives; demos added at run time (tests) stay when the catalogue is replaced.
 *
 * The task checker finds demos by id in a page-wide lookup (src/tasks/demo-lookup.ts, the one
 * module-level state a lab touches): every demo this list holds is registered there.
 */
import type { DemoDefinition, Part as NotesPart } from '../../demos/types';
import { registerTaskDemos } from '../../tasks/demo-lookup';
import { buildPicker } from '../dom/picker';
import type { Catalogue } from './catalogue';

export class DemoList {
  private demos: DemoDefinition<any>[];
  private partTitles: Readonly<Partial<Record<NotesPart, string>>>;
  /** Demos added at run time (registerDemo): kept when the catalogue is replaced. */
  private readonly added: DemoDefinition<any>[] = [];
  /** The rest of the catalogue, while it is still loading after a deep link. */
  private pendingCatalogue: Promise<void> | null = null;

  /** `home` is the home view (its cards); `onPick` opens a demo picked there; `changed` runs when the list changed. */
  constructor(catalogue: Catalogue, private readonly home: HTMLElement, private readonly onPick: (id: string) => void, private readonly changed: () => void) {
    this.demos = [...catalogue.demos];
    this.partTitles = catalogue.partTitles;
    registerTaskDemos(this.demos);
  }

  /** The demos, in order. */
  get all(): readonly DemoDefinition<any>[] {
    return this.demos;
  }

  /** The rest of the catalogue while it loads (what a link to another demo waits for), else null. */
  get pending(): Promise<void> | null {
    return this.pendingCatalogue;
  }

  find(id: string): DemoDefinition<any> | undefined {
    return this.demos.find((d) => d.id === id);
  }

  /** The title of `demo`'s part of the notes ('' while the catalogue's titles are not in). */
  partTitle(demo: DemoDefinition<any>): string {
    return this.partTitles[demo.part] ?? '';
  }

  /** Adds a demo at run time (tests, later embeds), replacing one with the same id. */
  register(demo: DemoDefinition<any>): void {
    registerTaskDemos([demo]);
    this.demos = this.demos.filter((d) => d.id !== demo.id).concat([demo]);
    this.added.push(demo);
    this.render();
  }

  /** Replaces the list and the parts' titles; demos added with {@link register} stay. */
  set(catalogue: Catalogue): void {
    const ids = new Set(catalogue.demos.map((d) => d.id));
    this.demos = [...catalogue.demos, ...this.added.filter((d) => !ids.has(d.id))];
    registerTaskDemos(this.demos);
    this.partTitles = catalogue.partTitles;
    this.render();
    this.changed();
  }

  /** Takes the whole catalogue when `catalogue` resolves; until then {@link pending} says it is coming. */
  complete(catalogue: Promise<Catalogue>, stillWanted: () => boolean): Promise<void> {
    const pending: Promise<void> = catalogue.then((c) => {
      if (stillWanted()) this.set(c);
    }, (e: unknown) => {
      console.error('Vector Geometry Lab: the list of demos could not be loaded', e);
    }).finally(() => {
      if (this.pendingCatalogue === pending) this.pendingCatalogue = null;
    });
    this.pendingCatalogue = pending;
    return pending;
  }

  /** Draws the home page's cards. */
  render(): void {
    buildPicker(this.home, { demos: this.demos, partTitles: this.partTitles, onPick: this.onPick });
  }
}
