// Shard worker entry when quadsim runs from its TypeScript sources (vitest, tsx): Node's worker
// threads do not inherit tsx's loader, so this registers it in the worker and loads shardWorker.ts.
// The built package uses lib/node/shards/shardWorker.js directly. A failure to load is reported in
// the control block at the places its workerData names (protocol.ts: failedIndex, readyIndex).
/* global console */
import { workerData } from 'node:worker_threads';
import { register } from 'tsx/esm/api';

try {
  register();
  await import('./shardWorker.ts');
} catch (error) {
  console.error(`quadsim shard worker: ${String(error)}`);
  const control = new Int32Array(workerData.control);
  Atomics.add(control, workerData.failedIndex, 1);
  Atomics.notify(control, workerData.readyIndex);
}
