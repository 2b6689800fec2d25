/**
 * The precision lens's companion panel: for the current state of ray-sphere,
 * ray-plane, ray-polygon, point-in-polygon or line-line, the main result three ways — the notes'
 * textbook formula in float64, the same in float32 (what a GPU shader gets) and our stable core —
 * next to the exact value, each with its error in ulps and bits lost (and, for a hit point, its
 * distance from the true surface), and in words what a method gets qualitatively wrong. It also
 * contributes (PanelSection.contribute) the readouts `ulps textbook`, `ulps float32`,
 * `ulps stable` (+ bits lost) and red marks in the scene where a method is wrong.
 *
 * Below: the "farther" control — the object 10^k times farther along the ray (k = 0 … 9,
 * `fartherState`) — with a plot of each method's bits lost against k (`fartherSeries`), and for
 * point-in-polygon the ulp map (computed in a worker; a click moves p to the cell).
 *
 * The farther control puts the moved object itself in the state (so a link reopens that far
 * scene exactly, and undo steps back through the moves); the panel remembers which state it
 * moved from (the base), so k stays meaningful: picking another k moves the base, not the
 * current picture, and any other edit makes the current state the new base (k = 0).
 *
 * Loaded lazily (src/surfaces/features.ts: only once `lens` is on), with src/lens and src/core/exact.
 */
import { LENS_VALUE_LIMIT, namesBeyond, sameValue } from '../../demos/state';
import type { DemoDefinition, DemoState } from '../../demos/types';
import {
  FARTHER_STEPS, hasLens, ulpMapCell, type FartherSeries, type LensDemoId, type LensMethod, type LensReport,
} from '../../lens';
import { fartherSeries, fartherState, lensReport } from './lens-states';
import { answerWords, errorSize, errorText, factorText, FARTHER_WORDS, fullDigits } from './lens-words';
import { minusSign } from '../../core/display';
import { LruMap } from '../../util/lru-map';
import { el, uid } from '../../shell/dom/dom';
import { verdictMarks, VERDICT_WORDS } from './lens-marks';
import { drawPlot, plotDescription, plotModel, PLOT_STYLES } from './lens-plot';
import type { LabCore, PanelFactory } from '../../shell/lab/lab-types';
import type { Snapshot } from '../../shell/lab/snapshot';
import type { ContributionInput, PanelContribution, PanelSection } from '../../shell/panel/panel-section';
import { UlpMapClient } from './ulp-map-client';
import { UlpMapView, type EdgeUlpMap, type MapTest } from './ulp-map-view';

/** The companion's factory (src/surfaces/features.ts loads this module). */
export const createPanel: PanelFactory = (lab) => new LensPanel(lab);

/** The state without the lens toggle, as a key (the farther control's memory, the caches). */
function stateKey(state: DemoState): string {
  return JSON.stringify(Object.keys(state).filter((k) => k !== 'lens').sort().map((k) => [k, state[k]]));
}

/** One row of the side-by-side list. */
interface Row {
  readonly li: HTMLLIElement;
  readonly value: HTMLElement;
  readonly answer: HTMLElement;
  readonly error: HTMLElement;
  readonly extra: HTMLElement;
  readonly verdict: HTMLElement;
}

class LensPanel implements PanelSection {
  readonly element: HTMLElement;
  private readonly quantity: HTMLElement;
  private readonly rows: Record<'exact' | 'textbook' | 'float32' | 'stable', Row>;
  private readonly note: HTMLElement;
  private readonly edges: HTMLDetailsElement;
  private readonly range: HTMLInputElement;
  private readonly rangeOut: HTMLOutputElement;
  private readonly fartherWords: HTMLElement;
  private readonly fartherStatus: HTMLElement;
  private readonly plotCanvas: HTMLCanvasElement;
  private readonly plotFigure: HTMLElement;
  private readonly mapView: UlpMapView;
  private readonly resize: ResizeObserver | null;

