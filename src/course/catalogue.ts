/**
 * The course parser with the lab's own demos: every demo of the registry findable by id, the
 * deferred code of the demos a course uses loaded first (a task's solution is checked against
 * the demo's complete readouts), and KaTeX checking each formula. What the player and the CLI
 * read a course file with.
 */
import { loadDemoCodes } from '../demos/load';
import { demos, findDemo } from '../demos/registry';
import { COURSE_LIMITS } from './format';
import { parseCourseData, readCourseJson, type ParsedCourse } from './parse';
import { checkTex } from './tex-check';

/** The registry's demos named by the steps of a parsed (not yet validated) course file. */
function demosNamed(data: unknown): typeof demos {
  const steps = typeof data === 'object' && data !== null && Array.isArray((data as { steps?: unknown }).steps)
    ? ((data as { steps: unknown[] }).steps).slice(0, COURSE_LIMITS.steps)
    : [];
  const ids = new Set(steps.map((s) => (typeof s === 'object' && s !== null ? (s as { demo?: unknown }).demo : undefined)));
  return demos.filter((d) => ids.has(d.id));
}

/**
 * Reads a course file's JSON text with the registry's demos and KaTeX: the size and the JSON
 * first, then the demos it names are loaded, then every check of parse.ts. Never rejects.
 */
export async function readCourseText(text: unknown): Promise<ParsedCourse> {
  const json = readCourseJson(text);
  if (json.kind === 'invalid') return json;
  try {
    await loadDemoCodes(demosNamed(json.data));
  } catch (e) {
    return { kind: 'invalid', errors: [`a demo of the course could not be loaded: ${e instanceof Error ? e.message : String(e)}`] };
  }
  return parseCourseData(json.data, { findDemo, checkTex });
}
