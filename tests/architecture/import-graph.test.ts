// The import graph of src/: no cycles anywhere (type-only imports included: a cycle of types is
// still two modules that cannot be understood one without the other), and the rooms in order —
// each imports only the rooms below it (ROOMS). The precision lens (src/lens) is a pure room on
// src/core alone: it computes on plain inputs, and reading them from a demo's state is its caller's.
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';

const root = resolve(import.meta.dirname, '..', '..');
const src = join(root, 'src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourceFiles(path) : /\.ts$/.test(path) && !path.endsWith('.d.ts') ? [path] : [];
  });
}

const importPattern = /(?:^|[;\s])(?:import|export)\s[^;]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)|^\s*import\s+['"]([^'"]+)['"]/gm;

function stripComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:])\/\/.*$/gm, '$1');
}

/** The src/ files a module imports (relative specifiers resolved like TypeScript: .ts, /index.ts). */
export function localImports(text: string, file: string): string[] {
  const out: string[] = [];
  for (const m of stripComments(text).matchAll(importPattern)) {
    const spec = m[1] ?? m[2] ?? m[3];
    if (!spec.startsWith('.')) continue;
    const base = resolve(dirname(file), spec.replace(/\.js$/, ''));
    const hit = [`${base}.ts`, join(base, 'index.ts'), base].find((p) => existsSync(p) && statSync(p).isFile());
    if (hit && hit.endsWith('.ts')) out.push(hit);
  }
  return out;
}

/** Every cycle of the graph, as one strongly connected component (of more than one module, or a self-import) each. */
export function cycles(graph: ReadonlyMap<string, readonly string[]>): string[][] {
  // Tarjan's strongly connected components, iterative enough for a few hundred modules.
  let index = 0;
  const idx = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const on = new Set<string>();
  const found: string[][] = [];
  const visit = (v: string) => {
    idx.set(v, index);
    low.set(v, index);
    index++;
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, idx.get(w)!));
    }
    if (low.get(v) === idx.get(v)) {
      const comp: string[] = [];
      let w: string;
      do {
        w = stack.pop()!;
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1 || (graph.get(v) ?? []).includes(v)) found.push(comp.sort());
    }
  };
  for (const v of graph.keys()) if (!idx.has(v)) visit(v);
  return found;
}

describe('the cycle finder itself', () => {
  it('finds a two-module cycle and a self-import, not a diamond', () => {
    const g = new Map<string, string[]>([
      ['a', ['b']], ['b', ['a']], ['c', ['c']], ['d', ['e', 'f']], ['e', ['g']], ['f', ['g']], ['g', []],
    ]);
    expect(cycles(g)).toEqual([['a', 'b'], ['c']]);
  });
  it('reads type-only, re-export and dynamic imports', () => {
    const file = join(src, 'shell', 'lab', 'x.ts');
    const text = "import type { Lab } from './lab';\nexport { a } from './parts';\nconst m = import('../../surfaces/page/api');\n// import { no } from '../../surfaces/mount';";
    expect(localImports(text, file).map((f) => relative(src, f))).toEqual(['shell/lab/lab.ts', 'shell/lab/parts.ts', 'surfaces/page/api.ts']);
  });
});

/**
 * The rooms of src/ and what each may import (besides itself), from the bottom up. A file's room
 * is the longest prefix of its path listed here. `lib` holds the package's entries (re-exports).
 */
export const ROOMS: Readonly<Record<string, readonly string[]>> = {
  util: [],
  core: [],
  trace: ['core'],
  construct: ['core'],
  lens: ['core'],
  scene: ['util', 'core'],
  demos: ['core', 'scene', 'trace'],
  tasks: ['core', 'demos', 'construct'],
  course: ['util', 'core', 'demos', 'tasks', 'construct'],
  shell: ['util', 'core', 'scene', 'demos', 'tasks'],
  features: ['util', 'core', 'scene', 'demos', 'trace', 'lens', 'tasks', 'construct', 'shell'],
  surfaces: ['util', 'core', 'scene', 'demos', 'trace', 'lens', 'tasks', 'construct', 'shell', 'features'],
  lib: ['util', 'core', 'scene', 'demos', 'trace', 'lens', 'tasks', 'construct', 'course', 'shell', 'features', 'surfaces'],
  // The course player and its command line are surfaces of the course room: a page, a CLI.
  'course/player': ['util', 'core', 'demos', 'tasks', 'construct', 'course', 'lib'],
  'course/cli': ['util', 'core', 'demos', 'tasks', 'construct', 'course'],
};

