// The tool bar's DOM (src/features/construct/ui/tool-bar-view.ts) on a minimal stand-in for the
// document (the shell project runs in Node): the new objects are never folded, a task's ops are in
// sight with their group named, the op table's groups fold otherwise; refreshing an unchanged tool
// writes no text again (a refresh runs every frame of a drag).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { toolGroups } from '../../../src/features/construct/tools';
import { ToolBarView } from '../../../src/features/construct/ui/tool-bar-view';
import type { ToolController } from '../../../src/features/construct/ui/tool-controller';

/** Just what the tool bar uses of an element; counts the writes of its text. */
class FakeElement {
  readonly tagName: string;
  readonly attributes = new Map<string, string>();
  children: FakeElement[] = [];
  parent: FakeElement | null = null;
  className = '';
  hidden = false;
  open = false;
  textWrites = 0;
  private text = '';
  constructor(tag: string) { this.tagName = tag.toUpperCase(); }
  get textContent(): string { return this.text; }
  set textContent(v: string) { this.textWrites++; this.text = v; }
  setAttribute(k: string, v: string): void { this.attributes.set(k, v); }
  getAttribute(k: string): string | null { return this.attributes.get(k) ?? null; }
  append(...cs: (FakeElement | string)[]): void {
    for (const c of cs) if (typeof c !== 'string') { c.parent = this; this.children.push(c); }
  }
  replaceChildren(...cs: FakeElement[]): void { this.children = []; this.append(...cs); }
  addEventListener(): void {}
  focus(): void {}
  contains(x: unknown): boolean { return x === this || this.children.some((c) => c.contains(x)); }
  closest(tag: string): FakeElement | null {
    for (let e: FakeElement | null = this; e; e = e.parent) if (e.tagName === tag.toUpperCase()) return e;
    return null;
  }
  all(): FakeElement[] { return [this, ...this.children.flatMap((c) => c.all())]; }
}

const realDocument = (globalThis as { document?: unknown }).document;
beforeAll(() => {
  (globalThis as { document?: unknown }).document = { createElement: (tag: string) => new FakeElement(tag), activeElement: null };
});
afterAll(() => {
  (globalThis as { document?: unknown }).document = realDocument;
});

function controller(over: Partial<ToolController> = {}): ToolController {
  return {
    active: null, prompt: 'Pick a tool', message: '', takesPlace: false, takesNumber: false, canFinish: false,
    picked: () => [], use: () => undefined, finish: () => undefined, cancel: () => undefined, miss: () => undefined, pick: () => undefined,
    ...over,
  } as unknown as ToolController;
}

const groupsOf = (bar: ToolBarView) => (bar.element as unknown as FakeElement).children[0].children;

describe('ToolBarView.build', () => {
  const opGroup = toolGroups(3).find((g) => g.id !== 'create')!;
  const op = opGroup.tools[0].op!;

  it('without a task: the new objects in sight (no data-group), every op group folded', () => {
    const bar = new ToolBarView(controller());
    bar.build(3);
    const [create, ...rest] = groupsOf(bar);
    expect(create.tagName).toBe('DIV');
    expect(create.className).toBe('vgl-construct-create');
    expect(create.getAttribute('data-group')).toBeNull();
    expect(rest.length).toBe(toolGroups(3).length - 1);
    for (const g of rest) {
      expect(g.tagName).toBe('DETAILS');
      expect(g.getAttribute('data-group')).not.toBeNull();
    }
  });

  it('with a task’s ops: its op group in sight too, named by data-group; the others left out', () => {
    const bar = new ToolBarView(controller());
    bar.build(3, new Set([op]));
    const [create, only, ...rest] = groupsOf(bar);
    expect(create.getAttribute('data-group')).toBeNull();
    expect(only.tagName).toBe('DIV');
    expect(only.className).toBe('vgl-construct-create');
    expect(only.getAttribute('data-group')).toBe(opGroup.id);
    expect(only.all().filter((e) => e.tagName === 'BUTTON').map((b) => b.getAttribute('data-tool'))).toEqual([`op:${op}`]);
    expect(rest).toEqual([]);
  });
});

describe('ToolBarView.refresh', () => {
  it('writes the field’s label only when it changes', () => {
    const tools = controller() as { takesPlace: boolean };
    const bar = new ToolBarView(tools as unknown as ToolController);
    bar.build(3);
    const label = (bar.element as unknown as FakeElement).all().find((e) => e.tagName === 'SPAN' && e.textContent.startsWith('Place'))!;
    const writes = label.textWrites;
    bar.refresh();
    expect(label.textContent).toBe('Number');
    expect(label.textWrites).toBe(writes + 1);
    bar.refresh();
    bar.refresh();
    expect(label.textWrites).toBe(writes + 1);
    tools.takesPlace = true;
    bar.refresh();
    expect(label.textContent).toBe('Place (x, y, z)');
    expect(label.textWrites).toBe(writes + 2);
  });
});
