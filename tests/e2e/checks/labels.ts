/**
 * Scene labels as the page lays them out (window.vectorLab.debug.labelRects()): no two label
 * boxes overlap, no label covers a handle's centre, every label lies inside the canvas with its
 * anchor on screen, and every character of a label has a glyph (the minus sign U+2212 included);
 * and which labels lie across the picture's arrows and lines (the segments projected by the test
 * itself, label-segments.ts).
 */
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { screenshot } from '../harness';
import { lengthInside, projectionError, screenSegments } from '../label-segments';

interface Box { x: number; y: number; width: number; height: number }
interface LabelRect extends Box { text: string; anchor: { x: number; y: number }; hidden?: boolean; missingGlyphs?: number }
interface ScreenHandle { name: string; x: number; y: number; visible: boolean }

/** Overlap allowed between two label boxes (px): rounding of the layout's positions. */
const OVERLAP_PX = 1.5;
/** The part of a handle no label may cover (px around its centre; handles are drawn 8 px wide). */
const HANDLE_PX = 6;
/** Demos whose label screenshots are saved (the ones that had crowded labels). */
const SHOTS = new Set(['ray-sphere', 'ray-polyhedron', 'determinant', 'outward-normals', 'viewer-axes', 'point-in-polygon']);

const pt = (p: { x: number; y: number }) => `(${Math.round(p.x)}, ${Math.round(p.y)})`;
const box = (b: Box) => `[${Math.round(b.x)}, ${Math.round(b.y)} ${Math.round(b.width)}×${Math.round(b.height)}]`;

/** What is wrong with the labels now (empty when nothing is). */
export async function labelProblems(page: Page): Promise<string[]> {
  const { rects, handles, canvas } = await page.evaluate(() => {
    const c = document.querySelector('canvas.vgl-canvas')!.getBoundingClientRect();
    return {
      rects: window.vectorLab.debug.labelRects() as LabelRect[],
      handles: window.vectorLab.handles() as ScreenHandle[],
      canvas: { x: c.left, y: c.top, width: c.width, height: c.height },
    };
  });
  const out: string[] = [];
  const name = (r: LabelRect) => `“${r.text}”`;
  for (const r of rects) {
    if (r.hidden) {
      out.push(`${name(r)} is not shown (its anchor ${pt(r.anchor)} is off screen)`);
      continue;
    }
    if (r.missingGlyphs) out.push(`${name(r)} has ${r.missingGlyphs} character(s) without a glyph`);
    if (r.x < canvas.x - 0.5 || r.y < canvas.y - 0.5 || r.x + r.width > canvas.x + canvas.width + 0.5 || r.y + r.height > canvas.y + canvas.height + 0.5) {
      out.push(`${name(r)} ${box(r)} leaves the canvas ${box(canvas)}`);
    }
  }
  const shown = rects.filter((r) => !r.hidden);
  for (let i = 0; i < shown.length; i++) {
    for (let j = i + 1; j < shown.length; j++) {
      const a = shown[i];
      const b = shown[j];
      const ox = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
      const oy = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
      if (ox > OVERLAP_PX && oy > OVERLAP_PX) out.push(`${name(a)} and ${name(b)} overlap by ${ox.toFixed(1)} × ${oy.toFixed(1)} px`);
    }
    for (const h of handles) {
      if (!h.visible) continue;
      const r = shown[i];
      const dx = Math.max(r.x - h.x, 0, h.x - (r.x + r.width));
      const dy = Math.max(r.y - h.y, 0, h.y - (r.y + r.height));
      if (dx * dx + dy * dy < HANDLE_PX * HANDLE_PX) out.push(`${name(r)} covers the handle ${h.name} at ${pt(h)}`);
    }
  }
  return out;
}

/** A label may touch a line by this much (px inside its box, shrunk by 1 px for rounding): a line's end at the box edge. */
const CROSS_PX = 1.5;