/** The room of a path relative to src/ (forward slashes), or null outside every room. */
export function roomOf(path: string, rooms: Readonly<Record<string, readonly string[]>> = ROOMS): string | null {
  let best: string | null = null;
  for (const r of Object.keys(rooms)) if ((path === r || path.startsWith(`${r}/`)) && (!best || r.length > best.length)) best = r;
  return best;
}

/** Every import that goes to a room its file's room may not import, as "from → to" (paths relative to src/). */
export function upwardImports(graph: ReadonlyMap<string, readonly string[]>, rooms: Readonly<Record<string, readonly string[]>> = ROOMS): string[] {
  const bad: string[] = [];
  for (const [file, deps] of graph) {
    const from = roomOf(file, rooms);
    for (const d of deps) {
      const to = roomOf(d, rooms);
      if (from && to && from !== to && !rooms[from].includes(to)) bad.push(`${file} (${from}) → ${d} (${to})`);
    }
  }
  return bad;
}

describe('the room rule itself', () => {
  it('flags an import that goes up, and none that goes down or stays in its room', () => {
    const g = new Map<string, string[]>([
      ['core/vectors.ts', ['core/types.ts']],
      ['shell/lab/lab.ts', ['core/vectors.ts', 'demos/types.ts', 'shell/dom/dom.ts']],
      ['core/bad.ts', ['shell/lab/lab.ts']],
      ['shell/panel/panels.ts', ['features/lens/lens-panel.ts']],
      ['lens/ray-sphere.ts', ['demos/ray-sphere.ts']],
      ['course/player/view.ts', ['lib/index.ts', 'course/format.ts']],
      ['course/parse.ts', ['lib/index.ts']],
    ]);
    expect(upwardImports(g)).toEqual([
      'core/bad.ts (core) → shell/lab/lab.ts (shell)',
      'shell/panel/panels.ts (shell) → features/lens/lens-panel.ts (features)',
      'lens/ray-sphere.ts (lens) → demos/ray-sphere.ts (demos)',
      'course/parse.ts (course) → lib/index.ts (lib)',
    ]);
  });
  it('knows every room of src/, and no room imports one above it in the table', () => {
    const dirs = readdirSync(src).filter((n) => statSync(join(src, n)).isDirectory()).sort();
    expect(dirs.filter((d) => !(d in ROOMS))).toEqual([]);
    const order = Object.keys(ROOMS);
    for (const [room, below] of Object.entries(ROOMS)) for (const b of below) expect(order.indexOf(b), `${room} → ${b}`).toBeLessThan(order.indexOf(room));
  });
});

describe('the import graph of src/', () => {
  const files = sourceFiles(src);
  const graph = new Map(files.map((f) => [f, localImports(readFileSync(f, 'utf8'), f)]));

  it('has the shell in it', () => {
    expect(files.some((f) => f.endsWith(join('shell', 'lab', 'lab.ts')))).toBe(true);
    expect([...graph.values()].flat().length).toBeGreaterThan(100);
  });

  it('has no import cycle', () => {
    const found = cycles(graph).map((c) => c.map((f) => relative(root, f)).join(' ⇄ '));
    expect(found).toEqual([]);
  });

  it('every room imports only the rooms below it (the pure rooms never the shell, the shell neither features nor surfaces)', () => {
    const rel = new Map([...graph].map(([f, deps]) => [relative(src, f).split(sep).join('/'), deps.map((d) => relative(src, d).split(sep).join('/'))]));
    // The rule sees real imports across rooms.
    expect([...rel].some(([f, deps]) => roomOf(f) === 'shell' && deps.some((d) => roomOf(d) === 'demos'))).toBe(true);
    expect(upwardImports(rel)).toEqual([]);
  });

  it('src/lens imports only src/lens and src/core (type-only imports included)', () => {
    const room = (f: string) => relative(src, f).split(sep)[0];
    const lens = [...graph].filter(([file]) => room(file) === 'lens');
    expect(lens.length).toBeGreaterThan(10);
    // The rule sees real imports: the lens does reach into the core.
    expect(lens.some(([, deps]) => deps.some((d) => room(d) === 'core'))).toBe(true);
    const bad = lens.flatMap(([file, deps]) => deps.filter((d) => room(d) !== 'lens' && room(d) !== 'core').map((d) => `${relative(root, file)} imports ${relative(root, d)}`));
    expect(bad).toEqual([]);
  });
});
