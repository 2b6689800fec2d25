/**
 * The package's command (package.json's `bin`, built to dist/cli/vector-geometry-lab.js):
 *
 *   npx vector-geometry-lab pack course.json --format scorm12|scorm2004|cmi5 -o course.zip
 *
 * It checks the course file as the player does (every problem printed, nothing written), then
 * zips the course player's files of the package's own dist/ (dist/course-files.json lists
 * them), the course file as course.json, and the LMS's manifest.
 */
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { readCourseText } from '../catalogue';
import { COURSE_LIMITS } from '../format';
import { FORMAT_NAMES, type PackFormat } from '../package/manifests';
import { readSiteList, SITE_LIST_FILE } from '../package/site-files';
import { zipCourse } from '../package/zip';
import { parseArgs, USAGE } from './args';

/** The package's dist/: this file is dist/cli/vector-geometry-lab.js. */
function distDir(): string {
  return resolve(dirname(fileURLToPath(import.meta.url)), '..');
}

function fail(lines: readonly string[]): never {
  for (const l of lines) process.stderr.write(`${l}\n`);
  process.exit(1);
}

async function pack(file: string, format: PackFormat, out: string | null): Promise<void> {
  if (!existsSync(file) || !statSync(file).isFile()) fail([`vector-geometry-lab: no course file at ${file}`]);
  // Checked before reading: a huge file is refused without loading it.
  if (statSync(file).size > COURSE_LIMITS.fileChars * 4) fail([`vector-geometry-lab: ${file} is too large for a course file (at most ${COURSE_LIMITS.fileChars} characters)`]);
  const text = readFileSync(file, 'utf8');
  const parsed = await readCourseText(text);
  if (parsed.kind === 'invalid') fail([`vector-geometry-lab: ${file} has problems; nothing was written:`, ...parsed.errors.map((e) => `  - ${e}`)]);
  const { course } = parsed;
  const dist = distDir();
  let list = null;
  try {
    list = readSiteList(JSON.parse(readFileSync(join(dist, SITE_LIST_FILE), 'utf8')));
  } catch {
    list = null;
  }
  if (!list) fail([`vector-geometry-lab: ${join(dist, SITE_LIST_FILE)} is missing or broken: build the package first (npm run build)`]);
  const site = new Map<string, Uint8Array>();
  for (const path of list.files) {
    const full = join(dist, path);
    if (!existsSync(full)) fail([`vector-geometry-lab: ${path} of the course player is missing from ${dist}: rebuild the package`]);
    site.set(path, readFileSync(full));
  }
  const bytes = zipCourse(course, text, site, format);
  const target = resolve(out ?? `${course.id}-${format}.zip`);
  writeFileSync(target, bytes);
  const tasks = course.steps.filter((s) => s.task).length;
  process.stdout.write(`Wrote ${target}: “${course.title}”, ${course.steps.length} steps, ${tasks} tasks, as a ${FORMAT_NAMES[format]} package (${site.size + 2} files, ${(bytes.length / 1e6).toFixed(2)} MB).\n`);
}

async function main(argv: readonly string[]): Promise<void> {
  const args = parseArgs(argv);
  if (args.kind === 'help') {
    process.stdout.write(USAGE);
    return;
  }
  if (args.kind === 'error') fail([`vector-geometry-lab: ${args.message}`, '', USAGE.trimEnd()]);
  await pack(args.file, args.format, args.out);
}

main(process.argv.slice(2)).catch((e: unknown) => fail([`vector-geometry-lab: ${e instanceof Error ? e.message : String(e)}`]));
