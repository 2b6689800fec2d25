/**
 * The inputs panel, generated from the demo's inputs with lil-gui: point / vector → a folder with
 * 2 or 3 number fields, scalar → slider, choice → dropdown, toggle → checkbox. Each field is
 * labelled with the input's short name (the notes' symbol: "r", "k", "mode"), so the widget keeps
 * its width in a narrow panel; the description follows on a line of its own under the field
 * (and is the field's tooltip and accessible description). A planar input's z field is disabled
 * while it stays in z = 0.
 *
 * lil-gui's number fields silently coerce text ("1abc" → 1, "abc" ignored without a word). Each
 * field is guarded: a capture-phase listener on its text input runs before lil-gui's own and
 * stops bad text from reaching it; on blur / Enter a visible message says what was refused
 * and that the last good value was kept (lil-gui then redisplays that value).
 */
import GUI, { type Controller, type NumberController } from 'lil-gui';
import type { DemoDefinition, DemoState, InputSpec, StateValue } from '../../demos/types';
import { formatNumber } from './format';
import { el, uid } from '../dom/dom';
import { isPlanar } from '../state/inputs';
import type { Snapshot } from '../lab/snapshot';
import type { PanelSection } from './panel-section';
import { parseNumberField } from './number-field';

/** What the fields change: the lab. */
export interface FieldsHost {
  /** Fields changed. `continuous` while a slider / number drag is in progress (commit follows). */
  readonly edits: { fields(values: Record<string, StateValue>, continuous: boolean): void };
  /** The continuous edit is finished (one undo entry). */
  commit(): void;
}

/**
 * Gives a controller's field its own accessible name ("P0 x", "r"). lil-gui names it by
 * aria-labelledby its name cell; that cell is one letter for a tuple's field ("x": of which
 * point?) and, in a panel scrolled inside a frame, off screen — where axe (and some screen
 * readers) count a label that is not visible as none.
 */
function nameWidget(c: Controller, name: string): void {
  const widget = (c as unknown as { $select?: HTMLElement }).$select ?? (c as unknown as { $input?: HTMLElement }).$input;
  if (!widget) return;
  widget.removeAttribute('aria-labelledby');
  widget.setAttribute('aria-label', name);
}

const AXES = ['x', 'y', 'z'] as const;
interface Bound {
  readonly input: InputSpec;
  readonly proxy: Record<string, number | string | boolean>;
  readonly controllers: Controller[];
}

/** The inputs section's fields: a section of the panel (built for each demo, shown each snapshot). */
export class GuiPanel implements PanelSection {
  private gui: GUI | null = null;
  private demo: DemoDefinition<any> | null = null;
  private bound: Bound[] = [];
  /** The inputs a task locks: their fields stay disabled through every refresh. */
  private locked: ReadonlySet<string> = new Set();
  /** The state last shown (for {@link setLocked}). */
  private state: DemoState | null = null;
  /** Guarded fields with a message up: the value kept, and how to clear the message. */
  private readonly shown = new Map<string, { kept: number; good: () => number; clear: () => void }>();
  /** Field messages currently shown (for tests / the API): controller label → message. */
  readonly errors = new Map<string, string>();

  /** `element` is the inputs section, `host` the fields' place in it. */
  constructor(readonly element: HTMLElement, private readonly host: HTMLElement, private readonly lab: FieldsHost) {}

  open(s: Snapshot): void {
    this.build(s.demo, s.state);
    this.setLocked(s.locked);
  }

  show(s: Snapshot): void {
    if (s.locked !== this.locked) this.setLocked(s.locked);
    this.refresh(s.state);
  }

  close(): void {
    this.destroy();
  }

  dispose(): void {
    this.destroy();
  }

  build(demo: DemoDefinition<any>, state: DemoState): void {
    this.destroy();
    this.demo = demo;
    this.state = state;
    const gui = new GUI({ container: this.host, title: 'Inputs', autoPlace: false, width: undefined });
    gui.domElement.classList.add('vgl-gui');
    this.gui = gui;
    if (demo.inputs.length === 0) {
      gui.domElement.append(el('p', { class: 'vgl-muted vgl-gui-empty', text: 'This demo has no inputs.' }));
    }
    for (const input of demo.inputs) {
      const proxy: Record<string, number | string | boolean> = {};
      const controllers: Controller[] = [];
      if (input.kind === 'point' || input.kind === 'vector') {
        const folder = gui.addFolder(`${input.name} — ${input.description}`);
        folder.domElement.classList.add('vgl-gui-tuple');
        folder.domElement.dataset.input = input.name;
        const n = demo.dim;
        const tuple = state[input.name] as readonly number[];
        for (let i = 0; i < n; i++) {
          const axis = AXES[i];
          proxy[axis] = tuple[i];
          // An implicit step: arrow keys / drag-scrub move by 0.1, typed values are not rounded to it.
          const c = (folder.add(proxy, axis) as unknown as NumberController).step(0.1, false) as unknown as Controller;
          c.name(axis);
          nameWidget(c, `${input.name} ${axis}`);
          this.guard(c, `${input.name}.${axis}`, () => proxy[axis] as number);
          c.onChange(() => this.lab.edits.fields({ [input.name]: AXES.slice(0, n).map((a) => proxy[a] as number) }, true));
          c.onFinishChange(() => this.lab.commit());
          controllers.push(c);
        }
      } else {
        let c: Controller;
        if (input.kind === 'scalar') {
          proxy.value = state[input.name] as number;
          c = gui.add(proxy, 'value', input.min, input.max, input.step);
          c.onChange((v: number) => this.lab.edits.fields({ [input.name]: v }, true));
          c.onFinishChange(() => this.lab.commit());
        } else if (input.kind === 'choice') {
          proxy.value = state[input.name] as string;
          const options: Record<string, string> = {};
          for (const o of input.options) options[o.label] = o.value;
          c = gui.add(proxy, 'value', options);
          c.onChange((v: string) => this.lab.edits.fields({ [input.name]: v }, false));
        } else {
          proxy.value = state[input.name] as boolean;
          c = gui.add(proxy, 'value');
          c.onChange((v: boolean) => this.lab.edits.fields({ [input.name]: v }, false));
        }
        this.label(c, input);
        if (input.kind === 'scalar') this.guard(c, input.name, () => proxy.value as number);
        controllers.push(c);
      }
      this.bound.push({ input, proxy, controllers });
    }
    this.refresh(state);
  }

