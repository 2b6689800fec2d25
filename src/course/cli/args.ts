/** The command line of `vector-geometry-lab`, read into what to do (or a message saying what is wrong). */
import type { PackFormat } from '../package/manifests';

/** What the command line asks for. */
export type CliArgs =
  | { readonly kind: 'pack'; readonly file: string; readonly format: PackFormat; readonly out: string | null }
  | { readonly kind: 'help' }
  | { readonly kind: 'error'; readonly message: string };

/** The help text. */
export const USAGE = `Usage: vector-geometry-lab pack <course.json> --format scorm12|scorm2004|cmi5 [-o <file.zip>]

Packs a course file with the lab's course player into a zip that an LMS imports:
  scorm12    SCORM 1.2 (imsmanifest.xml)
  scorm2004  SCORM 2004 4th edition (imsmanifest.xml)
  cmi5       cmi5 (cmi5.xml)
Without -o the zip is <course id>-<format>.zip in the current folder.
`;

const FORMATS: readonly PackFormat[] = ['scorm12', 'scorm2004', 'cmi5'];

/** Reads `argv` (without node and the script). */
export function parseArgs(argv: readonly string[]): CliArgs {
  if (argv.length === 0 || argv.includes('--help') || argv.includes('-h') || argv[0] === 'help') return { kind: 'help' };
  const [command, ...rest] = argv;
  if (command !== 'pack') return { kind: 'error', message: `unknown command “${command.slice(0, 40)}” (the command is pack)` };
  let file: string | null = null;
  let format: string | null = null;
  let out: string | null = null;
  for (let i = 0; i < rest.length; i++) {
    const a = rest[i];
    const value = (): string | null => (i + 1 < rest.length ? rest[++i] : null);
    if (a === '--format' || a === '-f') format = value();
    else if (a.startsWith('--format=')) format = a.slice('--format='.length);
    else if (a === '-o' || a === '--out') out = value();
    else if (a.startsWith('--out=')) out = a.slice('--out='.length);
    else if (a.startsWith('-')) return { kind: 'error', message: `unknown option ${a.slice(0, 40)}` };
    else if (file === null) file = a;
    else return { kind: 'error', message: `one course file at a time (got ${file} and ${a.slice(0, 60)})` };
  }
  if (!file) return { kind: 'error', message: 'which course file? (vector-geometry-lab pack course.json …)' };
  if (!format) return { kind: 'error', message: '--format is missing: scorm12, scorm2004 or cmi5' };
  if (!FORMATS.includes(format as PackFormat)) return { kind: 'error', message: `unknown format “${format.slice(0, 30)}” (scorm12, scorm2004 or cmi5)` };
  if (out === '') return { kind: 'error', message: '-o needs a file name' };
  return { kind: 'pack', file, format: format as PackFormat, out };
}
