/** The notice when a link's or a kept attempt's values for what a task locks were put back (demo and construction tasks alike). */
export function lockedNotice(names: readonly string[]): string | null {
  if (names.length === 0) return null;
  return `Ignored ${names.length === 1 ? 'a value' : `${names.length} values`} for what the task locks: ${names.join(', ')}.`;
}