  private demo: DemoDefinition<any> | null = null;
  private state: DemoState = {};
  private readonly reports = new LruMap<string, LensReport | null>(12);
  private readonly series = new LruMap<string, FartherSeries | null>(6);
  /** States the farther control made: their base state and k. */
  private readonly moves = new LruMap<string, { base: DemoState; k: number }>(300);
  private seriesTimer: ReturnType<typeof setTimeout> | null = null;
  private seriesWaiters: (() => void)[] = [];
  private shownSeries: FartherSeries | null = null;
  /** The CSS width the plot was last drawn at. */
  private plotWidth = 0;
  private k = 0;
  private verdictSummary = '';

  private readonly mapClient = new UlpMapClient();
  private mapTest: MapTest = 'half-plane';
  private mapKey = '';
  private mapWanted = '';

  constructor(private readonly ctx: LabCore) {
    this.quantity = el('p', { class: 'vgl-lens-quantity' });
    const row = (method: keyof LensPanel['rows'], name: string): Row => {
      const r: Row = {
        li: el('li', { class: 'vgl-lens-row', 'data-method': method }),
        value: el('div', { class: 'vgl-lens-value' }),
        answer: el('div', { class: 'vgl-lens-answer' }),
        error: el('div', { class: 'vgl-lens-error' }),
        extra: el('div', { class: 'vgl-lens-extra' }),
        verdict: el('p', { class: 'vgl-lens-verdict', hidden: true }),
      };
      r.li.append(el('div', { class: 'vgl-lens-head' }, [el('div', { class: 'vgl-lens-name', text: name }), r.error]), r.value, r.answer, r.extra, r.verdict);
      return r;
    };
    this.rows = {
      exact: row('exact', 'exact (for these doubles)'),
      textbook: row('textbook', 'textbook formula, float64'),
      float32: row('float32', 'textbook formula, float32 (GPU)'),
      stable: row('stable', 'stable form (our core), float64'),
    };
    const list = el('ol', { class: 'vgl-lens-rows', 'aria-label': 'The result three ways and exactly' }, Object.values(this.rows).map((r) => r.li));
    this.note = el('p', { class: 'vgl-lens-note vgl-muted' });
    this.edges = el('details', { class: 'vgl-lens-edges', hidden: true });

    const rangeId = uid('vgl-farther');
    this.range = el('input', { type: 'range', id: rangeId, min: 0, max: 9, step: 1, value: 0, class: 'vgl-lens-range' });
    this.rangeOut = el('output', { class: 'vgl-lens-range-out', for: rangeId });
    this.range.addEventListener('input', () => this.showK(Number(this.range.value)));
    this.range.addEventListener('change', () => this.moveTo(Number(this.range.value)));
    this.fartherWords = el('p', { class: 'vgl-lens-farther-words vgl-muted' });
    this.fartherStatus = el('p', { class: 'vgl-lens-farther-status', role: 'status' });
    const farther = el('div', { class: 'vgl-lens-farther' }, [
      el('div', { class: 'vgl-lens-farther-row' }, [el('label', { for: rangeId, text: 'Farther' }), this.range, this.rangeOut]),
      this.fartherWords, this.fartherStatus,
    ]);

    this.plotCanvas = el('canvas', { class: 'vgl-lens-plot-canvas', role: 'img', 'aria-label': 'Plot of bits lost against k (computing)' });
    const legend = el('ul', { class: 'vgl-lens-legend' }, PLOT_STYLES.map((s) => {
      const key = el('span', { class: 'vgl-lens-key', 'aria-hidden': 'true', text: s.key });
      key.style.color = s.color;
      return el('li', {}, [key, ` ${s.label}`]);
    }));
    legend.append(el('li', {}, [el('span', { class: 'vgl-lens-key', 'aria-hidden': 'true', text: '✗' }), ' qualitatively wrong (false miss…)']));
    this.plotFigure = el('figure', { class: 'vgl-lens-plot' }, [
      this.plotCanvas, legend,
      el('figcaption', { class: 'vgl-muted', text: 'Each method’s error as the object moves 10^k times farther: bits lost = log₂(ulps + 1), so one step up the axis doubles the error. The dashed blue line is the k shown now.' }),
    ]);

    this.mapView = new UlpMapView({
      pick: (i, j) => this.pickCell(i, j),
      test: (t) => {
        this.mapTest = t;
        this.mapKey = '';
        this.refreshMap();
      },
    });

    this.element = el('section', { class: 'vgl-section vgl-lens', role: 'group', 'aria-label': 'Precision lens' }, [
      el('h2', { text: 'Precision lens' }),
      this.quantity, list, this.note, this.edges,
      el('h3', { class: 'vgl-lens-h3', text: 'Farther away' }), farther, this.plotFigure,
      el('h3', { class: 'vgl-lens-h3 vgl-lens-map-title', text: 'Ulp map' }), this.mapView.element,
    ]);
    // Redrawn when the panel's width changes (its height follows the width, so height changes are its own).
    this.resize = typeof ResizeObserver === 'function'
      ? new ResizeObserver(() => {
        if (Math.floor(this.plotFigure.clientWidth) !== this.plotWidth) this.drawPlot();
      })
      : null;
    this.resize?.observe(this.plotFigure);
    if (ctx.options.readonly) {
      // A read-only embed shows the lens but offers no way to change the state.
      this.range.disabled = true;
      this.mapView.readonly = true;
    }
  }

