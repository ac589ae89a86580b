/**
 * One simulation on several threads, whatever the host (Node's worker_threads: src/node/shards/; a
 * page's nested Web Workers: src/worker/shardPool.ts): the drones' physics buffers live in a
 * `SharedArrayBuffer` (`SimulationOptions.fleetBuffer`) and each physics step's per-drone share —
 * which drones are integrated, the RK4 of every drone, its battery, motor time, acceleration and what
 * it has to report (core/sim/droneSteps.ts), three quarters of a step — is split into chunks of drones
 * that every thread takes in turn. This thread keeps everything else (commands, control, effects'
 * inputs, the surface and obstacle contacts of drones that report being near one, contacts between
 * all drones, events), so contacts between drones of different shards are found as on one thread, and
 * each drone's step is the same code on the same numbers: the result is the same to the bit.
 *
 * Per step (protocol.ts): `stepBegin` here; the generation bump wakes the workers (`Atomics`, no
 * message); every thread takes chunks of drones until none is left, so a worker the machine holds back
 * only leaves more chunks to the others; this thread waits for the chunks the workers took; `stepEnd`.
 * A thread checks for its next event `spinChecks` times before it sleeps in `Atomics.wait`, so a
 * hand-over between close steps costs no system call. `Atomics.wait` blocks: this runs on a thread
 * that may block (Node's, or a worker's, never a page's main thread).
 *
 * The simulation handed out is a `Simulation` whose `step()` is the sharded step, so whatever steps
 * it (its own `advance`, a host loop) runs on every thread.
 */
import { fleetStorageBytes, Simulation, type Scene, type SimulationOptions } from '../../core/index.ts';
import { simulationOnThisThread, stepped, type ChunkShares, type ShardedSimulation } from './onThisThread.ts';

export { simulationOnThisThread, type ChunkShares, type ShardedSimulation } from './onThisThread.ts';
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

/** Longest wait for the workers to start, or for one step of theirs, ms, before it is an error (default). */
const WORKER_TIMEOUT_MS = 60_000;

/** Options of `createShardedSimulation`. */
export interface ShardOptions {
  /** Threads in all, this one included: 1 … `MAX_THREADS` (1 = no workers, a plain `Simulation`). */
  readonly threads: number;
  /** Checks of the generation before a thread sleeps (0: sleep at once); default `DEFAULT_SPIN_CHECKS`. */
  readonly spinChecks?: number;
  /** Drones per chunk a thread takes at a time; default `DEFAULT_CHUNK_DRONES`, fewer for small fleets. */
  readonly chunkDrones?: number;
  /** Longest wait for the workers to be ready, ms; default `WORKER_TIMEOUT_MS`. */
  readonly startTimeoutMs?: number;
  /**
   * Longest wait for the workers' chunks of one step, ms; default `WORKER_TIMEOUT_MS`. It is how a
   * worker that dies during a step is noticed when its host cannot say so meanwhile (Node's 'error'
   * event runs on the event loop this thread blocks).
   */
  readonly stepTimeoutMs?: number;
}

/**
 * How a host starts one simulation's shard workers: each runs `runShard` (shardLoop.ts) on its data
 * and reports readiness and failure in the control block only. Returns how to let them go once the
 * control block has told them to return.
 */
export type StartShardWorkers = (data: readonly ShardWorkerData[]) => { release(): void };

/** Checks `threads`: a whole number 1 … MAX_THREADS; the problem, or undefined. */
export function threadsProblem(threads: number): string | undefined {
  return Number.isInteger(threads) && threads >= 1 && threads <= MAX_THREADS
    ? undefined
    : `threads must be a whole number 1–${String(MAX_THREADS)}, got ${String(threads)}`;
}

/**
 * Builds `scene`'s simulation stepped on `options.threads` threads, the workers started by `start`
 * (module comment). It runs on at most one thread per drone: with one thread, or one drone, no
 * worker starts. Blocks until the workers are ready; throws if one fails to start or `threads` is out of range.
 */
export function createShardedSimulationWith(
  scene: Scene,
  simOptions: SimulationOptions,
  options: ShardOptions,
  start: StartShardWorkers,
): ShardedSimulation {
  const problem = threadsProblem(options.threads);
  if (problem !== undefined) throw new RangeError(problem);
  const count = scene.drones.length;
  const threads = Math.min(options.threads, Math.max(1, count));
  if (threads === 1) return simulationOnThisThread(scene, simOptions);
  const asked = options.chunkDrones;
  if (asked !== undefined && !(Number.isInteger(asked) && asked >= 1))
    throw new RangeError(`chunkDrones must be a whole number of drones ≥ 1, got ${String(asked)}`);
  // At least four chunks a thread, so small fleets are shared too; at most MAX_CHUNKS a step.
  const chunkDrones = Math.max(
    asked ?? Math.min(DEFAULT_CHUNK_DRONES, Math.ceil(count / (4 * threads))),
    Math.ceil(count / MAX_CHUNKS),
  );
  const timeoutMs = options.startTimeoutMs ?? WORKER_TIMEOUT_MS;
  if (!(Number.isFinite(timeoutMs) && timeoutMs > 0))
    throw new RangeError(`startTimeoutMs must be a positive number of ms, got ${String(timeoutMs)}`);
  const stepTimeoutMs = options.stepTimeoutMs ?? WORKER_TIMEOUT_MS;
  if (!(Number.isFinite(stepTimeoutMs) && stepTimeoutMs > 0))
    throw new RangeError(`stepTimeoutMs must be a positive number of ms, got ${String(stepTimeoutMs)}`);
  const fleet = new SharedArrayBuffer(fleetStorageBytes(count));
  const sim = new ShardStepped(scene, { ...simOptions, fleetBuffer: () => fleet });
  const spinChecks = options.spinChecks ?? DEFAULT_SPIN_CHECKS;
  const barrier = new Barrier(sim, fleet, threads, chunkDrones, spinChecks, stepTimeoutMs, start);
  barrier.awaitReady(timeoutMs);
  sim.barrier = barrier;
  return stepped(
    sim,
    threads,
    () => barrier.shares(),
    () => barrier.dispose(),
  );
}

