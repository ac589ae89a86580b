/**
 * The worker threads of a local sweep (tinypool), started apart from the scheduling (pool.ts) so
 * that `quadsim sweep` starts them before it reads the plan: each loads the core while this thread
 * reads and checks the plan. So the plan is not the pool's workerData (it is not read yet when the
 * threads start) but travels with every batch (a structured clone of a few kB per batch of runs).
 */
import { cpus } from 'node:os';
import Tinypool from 'tinypool';
import { workerEntry } from '../workerEntry.ts';
import type { Plan } from './plan.ts';
import type { RunResult, RunSpec } from './runs.ts';
import { mark } from './timeline.ts';

/** What a worker is given: the plan and the runs of one batch. */
export interface WorkerBatch {
  readonly plan: Plan;
  readonly specs: readonly RunSpec[];
}

/** Most jobs of one sweep (threads of this process; beyond, shard with --shard or Ray). */
export const MAX_JOBS = 64;

/** The default of --jobs: every core, at most `MAX_JOBS`. */
export function defaultJobs(): number {
  return Math.max(1, Math.min(MAX_JOBS, cpus().length));
}

/**
 * Batches a worker holds at once: the one it runs and the next. Both are sent to the worker thread
 * (tinypool's concurrentTasksPerWorker), so it starts the next as soon as it ends one; with one at a
 * time it waited for this thread to take its answer and send the next, which this thread does only
 * between two of its own runs: ~8 % of a --jobs 2 sweep idle in the worker (profiled).
 */
export const BATCHES_PER_WORKER = 2;

/** `count` worker threads, started at once (they load their modules while the caller goes on). */
export class WorkerThreads {
  readonly count: number;
  readonly #pool: Tinypool;

  constructor(count: number) {
    this.count = count;
    mark('pool: starting');
    this.#pool = new Tinypool({
      filename: workerEntry(import.meta.url, 'worker'),
      minThreads: count,
      maxThreads: count,
      concurrentTasksPerWorker: BATCHES_PER_WORKER,
      idleTimeout: 1000,
    });
    mark('pool: started');
  }

  /** The results of one batch's runs, in the batch's order. */
  run(plan: Plan, specs: readonly RunSpec[]): Promise<RunResult[]> {
    const batch: WorkerBatch = { plan, specs };
    return this.#pool.run(batch) as Promise<RunResult[]>;
  }

  destroy(): Promise<void> {
    return this.#pool.destroy();
  }
}
