// Construct mode's pure modules (src/features/construct) stay out of the shell: they import
// src/construct, src/core, each other and fflate, and only the TYPES of the scene's drawables
// and the demos' declarations; no DOM global, no three.js.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '..', '..', '..');
const dir = join(root, 'src', 'features', 'construct');
const files = readdirSync(dir).filter((f) => f.endsWith('.ts')).map((f) => join(dir, f));
const strip = (t: string) => t.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
const imports = /^\s*(import|export)\s+(type\s+)?[^;]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/gm;
const TYPE_ONLY = new Set(['scene/drawables.ts', 'demos/types.ts']);

/** Why `text`, the content of `file`, breaks the rule (empty when it keeps it). */
function violations(text: string, file: string): string[] {
  const bad: string[] = [];
  for (const m of strip(text).matchAll(imports)) {
    const spec = m[3] ?? m[4];
    const typeOnly = m[2] !== undefined;
    if (!spec.startsWith('.')) {
      if (spec !== 'fflate') bad.push(`imports the package ${spec}`);
      continue;
    }
    const target = relative(join(root, 'src'), resolve(dirname(file), spec)).split('\\').join('/');
    if (/^(construct|core|features\/construct)(\/|$)/.test(target)) continue;
    if (TYPE_ONLY.has(`${target}.ts`) && typeOnly) continue;
    bad.push(`imports ${spec}${typeOnly ? ' (types)' : ''}`);
  }
  const dom = strip(text).match(/\b(window|document|navigator|HTMLElement|requestAnimationFrame|localStorage)\b/);
  if (dom) bad.push(`uses ${dom[0]}`);
  return bad;
}

describe('src/features/construct is pure', () => {
  it('has its modules', () => {
    expect(files.length).toBeGreaterThanOrEqual(8);
  });
  for (const file of files) {
    it(`${relative(root, file)} imports only the construction model, the core, fflate and types`, () => {
      expect(violations(readFileSync(file, 'utf8'), file)).toEqual([]);
    });
  }
  it('the rule itself flags a value import of the scene, another package, the shell and a DOM global', () => {
    const probe = join(dir, 'probe.ts');
    const text = [
      "import { PALETTE } from '../../scene/palette';", "import type { Drawable } from '../../scene/drawables';",
      "import { Vector3 } from 'three';", "import { mount } from '../../app/mount';", "import type { DemoDefinition } from '../../demos/types';",
      "import { evaluate } from '../../construct';", '// a comment naming window is fine', 'const w = window;',
    ].join('\n');
    expect(violations(text, probe)).toEqual(['imports ../../scene/palette', 'imports the package three', 'imports ../../app/mount', 'uses window']);
  });
});
