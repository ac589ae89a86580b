/**
 * The shared control block between a sharded simulation's thread and its shard workers (worker_threads
 * in Node, nested Web Workers in a browser page; nothing here depends on either): one
 * `Int32Array` on a `SharedArrayBuffer`, read and written with `Atomics` only, so no message is sent
 * per physics step.
 *
 * Each step the drones are cut into chunks of `chunkDrones`. The simulation's thread resets `DONE`,
 * publishes the step in `CLAIM` (its generation and the next unclaimed chunk, 0), bumps `GENERATION`
 * and notifies. Every thread, the simulation's own included, then takes chunks by compare-and-swap on
 * `CLAIM` until none is left; a worker adds each chunk it finishes to `DONE`. The simulation's thread
 * goes on when `DONE` counts every chunk it did not take itself. A worker the machine's scheduler
 * holds back therefore costs a step nothing beyond a chunk it has started: the others take the rest.
 */

/** Index of the step generation (bumped once per physics step; `EXIT_GENERATION` ends the workers). */
export const GENERATION = 0;
/** Index of the step's claim word: `claimWord(generation, next unclaimed chunk)`. */
export const CLAIM = 1;
/** Index of the number of chunks the workers finished in this step. */
export const DONE = 2;
/** Index of the number of workers that have built their fleet view and wait for steps. */
export const READY = 3;
/** Index of the number of workers that failed (their message goes to stderr). */
export const FAILED = 4;
/** Index of the total of chunks the workers took over every step (a statistic for the bench). */
export const WORKER_CHUNKS = 5;
/** Bytes of a control block. */
export const CONTROL_BYTES = 4 * 8;

/** The generation that tells the workers to return. */
export const EXIT_GENERATION = -1;

/** Bits of the chunk index in a claim word: at most 2047 chunks a step. */
const CHUNK_BITS = 11;
/** Most chunks a step. */
export const MAX_CHUNKS = (1 << CHUNK_BITS) - 1;
/** Generations run 1 … GENERATION_LIMIT − 1, then start again (a claim word stays a positive int32). */
export const GENERATION_LIMIT = 1 << (31 - CHUNK_BITS - 1);

/** The claim word of `generation` with `nextChunk` the next chunk to take. */
export const claimWord = (generation: number, nextChunk: number): number =>
  (generation << CHUNK_BITS) | nextChunk;
/** The generation of a claim word. */
export const claimGeneration = (word: number): number => word >>> CHUNK_BITS;
/** The next chunk to take of a claim word. */
export const claimChunk = (word: number): number => word & MAX_CHUNKS;

/**
 * Takes the next chunk of `generation`'s step: its index, or −1 when every chunk is taken (or the
 * step is over). Lock-free: a compare-and-swap on `CLAIM`, retried when another thread took one first.
 */
export function takeChunk(control: Int32Array, generation: number, chunks: number): number {
  for (;;) {
    const word = Atomics.load(control, CLAIM);
    const next = claimChunk(word);
    if (claimGeneration(word) !== generation || next >= chunks) return -1;
    if (Atomics.compareExchange(control, CLAIM, word, word + 1) === word) return next;
  }
}

/**
 * Counts a worker's failure in the control block and wakes the simulation's thread, wherever it waits
 * (for the workers to be ready, or for a step's chunks).
 */
export function reportFailure(control: Int32Array): void {
  Atomics.add(control, FAILED, 1);
  Atomics.notify(control, READY);
  Atomics.notify(control, DONE);
}

/**
 * What each shard worker is given (Node: its `workerData`; the browser: its `attach` message;
 * structured-cloned, the buffers shared).
 */
export interface ShardWorkerData {
  /** This worker's index, 0-based. */
  readonly worker: number;
  /** The control block (layout above). */
  readonly control: SharedArrayBuffer;
  /** The buffer behind the simulation's fleet (`SimulationOptions.fleetBuffer`). */
  readonly fleet: SharedArrayBuffer;
  /** Every drone's airframe (the scene's `drones[i].airframe`). */
  readonly airframes: readonly unknown[];
  /** The scene's `physics.gravityMps2`, m/s². */
  readonly gravityMps2: number;
  /** The simulation's `physicsStepS`, s. */
  readonly physicsStepS: number;
  /** Drones per chunk (the last chunk may hold fewer). */
  readonly chunkDrones: number;
  /** Checks of the generation before it sleeps in `Atomics.wait` (spinning keeps the wake-up cheap). */
  readonly spinChecks: number;
  /**
   * Where a bootstrap that cannot load this module reports its failure (`FAILED`, `READY`): carried
   * here so a plain JavaScript bootstrap (shardWorker.dev.mjs) holds no copy of the layout.
   */
  readonly failedIndex: number;
  readonly readyIndex: number;
}
