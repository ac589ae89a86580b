/**
 * One simulation on several threads (worker_threads): the drones' physics buffers live in a
 * `SharedArrayBuffer` (`SimulationOptions.fleetBuffer`) and each physics step's per-drone share —
 * which drones are integrated, the RK4 of every drone, its battery, motor time, acceleration and what
 * it has to report (sim/droneSteps.ts), three quarters of a step — is split into chunks of drones
 * taken by every thread. This thread keeps everything else (commands, control, effects' inputs, the
 * surface and obstacle contacts of drones that report being near one, contacts between all drones,
 * events), so contacts between drones of different shards are found as on one thread, and each
 * drone's step is the same code on the same numbers: the result is the same to the bit.
 *
 * Per step (protocol.ts): `stepBegin` here; the generation bump wakes the workers (`Atomics`, no
 * message); every thread takes chunks of drones until none is left, so a worker the machine holds back
 * only leaves more chunks to the others; this thread waits for the chunks the workers took; `stepEnd`.
 * A thread checks for its next event `spinChecks` times before it sleeps in `Atomics.wait`, so a
 * hand-over between close steps costs no system call.
 */
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { fleetStorageBytes, Simulation, type Scene, type SimulationOptions } from '../../core/index.ts';
import {
  CLAIM,
  claimWord,
  CONTROL_BYTES,
  DONE,
  EXIT_GENERATION,
  FAILED,
  GENERATION,
  GENERATION_LIMIT,
  MAX_CHUNKS,
  READY,
  takeChunk,
  WORKER_CHUNKS,
  type ShardWorkerData,
} from './protocol.ts';

/** Most threads one simulation may use (the simulation's and its workers). */
export const MAX_THREADS = 64;

/** Checks of a generation before sleeping, default (about a few microseconds of spinning). */
const DEFAULT_SPIN_CHECKS = 2000;

/** Drones per chunk, default: a chunk's integration takes some tens of microseconds. */
const DEFAULT_CHUNK_DRONES = 64;

/** Longest wait for the workers to start, or for one step of theirs, ms, before it is an error. */
const WORKER_TIMEOUT_MS = 60_000;

/** Options of `createShardedSimulation`. */
export interface ShardOptions {
  /** Threads in all, this one included: 1 … `MAX_THREADS` (1 = no workers, a plain `Simulation`). */
  readonly threads: number;
  /** Checks of the generation before a thread sleeps (0: sleep at once); default `DEFAULT_SPIN_CHECKS`. */
  readonly spinChecks?: number;
  /** Drones per chunk a thread takes at a time; default `DEFAULT_CHUNK_DRONES`, fewer for small fleets. */
  readonly chunkDrones?: number;
}

/** How the chunks of the steps so far were shared (`ShardedSimulation.shares`). */
export interface ChunkShares {
  /** Chunks of every step so far. */
  readonly chunks: number;
  /** Of them, taken by the workers (the rest by the simulation's thread). */
  readonly byWorkers: number;
}

/** A simulation and the one call that steps it on every thread; `dispose` ends the workers. */
export interface ShardedSimulation {
  readonly sim: Simulation;
  /** Threads in use (1: the simulation alone). */
  readonly threads: number;
  /** One physics step of `sim` (its `step()`, spread over the threads). */
  step(): void;
  /** Whole physics steps covering `seconds` of simulated time (as `Simulation.advance`). */
  advance(seconds: number): void;
  /** How the chunks were shared so far (the workers' part says how much of a core they had). */
  shares(): ChunkShares;
  /** Ends the workers; `step` then runs on this thread alone (after a failed step, it throws). Idempotent. */
  dispose(): void;
}

/** The worker module: the built .js next to this file, or a bootstrap that loads the .ts sources. */
function workerEntry(): string {
  const self = import.meta.url;
  return fileURLToPath(new URL(self.endsWith('.ts') ? './shardWorker.dev.mjs' : './shardWorker.js', self));
}

/** Checks `threads`: a whole number 1 … MAX_THREADS; the problem, or undefined. */
export function threadsProblem(threads: number): string | undefined {
  return Number.isInteger(threads) && threads >= 1 && threads <= MAX_THREADS
    ? undefined
    : `threads must be a whole number 1–${String(MAX_THREADS)}, got ${String(threads)}`;
}

/**
 * Builds `scene`'s simulation stepped on `options.threads` threads (module comment). With one thread,
 * or fewer drones than threads (nothing to share), no worker starts. Blocks until the workers are
 * ready; throws if one fails to start (its message on stderr) or `threads` is out of range.
 */
export function createShardedSimulation(
  scene: Scene,
  simOptions: SimulationOptions,
  options: ShardOptions,
): ShardedSimulation {
  const problem = threadsProblem(options.threads);
  if (problem !== undefined) throw new RangeError(problem);
  const count = scene.drones.length;
  const threads = Math.min(options.threads, Math.max(1, count));
  if (threads === 1) {
    const sim = new Simulation(scene, simOptions);
    return {
      sim,
      threads: 1,
      step: () => sim.step(),
      advance: (s) => sim.advance(s),
      shares: () => ({ chunks: 0, byWorkers: 0 }),
      dispose: () => undefined,
    };
  }
  const fleet = new SharedArrayBuffer(fleetStorageBytes(count));
  const sim = new Simulation(scene, { ...simOptions, fleetBuffer: () => fleet });
  // At least four chunks a thread, so small fleets are shared too; at most MAX_CHUNKS a step.
  const asked = options.chunkDrones;
  if (asked !== undefined && !(Number.isInteger(asked) && asked >= 1))
    throw new RangeError(`chunkDrones must be a whole number of drones ≥ 1, got ${String(asked)}`);
  const chunkDrones = Math.max(
    options.chunkDrones ?? Math.min(DEFAULT_CHUNK_DRONES, Math.ceil(count / (4 * threads))),
    Math.ceil(count / MAX_CHUNKS),
  );
  return new Shards(sim, scene, fleet, threads, chunkDrones, options.spinChecks ?? DEFAULT_SPIN_CHECKS);
}

