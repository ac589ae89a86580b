/**
 * The page's shard workers, started: the chunk the simulation worker imports only when its threads
 * plan (threadsPlan.ts) has more than one thread, so a page that is not cross-origin isolated never
 * loads the pool or the shard worker's file.
 */
import type { SimulationStepping } from '../host/headlessApi.ts';
import { pooledStepping, SHARD_START_TIMEOUT_MS, ShardPool } from './shardPool.ts';
import { createShardWorker } from './shardSpawn.ts';

/**
 * Starts `plan.threads − 1` shard workers and resolves with the stepping that shards scenes of
 * `plan.minDrones` drones or more over them, or with undefined (one worker) when they do not start;
 * either is said once with `log`.
 */
export async function startPageThreads(
  plan: { readonly threads: number; readonly minDrones: number },
  log: (line: string) => void,
): Promise<SimulationStepping | undefined> {
  try {
    const pool = await ShardPool.start(plan.threads - 1, createShardWorker, SHARD_START_TIMEOUT_MS);
    log(
      `quadsim: simulation on up to ${String(plan.threads)} threads (${String(plan.threads - 1)} shard workers) for scenes of ${String(plan.minDrones)} drones or more`,
    );
    return pooledStepping(pool, plan, log);
  } catch (error) {
    log(`quadsim: one simulation worker (${error instanceof Error ? error.message : String(error)})`);
    return undefined;
  }
}
