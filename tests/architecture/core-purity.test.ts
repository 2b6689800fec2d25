// The math core must stay usable from Node on its own: no three.js, no DOM (core/exact, the
// exact arithmetic, is never imported by the rest of core). construct (the construction model)
// is pure too: no three.js, no DOM (its demo conversions know demo ids and state keys as data).
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..', '..');
const src = join(root, 'src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourceFiles(path) : /\.(ts|js)$/.test(path) ? [path] : [];
  });
}

const importPattern = /(?:import|export)\s[^;]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)|^\s*import\s+['"]([^'"]+)['"]/gm;
const domGlobals = /\b(window|document|navigator|HTMLElement|HTMLCanvasElement|requestAnimationFrame|localStorage)\b/;

function stripComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
}

/** The layer (top folder of src/) an import lands in, or the package name for a bare import. */
function importTargets(text: string, fileDir: string): { spec: string; layer: string }[] {
  return [...stripComments(text).matchAll(importPattern)].map((m) => {
    const spec = m[1] ?? m[2] ?? m[3];
    if (!spec.startsWith('.')) return { spec, layer: `package:${spec}` };
    return { spec, layer: relative(src, resolve(fileDir, spec)).split(/[\\/]/)[0] };
  });
}

/** Why `text`, a file in `layer`, breaks the core rule (empty when it does not). */
function coreViolations(text: string, fileDir: string): string[] {
  const bad = importTargets(text, fileDir)
    .filter((t) => t.layer !== 'core')
    .map((t) => `imports ${t.spec}`);
  const dom = stripComments(text).match(domGlobals);
  if (dom) bad.push(`uses the DOM global ${dom[0]}`);
  return bad;
}

describe('the core rule itself', () => {
  const dir = join(src, 'core');
  it('flags an import of three', () => {
    expect(coreViolations("import * as THREE from 'three';", dir)).toEqual(['imports three']);
  });
  it('flags a dynamic import of three/addons', () => {
    expect(coreViolations("const m = await import('three/addons/x.js');", dir)).toHaveLength(1);
  });
  it('flags an import from the scene layer', () => {
    expect(coreViolations("import { x } from '../scene/drawables';", dir)).toHaveLength(1);
  });
  it('flags the DOM', () => {
    expect(coreViolations('const c = document.createElement("canvas");', dir)).toEqual(['uses the DOM global document']);
  });
  it('accepts core-relative imports and comments that mention the DOM', () => {
    expect(coreViolations("// no window here\nimport { dot } from './vectors';", dir)).toEqual([]);
  });
});

describe('src/core purity', () => {
  const coreFiles = sourceFiles(join(src, 'core'));
  it('has source files to check', () => {
    expect(coreFiles.length).toBeGreaterThan(5);
  });
  for (const file of coreFiles) {
    it(`${relative(root, file)} imports neither three nor the DOM`, () => {
      expect(coreViolations(readFileSync(file, 'utf8'), dirname(file))).toEqual([]);
    });
  }
});

describe('src/construct purity', () => {
  const files = existsSync(join(src, 'construct')) ? sourceFiles(join(src, 'construct')) : [];
  for (const file of files) {
    it(`${relative(root, file)} uses no DOM global`, () => {
      expect(stripComments(readFileSync(file, 'utf8')).match(domGlobals)?.[0] ?? null).toBeNull();
    });
  }
});

// Which room may import which room is the import-graph test's (its ROOMS table); this one says
// which pure rooms may import which packages: three.js is the scene's and the rooms above it.
describe('packages in the pure rooms', () => {
  const allowedPackages: Record<string, readonly string[]> = {
    trace: [], construct: [], lens: [], demos: [], tasks: [],
  };
  for (const [room, ok] of Object.entries(allowedPackages)) {
    for (const file of sourceFiles(join(src, room))) {
      it(`${relative(root, file)} imports ${ok.length ? ok.join(', ') : 'no package'}`, () => {
        const packages = importTargets(readFileSync(file, 'utf8'), dirname(file)).filter((t) => t.layer.startsWith('package:'));
        expect(packages.filter((t) => !ok.includes(t.spec)).map((t) => t.spec)).toEqual([]);
      });
    }
  }
});

/** Static value imports only (not `import type`, not `import()`): what a bundle must load with the file. */
const staticValueImport = /^\s*(?:import|export)\s+(?!type\b)[^;]*?from\s+['"]([^'"]+)['"]|^\s*import\s+['"]([^'"]+)['"]/gm;

/** Every src/ file `entry` loads through static value imports, transitively (relative to src/). */
function staticClosure(entry: string): Set<string> {
  const seen = new Set<string>();
  const todo = [entry];
  while (todo.length) {
    const file = todo.pop()!;
    if (seen.has(file)) continue;
    seen.add(file);
    for (const m of stripComments(readFileSync(file, 'utf8')).matchAll(staticValueImport)) {
      const spec = m[1] ?? m[2];
      if (!spec.startsWith('.')) continue;
      const base = resolve(dirname(file), spec);
      const target = [`${base}.ts`, join(base, 'index.ts'), base].find((p) => existsSync(p) && statSync(p).isFile());
      if (target) todo.push(target);
    }
  }
  return new Set([...seen].map((f) => relative(src, f).split('\\').join('/')));
}

describe('the ray tracer’s first picture (a deep link draws before the intersection code loads)', () => {
  const closure = staticClosure(join(src, 'demos', 'ray-tracer.ts'));
  it('src/demos/ray-tracer.ts loads its scene and camera code statically', () => {
    expect(closure).toContain('demos/lib/tracer-scene.ts');
    expect(closure).toContain('trace/compile.ts');
  });
  it('…but not the ray tree: no trace/pixel, trace/shade, core intersection or kernel, nor an index that re-exports them', () => {
    const forbidden = [...closure].filter((f) => /^(trace\/(pixel|shade|offset|index)|core\/(intersections\/|kernels\/|batch\/|index)|demos\/lib\/tracer-(tree|trace))/.test(f));
    expect(forbidden).toEqual([]);
  });
  it('the rule itself sees through an index: the tracing module does load them', () => {
    const lazy = staticClosure(join(src, 'demos', 'lib', 'tracer-trace.ts'));
    expect(lazy).toContain('trace/pixel.ts');
    expect(lazy).toContain('core/intersections/ray-sphere.ts');
  });
});
