/**
 * Where the lab gets its demos: the whole registry (src/demos/registry.ts: every demo in the
 * notes' order, and the parts' titles) or, for a deep link, just the one demo's module — so the
 * page draws that demo without first downloading the other 22. Both are lazy chunks; the whole
 * registry follows once the first frame is drawn.
 */
import type { DemoDefinition, Part } from '../../demos/types';
import { lazyModule } from './module-source';

/** The demos a lab offers, and the titles of the notes' parts (for the picker and the breadcrumb). */
export interface Catalogue {
  readonly demos: readonly DemoDefinition<any>[];
  readonly partTitles: Readonly<Partial<Record<Part, string>>>;
}

// One lazy chunk per demo module (the registry imports the same modules: they are shared).
const demoModules = import.meta.glob<{ default?: DemoDefinition<any> }>([
  '../../demos/*.ts', '!../../demos/registry.ts', '!../../demos/types.ts', '!../../demos/format.ts', '!../../demos/index.ts',
]);

const registry = lazyModule<Catalogue>(() => import('../../demos/registry').then((m) => ({ demos: m.demos, partTitles: m.partTitles })));

/** Every demo (loaded once per page; a failed load is tried again). */
export function loadCatalogue(): Promise<Catalogue> {
  return registry.load();
}

/**
 * The demo with this id, loading only its own module when its file is named after it (as every
 * demo's is: `ray-sphere` → src/demos/ray-sphere.ts), else from the whole registry; null when
 * there is none.
 */
export async function loadDemo(id: string): Promise<DemoDefinition<any> | null> {
  const load = /^[a-z0-9-]+$/.test(id) ? demoModules[`../../demos/${id}.ts`] : undefined;
  if (load) {
    try {
      const demo = (await load()).default;
      if (demo?.id === id) return demo;
    } catch {
      /* fall back to the registry */
    }
  }
  return (await loadCatalogue()).demos.find((d) => d.id === id) ?? null;
}
