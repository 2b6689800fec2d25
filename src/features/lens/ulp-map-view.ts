/**
 * The ulp map on a canvas (Kettner et al.'s "classroom examples" picture): 256 × 256
 * cells, each a pair of adjacent doubles (x, y) around a point of an edge, coloured by the sign
 * the naive float formula gives — and, since nothing may be told by colour alone, a cell whose
 * naive sign differs from the exact one is dark with a white ×; the exact sign's boundary (the
 * true edge line) is a thin black line. Clicking a cell (or Enter on the focused map, arrows to
 * move) moves the demo's point there. {@link paintUlpMap}, {@link cellAt} and {@link cellOf} are
 * pure (tested in Node); {@link UlpMapView} is the DOM around them.
 */
import type { Vec2 } from '../../core/types';
import type { UlpMap } from '../../lens';
import { el, uid } from '../../shell/dom/dom';

/** Canvas pixels per cell: room for a × in every wrong cell. */
export const CELL_PX = 4;

type Rgb = readonly [number, number, number];

/** Cell colours by naive sign (−1, 0, 1): light when right, dark when wrong. */
export const MAP_COLORS: { readonly right: Readonly<Record<-1 | 0 | 1, Rgb>>; readonly wrong: Readonly<Record<-1 | 0 | 1, Rgb>>; readonly cross: Rgb; readonly line: Rgb } = {
  right: { [-1]: [191, 219, 254], 0: [226, 232, 240], 1: [254, 215, 170] },
  wrong: { [-1]: [30, 64, 175], 0: [51, 65, 85], 1: [154, 52, 18] },
  cross: [255, 255, 255],
  line: [15, 23, 42],
};

/** The map's pixels (RGBA, `size · cell` square, row 0 of the map at the bottom). */
export function paintUlpMap(map: Pick<UlpMap, 'size' | 'naive' | 'exact' | 'differs'>, cell = CELL_PX): { data: Uint8ClampedArray; width: number; height: number } {
  const n = map.size, w = n * cell;
  const data = new Uint8ClampedArray(w * w * 4);
  const put = (px: number, py: number, c: Rgb) => {
    const o = (py * w + px) * 4;
    data[o] = c[0];
    data[o + 1] = c[1];
    data[o + 2] = c[2];
    data[o + 3] = 255;
  };
  for (let j = 0; j < n; j++) {
    const top = (n - 1 - j) * cell;
    for (let i = 0; i < n; i++) {
      const c = j * n + i;
      const s = map.naive[c] as -1 | 0 | 1;
      const bad = map.differs[c] === 1;
      const fill = bad ? MAP_COLORS.wrong[s] : MAP_COLORS.right[s];
      for (let b = 0; b < cell; b++) for (let a = 0; a < cell; a++) {
        put(i * cell + a, top + b, bad && cell >= 3 && (a === b || a + b === cell - 1) ? MAP_COLORS.cross : fill);
      }
      // The exact sign's boundary: the right border where the next column's exact sign differs, the top border where the next row's does.
      if (i + 1 < n && map.exact[c] !== map.exact[c + 1]) for (let b = 0; b < cell; b++) put(i * cell + cell - 1, top + b, MAP_COLORS.line);
      if (j + 1 < n && map.exact[c] !== map.exact[c + n]) for (let a = 0; a < cell; a++) put(i * cell + a, top, MAP_COLORS.line);
    }
  }
  return { data, width: w, height: w };
}

/** The cell under (x, y) CSS pixels of a map drawn `width` × `height`, or null outside it. */
export function cellAt(x: number, y: number, width: number, height: number, size: number): { i: number; j: number } | null {
  if (!(x >= 0 && y >= 0 && x < width && y < height)) return null;
  return { i: Math.min(size - 1, Math.floor((x / width) * size)), j: size - 1 - Math.min(size - 1, Math.floor((y / height) * size)) };
}

/** The cell whose point is exactly `p`, or null when p is not one of the map's points. */
export function cellOf(map: Pick<UlpMap, 'xs' | 'ys'>, p: Vec2): { i: number; j: number } | null {
  const find = (a: Float64Array, v: number) => {
    let lo = 0, hi = a.length - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] === v) return mid;
      if (a[mid] < v) lo = mid + 1;
      else hi = mid - 1;
    }
    return -1;
  };
  const i = find(map.xs, p[0]), j = find(map.ys, p[1]);
  return i < 0 || j < 0 ? null : { i, j };
}

/** Which naive test the map shows. */
export type MapTest = 'half-plane' | 'orientation';

