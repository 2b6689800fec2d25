// `npm run bench`: Node 20 cannot run TypeScript, so bundle the bench entry (tests/bench/main.ts,
// which imports src/core directly) with esbuild into node_modules/.cache and run it. Packages stay
// external (three, esbuild, later playwright-core) and resolve from the repo's node_modules.
// Arguments select sections by name: `npm run bench -- speed size`.
import { build } from 'esbuild';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..');
const outfile = join(root, 'node_modules', '.cache', 'vector-geometry-lab-bench', 'bench.mjs');

await build({
  entryPoints: [join(here, 'main.ts')],
  outfile,
  bundle: true,
  platform: 'node',
  format: 'esm',
  target: 'node20',
  packages: 'external',
  sourcemap: 'inline',
  logLevel: 'warning',
});

const { main } = await import(pathToFileURL(outfile).href);
await main({ root, only: process.argv.slice(2) });
