/**
 * Starts the simulation's module Web Worker from code carried inside the package's browser bundle (a
 * Blob URL): it works whichever bundler — or none — serves the host page, and from another origin
 * than the page's, where a worker file could not be started.
 */
import InlineSimulationWorker from '../worker/simWorker.ts?worker&inline';
import { simulationWorkerName } from '../worker/workerName.ts';

/** The simulation worker, asked for `threads` threads (undefined: it chooses; worker/workerName.ts). */
export function createSimulationWorker(threads?: number): Worker {
  return new InlineSimulationWorker({ name: simulationWorkerName(threads) });
}