/** What the sign means, per test, for the legend and the cell readout. */
const MEANING: Readonly<Record<MapTest, Readonly<Record<-1 | 0 | 1, string>>>> = {
  'half-plane': { [-1]: '< 0: inside the edge', 0: '= 0: on the edge', 1: '> 0: outside the edge' },
  orientation: { [-1]: '< 0: clockwise (right of the edge)', 0: '= 0: collinear', 1: '> 0: counter-clockwise (left of the edge)' },
};

/** A map with the edge it is about. */
export type EdgeUlpMap = UlpMap & { readonly edge: number };

export interface UlpMapCallbacks {
  /** A cell was picked (click, Enter): move the point to `ulpMapCell(map, i, j)`. */
  pick(i: number, j: number): void;
  /** Another test was chosen. */
  test(test: MapTest): void;
}

/** Swatch text of the legend: a coloured block, its meaning in words. */
function swatch(color: Rgb, text: string, mark = ''): HTMLElement {
  const box = el('span', { class: 'vgl-lens-swatch', 'aria-hidden': 'true', text: mark });
  box.style.background = `rgb(${color.join(' ')})`;
  return el('li', {}, [box, text]);
}

/** The map, its test choice, legend and readouts. */
export class UlpMapView {
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly legend: HTMLElement;
  private readonly wrongOut: HTMLOutputElement;
  private readonly cellOut: HTMLElement;
  private readonly caption: HTMLElement;
  private readonly radios: HTMLInputElement[] = [];
  private map: EdgeUlpMap | null = null;
  private image: ImageData | null = null;
  private point: Vec2 | null = null;
  private cursor: { i: number; j: number } | null = null;
  private testShown: MapTest = 'half-plane';
  /** True: the map shows cells but a click or Enter does not move p. */
  readonly = false;

  constructor(private readonly cb: UlpMapCallbacks) {
    const name = uid('vgl-map-test');
    const choice = el('fieldset', { class: 'vgl-lens-map-tests' }, [el('legend', { text: 'Naive test' })]);
    for (const [value, text] of [['half-plane', "the notes' half-plane test, n(k) • p − n(k) • Pk"], ['orientation', "Kettner et al.'s orientation test, orient(p, Pk, Pk+1)"]] as const) {
      const input = el('input', { type: 'radio', name, value });
      input.checked = value === 'half-plane';
      input.addEventListener('change', () => input.checked && this.cb.test(value));
      this.radios.push(input);
      choice.append(el('label', {}, [input, ` ${text}`]));
    }
    this.canvas = el('canvas', {
      class: 'vgl-lens-map-canvas', tabindex: 0, role: 'img',
      'aria-label': 'Ulp map (no map yet)',
      'aria-keyshortcuts': 'ArrowUp ArrowDown ArrowLeft ArrowRight Enter',
    });
    this.canvas.addEventListener('pointermove', (e) => this.hover(e));
    this.canvas.addEventListener('pointerleave', () => this.setCursor(null));
    this.canvas.addEventListener('click', (e) => {
      const c = this.cellFromEvent(e);
      if (c && !this.readonly) this.cb.pick(c.i, c.j);
    });
    this.canvas.addEventListener('keydown', (e) => this.key(e));
    this.legend = el('ul', { class: 'vgl-lens-legend vgl-lens-map-legend' });
    this.wrongOut = el('output', { class: 'vgl-lens-map-wrong', 'aria-live': 'polite' });
    this.cellOut = el('p', { class: 'vgl-lens-map-cell', 'aria-live': 'polite' });
    this.caption = el('figcaption', { class: 'vgl-muted' });
    this.element = el('figure', { class: 'vgl-lens-map' }, [
      choice,
      el('div', { class: 'vgl-lens-map-frame' }, [this.canvas]),
      this.wrongOut, this.cellOut, this.legend, this.caption,
    ]);
    this.showLegend('half-plane');
  }

  /** The map shown, or null. */
  get current(): EdgeUlpMap | null {
    return this.map;
  }