/** Every label box crossed by an arrow, segment or line of the picture, as "“label” × key (n px)" (empty when none is). */
export async function labelCrossings(page: Page): Promise<string[]> {
  const s = await page.evaluate(() => {
    const c = document.querySelector('canvas.vgl-canvas')!.getBoundingClientRect();
    return {
      drawables: window.vectorLab.debug.drawables(), camera: window.vectorLab.debug.camera()!, rects: window.vectorLab.debug.labelRects() as LabelRect[],
      canvas: { x: c.left, y: c.top, width: c.width, height: c.height },
    };
  });
  const segments = screenSegments(s.drawables as never, s.camera, s.canvas);
  expect(segments.length).toBeGreaterThan(0);
  const out: string[] = [];
  for (const r of s.rects) {
    if (r.hidden) continue;
    for (const g of segments) {
      const len = lengthInside(g, r);
      if (len > CROSS_PX) out.push(`“${r.text}” × ${g.key}${g.label === r.text ? ' (its own)' : ''} (${len.toFixed(0)} px)`);
    }
  }
  return out;
}

/** The test's projection of the handles is the page's (else the crossings above mean nothing). */
export async function projectionChecked(page: Page, names: readonly string[]): Promise<void> {
  const s = await page.evaluate(() => {
    const c = document.querySelector('canvas.vgl-canvas')!.getBoundingClientRect();
    return { camera: window.vectorLab.debug.camera()!, state: window.vectorLab.getState()!, handles: window.vectorLab.handles() as ScreenHandle[], canvas: { x: c.left, y: c.top, width: c.width, height: c.height } };
  });
  const points = s.handles.filter((h) => names.includes(h.name)).map((h) => ({ at: s.state[h.name] as number[], x: h.x, y: h.y }));
  expect(points).toHaveLength(names.length);
  expect(projectionError(points, s.camera, s.canvas)).toBeLessThan(1.5);
}

/**
 * A real pointer drag of handle `name` through `steps` offsets (px from where it starts); after
 * each move, the labels' crossings (see {@link labelCrossings}), prefixed with the step — and a
 * problem if no move changed the input (the press missed the handle and orbited the camera).
 */
export async function crossingsDuringDrag(page: Page, name: string, steps: readonly (readonly [number, number])[]): Promise<{ problems: string[]; texts: Set<string> }> {
  const h = (await page.evaluate(() => window.vectorLab.handles())).find((x) => x.name === name)!;
  expect(h.visible, `handle ${name} on screen`).toBe(true);
  const problems: string[] = [];
  const texts = new Set<string>();
  const valueOf = () => page.evaluate((n) => JSON.stringify(window.vectorLab.getState()?.[n]), name);
  const start = await valueOf();
  let moved = false;
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  try {
    for (const [i, [dx, dy]] of steps.entries()) {
      await page.mouse.move(h.x + dx, h.y + dy, { steps: 2 });
      await page.evaluate(() => window.vectorLab.idle());
      moved ||= (await valueOf()) !== start;
      for (const p of await labelCrossings(page)) problems.push(`step ${i + 1}: ${p}`);
      for (const r of await page.evaluate(() => window.vectorLab.debug.labelRects())) if (!r.hidden) texts.add(r.text);
    }
  } finally {
    await page.mouse.up();
  }
  if (!moved) problems.push(`the drag did not move ${name}`);
  return { problems, texts };
}

/** `n` offsets around a circle of radius r through the start (a drag that turns the picture every way). */
export const circle = (r: number, n = 12): [number, number][] =>
  Array.from({ length: n }, (_, i) => [r * Math.sin((2 * Math.PI * (i + 1)) / n), -r * (1 - Math.cos((2 * Math.PI * (i + 1)) / n))]);
/** `n` offsets along a straight line to (dx, dy). */
export const straight = (dx: number, dy: number, n = 10): [number, number][] => Array.from({ length: n }, (_, i) => [(dx * (i + 1)) / n, (dy * (i + 1)) / n]);

/**
 * The labels of demo `id` in the state shown (`which`): there are some, and nothing is wrong
 * with them; each problem is prefixed with the state. The crowded demos' screenshots are saved
 * as labels-<id>(-preset)-<width>.png.
 */
export async function checkLabels(page: Page, id: string, which: 'default' | 'preset'): Promise<string[]> {
  const problems: string[] = [];
  const count = await page.evaluate(() => window.vectorLab.debug.labelRects().length);
  if (count === 0) problems.push(`${which}: no label shown`);
  for (const p of await labelProblems(page)) problems.push(`${which}: ${p}`);
  if (SHOTS.has(id)) await screenshot(page, `labels-${id}${which === 'preset' ? '-preset' : ''}-${page.viewportSize()!.width}`);
  return problems;
}
