/**
 * Starts a shard worker from its own file beside the simulation worker's (the page build, `dist/`).
 * The package's browser bundle swaps in `shardSpawn.inline.ts` (vite.lib.config.ts), as it does for
 * the simulation worker itself.
 */
export function createShardWorker(name: string): Worker {
  return new Worker(new URL('./shardWorker.ts', import.meta.url), { type: 'module', name });
}
