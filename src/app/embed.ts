/**
 * embed.html's entry: one demo filling the frame, configured by the hash —
 * `embed.html#demo=<id>&state=<JSON>&panel=none&controls=none&readonly&camera=…&world=left&up=z&origin=…`
 * (see link-options.ts) — talking to the parent page through postMessage (messages.ts), and
 * exposing the same `window.vectorLab` automation API as the lab page. A new hash (the parent
 * changed the iframe's src fragment) rebuilds it.
 */
import { createApi } from './api';
import { parseLink } from './link-options';
import { connectParent } from './messages';
import { createLab } from './mount';

const host = document.getElementById('app') ?? document.body.appendChild(document.createElement('main'));
let stop: (() => void) | null = null;

function start(): void {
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
  const { lab, instance } = createLab(host, options, { notes, fill: true });
  window.vectorLab = createApi(lab);
  const disconnect = connectParent(instance, { window, origin: link.origin });
  stop = () => {
    disconnect();
    instance.destroy();
  };
}

window.addEventListener('hashchange', () => {
  stop?.();
  start();
});
start();
