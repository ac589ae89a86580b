/**
 * A shard worker (worker_threads): runs `runShard` (src/host/shards/shardLoop.ts) on its
 * `workerData` until the simulation ends it.
 */
import { workerData } from 'node:worker_threads';
import { reportFailure, type ShardWorkerData } from '../../host/shards/protocol.ts';

const data = workerData as ShardWorkerData;
try {
  // Loaded here, not by a static import: a core that fails to load is reported as a failure below
  // (the simulation's thread waits on the control block and cannot hear a worker's 'error' event).
  const { runShard } = await import('../../host/shards/shardLoop.ts');
  runShard(data, (line) => console.error(line));
} catch (error) {
  console.error(`quadsim shard worker ${String(data.worker)}: ${String(error)}`);
  reportFailure(new Int32Array(data.control));
}
