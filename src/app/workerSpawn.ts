/**
 * Starts the simulation's module Web Worker from its own file beside the page's scripts (the page
 * build, `dist/`). The package's browser bundle swaps in `workerSpawn.inline.ts` (vite.lib.config.ts).
 */
import { simulationWorkerName } from '../worker/workerName.ts';

/** The simulation worker, asked for `threads` threads (undefined: it chooses; worker/workerName.ts). */
export function createSimulationWorker(threads?: number): Worker {
  return new Worker(new URL('../worker/simWorker.ts', import.meta.url), {
    type: 'module',
    name: simulationWorkerName(threads),
  });
}