  /** Shows `map` (null: `why` instead) for test `test`, with the demo's point `p` ringed where it is a cell. */
  show(map: EdgeUlpMap | null, test: MapTest, p: Vec2, why = ''): void {
    this.testShown = test;
    for (const r of this.radios) r.checked = r.value === test;
    this.showLegend(test);
    if (map !== this.map) {
      this.map = map;
      this.image = null;
      this.cursor = null;
      if (map) {
        const px = paintUlpMap(map);
        this.canvas.width = px.width;
        this.canvas.height = px.height;
        this.image = new ImageData(px.data as Uint8ClampedArray<ArrayBuffer>, px.width, px.height);
      }
    }
    this.point = p;
    this.canvas.hidden = !map;
    if (!map) {
      this.wrongOut.textContent = why;
      this.wrongOut.dataset.wrong = '';
      this.caption.textContent = '';
      this.cellOut.textContent = '';
      return;
    }
    const pct = (100 * map.wrongFraction).toFixed(map.wrongFraction < 0.001 && map.wrong > 0 ? 3 : 2);
    this.wrongOut.textContent = `Wrong sign in ${map.wrong.toLocaleString('en-US')} of ${(map.size * map.size).toLocaleString('en-US')} cells (${pct} %)${map.wrong ? ', marked ×' : ''}.`;
    this.wrongOut.dataset.wrong = String(map.wrong);
    this.wrongOut.dataset.fraction = String(map.wrongFraction);
    const n = map.size;
    this.caption.textContent = `Edge ${map.edge} (P${map.edge} → P${(map.edge + 1) % 5}). x runs over ${n} adjacent doubles from ${map.xs[0]} to ${map.xs[n - 1]}, y from ${map.ys[0]} (bottom) to ${map.ys[n - 1]} (top): one ulp per cell.${this.readonly ? '' : ' Click a cell to move p there.'}`;
    this.canvas.setAttribute('aria-label', `Ulp map of edge ${map.edge}: ${this.wrongOut.textContent} Arrow keys pick a cell, Enter moves p there.`);
    this.paint();
  }

  private showLegend(test: MapTest): void {
    const m = MEANING[test];
    this.legend.replaceChildren(
      swatch(MAP_COLORS.right[-1], `naive ${m[-1]}`),
      swatch(MAP_COLORS.right[1], `naive ${m[1]}`),
      swatch(MAP_COLORS.right[0], `naive ${m[0]}`),
      swatch(MAP_COLORS.wrong[1], 'dark with ×: the naive sign is wrong (the exact sign differs)', '×'),
      swatch(MAP_COLORS.line, 'black line: the exact edge line (where the exact sign changes)'),
      el('li', {}, [el('span', { class: 'vgl-lens-swatch vgl-lens-swatch-ring', 'aria-hidden': 'true' }), 'ring: p, when it is one of the cells']),
    );
  }

  private paint(): void {
    const ctx = this.canvas.getContext('2d');
    const map = this.map;
    if (!ctx || !map || !this.image) return;
    ctx.putImageData(this.image, 0, 0);
    const ring = (c: { i: number; j: number }, color: string, width: number) => {
      const x = c.i * CELL_PX, y = (map.size - 1 - c.j) * CELL_PX;
      ctx.strokeStyle = color;
      ctx.lineWidth = width;
      ctx.strokeRect(x - 6, y - 6, CELL_PX + 12, CELL_PX + 12);
    };
    const at = this.point ? cellOf(map, this.point) : null;
    if (at) {
      ring(at, '#ffffff', 5);
      ring(at, '#0f172a', 2.5);
    }
    if (this.cursor) ring(this.cursor, '#2563eb', 2);
  }

  private cellFromEvent(e: MouseEvent): { i: number; j: number } | null {
    if (!this.map) return null;
    const r = this.canvas.getBoundingClientRect();
    return cellAt(e.clientX - r.left, e.clientY - r.top, r.width, r.height, this.map.size);
  }

  private hover(e: PointerEvent): void {
    this.setCursor(this.cellFromEvent(e));
  }

  private setCursor(c: { i: number; j: number } | null): void {
    this.cursor = c;
    this.paint();
    const map = this.map;
    if (!map || !c) {
      this.cellOut.textContent = '';
      return;
    }
    const k = c.j * map.size + c.i;
    const m = MEANING[this.testShown];
    const naive = map.naive[k] as -1 | 0 | 1, exact = map.exact[k] as -1 | 0 | 1;
    this.cellOut.textContent = `Cell (${c.i}, ${c.j}) = (${map.xs[c.i]}, ${map.ys[c.j]}): naive ${m[naive]}; exact ${m[exact]}${naive === exact ? '' : ' — ✗ the naive sign is wrong'}.`;
  }

  private key(e: KeyboardEvent): void {
    const map = this.map;
    if (!map) return;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const c = this.cursor ?? (this.point ? cellOf(map, this.point) : null) ?? { i: map.size >> 1, j: map.size >> 1 };
    if (e.key in moves) {
      const [di, dj] = moves[e.key];
      const step = e.shiftKey ? 8 : 1;
      this.setCursor({ i: Math.max(0, Math.min(map.size - 1, c.i + di * step)), j: Math.max(0, Math.min(map.size - 1, c.j + dj * step)) });
      e.preventDefault();
    } else if ((e.key === 'Enter' || e.key === ' ') && !this.readonly) {
      this.cb.pick(c.i, c.j);
      e.preventDefault();
    }
  }
}
