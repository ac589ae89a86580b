/**
 * The worker-thread entry of the local pool (threads.ts, pool.ts): each task is a batch, the plan
 * and some run specs, answered with their results in the same order.
 */
import { executeRun, type RunResult } from './runs.ts';
import type { WorkerBatch } from './threads.ts';
import { flushTimeline, mark } from './timeline.ts';

mark('worker: modules loaded');

export default function runBatch({ plan, specs }: WorkerBatch): RunResult[] {
  mark('worker: batch received');
  try {
    return specs.map((spec) => executeRun(plan, spec));
  } finally {
    flushTimeline(); // also when a run throws: the marks of the runs before it are kept
  }
}