  // ------------------------------------------------------------ the section's life

  open(s: Snapshot): void {
    const { demo, state } = s;
    if (demo !== this.demo) {
      this.moves.clear();
      this.shownSeries = null;
      this.mapKey = this.mapWanted = '';
      this.mapView.show(null, this.mapTest, [0, 0]);
    }
    this.demo = demo;
    this.state = state;
    const pip = demo.id === 'point-in-polygon';
    this.mapView.element.hidden = !pip;
    this.element.querySelector<HTMLElement>('.vgl-lens-map-title')!.hidden = !pip;
    this.fartherWords.textContent = hasLens(demo.id) ? `k ${FARTHER_WORDS[demo.id]}` : '';
  }

  contribute(u: ContributionInput): PanelContribution | null {
    const r = this.reportFor(u.demo, u.state);
    if (!r) return null;
    return { readouts: { ...r.readouts }, drawables: verdictMarks(r, u.state) };
  }

  show(u: Snapshot): void {
    if (u.demo !== this.demo) this.open(u);
    this.state = u.state;
    const r = this.reportFor(u.demo, u.state);
    this.showReport(r);
    const move = this.moves.peek(stateKey(u.state));
    this.k = move?.k ?? 0;
    this.range.value = String(this.k);
    this.showK(this.k);
    this.scheduleSeries();
    this.drawPlot();
    if (u.demo.id === 'point-in-polygon') this.refreshMap();
  }

  idle(): Promise<void> {
    const series = this.seriesTimer === null ? Promise.resolve() : new Promise<void>((ok) => this.seriesWaiters.push(ok));
    return series.then(() => this.mapClient.idle());
  }

  close(): void {
    this.demo = null;
  }

  dispose(): void {
    this.resize?.disconnect();
    this.mapClient.dispose();
    if (this.seriesTimer !== null) clearTimeout(this.seriesTimer);
    this.flushSeriesWaiters();
  }

  // ------------------------------------------------------------ the report

  private reportFor(demo: DemoDefinition<any>, state: DemoState): LensReport | null {
    const id = demo.id;
    if (!hasLens(id)) return null;
    return this.reports.getOr(`${id}|${stateKey(state)}`, () => {
      try {
        return lensReport(id, state);
      } catch (e) {
        if (import.meta.env?.DEV) console.error('lensReport threw', e);
        return null;
      }
    });
  }

