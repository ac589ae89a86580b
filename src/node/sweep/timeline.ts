/**
 * The timeline of one `quadsim sweep` process, for `npm run bench:sweep` (docs/sweeps.md#benchmark):
 * with `QUADSIM_SWEEP_TIMELINE=<file>` in the environment, every thread of the sweep (the CLI's and the
 * workers') appends JSON lines to that file: marks (when, on the wall clock, and this thread's CPU time
 * then) at the sweep's steps, one per run, and at the end the CPU time of every thread of the process.
 * Without the variable nothing is recorded (one boolean test per mark) and the sweep is unchanged.
 *
 * CPU time per thread is Linux's /proc/thread-self/schedstat (ns on a CPU; updated at the scheduler's
 * ticks, so a reading may lag by one tick, ~1–4 ms); elsewhere it is NaN. Wall times are ms on one clock
 * for every thread (performance.timeOrigin + performance.now(), Unix epoch ms).
 */
import { appendFileSync, readdirSync, readFileSync, readlinkSync } from 'node:fs';
import { performance as nodePerformance } from 'node:perf_hooks';
import { isMainThread, threadId } from 'node:worker_threads';

/** The file the marks go to, or undefined: off. */
const FILE = process.env['QUADSIM_SWEEP_TIMELINE'] || undefined;

/** Whether this process records its timeline. */
const timelineOn = FILE !== undefined;

/** One line of the timeline file. */
export type TimelineLine =
  | {
      readonly kind: 'mark';
      /** worker_threads' threadId: 0 for the CLI's thread. */
      readonly thread: number;
      /** The kernel's id of the thread (to find it in the `threads` line). */
      readonly tid: number;
      readonly label: string;
      /** Unix epoch, ms. */
      readonly atMs: number;
      /** This thread's CPU time since it started, ms. */
      readonly cpuMs: number;
      /** The run's index, for `run` marks. */
      readonly run?: number;
    }
  | {
      readonly kind: 'threads';
      /** Unix epoch ms when the process started (the CLI thread's performance.timeOrigin). */
      readonly processStartMs: number;
      /** Node's own start-up marks (performance.nodeTiming), Unix epoch ms. */
      readonly node: Readonly<Record<string, number>>;
      /** Every thread of the process then: kernel id and CPU time, ms (the JS threads and Node's/V8's own). */
      readonly threads: readonly { readonly tid: number; readonly cpuMs: number }[];
      /** The whole process's CPU time then (process.cpuUsage), ms. */
      readonly processCpuMs: number;
    };

const schedstatMs = (path: string): number => {
  try {
    return Number(readFileSync(path, 'utf8').split(' ')[0]) / 1e6;
  } catch {
    return Number.NaN;
  }
};

const ownTid = (): number => {
  try {
    return Number(readlinkSync('/proc/thread-self').split('/').at(-1));
  } catch {
    return -1;
  }
};

const tid = timelineOn ? ownTid() : -1;
const pending: string[] = [];

/** Records a mark now (`run`: the run's index). Flushed by flushTimeline, or at exit in the CLI's thread. */
export function mark(label: string, run?: number): void {
  if (!timelineOn) return;
  const line: TimelineLine = {
    kind: 'mark',
    thread: threadId,
    tid,
    label,
    atMs: performance.timeOrigin + performance.now(),
    cpuMs: schedstatMs('/proc/thread-self/schedstat'),
    ...(run === undefined ? {} : { run }),
  };
  pending.push(JSON.stringify(line));
}

/** Appends the marks recorded so far to the file (a worker does it after each batch). */
export function flushTimeline(): void {
  if (FILE === undefined || pending.length === 0) return;
  appendFileSync(FILE, `${pending.join('\n')}\n`);
  pending.length = 0;
}

/** Records the CPU time of every thread of the process (call it while the workers still live). */
export function markThreads(): void {
  if (!timelineOn) return;
  let threads: { tid: number; cpuMs: number }[] = [];
  try {
    threads = readdirSync('/proc/self/task').map((t) => ({
      tid: Number(t),
      cpuMs: schedstatMs(`/proc/self/task/${t}/schedstat`),
    }));
  } catch {
    // Not Linux: no per-thread figures.
  }
  const timing = nodePerformance.nodeTiming;
  const node: Record<string, number> = {};
  for (const key of ['nodeStart', 'v8Start', 'environment', 'bootstrapComplete', 'loopStart'] as const)
    node[key] = performance.timeOrigin + timing[key];
  const usage = process.cpuUsage();
  const line: TimelineLine = {
    kind: 'threads',
    processStartMs: performance.timeOrigin,
    node,
    threads,
    processCpuMs: (usage.user + usage.system) / 1000,
  };
  pending.push(JSON.stringify(line));
}

if (timelineOn && isMainThread)
  process.once('exit', () => {
    mark('exit');
    flushTimeline();
  });
