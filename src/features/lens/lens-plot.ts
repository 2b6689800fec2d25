/**
 * The precision lens's small plot: the error of each method — bits lost,
 * `log₂(ulps + 1)`, so a log scale of ulps — against k, the object moved 10^k times farther
 * (a `FartherSeries`, src/lens/farther.ts). Drawn on a plain 2D canvas: axes with labelled ticks, one line
 * per method told apart by colour AND dash AND marker (circle, square, triangle), a ✗ at the top
 * where a method's answer is qualitatively wrong (a false miss has no value to plot), and a
 * dashed line at the current k. {@link plotModel} does the layout (pure, tested in Node);
 * {@link drawPlot} only paints it.
 */
import type { FartherSeries, MethodId, VerdictKind } from '../../lens';

/**
 * The methods in the plot's order, with how each is drawn, and the bits of their format's
 * significand: a method cannot lose more than those (an error as large as the value itself, a
 * wrong sign, is "all 24 bits lost" in the lens's words), so that is where its line stops rising.
 */
export const PLOT_STYLES: readonly { readonly method: MethodId; readonly label: string; readonly color: string; readonly dash: readonly number[]; readonly marker: 'circle' | 'square' | 'triangle'; readonly key: string; readonly bits: 53 | 24 }[] = [
  { method: 'textbook', label: 'textbook formula, float64', color: '#dc2626', dash: [], marker: 'circle', key: '●━━', bits: 53 },
  { method: 'float32', label: 'textbook formula, float32 (GPU)', color: '#7c3aed', dash: [6, 4], marker: 'square', key: '■╍╍', bits: 24 },
  { method: 'stable', label: 'stable form (our core)', color: '#15803d', dash: [2, 3], marker: 'triangle', key: '▲┅┅', bits: 53 },
];

/** Bits lost as plotted and described: at most the format's own bits. */
function plotted(bits: number, style: { readonly bits: number }): number {
  return Math.min(bits, style.bits);
}

/** A point of the plot in canvas CSS pixels. */
export interface PlotPoint {
  readonly x: number;
  readonly y: number;
  readonly k: number;
}

/** The plot laid out for a size (CSS pixels). */
export interface PlotModel {
  readonly width: number;
  readonly height: number;
  /** The plotting area: x0 (k = first) … x1 (k = last), y0 (top, yMax) … y1 (bottom, 0 bits). */
  readonly area: { readonly x0: number; readonly x1: number; readonly y0: number; readonly y1: number };
  readonly yMax: number;
  readonly yTicks: readonly { readonly value: number; readonly y: number }[];
  readonly xTicks: readonly { readonly k: number; readonly x: number }[];
  /** Per method: its polylines (broken where it has no value) and its points. */
  readonly lines: Readonly<Record<MethodId, readonly (readonly PlotPoint[])[]>>;
  readonly points: Readonly<Record<MethodId, readonly PlotPoint[]>>;
  /** Per method: the k where its answer is qualitatively wrong, drawn as ✗ (at its value, or at the top without one). */
  readonly wrong: Readonly<Record<MethodId, readonly (PlotPoint & { readonly kind: VerdictKind })[]>>;
  /** The current k's x, or null. */
  readonly current: number | null;
  readonly fontSize: number;
}

/** The smallest tick step of 1, 2, 4, 8, 16 bits that covers `max` in at most 6 steps, and that top. */
export function bitsAxis(max: number): { step: number; top: number } {
  const m = Math.max(4, Number.isFinite(max) ? max : 0);
  for (const step of [1, 2, 4, 8, 16]) {
    const top = Math.ceil(m / step) * step;
    if (top / step <= 6) return { step, top };
  }
  return { step: 16, top: Math.ceil(m / 16) * 16 };
}

/** Lays the series out in a canvas of `width` × `height` CSS pixels, with the current `k` marked (null: none). */
export function plotModel(series: Pick<FartherSeries, 'k' | 'bitsLost' | 'verdicts'>, width: number, height: number, k: number | null): PlotModel {
  const fontSize = width < 300 ? 10 : 11;
  const area = { x0: fontSize * 3.6, x1: Math.max(fontSize * 3.6 + 10, width - 10), y0: fontSize * 1.8, y1: Math.max(fontSize * 1.8 + 10, height - fontSize * 3.2) };
  const ks = series.k;
  const kMin = ks[0] ?? 0, kMax = ks[ks.length - 1] ?? 9;
  const xOf = (kk: number) => area.x0 + ((kk - kMin) / Math.max(1, kMax - kMin)) * (area.x1 - area.x0);
  let max = 0;
  for (const s of PLOT_STYLES) for (const b of series.bitsLost[s.method]) if (b !== null && Number.isFinite(b)) max = Math.max(max, plotted(b, s));
  const { step, top } = bitsAxis(max);
  const yOf = (bits: number) => area.y1 - (Math.min(bits, top) / top) * (area.y1 - area.y0);
  const lines = {} as Record<MethodId, PlotPoint[][]>;
  const points = {} as Record<MethodId, PlotPoint[]>;
  const wrong = {} as Record<MethodId, (PlotPoint & { kind: VerdictKind })[]>;
  for (const s of PLOT_STYLES) {
    const ls: PlotPoint[][] = [];
    const ps: PlotPoint[] = [];
    const ws: (PlotPoint & { kind: VerdictKind })[] = [];
    let run: PlotPoint[] = [];
    ks.forEach((kk, i) => {
      const b = series.bitsLost[s.method][i];
      const verdict = series.verdicts[s.method][i];
      if (b === null || !Number.isFinite(b)) {
        if (run.length) ls.push(run);
        run = [];
        if (verdict) ws.push({ x: xOf(kk), y: area.y0, k: kk, kind: verdict });
        return;
      }
      const p = { x: xOf(kk), y: yOf(plotted(b, s)), k: kk };
      run.push(p);
      ps.push(p);
      if (verdict) ws.push({ ...p, kind: verdict });
    });
    if (run.length) ls.push(run);
    lines[s.method] = ls;
    points[s.method] = ps;
    wrong[s.method] = ws;
  }
  const yTicks: { value: number; y: number }[] = [];
  for (let v = 0; v <= top; v += step) yTicks.push({ value: v, y: yOf(v) });
  return {
    width, height, area, yMax: top, yTicks,
    xTicks: ks.map((kk) => ({ k: kk, x: xOf(kk) })),
    lines, points, wrong,
    current: k === null || k < kMin || k > kMax ? null : xOf(k),
    fontSize,
  };
}