  private showReport(r: LensReport | null): void {
    if (!r) {
      this.quantity.textContent = 'The lens has nothing to show for this demo.';
      return;
    }
    this.quantity.textContent = `Measured: ${r.quantity}.`;
    const ex = this.rows.exact;
    ex.value.textContent = r.exact.decimal === null ? '—' : minusSign(r.exact.decimal);
    ex.answer.textContent = answerWords(r.exact.answer);
    ex.error.textContent = 'the reference';
    ex.extra.textContent = '';
    for (const m of r.methods) {
      const row = this.rows[m.method];
      row.li.dataset.ulps = m.ulps === null ? '' : String(m.ulps);
      row.li.dataset.bitsLost = m.bitsLost === null ? '' : String(m.bitsLost);
      row.li.dataset.verdict = m.verdict?.kind ?? '';
      row.li.classList.toggle('vgl-lens-wrong', m.verdict !== null);
      row.value.textContent = m.value === null ? '—' : fullDigits(m.value, m.format);
      row.answer.textContent = answerWords(m.answer);
      row.error.textContent = errorText(m);
      const extra: string[] = [];
      if (m.relativeError !== null && m.relativeError > 0) extra.push(`relative error ${errorSize(m.relativeError)}`);
      if (m.pointDistance !== null) extra.push(`point off the true ${r.demo === 'line-line' ? 'crossing' : 'surface'} by ${errorSize(m.pointDistance)}`);
      row.extra.textContent = extra.join(' · ');
      row.verdict.hidden = m.verdict === null;
      row.verdict.textContent = m.verdict ? `✗ ${VERDICT_WORDS[m.verdict.kind]}: ${m.verdict.message}` : '';
    }
    this.note.textContent = `Error in ulps: the floats between a result and the exact value rounded to the result's own format (0: correctly rounded); bits lost = log₂(ulps + 1), of 53 for float64 and 24 for float32.${r.pointDistanceLabel ? ` The point's error: ${r.pointDistanceLabel}.` : ''}`;
    this.showEdges(r);
    const summary = r.verdicts.map((v) => `${v.method}: ${VERDICT_WORDS[v.kind]}`).join('; ');
    if (summary !== this.verdictSummary) {
      this.verdictSummary = summary;
      if (summary) this.ctx.live.announce(`Precision lens: ${summary}.`);
    }
  }

  private showEdges(r: LensReport): void {
    const edges = r.edges;
    this.edges.hidden = !edges;
    if (!edges) return;
    const sign = (s: -1 | 0 | 1) => (s > 0 ? '+' : s < 0 ? '−' : '0');
    const head = el('tr', {}, ['edge', 'exact', 'textbook', 'float32', 'core passes'].map((t) => el('th', { scope: 'col', text: t })));
    const body = edges.map((e) => {
      const wrong = (s: -1 | 0 | 1) => (s !== e.exactSign ? ' ✗' : '');
      const corePass = e.stablePasses === e.exactSign <= 0;
      return el('tr', {}, [
        el('th', { scope: 'row', text: String(e.index) }),
        el('td', { text: sign(e.exactSign) }),
        el('td', { text: sign(e.textbookSign) + wrong(e.textbookSign) }),
        el('td', { text: sign(e.float32Sign) + wrong(e.float32Sign) }),
        el('td', { text: `${e.stablePasses ? 'yes' : 'no'}${corePass ? '' : ' ✗'}` }),
      ]);
    });
    this.edges.replaceChildren(
      el('summary', { text: 'Every edge’s sign (+ outside, − inside)' }),
      el('table', { class: 'vgl-lens-edge-table' }, [el('thead', {}, [head]), el('tbody', {}, body)]),
    );
  }

  // ------------------------------------------------------------ farther

  private showK(k: number): void {
    this.rangeOut.textContent = `k = ${k}: ${factorText(k)}`;
    this.range.setAttribute('aria-valuetext', `k = ${k}, ${10 ** k} times farther`);
  }

  /** The state the current one was moved from (itself when the farther control did not make it). */
  private base(): DemoState {
    return this.moves.peek(stateKey(this.state))?.base ?? this.state;
  }

  private moveTo(k: number): void {
    const demo = this.demo;
    if (!demo || !hasLens(demo.id) || k === this.k) return;
    const base = this.base();
    const next = fartherState(demo.id, base, k);
    const far = namesBeyond(demo, next, LENS_VALUE_LIMIT);
    if (far.length) {
      this.fartherStatus.textContent = `k = ${k} would put ${far.join(', ')} beyond ±1e15, the lens's limit: not moved.`;
      this.range.value = String(this.k);
      this.showK(this.k);
      return;
    }
    this.fartherStatus.textContent = '';
    this.moves.set(stateKey(base), { base, k: 0 });
    this.moves.set(stateKey(next), { base, k });
    const partial: Record<string, unknown> = {};
    for (const [name, v] of Object.entries(next)) if (!sameValue(v, this.state[name])) partial[name] = v;
    this.ctx.setState(partial);
    this.ctx.live.announce(`Moved ${factorText(k)} farther (k = ${k})`);
  }