  /** Names a scalar / choice / toggle field by its symbol, with its description under it. */
  private label(c: Controller, input: InputSpec): void {
    c.name(input.name);
    nameWidget(c, input.name);
    c.domElement.dataset.input = input.name;
    c.domElement.title = input.description;
    const desc = el('div', { class: 'vgl-gui-desc', id: uid('vgl-desc'), text: input.description });
    c.domElement.after(desc);
    const widget = (c as unknown as { $input?: HTMLElement; $select?: HTMLElement }).$select
      ?? (c as unknown as { $input?: HTMLElement }).$input;
    widget?.setAttribute('aria-describedby', desc.id);
  }

  /** Shows `state` in the fields (a field being typed in keeps its text); a planar input's z is disabled. */
  refresh(state: DemoState, force = false): void {
    this.state = state;
    for (const b of this.bound) {
      const v = state[b.input.name];
      // Only the fields whose value moved are redrawn (lil-gui's updateDisplay writes the DOM):
      // a drag changes one input.
      if (Array.isArray(v)) {
        v.forEach((x, i) => {
          const axis = AXES[i];
          if (Object.is(b.proxy[axis], x) && !force) return;
          b.proxy[axis] = x;
          b.controllers[i]?.updateDisplay();
        });
        const z = b.controllers[2];
        if (z && this.demo) {
          const planar = isPlanar(this.demo, b.input, state);
          const off = planar || this.locked.has(b.input.name);
          if (z._disabled !== off) z.disable(off);
          const title = planar ? `${b.input.name} stays in the plane z = 0 here` : '';
          if (!this.locked.has(b.input.name) && z.domElement.title !== title) z.domElement.title = title;
        }
      } else if (v !== undefined && (!Object.is(b.proxy.value, v) || force)) {
        b.proxy.value = v as number | string | boolean;
        for (const c of b.controllers) c.updateDisplay();
      }
    }
    // A message about a refused text is stale once the value moved on (drag, undo…).
    for (const [, m] of this.shown) if (m.good() !== m.kept) m.clear();
  }

  /** Disables the fields of `names` (the inputs a task locks) and enables the others. */
  setLocked(names: ReadonlySet<string>): void {
    this.locked = names;
    for (const b of this.bound) {
      const lock = names.has(b.input.name);
      for (const c of b.controllers) c.disable(lock);
      const row = b.input.kind === 'point' || b.input.kind === 'vector' ? b.controllers[0]?.parent.domElement : b.controllers[0]?.domElement;
      row?.classList.toggle('vgl-locked', lock);
      if (lock) row?.setAttribute('title', `${b.input.name} is fixed by the task`);
      else row?.removeAttribute('title');
    }
    // A planar input's z field stays disabled (refresh decides it with the state).
    if (this.state) this.refresh(this.state, true);
  }

  destroy(): void {
    this.gui?.destroy();
    this.gui = null;
    this.demo = null;
    this.bound = [];
    this.errors.clear();
    this.shown.clear();
  }

  /** Refuses bad text in a number controller's field, with a visible message. */
  private guard(c: Controller, key: string, good: () => number): void {
    const input = (c as unknown as { $input?: HTMLInputElement }).$input;
    if (!input) return;
    const msg = el('p', { class: 'vgl-field-error', id: uid('vgl-err'), role: 'alert', hidden: true });
    c.domElement.after(msg);
    input.setAttribute('inputmode', 'decimal');
    input.setAttribute('aria-describedby', [input.getAttribute('aria-describedby'), msg.id].filter(Boolean).join(' '));
    const show = (text: string | null) => {
      if (text === null) {
        msg.hidden = true;
        msg.textContent = '';
        input.removeAttribute('aria-invalid');
        c.domElement.classList.remove('vgl-invalid');
        this.errors.delete(key);
        this.shown.delete(key);
      } else {
        msg.hidden = false;
        msg.textContent = text;
        input.setAttribute('aria-invalid', 'true');
        c.domElement.classList.add('vgl-invalid');
        this.errors.set(key, text);
        this.shown.set(key, { kept: good(), good, clear: () => show(null) });
      }
    };
    input.addEventListener('input', (e) => {
      const r = parseNumberField(input.value);
      if (r.ok) {
        if (input.value.includes('\u2212')) input.value = input.value.replace(/\u2212/g, '-');
        show(null);
      } else {
        e.stopImmediatePropagation(); // lil-gui never sees the bad text
      }
    }, { capture: true });
    const check = () => {
      const r = parseNumberField(input.value);
      if (!r.ok) show(`${key}: ${r.reason} — kept ${formatNumber(good())}`);
    };
    input.addEventListener('blur', check, { capture: true });
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') check();
    }, { capture: true });
  }
}
