/**
 * The simulation worker's name carries the page's `threads` option (`SimulatorOptions.threads`): a
 * worker's name is the one thing it knows before its first message, and the worker decides at start
 * whether to start shard workers. `quadsim-simulation` (threads left to the worker) or
 * `quadsim-simulation threads=N`.
 */

const PREFIX = 'quadsim-simulation';

/** Most threads a page may ask for (the simulation worker and its shard workers). */
export const MAX_PAGE_THREADS = 16;

/** The name to start the simulation worker with, for `threads` threads (undefined: the worker chooses). */
export function simulationWorkerName(threads: number | undefined): string {
  return threads === undefined ? PREFIX : `${PREFIX} threads=${String(threads)}`;
}

/**
 * The threads a simulation worker's name asks for: a whole number 1 … MAX_PAGE_THREADS, undefined when
 * it asks none, or a problem (a name this module did not write).
 */
export function threadsOfWorkerName(name: string): number | undefined | { readonly problem: string } {
  if (name === PREFIX || name === '') return undefined;
  const match = /^quadsim-simulation threads=(\d{1,3})$/.exec(name);
  const threads = match === null ? Number.NaN : Number(match[1]);
  if (Number.isInteger(threads) && threads >= 1 && threads <= MAX_PAGE_THREADS) return threads;
  return { problem: `the worker's name '${name.slice(0, 80)}' asks no valid thread count` };
}

/** `threads` as a page option: undefined when not a whole number 1 … MAX_PAGE_THREADS. */
export function pageThreads(threads: unknown): number | undefined {
  return typeof threads === 'number' &&
    Number.isInteger(threads) &&
    threads >= 1 &&
    threads <= MAX_PAGE_THREADS
    ? threads
    : undefined;
}
