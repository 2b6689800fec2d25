/**
 * The module graph of built ES modules (minified or not), read from the files: what a bundle
 * really pulls in. Comments are dropped first (the unminified npm build keeps its TSDoc, whose
 * examples contain `import … from '…'`).
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';

export interface ModuleGraph {
  /** The entry and every file it imports through relative specifiers, transitively. */
  readonly files: string[];
  /** The bare specifiers (packages) imported anywhere in `files`, sorted. */
  readonly packages: string[];
}

const STATIC_IMPORT = /(?:\bfrom\s*|\bimport\s*)["']([^"']+)["']/g;
const ANY_IMPORT = /(?:\bfrom\s*|\bimport\s*\(?\s*)["']([^"']+)["']/g;

function withoutComments(text: string): string {
  // Doc blocks and whole-line comments only: a lone "/*" inside a string of minified code must not
  // hide what follows it.
  return text.replace(/\/\*\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '');
}

/** `entry`'s graph: static and (with `dynamic`) dynamic `import()`s. */
export function moduleGraph(entry: string, dynamic = true): ModuleGraph {
  const seen = new Set<string>();
  const packages = new Set<string>();
  const todo = [entry];
  while (todo.length) {
    const f = todo.pop()!;
    if (seen.has(f)) continue;
    seen.add(f);
    for (const m of withoutComments(readFileSync(f, 'utf8')).matchAll(dynamic ? ANY_IMPORT : STATIC_IMPORT)) {
      const spec = m[1];
      if (/^\.{1,2}\//.test(spec)) {
        if (spec.endsWith('.js')) todo.push(resolve(dirname(f), spec));
      } else {
        packages.add(spec);
      }
    }
  }
  return { files: [...seen], packages: [...packages].sort() };
}
