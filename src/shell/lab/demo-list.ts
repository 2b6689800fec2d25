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
  private added: DemoDefinition<any>[] = [];
  /** The ids of demos that are not cards of the home page (a construction, shown as a demo). */
  private readonly unlisted = new Set<string>();
  /** The rest of the catalogue, while it is still loading after a deep link. */
  private pendingCatalogue: Promise<void> | null = null;

  /**
   * `home` is the home view (its cards); `onPick` opens a demo picked there; `changed` runs when
   * the list changed; `onConstruct`, when the lab has Construct mode, opens it from the home page.
   */
  constructor(
    catalogue: Catalogue, private readonly home: HTMLElement, private readonly onPick: (id: string) => void, private readonly changed: () => void,
    private readonly onConstruct?: () => void,
  ) {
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

  /** The title of `demo`'s part of the notes ('' while the catalogue's titles are not in, and for a demo off the home page). */
  partTitle(demo: DemoDefinition<any>): string {
    return this.unlisted.has(demo.id) ? '' : this.partTitles[demo.part] ?? '';
  }

  /** The demos shown as cards of the home page (those registered `listed: false` left out). */
  get listed(): readonly DemoDefinition<any>[] {
    return this.unlisted.size ? this.demos.filter((d) => !this.unlisted.has(d.id)) : this.demos;
  }

  /**
   * Adds a demo at run time (tests, later embeds, a construction shown as a demo), replacing one
   * with the same id; `listed: false` keeps it off the home page (it is found, not offered).
   */
  register(demo: DemoDefinition<any>, opts: { readonly listed?: boolean } = {}): void {
    registerTaskDemos([demo]);
    this.demos = this.demos.filter((d) => d.id !== demo.id).concat([demo]);
    this.added = this.added.filter((d) => d.id !== demo.id).concat([demo]);
    const wasListed = !this.unlisted.has(demo.id);
    if (opts.listed === false) this.unlisted.add(demo.id);
    else this.unlisted.delete(demo.id);
    if (opts.listed !== false || wasListed) this.render();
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
    buildPicker(this.home, { demos: this.listed, partTitles: this.partTitles, onPick: this.onPick, onConstruct: this.onConstruct });
  }
}