/** A simulation whose `step()` goes through its barrier while it has one. */
class ShardStepped extends Simulation {
  barrier: Barrier | undefined;

  override step(): void {
    if (this.barrier === undefined) super.step();
    else this.barrier.step();
  }
}

/** The simulation's side of the control block (protocol.ts) and its workers. */
class Barrier {
  private readonly control: Int32Array;
  private readonly workers: { release(): void };
  private readonly workerCount: number;
  private readonly count: number;
  private readonly chunks: number;
  private generation = 0;
  private steps = 0;
  private disposed = false;
  /** Why a step failed; the simulation takes no step after it. */
  private failure: string | undefined;

  constructor(
    private readonly sim: ShardStepped,
    fleet: SharedArrayBuffer,
    threads: number,
    private readonly chunkDrones: number,
    private readonly spinChecks: number,
    private readonly stepTimeoutMs: number,
    start: StartShardWorkers,
  ) {
    const controlBuffer = new SharedArrayBuffer(CONTROL_BYTES);
    this.control = new Int32Array(controlBuffer);
    const scene = sim.scene;
    this.count = scene.drones.length;
    this.chunks = Math.ceil(this.count / chunkDrones);
    const airframes = scene.drones.map((d) => d.airframe);
    const data = Array.from({ length: threads - 1 }, (_, worker): ShardWorkerData => ({
      worker,
      control: controlBuffer,
      fleet,
      airframes,
      gravityMps2: scene.physics.gravityMps2,
      physicsStepS: sim.physicsStepS,
      chunkDrones,
      spinChecks,
      failedIndex: FAILED,
      readyIndex: READY,
    }));
    this.workerCount = data.length;
    this.workers = start(data);
  }

  /** Blocks until every worker is ready; fails (ending them) when one failed or after `timeoutMs`. */
  awaitReady(timeoutMs: number): void {
    const c = this.control;
    const deadline = Date.now() + timeoutMs;
    for (;;) {
      const ready = Atomics.load(c, READY);
      if (Atomics.load(c, FAILED) > 0) this.fail('a shard worker failed to start (its message is logged)');
      if (ready >= this.workerCount) return;
      if (Date.now() > deadline) this.fail(`shard workers not ready after ${String(timeoutMs / 1000)} s`);
      Atomics.wait(c, READY, ready, 50);
    }
  }

  private fail(message: string, cause?: unknown): never {
    // A step may be half done (between stepBegin and stepEnd) and a worker still writing: no step after.
    this.failure = message;
    this.dispose();
    throw new Error(message, cause === undefined ? undefined : { cause });
  }

  step(): void {
    if (this.failure !== undefined) throw new Error(`the sharded simulation failed: ${this.failure}`);
    const sim = this.sim;
    const c = this.control;
    // A worker whose host reported it dead between steps (Node's 'error', a Web Worker's onerror).
    if (Atomics.load(c, FAILED) > 0) this.fail('a shard worker failed (its message is logged)');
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
    try {
      for (let k = takeChunk(c, generation, chunks); k >= 0; k = takeChunk(c, generation, chunks)) {
        sim.stepIntegrate(k * size, Math.min(this.count, (k + 1) * size));
        mine++;
      }
    } catch (error) {
      // The workers may still be on this step's chunks: a next step would reset DONE under them.
      this.fail(`a step failed on the simulation's thread: ${String(error)}`, error);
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
    const deadline = done < chunks ? Date.now() + this.stepTimeoutMs : 0;
    while (done < chunks) {
      if (Atomics.load(c, FAILED) > 0) this.fail('a shard worker failed (its message is logged)');
      if (Date.now() > deadline)
        this.fail(`shard workers did not finish a step in ${String(this.stepTimeoutMs / 1000)} s`);
      Atomics.wait(c, DONE, done, 50);
      done = Atomics.load(c, DONE);
    }
  }

  shares(): ChunkShares {
    return { chunks: this.steps * this.chunks, byWorkers: Atomics.load(this.control, WORKER_CHUNKS) };
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    // After a failure the barrier stays: every later step throws.
    if (this.failure === undefined) this.sim.barrier = undefined;
    Atomics.store(this.control, GENERATION, EXIT_GENERATION);
    Atomics.notify(this.control, GENERATION);
    this.workers.release();
  }
}