class Shards implements ShardedSimulation {
  private readonly control: Int32Array;
  private readonly workers: Worker[] = [];
  private readonly count: number;
  private readonly chunks: number;
  private generation = 0;
  private steps = 0;
  private disposed = false;
  /** Why a step failed; the simulation takes no step after it. */
  private failure: string | undefined;

  constructor(
    readonly sim: Simulation,
    scene: Scene,
    fleet: SharedArrayBuffer,
    readonly threads: number,
    private readonly chunkDrones: number,
    private readonly spinChecks: number,
  ) {
    const controlBuffer = new SharedArrayBuffer(CONTROL_BYTES);
    this.control = new Int32Array(controlBuffer);
    this.count = scene.drones.length;
    this.chunks = Math.ceil(this.count / chunkDrones);
    const airframes = scene.drones.map((d) => d.airframe);
    const entry = workerEntry();
    for (let w = 0; w < threads - 1; w++) {
      const workerData: ShardWorkerData = {
        worker: w,
        control: controlBuffer,
        fleet,
        airframes,
        gravityMps2: scene.physics.gravityMps2,
        physicsStepS: sim.physicsStepS,
        chunkDrones,
        spinChecks,
      };
      const worker = new Worker(entry, { workerData });
      // The workers never keep the process alive: the simulation's thread owns the run.
      worker.unref();
      // A worker that dies outside its own catch (a module that cannot load): counted as failed, and
      // its 'error' event handled, never an uncaught exception that ends the process.
      worker.on('error', (error) => {
        if (this.disposed) return;
        console.error(`quadsim shard worker ${String(w)}: ${String(error)}`);
        Atomics.add(this.control, FAILED, 1);
      });
      this.workers.push(worker);
    }
    this.awaitReady(threads - 1);
  }

  private awaitReady(workerCount: number): void {
    const c = this.control;
    const deadline = Date.now() + WORKER_TIMEOUT_MS;
    for (;;) {
      const ready = Atomics.load(c, READY);
      if (Atomics.load(c, FAILED) > 0) this.fail('a shard worker failed to start (its message is on stderr)');
      if (ready >= workerCount) return;
      if (Date.now() > deadline)
        this.fail(`shard workers not ready after ${String(WORKER_TIMEOUT_MS / 1000)} s`);
      Atomics.wait(c, READY, ready, 50);
    }
  }

  private fail(message: string): never {
    // A step may be half done (between stepBegin and stepEnd) and a worker still writing: no step after.
    this.failure = message;
    this.dispose();
    throw new Error(message);
  }

  step(): void {
    if (this.failure !== undefined) throw new Error(`the sharded simulation failed: ${this.failure}`);
    if (this.disposed) return this.sim.step();
    const sim = this.sim;
    const c = this.control;
    sim.stepBegin();
    const generation = (this.generation % (GENERATION_LIMIT - 1)) + 1;
    this.generation = generation;
    Atomics.store(c, DONE, 0);
    Atomics.store(c, CLAIM, claimWord(generation, 0));
    Atomics.store(c, GENERATION, generation);
    Atomics.notify(c, GENERATION);
    const size = this.chunkDrones;
    const chunks = this.chunks;
    let mine = 0;
    for (let k = takeChunk(c, generation, chunks); k >= 0; k = takeChunk(c, generation, chunks)) {
      sim.stepIntegrate(k * size, Math.min(this.count, (k + 1) * size));
      mine++;
    }
    this.awaitWorkers(chunks - mine);
    this.steps++;
    sim.stepEnd();
  }

  /** Waits until the workers have finished the `chunks` they took. */
  private awaitWorkers(chunks: number): void {
    const c = this.control;
    let done = Atomics.load(c, DONE);
    for (let i = 0; i < this.spinChecks && done < chunks; i++) done = Atomics.load(c, DONE);
    // In slices, so a worker's failure that lands between the check and the wait is seen within 50 ms.
    const deadline = done < chunks ? Date.now() + WORKER_TIMEOUT_MS : 0;
    while (done < chunks) {
      if (Atomics.load(c, FAILED) > 0) this.fail('a shard worker failed (its message is on stderr)');
      if (Date.now() > deadline)
        this.fail(`shard workers did not finish a step in ${String(WORKER_TIMEOUT_MS / 1000)} s`);
      Atomics.wait(c, DONE, done, 50);
      done = Atomics.load(c, DONE);
    }
  }

  advance(seconds: number): void {
    const steps = Math.round(seconds / this.sim.physicsStepS);
    for (let i = 0; i < steps; i++) this.step();
  }

  shares(): ChunkShares {
    return { chunks: this.steps * this.chunks, byWorkers: Atomics.load(this.control, WORKER_CHUNKS) };
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    Atomics.store(this.control, GENERATION, EXIT_GENERATION);
    Atomics.notify(this.control, GENERATION);
    for (const worker of this.workers) void worker.terminate();
  }
}
