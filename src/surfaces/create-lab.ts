/**
 * One live demo inside any element of any page — the base of `mount` (mount.ts), the
 * `<vector-lab>` element and embed.html. Each call makes its own Lab (no shared state), so a
 * page can hold several; `destroy()` frees the WebGL context and every listener and gives the
 * element its old content back. The caller says which demos there are (a {@link Catalogue}):
 * mount and the element pass the whole registry, embed.html only the linked demo at first.
 *
 * A `task` with no `demo` (or with a `construction`) is a construction task: it opens in
 * Construct mode (lab-tasks.ts). Options from outside are checked one by one: an unknown key, a
 * wrong type, broken JSON, NaN, a huge number or an unknown demo never throws — the demo opens in its default state (or the demo
 * list, for an unknown id) with a notice saying, as text, what was ignored.
 */
import type { ChangeDetail, MountOptions, SetStateResult, StateFileJSON, TaskResultJSON, VectorLabInstance } from './types';
import type { Catalogue } from '../shell/lab/catalogue';
import { Lab } from '../shell/lab/lab';
import { clip, DEFAULT_LAYOUT, parseCamera, parsePersistKey, type CameraView, type EmbedLayout } from '../shell/links/parse-link';
import type { ModuleSource } from '../shell/lab/module-source';
import type { TaskSource } from '../shell/lab/lab-tasks';
import { labFeatures } from './features';
import { constructionOf, handlePositions, readouts, taskMachine } from './lab-queries';
import { withConstruct, type ConstructSource } from './with-construct';

/** The state-file and PNG code (lab-files.ts, over shell/links/files.ts): what the instance's toPNG, exportState and importState run. */
export type IoModule = typeof import('../shell/links/lab-files');

/** Where an instance gets its {@link IoModule}. */
export type IoSource = ModuleSource<IoModule>;

const OPTION_KEYS = ['demo', 'state', 'panel', 'controls', 'readonly', 'preserveDrawingBuffer', 'camera', 'world', 'up', 'task', 'persist', 'construction'];

/** Internal extras of {@link createLab} (embed.html, the custom element). */
export interface CreateExtras {
  /** The demos there are. */
  readonly catalogue: Catalogue;
  /** The rest of the demos, when `catalogue` holds only some (embed.html's deep link). */
  readonly complete?: Promise<Catalogue>;
  /** Notes to show in the notice (what the caller already ignored). */
  readonly notes?: readonly string[];
  /** The lab fills the window (embed.html); it then also takes undo / redo keys page-wide. */
  readonly fill?: boolean;
  /** Where the task machinery comes from: lazy for embed.html (lazy-tasks.ts), at once in the library (mount.ts). */
  readonly tasks: TaskSource;
  /**
   * Where the state-file and PNG code comes from: at once in the library (mount.ts), so there
   * exportState and importState answer synchronously; lazy for embed.html, which loads it just
   * after its first frame (embed.ts) — until it is in, toPNG waits for it, and exportState /
   * importState (which cannot wait) start loading it and return null / false.
   */
  readonly io: IoSource;
  /** Where Construct mode comes from: at once in the library (mount.ts), lazy for embed.html (loaded beside a construction link). */
  readonly construct: ConstructSource;
}

/** Options after validation. */
interface Normalized {
  demo: string | null;
  state?: unknown;
  layout: EmbedLayout;
  camera?: CameraView;
  world: { handedness?: 'left' | 'right'; up?: 'y' | 'z' };
  /** A task: an id or JSON text, or a spec object (checked against the demo when it is shown). */
  task?: unknown;
  persist?: string;
  /** A construction (JSON text, an object, a link's code), read by Construct mode when it opens. */
  construction?: unknown;
  notes: string[];
}

function describe(v: unknown): string {
  if (typeof v === 'string') return `“${clip(v, 40)}”`;
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'number') return Number.isNaN(v) ? 'NaN' : String(v);
  return typeof v;
}

