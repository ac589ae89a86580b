/**
 * One simulation on several threads in Node (`quadsim run --threads`, `quadsim serve --threads`,
 * `createHeadlessSimulatorOnThreads`): the host-neutral sharding (src/host/shards/shards.ts) with its
 * workers on worker_threads (shardWorker.ts). Replies, states and files are the same to the bit as on
 * one thread.
 */
import { Worker } from 'node:worker_threads';
import type { Scene, SimulationOptions } from '../../core/index.ts';
import { reportFailure } from '../../host/shards/protocol.ts';
import {
  createShardedSimulationWith,
  type ShardedSimulation,
  type ShardOptions,
  type StartShardWorkers,
} from '../../host/shards/shards.ts';
import { workerEntry } from '../workerEntry.ts';

export {
  MAX_THREADS,
  threadsProblem,
  type ChunkShares,
  type ShardedSimulation,
  type ShardOptions,
} from '../../host/shards/shards.ts';

/** Starts one worker thread per shard (module comment); a thread that cannot start is counted failed. */
const startWorkerThreads: StartShardWorkers = (data) => {
  const entry = workerEntry(import.meta.url, 'shardWorker');
  const workers: Worker[] = [];
  let released = false;
  const release = (): void => {
    released = true;
    for (const worker of workers) void worker.terminate();
  };
  try {
    for (const workerData of data) {
      const worker = new Worker(entry, { workerData });
      // The workers never keep the process alive: the simulation's thread owns the run.
      worker.unref();
      // A worker that dies outside its own catch (a module that cannot load, a crash): counted as
      // failed, and its 'error' event handled, never an uncaught exception that ends the process. The
      // event runs on this thread's event loop, which a step blocks in Atomics.wait: a death is
      // noticed by the next step when the loop runs between steps (a served simulation); one during
      // a step, or in a run that steps without yielding, only by the per-step timeout
      // (`ShardOptions.stepTimeoutMs`, 60 s by default) if a step waits for the dead worker's chunk.
      worker.on('error', (error) => {
        if (released) return;
        console.error(`quadsim shard worker ${String(workerData.worker)}: ${String(error)}`);
        reportFailure(new Int32Array(workerData.control));
      });
      workers.push(worker);
    }
  } catch (error) {
    release();
    throw error;
  }
  return { release };
};

/**
 * Builds `scene`'s simulation stepped on `options.threads` threads (src/host/shards/shards.ts). At
 * most one thread per drone: with one thread, or one drone, no worker starts. Blocks until the workers are ready;
 * throws if one fails to start (its message on stderr) or `threads` is out of range.
 */
export function createShardedSimulation(
  scene: Scene,
  simOptions: SimulationOptions,
  options: ShardOptions,
): ShardedSimulation {
  return createShardedSimulationWith(scene, simOptions, options, startWorkerThreads);
}
