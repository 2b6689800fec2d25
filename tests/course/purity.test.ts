// src/course is a pure room: the course format, the parser, the runtimes and the packaging
// import neither the shell (src/shell, src/features, src/surfaces, src/scene) nor three.js, and touch no DOM — the
// runtimes take their window and fetch as parameters, so they run in Node. Only the player
// (src/course/player) reaches the lab, through lab-port.ts alone; the CLI (src/course/cli) uses Node.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const room = resolve(import.meta.dirname, '../../src/course');
const src = resolve(room, '..');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** The src/ files a module imports (static, dynamic, type-only), resolved as TypeScript does. */
function localImports(text: string, file: string): string[] {
  const specs = [...text.matchAll(/(?:from\s+|import\(\s*|^\s*import\s+)['"](\.[^'"]+)['"]/gm)].map((m) => m[1]);
  return specs.flatMap((spec) => {
    const base = resolve(dirname(file), spec.replace(/\.js$/, ''));
    const hit = [`${base}.ts`, join(base, 'index.ts')].find((p) => existsSync(p));
    return hit ? [hit] : [];
  });
}

const code = (f: string): string => readFileSync(f, 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:])\/\/.*$/gm, '$1');

describe('src/course', () => {
  const pure = files(room).filter((f) => !/[\\/](player|cli)[\\/]/.test(f));

  it('outside the player imports no shell, no three.js, and uses no DOM global', () => {
    for (const f of pure) {
      const text = code(f);
      const shell = localImports(text, f).map((i) => relative(src, i)).filter((i) => /^(shell|features|surfaces|scene|lib)[\\/]/.test(i) || i.startsWith('course/player'));
      expect(shell, relative(src, f)).toEqual([]);
      expect(text, relative(src, f)).not.toMatch(/from ['"]three|from ['"]node:|\b(document|localStorage|location|navigator)\./);
      expect(text, relative(src, f)).not.toMatch(/\bwindow\.(?!\w+\s*[:=])/);
    }
    expect(pure.length).toBeGreaterThan(10);
  });

  it('reaches the lab from the player through lab-port.ts alone', () => {
    for (const f of files(join(room, 'player'))) {
      const shell = localImports(code(f), f).map((i) => relative(src, i)).filter((i) => /^(shell|features|surfaces|scene|lib)[\\/]/.test(i));
      expect(shell, relative(src, f)).toEqual(f.endsWith('lab-port.ts') ? ['lib/index.ts', 'lib/types.ts'] : []);
    }
  });
});
