/**
 * The browser bench's floor: what a drag frame costs on this machine in a bare page
 * that does nothing but show numbers — no scene, no math, no lab. Its pointermove handler writes
 * N numbers into N text nodes and K into K number fields (`input.value`), as a panel with a
 * formula, a values table and fields would. Measured exactly like the lab's handler (window
 * capture → window bubble, same drag, same warm-up), unthrottled and CPU throttled like the lab.
 *
 * It is the part of the lab's throttled frame that no code of ours can remove while the panel
 * shows every number live: the 8 ms goal leaves the lab what the floor leaves.
 */
import type { Page } from 'playwright-core';
import { printTable } from './harness';

/** Numbers a drag frame of the lab writes in a typical demo: about 130 digit runs in the formula (cross-product: 129) and 9 fields (three 3D inputs). */
export const FLOOR_CASES: readonly (readonly [texts: number, fields: number])[] = [[0, 0], [40, 3], [130, 9]];

export interface FloorFigures {
  readonly texts: number;
  readonly fields: number;
  readonly rate: number;
  readonly p50Ms: number;
  readonly p95Ms: number;
  readonly maxMs: number;
}

/**
 * Measures the floor on `page` (which it navigates: give it a page of its own, on the bench's
 * server so that timers have the same resolution), at each CPU throttling `rate`.
 */
export async function measureFloor(
  page: Page, url: string, rates: readonly number[], throttle: (p: Page, rate: number) => Promise<void>,
  drag: (p: Page, x: number, y: number, moves: number, radius?: number) => Promise<void>, moves: number, warmup: number,
  q: (xs: readonly number[], p: number) => number,
): Promise<FloorFigures[]> {
  await page.goto(url);
  // Where the drag goes: the middle of the pad (the left 60 % of the viewport), whatever its size.
  const { x, y } = await page.evaluate(() => ({ x: Math.round(innerWidth * 0.3), y: Math.round(innerHeight / 2) }));
  const out: FloorFigures[] = [];
  for (const [texts, fields] of FLOOR_CASES) {
    await page.evaluate(([n, k]) => {
      document.open();
      document.write(`<!doctype html><body style="margin:0;display:flex;font:14px sans-serif"><div id="pad" style="width:60vw;height:100vh;background:#f1f5f9"></div>`
        + `<div id="panel" style="width:40vw">${Array.from({ length: n }, (_, i) => `<span>${i}.00</span> `).join('')}${Array.from({ length: k }, () => '<input type="number" value="1">').join('')}</div></body>`);
      document.close();
      const nodes = [...document.querySelectorAll('#panel span')].map((s) => s.firstChild as Text);
      const inputs = [...document.querySelectorAll<HTMLInputElement>('#panel input')];
      const b = { on: false, handler: [] as number[], t: 0 };
      (window as unknown as { __floor: typeof b }).__floor = b;
      window.addEventListener('pointermove', () => { b.t = performance.now(); }, { capture: true });
      document.getElementById('pad')!.addEventListener('pointermove', (e) => {
        const x = e.clientX / 100;
        for (let i = 0; i < nodes.length; i++) nodes[i].data = (x * (i + 1)).toFixed(2);
        for (let i = 0; i < inputs.length; i++) inputs[i].value = (x + i).toFixed(3);
      });
      window.addEventListener('pointermove', () => {
        if (b.on && b.t) b.handler.push(performance.now() - b.t);
        b.t = 0;
      });
    }, [texts, fields] as const);
    for (const rate of rates) {
      await throttle(page, rate);
      await drag(page, x, y, warmup, 20);
      await page.evaluate(() => {
        const b = (window as unknown as { __floor: { on: boolean; handler: number[] } }).__floor;
        b.on = true;
        b.handler = [];
      });
      await drag(page, x, y, moves);
      const h = await page.evaluate(() => {
        const b = (window as unknown as { __floor: { on: boolean; handler: number[] } }).__floor;
        b.on = false;
        return b.handler;
      });
      if (h.length < moves) throw new Error(`bench floor: ${h.length} of ${moves} pointer moves reached the pad`);
      out.push({ texts, fields, rate, p50Ms: q(h, 0.5), p95Ms: q(h, 0.95), maxMs: h.length ? Math.max(...h) : NaN });
    }
    await throttle(page, 1);
  }
  printTable(
    ['bare page: pointermove writes', 'CPU', 'handler p50', 'p95', 'max'],
    out.map((f) => [`${f.texts} text nodes + ${f.fields} fields`, f.rate === 1 ? 'unthrottled' : `throttled ${f.rate}×`, f.p50Ms.toFixed(3), f.p95Ms.toFixed(3), f.maxMs.toFixed(3)]),
  );
  return out;
}
