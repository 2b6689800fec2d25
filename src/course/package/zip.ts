/**
 * A course as a zip any LMS imports: the player's files of the built site, the course file as
 * course.json (course.html reads it when launched without a query), and imsmanifest.xml
 * (SCORM 1.2, 2004) or cmi5.xml (cmi5). Zipped with fflate, deterministically (fixed dates, the
 * order given), files that are compressed already stored as they are.
 */
import { strToU8, zipSync, type Zippable } from 'fflate';
import type { Course } from '../format';
import { cmi5CourseStructure, scorm12Manifest, scorm2004Manifest, type PackFormat } from './manifests';
import { isSafePath } from './site-files';

/** The name of the course file inside a package. */
export const PACKAGE_COURSE_FILE = 'course.json';

/** The names of the LMS's files; a site file of that name would shadow them. */
const RESERVED = new Set([PACKAGE_COURSE_FILE, 'imsmanifest.xml', 'cmi5.xml']);
const STORED = /\.(woff2?|png|jpe?g|gif|webp|zip)$/;
/** The zip's dates (DOS time starts in 1980): a fixed one, so that the same input gives the same bytes. */
const MTIME = new Date(Date.UTC(2024, 0, 1));

/**
 * The package's bytes. `site` maps the site's paths (course-files.json's list) to their bytes;
 * `courseJson` is the course file's validated text. Throws when a path is not a plain relative
 * one or shadows a package file (misuse: the list comes from the build).
 */
export function zipCourse(course: Course, courseJson: string, site: ReadonlyMap<string, Uint8Array>, format: PackFormat): Uint8Array {
  const files: Zippable = {};
  const names: string[] = [];
  for (const [path, bytes] of site) {
    if (!isSafePath(path)) throw new Error(`zipCourse: the site path “${path.slice(0, 60)}” is not a plain relative path`);
    if (RESERVED.has(path)) throw new Error(`zipCourse: the site has a file named ${path}, which the package writes itself`);
    files[path] = [bytes, { level: STORED.test(path) ? 0 : 6, mtime: MTIME }];
    names.push(path);
  }
  files[PACKAGE_COURSE_FILE] = [strToU8(courseJson), { level: 6, mtime: MTIME }];
  names.push(PACKAGE_COURSE_FILE);
  const manifest = format === 'cmi5'
    ? { name: 'cmi5.xml', text: cmi5CourseStructure(course) }
    : { name: 'imsmanifest.xml', text: format === 'scorm12' ? scorm12Manifest(course, names) : scorm2004Manifest(course, names) };
  const ordered: Zippable = { [manifest.name]: [strToU8(manifest.text), { level: 6, mtime: MTIME }] };
  for (const name of names) ordered[name] = files[name];
  return zipSync(ordered);
}
