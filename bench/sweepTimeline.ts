/**
 * The timeline of one `quadsim sweep` process (QUADSIM_SWEEP_TIMELINE, src/node/sweep/timeline.ts),
 * summed up for `npm run bench:sweep`: when each step happened (wall, ms since the process started)
 * and the CPU time of its thread then, each thread's runs, warm run and JIT warm-up, the CPU of every
 * thread, and from the CPU times what the command takes on free cores (`freeCoresS`, the model below),
 * which under load (where wall times only tell how busy the machine was) is the figure to compare.
 *
 * The model: on `cores` free cores, the process is its CLI thread alone until the pool is started
 * (S, that thread's CPU then: Node's start, the CLI's modules, tinypool); then all the rest of its CPU
 * (the CLI thread's, the workers', Node's and V8's own threads': compiler, GC) shares the cores, since
 * the runs are handed out one small batch at a time and every thread keeps busy to the end (P / cores;
 * how the runs fell between the threads under load says nothing of free cores, where the thread that
 * started first simply runs more of them); then the CLI thread's exit (E). With one job the helper
 * threads run on the other core beside the CLI thread, so that thread's CPU is the time.
 */
import { readFileSync } from 'node:fs';
import type { TimelineLine } from '../src/node/sweep/timeline.ts';

type Mark = Extract<TimelineLine, { kind: 'mark' }>;
type Threads = Extract<TimelineLine, { kind: 'threads' }>;

export interface ThreadSummary {
  readonly thread: number;
  readonly runs: number;
  /** CPU of one warm run, ms: over the second half of this thread's runs. */
  readonly warmRunMs: number;
  /** CPU of this thread's first 20 runs beyond 20 warm ones, ms (the JIT's warm-up, in this thread). */
  readonly warmUpMs: number;
  /** Wall, ms since the process started: the first run done, the last run done. */
  readonly firstRunAtMs: number;
  readonly lastRunAtMs: number;
  /** This thread's CPU at the end, ms. */
  readonly cpuMs: number;
  /** A worker's start-up: CPU before its modules were loaded (Node's worker, tinypool, the bundle), ms. */
  readonly startCpuMs: number;
}

export interface TimelineSummary {
  readonly jobs: number;
  readonly lines: readonly string[];
  readonly threads: readonly ThreadSummary[];
  /** CPU, ms: the JS threads, Node's and V8's other threads, the whole process. */
  readonly helpersCpuMs: number;
  readonly processCpuMs: number;
  /** The model's figures, ms: S, P, E and the time on free cores (s). */
  readonly serialMs: number;
  readonly parallelMs: number;
  readonly exitMs: number;
  readonly freeCoresS: number;
  /** CPU of one warm run, ms (the threads' warm runs, weighted by their runs). */
  readonly warmRunMs: number;
  /** The process's CPU beyond its runs at the warm rate, ms: start-up, JIT warm-up, compiler and GC threads, pool. */
  readonly beyondRunsMs: number;
  /** Runs per second from the 10 % run to the last (wall). */
  readonly steadyRps: number;
  /** When the first run was done, s since the process started. */
  readonly firstResultS: number;
}

const fmt = (ms: number): string => (Number.isFinite(ms) ? ms.toFixed(0) : '–');

export function readTimeline(path: string): TimelineLine[] {
  return readFileSync(path, 'utf8')
    .split('\n')
    .filter((l) => l.length > 0)
    .map((l) => JSON.parse(l) as TimelineLine);
}

function threadSummary(marks: readonly Mark[], t0: number, startLabel: string): ThreadSummary {
  const runs = marks.filter((m) => m.label === 'run');
  const start = marks.find((m) => m.label === startLabel);
  const startCpu = start?.cpuMs ?? Number.NaN;
  const half = Math.floor(runs.length / 2);
  const mid = runs[half - 1];
  const last = runs.at(-1);
  const warmRunMs =
    mid !== undefined && last !== undefined && last !== mid
      ? (last.cpuMs - mid.cpuMs) / (runs.length - half)
      : Number.NaN;
  const k = Math.min(20, runs.length);
  const kth = runs[k - 1];
  const warmUpMs = kth === undefined ? Number.NaN : kth.cpuMs - startCpu - k * warmRunMs;
  const loaded = marks.find((m) => m.label === 'worker: modules loaded');
  return {
    thread: marks[0]?.thread ?? -1,
    runs: runs.length,
    warmRunMs,
    warmUpMs,
    firstRunAtMs: (runs[0]?.atMs ?? Number.NaN) - t0,
    lastRunAtMs: (last?.atMs ?? Number.NaN) - t0,
    cpuMs: marks.reduce((a, m) => Math.max(a, m.cpuMs), 0),
    startCpuMs: loaded?.cpuMs ?? Number.NaN,
  };
}

