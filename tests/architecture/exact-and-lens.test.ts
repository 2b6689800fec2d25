// Two loading rules of the precision lens:
// 1. src/core/exact (the BigInt reference) is never imported by the rest of src/core, so the
//    core's bundle (dist/lib/core.js, and every demo) does not grow; it ships as dist/lib/exact.js.
// 2. The lens (src/lens) adds nothing to the first load of the app: no module reached by static
//    imports from the pages' entries is in src/lens (the lens UI loads it with import()).
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..', '..');
const src = join(root, 'src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourceFiles(path) : /\.ts$/.test(path) ? [path] : [];
  });
}

function stripComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
}

const staticImport = /(?:import|export)\s[^;]*?from\s+['"]([^'"]+)['"]|^\s*import\s+['"]([^'"]+)['"]/gm;
const dynamicImport = /import\(\s*['"]([^'"]+)['"]\s*\)/g;

/** The relative imports of a file, resolved to .ts files, static or dynamic. */
function relativeImports(file: string, kind: 'static' | 'dynamic'): string[] {
  const text = stripComments(readFileSync(file, 'utf8'));
  const specs = [...text.matchAll(kind === 'static' ? staticImport : dynamicImport)].map((m) => m[1] ?? m[2]);
  return specs.filter((s) => s.startsWith('.')).flatMap((s) => {
    const base = resolve(dirname(file), s.replace(/\.js$/, ''));
    return [`${base}.ts`, join(base, 'index.ts'), base].filter((c) => existsSync(c) && statSync(c).isFile()).slice(0, 1);
  });
}

/** Every file reached from `entries` through static imports. */
function staticClosure(entries: string[]): Set<string> {
  const seen = new Set<string>();
  const todo = [...entries];
  while (todo.length) {
    const f = todo.pop()!;
    if (seen.has(f)) continue;
    seen.add(f);
    todo.push(...relativeImports(f, 'static'));
  }
  return seen;
}

const inside = (dir: string) => (file: string) => !relative(dir, file).startsWith('..');

describe('src/core/exact is only imported from inside it (the core bundle does not grow)', () => {
  const exactDir = join(src, 'core', 'exact');
  const others = sourceFiles(join(src, 'core')).filter((f) => !inside(exactDir)(f));
  it('there are core files and exact files to check', () => {
    expect(others.length).toBeGreaterThan(5);
    expect(existsSync(join(exactDir, 'index.ts'))).toBe(true);
  });
  for (const file of others) {
    it(`${relative(root, file)} does not import src/core/exact`, () => {
      const bad = [...relativeImports(file, 'static'), ...relativeImports(file, 'dynamic')].filter(inside(exactDir));
      expect(bad.map((f) => relative(root, f))).toEqual([]);
    });
  }
  it('the rule itself: the static closure of src/core/index.ts holds no exact file', () => {
    const closure = [...staticClosure([join(src, 'core', 'index.ts')])];
    expect(closure.length).toBeGreaterThan(5);
    expect(closure.filter(inside(exactDir))).toEqual([]);
    // …while the exact entry does reach the core's validation (the check sees real imports).
    expect([...staticClosure([join(exactDir, 'index.ts')])].some((f) => f.endsWith(join('core', 'validate.ts')))).toBe(true);
  });
});

describe('the lens adds nothing to the first load', () => {
  const lensDir = join(src, 'lens');
  const entries = [join(src, 'surfaces', 'page', 'main.ts'), join(src, 'surfaces', 'embed', 'embed.ts'), join(src, 'lib', 'index.ts')].filter((f) => existsSync(f));
  it('the pages and the library have entries to start from', () => {
    expect(entries.length).toBe(3);
  });
  it('no module statically reachable from the entries is in src/lens (nor src/core/exact)', () => {
    const closure = [...staticClosure(entries)];
    expect(closure.length).toBeGreaterThan(20);
    expect(closure.filter(inside(lensDir)).map((f) => relative(root, f))).toEqual([]);
    expect(closure.filter(inside(join(src, 'core', 'exact'))).map((f) => relative(root, f))).toEqual([]);
  });
  it('the rule itself: the lens entry does reach the exact reference statically', () => {
    if (!existsSync(join(lensDir, 'index.ts'))) return;
    expect([...staticClosure([join(lensDir, 'index.ts')])].some(inside(join(src, 'core', 'exact')))).toBe(true);
  });
});
