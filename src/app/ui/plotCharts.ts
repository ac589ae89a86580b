/**
 * The plots' uPlot charts, in their own chunk (plots.ts imports it after the first frame): uPlot is
 * not needed to draw the view, so the page's first load does not carry it.
 */
import uPlot from 'uplot';
import uplotCss from 'uplot/dist/uPlot.min.css?inline';
import { P } from './plotWindow.ts';
import { STYLE_ID } from './styles.ts';

const UPLOT_STYLE_ID = 'quadsim-uplot-styles';

/** Adds uPlot's stylesheet to `doc` once, before the UI's own (styles.ts), whose rules override it. */
function installChartStyles(doc: Document): void {
  if (doc.getElementById(UPLOT_STYLE_ID) !== null) return;
  const style = doc.createElement('style');
  style.id = UPLOT_STYLE_ID;
  style.textContent = uplotCss;
  const page = doc.getElementById(STYLE_ID);
  if (page !== null && page.parentNode !== null) page.parentNode.insertBefore(style, page);
  else doc.head.prepend(style);
}

const COLORS = ['#1f6fd1', '#d1491f', '#2a9d55', '#8e44ad'] as const;

/** One chart: its title, unit, plotted window columns (plotWindow.ts's `P`) and their labels. */
export interface ChartSpec {
  readonly title: string;
  readonly unit: string;
  readonly columns: readonly number[];
  readonly labels: readonly string[];
  /** Smallest y span shown, in the unit: a flat signal gets a sensible range around it, not ±0. */
  readonly minSpan: number;
  readonly decimals: number;
  /** The y range for data in [min, max] (plots.ts's `plotRange` with this chart's span). */
  range(min: number | null, max: number | null): [number, number];
}

/** The drawn charts. */
export interface Charts {
  /** Follows the hosts' widths. */
  resize(): void;
  /** Draws the window's columns; the legends show the latest values unless the cursor is over a chart. */
  setData(columns: readonly Float64Array[]): void;
  destroy(): void;
}

/** Draws one uPlot chart per spec into the matching host, `heightPx` tall with its axes. */
export function createCharts(
  specs: readonly ChartSpec[],
  hosts: readonly HTMLElement[],
  heightPx: number,
): Charts {
  const doc = hosts[0]?.ownerDocument;
  if (doc !== undefined) installChartStyles(doc);
  const charts = specs.map((spec, k) => {
    const host = hosts[k];
    if (host === undefined) throw new Error('createCharts: one host per chart');
    const opts: uPlot.Options = {
      width: Math.max(160, Math.floor(host.clientWidth) || 300),
      height: heightPx,
      scales: {
        x: { time: false },
        y: { range: (_u, min, max) => spec.range(min, max) },
      },
      series: [
        { label: 't', value: (_u, v) => (v == null ? '–' : `${v.toFixed(1)} s`) },
        ...spec.labels.map((label, i) => ({
          label,
          stroke: COLORS[i] ?? '#333',
          width: 1.5,
          value: (_u: uPlot, v: number | null) =>
            v == null ? '–' : `${v.toFixed(spec.decimals)} ${spec.unit}`,
        })),
      ],
      axes: [
        { label: 'simulated time (s)', labelSize: 14, labelGap: 0, size: 24, gap: 2, font: '11px system-ui' },
        {
          label: `${spec.title} (${spec.unit})`,
          labelSize: 14,
          labelGap: 0,
          size: spec.decimals === 0 ? 44 : 38,
          gap: 2,
          font: '11px system-ui',
          labelFont: '600 11px system-ui',
        },
      ],
      cursor: { drag: { x: false, y: false } },
      legend: { show: true },
    };
    const empty = [new Float64Array(0), ...spec.columns.map(() => new Float64Array(0))];
    return { spec, host, plot: new uPlot(opts, empty, host) };
  });
  return {
    resize() {
      for (const c of charts) {
        const width = Math.max(160, Math.floor(c.host.clientWidth));
        if (c.plot.width !== width) c.plot.setSize({ width, height: heightPx });
      }
    },
    setData(cols) {
      const t = cols[P.t] ?? new Float64Array(0);
      for (const c of charts) {
        const data: uPlot.AlignedData = [t, ...c.spec.columns.map((k) => cols[k] ?? new Float64Array(0))];
        c.plot.setData(data);
        const idx = c.plot.cursor.idx;
        if ((idx === null || idx === undefined) && t.length > 0) c.plot.setLegend({ idx: t.length - 1 });
      }
    },
    destroy() {
      for (const c of charts) c.plot.destroy();
    },
  };
}
