/**
 * embed.html's entry: one demo filling the frame, configured by the hash —
 * `embed.html#demo=<id>&state=<JSON>&panel=none&controls=none&readonly&camera=…&world=left&up=z&origin=…`
 * (see link-options.ts) — talking to the parent page through postMessage (messages.ts), and
 * exposing the same `window.vectorLab` automation API as the lab page. A new hash (the parent
 * changed the iframe's src fragment) rebuilds it.
 *
 * It loads only the linked demo's module before drawing it (catalogue.ts); the other demos
 * follow after the first frame (for the demo list, shown when the link names no known demo).
 */
import { createApi } from './api';
import { loadCatalogue, loadDemo, type Catalogue } from './catalogue';
import { createLab } from './create-lab';
import { parseLink } from './link-options';
import { connectParent } from './messages';
import { afterNextFrame } from '../ui/dom';

const host = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));
let stop: (() => void) | null = null;
let generation = 0;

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
    ...link.world.handedness ? { world: link.world.handedness } : {},
    ...link.world.up ? { up: link.world.up } : {},
  };
  if (!link.stateError && link.state !== undefined) options.state = link.state;
  if (link.camera) options.camera = link.camera;
  if (!link.demo) notes.push('The link names no demo (embed.html#demo=<id>). Pick one below.');
  const demo = link.demo ? await loadDemo(link.demo) : null;
  if (run !== generation) return; // the hash changed while the demo was loading
  const catalogue: Catalogue = demo ? { demos: [demo], partTitles: {} } : await loadCatalogue();
  if (run !== generation) return;
  const complete = demo ? new Promise<void>((resolve) => afterNextFrame(resolve)).then(loadCatalogue) : undefined;
  const { lab, instance } = createLab(host, options, { notes, fill: true, catalogue, complete });
  window.vectorLab = createApi(lab);
  const disconnect = connectParent(instance, { window, origin: link.origin });
  stop = () => {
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
