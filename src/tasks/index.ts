/**
 * The task API (api.ts) with every demo of the registry findable by id — what Node, servers and
 * dist/lib/tasks.js use: `checkTask('graze', 'ray-sphere', state)`. The lab imports api.ts and
 * registers its own catalogue instead (a deep link must not load every demo first).
 * May import: src/core, src/demos, src/construct.
 */
import { loadDemoCodes } from '../demos/load';
import { demos } from '../demos/registry';
import { registerTaskDemos } from './demo-lookup';

registerTaskDemos(demos);
// Every demo's deferred code (DemoDefinition.load) before the first check: the checks are synchronous.
await loadDemoCodes(demos);

export * from './api';
