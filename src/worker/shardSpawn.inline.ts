/**
 * Starts a shard worker from code carried inside the simulation worker (a Blob URL): the simulation
 * worker of the package's browser bundle is itself a Blob URL, beside which there is no file.
 */
import InlineShardWorker from './shardWorker.ts?worker&inline';

export function createShardWorker(name: string): Worker {
  return new InlineShardWorker({ name });
}