/** Checks mount options; never throws. */
export function normalizeOptions(options: unknown): Normalized {
  const ignored: string[] = [];
  const notes: string[] = [];
  const out: Normalized = { demo: null, layout: { ...DEFAULT_LAYOUT }, world: {}, notes };
  if (options === null || typeof options !== 'object' || Array.isArray(options)) {
    notes.push('No demo was named (mount needs { demo: "<id>" }). Pick one below.');
    return out;
  }
  const o = options as Record<string, unknown>;
  for (const key of Object.keys(o)) if (!OPTION_KEYS.includes(key)) ignored.push(`the unknown option “${clip(key, 40)}”`);

  const c = o.construction;
  if (typeof c === 'string' ? c.trim() !== '' : c !== null && typeof c === 'object' && !Array.isArray(c)) out.construction = c;
  else if (c !== undefined && c !== null && c !== '') ignored.push(`construction=${describe(c)} (expected a construction's JSON or a link's code)`);

  if (typeof o.demo === 'string' && o.demo !== '') out.demo = o.demo;
  else if (o.demo !== undefined && o.demo !== '') ignored.push(`demo=${describe(o.demo)} (expected a demo id)`);

  if (typeof o.state === 'string') {
    if (o.state.trim() !== '') {
      try {
        out.state = JSON.parse(o.state);
      } catch {
        notes.push('The state could not be read (it is not valid JSON); showing the default values.');
      }
    }
  } else if (o.state !== undefined && o.state !== null) {
    out.state = o.state; // validated value by value when the demo is shown
  }

  const flag = (key: 'panel' | 'controls', on: string): boolean => {
    const v = o[key];
    if (v === undefined || v === true || v === on) return true;
    if (v === false || v === 'none') return false;
    ignored.push(`${key}=${describe(v)} (expected "none" or "${on}")`);
    return true;
  };
  out.layout = {
    panel: flag('panel', 'formula'),
    controls: flag('controls', 'gui'),
    readonly: o.readonly === true,
    preserveDrawingBuffer: o.preserveDrawingBuffer === true,
  };
  for (const key of ['readonly', 'preserveDrawingBuffer'] as const) {
    if (o[key] !== undefined && typeof o[key] !== 'boolean') ignored.push(`${key}=${describe(o[key])} (expected true or false)`);
  }

  if (o.camera !== undefined) {
    const c = parseCamera(o.camera);
    if (c.ok) out.camera = c.value;
    else ignored.push(`the camera (${c.reason})`);
  }
  if (o.world === 'left' || o.world === 'right') out.world.handedness = o.world;
  else if (o.world !== undefined) ignored.push(`world=${describe(o.world)} (expected left or right)`);
  if (o.up === 'y' || o.up === 'z') out.world.up = o.up;
  else if (o.up !== undefined) ignored.push(`up=${describe(o.up)} (expected y or z)`);

  if (typeof o.task === 'string' ? o.task.trim() !== '' : o.task !== null && typeof o.task === 'object' && !Array.isArray(o.task)) out.task = o.task;
  else if (o.task !== undefined && o.task !== null && o.task !== '') ignored.push(`task=${describe(o.task)} (expected a task id, a JSON spec or a spec object)`);
  if (o.persist !== undefined) {
    const p = parsePersistKey(o.persist);
    if (p.ok) out.persist = p.value;
    else ignored.push(`persist=${describe(o.persist)} (${p.reason})`);
  }

  // A construction is shown instead of a demo: a demo and its state beside it are not used (nor,
  // without a task, a persist key), and the notice says so.
  if (out.construction !== undefined) {
    const beside = [out.demo ? `demo=${describe(out.demo)}` : '', out.state !== undefined ? 'the state' : '', out.task === undefined && out.persist ? 'persist' : ''].filter(Boolean);
    if (beside.length) ignored.push(`${beside.join(', ')} (a construction is shown instead)`);
    out.demo = null;
    delete out.state;
  }
  if (ignored.length) notes.unshift(`Ignored ${ignored.join(', ')}.`);
  return out;
}

function isElement(x: unknown): x is HTMLElement {
  return !!x && typeof x === 'object' && (x as Node).nodeType === 1 && typeof (x as HTMLElement).appendChild === 'function';
}