/** The summary of one timeline file of a `--jobs jobs` sweep on a machine of `cores` cores. */
export function summarizeTimeline(all: readonly TimelineLine[], jobs: number, cores = 2): TimelineSummary {
  const marks = all.filter((l): l is Mark => l.kind === 'mark');
  const snapshot = all.find((l): l is Threads => l.kind === 'threads');
  if (snapshot === undefined) throw new Error('timeline: no threads line (did the sweep finish?)');
  const t0 = snapshot.processStartMs;
  const main = marks.filter((m) => m.thread === 0);
  const at = (label: string): Mark | undefined => main.find((m) => m.label === label);
  const workerIds = [...new Set(marks.filter((m) => m.thread !== 0).map((m) => m.thread))].sort(
    (a, b) => a - b,
  );
  const mainSummary = threadSummary(main, t0, "run 0's scene checked");
  const workers = workerIds.map((id) =>
    threadSummary(
      marks.filter((m) => m.thread === id),
      t0,
      'worker: batch received',
    ),
  );
  const jsTids = new Set(marks.map((m) => m.tid));
  const jsCpu = snapshot.threads.filter((t) => jsTids.has(t.tid)).reduce((a, t) => a + t.cpuMs, 0);
  const helpersCpuMs = snapshot.processCpuMs - jsCpu;
  const exit = at('exit');
  const snapshotCpu = at('results written')?.cpuMs ?? Number.NaN;
  const exitMs = (exit?.cpuMs ?? Number.NaN) - snapshotCpu;
  const poolStarted = at('pool: started');
  const serialMs = jobs === 1 || poolStarted === undefined ? mainSummary.cpuMs : poolStarted.cpuMs;
  const parallelMs = jobs === 1 ? 0 : snapshot.processCpuMs - serialMs;
  const freeMs =
    jobs === 1
      ? Math.max(mainSummary.cpuMs, snapshot.processCpuMs / cores)
      : serialMs + parallelMs / Math.min(jobs, cores) + exitMs;

  const runAts = marks
    .filter((m) => m.label === 'run')
    .map((m) => m.atMs - t0)
    .sort((a, b) => a - b);
  const from = Math.floor(runAts.length / 10);
  const steadyRps = (runAts.length - 1 - from) / (((runAts.at(-1) ?? 0) - (runAts[from] ?? 0)) / 1000);

  const step = (label: string, name = label): string => {
    const m = at(label);
    return m === undefined ? '' : `${name} ${fmt(m.atMs - t0)} | ${fmt(m.cpuMs)}`;
  };
  const node = snapshot.node;
  const lines = [
    `--jobs ${jobs} timeline, ms since the process started: wall | CPU of the thread then`,
    `  CLI thread: Node bootstrapped ${fmt((node['bootstrapComplete'] ?? Number.NaN) - t0)}, ` +
      [
        step('sweep: options read', 'options read'),
        step('pool: started', 'pool started'),
        step('sweep: modules loaded', 'sweep modules loaded'),
        step('plan read'),
        step("run 0's scene checked", "run 0's scene checked"),
        `first run done ${fmt(mainSummary.firstRunAtMs)}`,
        `last run done ${fmt(mainSummary.lastRunAtMs)}`,
        step('all results'),
        step('results written'),
        step('exit'),
      ]
        .filter((s) => s !== '')
        .join(', '),
    ...workers.map((w, i) => {
      const wm = marks.filter((m) => m.thread === workerIds[i]);
      const loaded = wm.find((m) => m.label === 'worker: modules loaded');
      return (
        `  worker ${String(w.thread)}: modules loaded ${fmt((loaded?.atMs ?? Number.NaN) - t0)} | ${fmt(w.startCpuMs)}, ` +
        `first run done ${fmt(w.firstRunAtMs)}, last run done ${fmt(w.lastRunAtMs)}`
      );
    }),
    `  runs: ${[mainSummary, ...workers].map((s) => `${s.thread === 0 ? 'CLI thread' : `worker ${String(s.thread)}`} ${String(s.runs)} (warm ${s.warmRunMs.toFixed(2)} ms, warm-up ${fmt(s.warmUpMs)} ms)`).join(', ')} (CPU)`,
    `  CPU: CLI thread ${fmt(mainSummary.cpuMs)}, ${workers.map((w) => `worker ${String(w.thread)} ${fmt(w.cpuMs)}`).join(', ')}${workers.length > 0 ? ', ' : ''}` +
      `Node/V8 threads (compiler, GC) ${fmt(helpersCpuMs)}, process ${fmt(snapshot.processCpuMs)} ms`,
    jobs === 1
      ? `  on free cores: ≈ the CLI thread's CPU = ${(freeMs / 1000).toFixed(2)} s`
      : `  on ${String(cores)} free cores: ≈ S ${fmt(serialMs)} (CLI thread to the pool's start) + P ${fmt(parallelMs)} / ${String(Math.min(jobs, cores))} + E ${fmt(exitMs)} (exit) = ${(freeMs / 1000).toFixed(2)} s`,
  ];
  const perThread = [mainSummary, ...workers];
  const runs = perThread.reduce((a, t) => a + t.runs, 0);
  const warmRunMs = perThread.reduce((a, t) => a + (t.runs > 1 ? t.warmRunMs * t.runs : 0), 0) / runs;
  const beyondRunsMs = snapshot.processCpuMs - runs * warmRunMs;
  lines.push(
    `  CPU beyond ${String(runs)} warm runs: ${fmt(beyondRunsMs)} ms (${(beyondRunsMs / warmRunMs).toFixed(0)} warm runs' worth)`,
  );
  return {
    jobs,
    lines,
    warmRunMs,
    beyondRunsMs,
    threads: [mainSummary, ...workers],
    helpersCpuMs,
    processCpuMs: snapshot.processCpuMs,
    serialMs,
    parallelMs,
    exitMs,
    freeCoresS: freeMs / 1000,
    steadyRps,
    firstResultS: (runAts[0] ?? Number.NaN) / 1000,
  };
}

// As a command: `tsx bench/sweepTimeline.ts <timeline.jsonl> <jobs>` prints the summary.
if (process.argv[1] !== undefined && import.meta.url.endsWith(process.argv[1].replace(/^.*\//, '/'))) {
  const [file, jobs] = process.argv.slice(2);
  if (file !== undefined)
    console.log(summarizeTimeline(readTimeline(file), Number(jobs ?? 2)).lines.join('\n'));
}
