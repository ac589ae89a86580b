/**
 * Runs a plan's runs on `jobs` threads, handing the results to `onResult` in run order whatever
 * order they finish in. With jobs = 1 everything runs in this thread. With jobs = N > 1 this thread
 * is one of the N: it runs batches itself between handing out batches to N − 1 worker threads
 * (threads.ts), started once per sweep (by the caller, ahead of the plan, or here). So a sweep never pays
 * for a worker that only idles while this thread waits, and the work starts at once while the
 * workers are still loading. At most a window of batches is out (run or waiting to be emitted in
 * order), so a sweep of millions of runs holds only a few hundred results in memory.
 */
import type { Plan } from './plan.ts';
import { executeRun, type RunResult, type RunSpec } from './runs.ts';
import { BATCHES_PER_WORKER, WorkerThreads } from './threads.ts';
import { mark } from './timeline.ts';

export { defaultJobs } from './threads.ts';

/**
 * Runs in the next batch (guided scheduling): a quarter of each thread's share of what is left, at
 * most 8 (a message then costs little next to a batch's flights) and at least 1. The batches shrink
 * towards the end, so the threads finish together instead of one waiting for another's last batch.
 */
export function batchSize(remainingRuns: number, jobs: number): number {
  return Math.max(1, Math.min(8, Math.floor(remainingRuns / (jobs * 4))));
}

/**
 * Batches per thread that may be done but not yet emitted (waiting for an earlier one): the bound of
 * the results held, large enough that this thread runs on while the workers start up.
 */
const AHEAD_PER_THREAD = 32;

/** Lets pending messages (worker results) be handled between two runs in this thread. */
const yieldToEvents = (): Promise<void> => new Promise((resolve) => setImmediate(resolve));

/**
 * Runs `total` runs on `jobs` threads. `started`: worker threads the caller started ahead (it then
 * destroys them); without them, the ones needed are started and destroyed here.
 */
export async function runAll(
  plan: Plan,
  specs: readonly RunSpec[] | (() => Iterator<RunSpec>),
  total: number,
  jobs: number,
  onResult: (result: RunResult) => void,
  started?: WorkerThreads,
): Promise<void> {
  const iterator = typeof specs === 'function' ? specs() : specs[Symbol.iterator]();
  let exhausted = false;
  let taken = 0;
  const takeBatch = (): RunSpec[] => {
    const size = batchSize(total - taken, jobs);
    const batch: RunSpec[] = [];
    while (!exhausted && batch.length < size) {
      const next = iterator.next();
      if (next.done === true) exhausted = true;
      else batch.push(next.value);
    }
    taken += batch.length;
    return batch;
  };
  // No more workers than there are runs for (a sweep of one run starts none).
  const workers = Math.min(jobs - 1, total - 1, started?.count ?? Infinity);
  if (workers <= 0) {
    for (let batch = takeBatch(); batch.length > 0; batch = takeBatch())
      for (const spec of batch) onResult(executeRun(plan, spec));
    return;
  }
  const pool = started ?? new WorkerThreads(workers);
  const window = jobs * AHEAD_PER_THREAD;
  /** Batches finished but not yet emitted (an earlier one is still running), by batch number. */
  const finished = new Map<number, RunResult[]>();
  let nextBatch = 0;
  let nextToEmit = 0;
  let workerBatches = 0;
  /** The first error of a worker or of onResult (then no more batches are handed out). */
  const failures: unknown[] = [];
  /** Wakes this thread when it waits for a worker (the window full, or nothing left to run here). */
  let wake: (() => void) | undefined;

  const finish = (id: number, results: RunResult[]): void => {
    finished.set(id, results);
    for (let ready = finished.get(nextToEmit); ready !== undefined; ready = finished.get(nextToEmit)) {
      finished.delete(nextToEmit++);
      for (const r of ready) onResult(r);
    }
  };
  const fillWorkers = (): void => {
    while (failures.length === 0 && !exhausted && workerBatches < workers * BATCHES_PER_WORKER) {
      if (nextBatch - nextToEmit >= window) break;
      const batch = takeBatch();
      if (batch.length === 0) break;
      const id = nextBatch++;
      workerBatches++;
      pool.run(plan, batch).then(
        (results) => {
          workerBatches--;
          // After a failure nothing more is emitted or handed out (the sweep is being torn down).
          if (failures.length === 0) {
            try {
              finish(id, results);
            } catch (error) {
              failures.push(error);
            }
            fillWorkers();
          }
          wake?.();
        },
        (error: unknown) => {
          workerBatches--;
          failures.push(error);
          wake?.();
        },
      );
    }
  };

  try {
    for (;;) {
      if (failures.length > 0) throw failures[0];
      if (!exhausted && nextBatch - nextToEmit < window) {
        // This thread's share: one batch (the first is this thread's, so the first results come
        // without waiting for a worker to load). The workers are given theirs before it is run (queued
        // in the pool while a worker still loads), and its runs go one by one with the workers'
        // messages handled in between: a worker's finished batch is replaced within one run.
        const batch = takeBatch();
        if (batch.length === 0) continue;
        const id = nextBatch++;
        fillWorkers();
        const results: RunResult[] = [];
        for (const spec of batch) {
          results.push(executeRun(plan, spec));
          await yieldToEvents();
          if (failures.length > 0) throw failures[0];
        }
        finish(id, results);
        continue;
      }
      fillWorkers();
      if (workerBatches === 0) break;
      mark('CLI thread: waits for a worker');
      await new Promise<void>((resolve) => (wake = resolve));
      wake = undefined;
      mark('CLI thread: woken');
    }
    if (failures.length > 0) throw failures[0];
  } finally {
    if (started === undefined) await pool.destroy();
  }
}