/** Makes the Lab and the instance around it (the Lab is for embed.html's automation API). */
export function createLab(element: HTMLElement, options: unknown, extras: CreateExtras): { lab: Lab; instance: VectorLabInstance } {
  if (!isElement(element)) throw new TypeError('vector-lab mount(): the first argument must be an element');
  const n = normalizeOptions(options);
  const notes = [...(extras.notes ?? []), ...n.notes];
  const saved = [...element.childNodes];
  const doc = element.ownerDocument;
  const root = doc.createElement('div');
  element.replaceChildren(root);
  const lab = new Lab(root, {
    demos: extras.catalogue.demos,
    partTitles: extras.catalogue.partTitles,
    layout: 'embed',
    urlSync: false,
    setTitle: false,
    globalKeys: extras.fill ?? false,
    fill: extras.fill ?? false,
    embed: n.layout,
    features: labFeatures(extras.tasks, extras.construct),
  });
  const construct = extras.construct;
  if (extras.complete) lab.parts.track(lab.catalogue.complete(extras.complete, () => !lab.isDisposed));
  lab.view.setWorld(n.world);
  const notice = notes.join(' ') || undefined;
  if (n.task !== undefined) {
    // With the student's construction, the task is a construction task whatever the demo.
    const demo = n.construction !== undefined ? null : n.demo;
    const opts = { state: n.state, construction: n.construction, persist: n.persist, camera: n.camera, notice };
    if (!lab.tasks.request(demo, n.task, opts) && n.demo) lab.show(n.demo, { notice });
  } else if (n.construction !== undefined) {
    const given = n.construction;
    withConstruct(construct, lab, (m) => void m.openConstruction(lab, given, { camera: n.camera, notice, home: true }));
  } else if (n.demo && n.persist) {
    if (!lab.tasks.open(n.demo, undefined, { state: n.state, camera: n.camera, notice, persist: n.persist })) lab.show(n.demo, { notice });
  }
  else if (n.demo) lab.show(n.demo, { state: n.state, camera: n.camera, notice });
  else lab.home({ notice: notice ?? 'No demo was named (mount needs { demo: "<id>" }). Pick one below.' });

  const dead = () => lab.isDisposed;
  /** The io module if it is in; else null, and it starts loading (see {@link CreateExtras.io}). */
  const io = (): IoModule | null => {
    const m = extras.io.module();
    if (!m) extras.io.load().catch(() => undefined);
    return m;
  };
  const instance: VectorLabInstance = {
    element,
    get demo() {
      return dead() ? null : lab.demoId;
    },
    getState: () => (dead() ? null : lab.getState()),
    setState: (partial): SetStateResult => (dead()
      ? { applied: [], rejected: [{ name: '(state)', reason: 'the demo was destroyed' }] }
      : lab.setState(partial)),
    on: (event: 'change' | 'task', fn: (d: any) => void) => {
      if (event !== 'change' && event !== 'task') throw new TypeError(`vector-lab on(): unknown event "${String(event)}" (only "change" and "task")`);
      if (typeof fn !== 'function') throw new TypeError('vector-lab on(): the listener must be a function');
      if (dead()) return () => undefined;
      if (event === 'task') return lab.tasks.onResult((r) => fn(r as unknown as TaskResultJSON));
      const off = lab.on('change', (e) => fn({ demo: e.demo, state: e.state } satisfies ChangeDetail));
      return () => void off();
    },
    destroy: () => {
      if (dead()) return;
      lab.dispose();
      root.remove();
      if (element.childNodes.length === 0) element.append(...saved);
    },
    readouts: () => (dead() ? null : readouts(lab)),
    notice: () => (dead() ? null : lab.notice.message),
    getCamera: () => (dead() ? null : lab.view.getCamera()),
    setCamera: (c) => (dead() ? false : lab.view.setCamera(c)),
    toPNG: () => {
      if (dead()) return Promise.resolve(null);
      const m = io();
      return m ? m.scenePng(lab) : extras.io.load().then((l) => (dead() ? null : l.scenePng(lab)));
    },
    exportState: () => {
      const m = dead() ? null : io();
      return m ? (m.stateFile(lab) as StateFileJSON | null) : null;
    },
    importState: (file) => {
      const m = dead() ? null : io();
      if (!m) return false;
      if (typeof file === 'string') return m.importStateText(lab, file);
      let text: string;
      try {
        text = JSON.stringify(file);
      } catch {
        return false;
      }
      return typeof text === 'string' && m.importStateText(lab, text);
    },
    idle: () => (dead() ? Promise.resolve() : lab.idle()),
    handles: () => (dead() ? [] : handlePositions(lab)),
    check: () => (dead() ? null : taskMachine(lab)?.check() ?? null),
    getScore: () => (dead() ? 0 : taskMachine(lab)?.getScore() ?? 0),
    getMaxScore: () => (dead() ? 0 : taskMachine(lab)?.getMaxScore() ?? 0),
    resetTask: () => {
      if (!dead()) taskMachine(lab)?.reset();
    },
    showSolution: () => !dead() && (taskMachine(lab)?.showSolution() ?? false),
    getTask: () => (dead() ? null : taskMachine(lab)?.info() ?? null),
    taskError: () => (dead() ? null : taskMachine(lab)?.error ?? null),
    getConstruction: () => (dead() ? null : constructionOf(lab)),
    setConstruction: async (c) => {
      if (dead()) return { ok: false, errors: ['the demo was destroyed'] };
      const m = await construct.load();
      return dead() ? { ok: false, errors: ['the demo was destroyed'] } : m.openConstruction(lab, c, { what: 'The construction' });
    },
  };
  return { lab, instance };
}