  /** The series for the current base: at once when known, else computed after the state rests a moment (drags). */
  private scheduleSeries(): void {
    const demo = this.demo;
    if (!demo || !hasLens(demo.id)) return;
    const base = this.base();
    const key = `${demo.id}|${stateKey(base)}`;
    const known = this.series.peek(key);
    if (known !== undefined) {
      this.shownSeries = known;
      return;
    }
    if (this.seriesTimer !== null) clearTimeout(this.seriesTimer);
    this.seriesTimer = setTimeout(() => {
      this.seriesTimer = null;
      const id = demo.id as LensDemoId;
      this.shownSeries = this.series.getOr(key, () => {
        try {
          return fartherSeries(id, base, FARTHER_STEPS);
        } catch (e) {
          if (import.meta.env?.DEV) console.error('fartherSeries threw', e);
          return null;
        }
      });
      this.drawPlot();
      this.flushSeriesWaiters();
    }, this.shownSeries ? 150 : 0);
  }

  private flushSeriesWaiters(): void {
    const w = this.seriesWaiters;
    this.seriesWaiters = [];
    for (const f of w) f();
  }

  private drawPlot(): void {
    const canvas = this.plotCanvas;
    const s = this.shownSeries;
    const width = Math.floor(this.plotFigure.clientWidth);
    if (!s || width <= 0) return;
    this.plotWidth = width;
    const height = Math.round(Math.max(150, Math.min(200, width * 0.5)));
    const dpr = Math.min(3, window.devicePixelRatio || 1);
    canvas.style.height = `${height}px`;
    if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
      canvas.width = Math.round(width * dpr);
      canvas.height = Math.round(height * dpr);
    }
    const ctx = canvas.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawPlot(ctx, plotModel(s, width, height, this.k));
    canvas.dataset.k = String(this.k);
    canvas.setAttribute('aria-label', `${plotDescription(s)} Now k = ${this.k}.`);
  }

  // ------------------------------------------------------------ the ulp map (point-in-polygon)

  private pickCell(i: number, j: number): void {
    const map = this.mapView.current;
    if (!map) return;
    const p = ulpMapCell(map, i, j);
    this.ctx.setState({ p: [p[0], p[1]] });
    this.ctx.live.announce(`p moved to the cell (${i}, ${j}): (${p[0]}, ${p[1]})`);
  }

  /** Shows the map for the state: the one shown while p is one of its cells and the polygon is the same, else a new one from the worker. */
  private refreshMap(): void {
    const state = this.state;
    const p = state.p as unknown as [number, number];
    const polygonKey = JSON.stringify([this.mapTest, state.N, state.P0, state.P1, state.P2, state.P3, state.P4]);
    const current = this.mapView.current;
    if (current && this.mapKey === polygonKey && inside(current, p)) {
      this.mapView.show(current, this.mapTest, p);
      return;
    }
    const wanted = `${polygonKey}|${JSON.stringify(p)}`;
    if (wanted === this.mapWanted) return;
    this.mapWanted = wanted;
    const test = this.mapTest;
    this.mapView.element.dataset.busy = 'true';
    void this.mapClient.request(state, { test }).then((o) => {
      if ('superseded' in o || this.mapWanted !== wanted) return;
      delete this.mapView.element.dataset.busy;
      const now = this.state.p as unknown as [number, number];
      if ('error' in o) this.mapView.show(null, test, now, `The map could not be computed: ${o.error}`);
      else if (!o.map) this.mapView.show(null, test, now, 'No map: the polygon has no area.');
      else {
        this.mapKey = polygonKey;
        this.mapView.show(o.map as EdgeUlpMap, test, now);
      }
    });
  }
}

/** Whether p lies in the map's square of doubles. */
function inside(map: EdgeUlpMap, p: readonly number[]): boolean {
  const n = map.size;
  return p[0] >= map.xs[0] && p[0] <= map.xs[n - 1] && p[1] >= map.ys[0] && p[1] <= map.ys[n - 1];
}
