// Comments explain why the code is as it is, in the present tense; the history of a change (its
// issue, what the code used to do) belongs in the commit message. This test keeps issue numbers
// out of src/ and tests/: no file may contain "issue 7", "(issue 10)", "issue #12"… anywhere,
// comments, test names and strings included (this file's own examples aside).
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..', '..');
const src = join(root, 'src');
const tests = join(root, 'tests');
/** This file (its examples are issue references) and what the tests write (builds, screenshots). */
const SKIPPED = /^tests\/(architecture\/comments\.test\.ts$|e2e\/\.artifacts\/|.*\.png$)/;

/** An issue reference: "issue 7", "Issue #10", "issue12". */
const ISSUE_REFERENCE = /\bissue\s*#?\d+/i;

/** Every file under `dir`, as a path from the repository root with forward slashes. */
function allFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? allFiles(path) : [relative(root, path).split('\\').join('/')];
  });
}

/** `path:line: text` for each line of the file that cites an issue. */
function issueReferences(path: string): string[] {
  return readFileSync(join(root, path), 'utf8')
    .split('\n')
    .flatMap((line, i) => (ISSUE_REFERENCE.test(line) ? [`${path}:${i + 1}: ${line.trim()}`] : []));
}

describe('comments in src/', () => {
  it('recognises the forms an issue reference takes', () => {
    for (const text of ['(issue 7)', 'issue 10: tasks', 'Issue #12', 'see issue#3', '// issue12']) {
      expect(ISSUE_REFERENCE.test(text), text).toBe(true);
    }
    for (const text of ['an issue with overflow', 'tissue 7', 'issues', 'the issue: 7 ulps']) {
      expect(ISSUE_REFERENCE.test(text), text).toBe(false);
    }
  });

  it('cite no issue numbers (history goes in commit messages)', () => {
    const files = allFiles(src);
    expect(files.length).toBeGreaterThan(100);
    const found = files.flatMap(issueReferences);
    expect(found).toEqual([]);
  });

  it('and the tests cite none either', () => {
    const files = allFiles(tests).filter((f) => !SKIPPED.test(f) && /\.(ts|mjs|js|json|md)$/.test(f));
    expect(files.length).toBeGreaterThan(100);
    expect(files.flatMap(issueReferences)).toEqual([]);
  });
});
