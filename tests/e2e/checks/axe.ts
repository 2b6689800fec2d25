/**
 * The accessibility audit: axe-core, WCAG 2 A and AA plus best practices, over a page or frame.
 * A finding is one violated rule at one element, readable: `rule (impact): selector — <html> — why`.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Frame, Page } from 'playwright-core';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];

/** One violated rule at one element, readable. */
export type Finding = string;

/**
 * Runs axe in `target` (injecting it first) over its document, its own iframes excluded (each is
 * audited by itself). `exclude`: selectors left out (see {@link auditDemoState}).
 */
export async function audit(target: Page | Frame, exclude: string[] = []): Promise<Finding[]> {
  if (!(await target.evaluate(() => 'axe' in window))) await target.addScriptTag({ content: AXE });
  return target.evaluate(async ([tags, out]) => {
    const axe = (window as unknown as { axe: typeof import('axe-core') }).axe;
    const context = out.length ? { include: [['html']], exclude: out.map((x) => [x]) } : document;
    const r = await axe.run(context, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'], iframes: false });
    return r.violations.flatMap((v) => v.nodes.map((n) =>
      `${v.id} (${v.impact}): ${n.target.join(' ')} — ${n.html.slice(0, 160)}${n.failureSummary ? ` — ${n.failureSummary.split('\n').slice(1, 2).join('').trim()}` : ''}`));
  }, [TAGS, exclude] as const);
}

/** Prefixes each finding with where it was found. */
export function at(where: string, findings: Finding[]): Finding[] {
  return findings.map((f) => `${where}: ${f}`);
}

/**
 * The audit of a demo page in its default or preset state. The preset changes numbers, not
 * structure or colours (no demo's TeX uses \color): its audit leaves out KaTeX's visual copy of
 * the formulas (.katex-html: aria-hidden, about half of the page's elements, each coloured like
 * its row), which the default state's audit covers in full; the MathML that screen readers read
 * is audited in both.
 */
export function auditDemoState(page: Page | Frame, which: 'default' | 'preset'): Promise<Finding[]> {
  return audit(page, which === 'preset' ? ['.katex-html'] : []);
}
