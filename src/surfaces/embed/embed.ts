/**
 * embed.html's entry: one demo filling the frame, configured by the hash —
 * `embed.html#demo=<id>&state=<JSON>&panel=none&controls=none&readonly&camera=…&world=left&up=z&origin=…`
 * and for a task `&task=<id or JSON>&persist=<key>&lti=1`, or a construction of the reader's own
 * instead of a demo, `embed.html#construct=<code>` (see parse-link.ts) — talking to the
 * parent page through postMessage (messages.ts: state, task results, errors), posting its content
 * height when it changes (frame-size.ts), and exposing the same `window.vectorLab` automation
 * API as the lab page. A new hash (the parent changed the iframe's src fragment) rebuilds it.
 *
 * It loads only the linked demo's module before drawing it (catalogue.ts); the other demos
 * follow after the first frame (for the demo list, shown when the link names no known demo).
 * So do the postMessage code (messages.ts) and the instance's state-file and PNG code
 * (lab-files.ts): until the bridge to the parent is connected, the parent's messages wait in an
 * inbox and what the demo does is recorded, so the parent gets what it would have got from a
 * bridge connected at once — `ready`, the errors, the changes, in that order, then the answers.
 */
import type * as ApiModule from '../page/api';
import { loadCatalogue, loadDemo, type Catalogue } from '../../shell/lab/catalogue';
import { createLab } from '../create-lab';
import { FrameHeight } from './frame-size';
import type { Lab } from '../../shell/lab/lab';
import { clip, parseLink, type ParsedLink } from '../../shell/links/parse-link';
import type * as MessagesModule from './messages';
import type { EarlyEvent, FrameError } from './messages';
import { lazyModule } from '../../shell/lab/module-source';
import { lazyTasks } from '../lazy-tasks';
import { lazyConstruct } from '../lazy-construct';
import { afterNextFrameOr } from '../../shell/dom/after-frame';
import { afterNextFrame } from '../../shell/dom/dom';
import type { TaskMachine } from '../../shell/lab/lab-tasks';
import { taskMachine } from '../lab-queries';

const host = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));
let stop: (() => void) | null = null;
let generation = 0;
let origin: string | undefined;
/** The automation API's module, once loaded (just after the first frame of the first demo). */
let api: typeof ApiModule | null = null;
let lti = false;
/** The instance's state-file and PNG code (create-lab.ts' io): not needed to draw, loaded just after the first frame. */
const lazyIo = lazyModule(() => import('../../shell/links/lab-files'));

/** What `#construct=` with no code opens: an empty construction. */
const EMPTY_CONSTRUCTION = '{"version":1,"dimension":3,"objects":[]}';

/** How long a frame that draws nothing (a hidden one) waits before it connects to its parent anyway. */
const UNDRAWN_MS = 1000;
/** The postMessage code, once loaded (just after the first frame of the first demo). */
let messages: typeof MessagesModule | null = null;
const framed = window.parent !== window;
/** True while a demo is connected to the parent (messages.ts' bridge answers then). */
let connected = false;
/** The parent's messages that came while no demo was connected (loading, or messages.ts not in yet): answered in order by the next. */
const inbox: MessageEvent[] = [];
/** While the demo shown waits for messages.ts: what it did, to be posted after its `ready`. */
let early: EarlyEvent[] | null = null;
if (framed) {
  window.addEventListener('message', (e) => {
    if (!connected && e.source === window.parent) inbox.push(e);
  });
}

/** Posts the content height to the parent (and Canvas' message with lti=1). */
const frameHeight = new FrameHeight({
  window,
  post: (height) => {
    if (!framed) return;
    const to = origin ?? '*';
    const withLti = lti;
    const send = () => {
      try {
        window.parent.postMessage({ type: 'vector-lab:resize', height }, to);
        if (withLti) window.parent.postMessage({ subject: 'lti.frameResize', height }, to);
      } catch {
        /* the parent went away */
      }
    };
    if (early) early.push({ kind: 'post', send });
    else send();
  },
});

/** What went wrong while loading, for the parent page. */
function loadErrors(lab: Lab, link: ParsedLink): FrameError[] {
  const errors: FrameError[] = [];
  if (link.construct !== undefined) {
    if (!lab.demoId) errors.push({ reason: 'construction', message: lab.notice.message ?? 'The link’s construction could not be opened.' });
  } else if (!link.demo) errors.push({ reason: 'demo', message: 'The link names no demo (embed.html#demo=<id>).' });
  else if (!lab.demoId) errors.push({ reason: 'demo', message: `There is no demo called “${clip(link.demo, 80)}”.` });
  if (lab.stage.error) errors.push({ reason: 'webgl', message: lab.stage.error });
  const taskError = taskMachine(lab)?.error;
  if (taskError) errors.push({ reason: 'task', message: taskError });
  return errors;
}