/** The plot's text alternative: every method's bits lost per k, and its wrong answers. */
export function plotDescription(series: Pick<FartherSeries, 'k' | 'bitsLost' | 'verdicts'>): string {
  const parts = PLOT_STYLES.map((s) => {
    const vals = series.k.map((_, i) => {
      const b = series.bitsLost[s.method][i];
      const v = series.verdicts[s.method][i];
      return v ? `✗ ${v.replace('-', ' ')}` : b === null ? '—' : b >= s.bits ? `all ${s.bits}` : (Math.round(b * 10) / 10).toString();
    });
    return `${s.label}: ${vals.join(', ')}`;
  });
  return `Bits lost against k = ${series.k[0]} … ${series.k[series.k.length - 1]} (the object 10^k times farther). ${parts.join('. ')}.`;
}

function marker(ctx: CanvasRenderingContext2D, kind: 'circle' | 'square' | 'triangle', x: number, y: number, r: number): void {
  ctx.beginPath();
  if (kind === 'circle') ctx.arc(x, y, r, 0, Math.PI * 2);
  else if (kind === 'square') ctx.rect(x - r, y - r, 2 * r, 2 * r);
  else {
    ctx.moveTo(x, y - r * 1.2);
    ctx.lineTo(x + r * 1.1, y + r * 0.8);
    ctx.lineTo(x - r * 1.1, y + r * 0.8);
    ctx.closePath();
  }
  ctx.fill();
}

/** Paints `model` into a 2D context already scaled to CSS pixels. */
export function drawPlot(ctx: CanvasRenderingContext2D, model: PlotModel): void {
  const { area, fontSize: fs } = model;
  ctx.clearRect(0, 0, model.width, model.height);
  ctx.font = `${fs}px ui-sans-serif, system-ui, sans-serif`;
  ctx.lineWidth = 1;
  // Grid and the y ticks (bits lost).
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const t of model.yTicks) {
    ctx.strokeStyle = t.value === 0 ? '#64748b' : '#e2e8f0';
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.moveTo(area.x0, t.y);
    ctx.lineTo(area.x1, t.y);
    ctx.stroke();
    ctx.fillStyle = '#475569';
    ctx.fillText(String(t.value), area.x0 - 4, t.y);
  }
  ctx.strokeStyle = '#64748b';
  ctx.beginPath();
  ctx.moveTo(area.x0, area.y0);
  ctx.lineTo(area.x0, area.y1);
  ctx.stroke();
  // The x ticks (k).
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const t of model.xTicks) {
    ctx.beginPath();
    ctx.moveTo(t.x, area.y1);
    ctx.lineTo(t.x, area.y1 + 3);
    ctx.stroke();
    ctx.fillText(String(t.k), t.x, area.y1 + 5);
  }
  ctx.fillStyle = '#334155';
  ctx.fillText('k: the object 10^k times farther', (area.x0 + area.x1) / 2, area.y1 + fs + 9);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText('bits lost (log₂(ulps + 1))', 2, 2);
  // The current k.
  if (model.current !== null) {
    ctx.strokeStyle = '#2563eb';
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(model.current, area.y0);
    ctx.lineTo(model.current, area.y1);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  // One line per method.
  for (const s of PLOT_STYLES) {
    ctx.strokeStyle = s.color;
    ctx.fillStyle = s.color;
    ctx.lineWidth = 2;
    ctx.setLineDash(s.dash as number[]);
    for (const run of model.lines[s.method]) {
      ctx.beginPath();
      run.forEach((p, i) => (i === 0 ? ctx.moveTo(p.x, p.y) : ctx.lineTo(p.x, p.y)));
      ctx.stroke();
    }
    ctx.setLineDash([]);
    for (const p of model.points[s.method]) marker(ctx, s.marker, p.x, p.y, fs * 0.3);
    ctx.font = `bold ${fs + 2}px ui-sans-serif, system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    for (const w of model.wrong[s.method]) ctx.fillText('✗', w.x, w.y === area.y0 ? w.y + fs * 0.7 : w.y - fs);
    ctx.font = `${fs}px ui-sans-serif, system-ui, sans-serif`;
    ctx.lineWidth = 1;
  }
}
