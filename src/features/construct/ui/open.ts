/**
 * The ways into Construct mode (entry.ts is the surfaces' door to it): a construction link's
 * code (`#construct=…`, the home page's Construct entry), a construction from outside (a file, a mount option, an
 * element's attribute, a message, a script) and "Edit as construction" on a demo the model can
 * express. Whatever comes from outside is read by readConstructionInput (parsed and checked
 * before anything is evaluated); a bad one is a notice that names the object, as text, and the
 * lab stays as it was (or, for a link, shows the home page).
 */
import { constructionFromDemo, emptyConstruction } from '../../../construct';
import type { LabCore } from '../../../shell/lab/lab-types';
import { problemsText, readConstructionInput } from '../read-input';
import { CONSTRUCT_DEMO_ID, ConstructSession, type LoadOptions } from './session';

export { CONSTRUCT_DEMO_ID, ConstructSession } from './session';

/** The outcome of opening a construction: `errors` name the objects (parseConstruction's texts). */
export interface OpenResult {
  readonly ok: boolean;
  readonly errors: readonly string[];
}

/** The lab's Construct mode session (made the first time it is asked for). */
export function sessionOf(lab: LabCore): ConstructSession {
  return lab.parts.get<ConstructSession>(CONSTRUCT_DEMO_ID) ?? lab.parts.add(new ConstructSession(lab), CONSTRUCT_DEMO_ID);
}

/**
 * Opens a construction from outside (JSON text, a parsed object, or a link's code). A bad one
 * leaves the lab as it is, with a notice naming the object (`home`: shows the home page with
 * it, as for a link to a demo that does not exist).
 */
export function openConstruction(lab: LabCore, input: unknown, opts: LoadOptions & { readonly home?: boolean; readonly what?: string } = {}): OpenResult {
  const r = readConstructionInput(input);
  if (r.kind !== 'ok') {
    const said = `${opts.what ?? 'The construction'} could not be opened: ${problemsText(r.errors)}.`;
    const notice = opts.notice ? `${opts.notice} ${said}` : said;
    if (opts.home || !lab.currentDemo) lab.home({ notice });
    else lab.notice.show(notice);
    return { ok: false, errors: r.errors.map((e) => e.text) };
  }
  sessionOf(lab).load(r.construction, opts);
  return { ok: true, errors: [] };
}

/** Opens a construction link's code ('' for an empty construction); a bad link shows the home page with a notice. */
export function openLinkedConstruction(lab: LabCore, code: string, opts: LoadOptions = {}): OpenResult {
  if (code.trim() === '') {
    sessionOf(lab).load(emptyConstruction(), opts);
    return { ok: true, errors: [] };
  }
  return openConstruction(lab, code, { ...opts, home: true, what: 'The link’s construction' });
}

/** "Edit as construction": the demo shown, in its state, as a construction to build on (the camera stays). */
export function editAsConstruction(lab: LabCore): boolean {
  const demo = lab.currentDemo;
  if (!demo || demo.id === CONSTRUCT_DEMO_ID) return false;
  const r = constructionFromDemo(demo.id, lab.getState() ?? {});
  if (r.kind !== 'ok') {
    lab.notice.show(`This demo cannot be opened as a construction: ${problemsText(r.errors)}.`);
    return false;
  }
  sessionOf(lab).load(r.construction, { push: true, camera: lab.view.getCamera() ?? undefined });
  lab.live.announce(`${demo.title} opened as a construction`);
  return true;
}