async function start(): Promise<void> {
  const run = ++generation;
  const link = parseLink(location.hash, 'embed');
  const ignored = [...link.worldErrors, ...link.problems];
  const notes: string[] = [];
  if (ignored.length) notes.push(`Ignored ${ignored.join(', ')}.`);
  if (link.stateError) notes.push(`The link's state could not be read (${link.stateError}); showing the default values.`);
  const options: Record<string, unknown> = {
    demo: link.demo ?? '',
    panel: link.layout.panel,
    controls: link.layout.controls,
    readonly: link.layout.readonly,
    preserveDrawingBuffer: link.layout.preserveDrawingBuffer,
    ...link.world.handedness ? { world: link.world.handedness } : {},
    ...link.world.up ? { up: link.world.up } : {},
  };
  if (!link.stateError && link.state !== undefined) options.state = link.state;
  if (link.camera) options.camera = link.camera;
  if (link.task !== undefined) options.task = link.task;
  if (link.persist) options.persist = link.persist;
  const construct = link.construct;
  // A construction link: Construct mode instead of a demo (an empty code, an empty construction).
  if (construct !== undefined) options.construction = construct.trim() || EMPTY_CONSTRUCTION;
  if (!link.demo && construct === undefined) notes.push('The link names no demo (embed.html#demo=<id>). Pick one below.');
  // A task link needs the task machinery for its first frame (the bar, the start state): loaded beside the demo;
  // a construction link, Construct mode.
  const tasks = link.task !== undefined || link.persist ? lazyTasks.load().catch(() => null) : null;
  const constructMode = construct !== undefined ? lazyConstruct.load().catch(() => null) : null;
  const [demo] = await Promise.all([link.demo && construct === undefined ? loadDemo(link.demo) : null, tasks, constructMode]);
  if (run !== generation) return; // the hash changed while the demo was loading
  const catalogue: Catalogue = demo ? { demos: [demo], partTitles: {} } : construct !== undefined ? { demos: [], partTitles: {} } : await loadCatalogue();
  if (run !== generation) return;
  const complete = demo || construct !== undefined ? new Promise<void>((resolve) => afterNextFrame(resolve)).then(loadCatalogue) : undefined;
  const { lab, instance } = createLab(host, options, { notes, fill: true, catalogue, complete, tasks: lazyTasks, io: lazyIo, construct: lazyConstruct });
  afterNextFrame(() => void lazyIo.load().catch(() => undefined)); // toPNG would wait for it; exportState cannot
  if (api) window.vectorLab = api.createApi(lab);
  else {
    // Not needed to draw: `window.vectorLab` appears just after the first frame.
    afterNextFrame(() => void import('../page/api').then((m) => {
      api = m;
      if (run === generation) window.vectorLab = m.createApi(lab);
    }, (e: unknown) => console.error('Vector Geometry Lab: window.vectorLab could not be loaded', e)));
  }
  const heading = document.getElementById('vgl-embed-title');
  if (heading) heading.textContent = `${lab.currentDemo?.title ?? demo?.title ?? 'Demos'} — Vector Geometry Lab`;
  origin = link.origin;
  lti = link.lti;
  let disconnect: () => void = () => undefined;
  let offEarly: (() => void)[] = [];
  if (framed) {
    const errors = loadErrors(lab, link);
    const ready = { demo: instance.demo, state: instance.getState(), task: instance.getTask() };
    const events: EarlyEvent[] = [];
    const connect = (m: typeof MessagesModule) => {
      for (const off of offEarly) off();
      early = null;
      connected = true;
      disconnect = m.connectParent(instance, { window, origin: link.origin, errors, early: { ready, events, inbox: inbox.splice(0) } });
    };
    if (messages) connect(messages);
    else {
      // Not needed to draw: the bridge is connected just after the first frame, with what happened until then.
      early = events;
      offEarly = [
        instance.on('change', (detail) => events.push({ kind: 'change', detail })),
        instance.on('task', (result) => events.push({ kind: 'task', result, prompt: instance.getTask()?.prompt })),
      ];
      afterNextFrameOr(UNDRAWN_MS, () => void import('./messages').then((m) => {
        messages = m;
        if (run === generation) connect(m);
      }, (e: unknown) => console.error('Vector Geometry Lab: the messages to the page could not be loaded', e)));
    }
  }
  if (!taskMachine(lab)) frameHeight.watch([]);
  void lab.parts.when<TaskMachine>('task').then((m) => frameHeight.watch([m.bar]));
  stop = () => {
    for (const off of offEarly) off();
    early = null;
    connected = false;
    disconnect();
    instance.destroy();
  };
}

function restart(): void {
  stop?.();
  stop = null;
  start().catch((e: unknown) => {
    console.error('Vector Geometry Lab: the demo could not be loaded', e);
    host.textContent = 'This demo could not be loaded (a network problem?). Reload the page to try again.';
  });
}

window.addEventListener('hashchange', restart);
restart();
