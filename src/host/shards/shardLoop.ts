/**
 * A shard worker's work, whatever runs it (a Node worker thread: src/node/shards/shardWorker.ts; a
 * nested Web Worker of the page's simulation worker: src/worker/shardWorker.ts): views the
 * simulation's fleet buffers and, on every bump of the control block's generation, takes chunks of the
 * step's drones and runs their share of the step (`FleetShard.integrate`: integration, batteries,
 * motor times, accelerations, reports) until none is left (protocol.ts). Returns when the generation
 * becomes `EXIT_GENERATION`. Only `Atomics` and `SharedArrayBuffer`: no host API.
 */
import { FleetShard, fleetStorageBytes, type Airframe } from '../../core/index.ts';
import {
  CONTROL_BYTES,
  DONE,
  EXIT_GENERATION,
  GENERATION,
  READY,
  reportFailure,
  takeChunk,
  WORKER_CHUNKS,
  type ShardWorkerData,
} from './protocol.ts';

/**
 * Runs one shard until its simulation ends it. A failure (a fleet view that cannot be built) is
 * counted in the control block and written with `log`, never thrown: the simulation's thread waits on
 * the control block and would not hear an exception.
 */
export function runShard(data: ShardWorkerData, log: (line: string) => void): void {
  const control = new Int32Array(data.control);
  try {
    const shard = new FleetShard(
      data.airframes as readonly Airframe[],
      data.gravityMps2,
      data.physicsStepS,
      data.fleet,
    );
    const count = shard.droneCount;
    const size = data.chunkDrones;
    const chunks = Math.ceil(count / size);
    let seen = Atomics.load(control, GENERATION);
    // Ended before this worker started: no generation change is coming to wake a wait.
    if (seen === EXIT_GENERATION) return;
    Atomics.add(control, READY, 1);
    Atomics.notify(control, READY);
    for (;;) {
      let generation = Atomics.load(control, GENERATION);
      for (let i = 0; i < data.spinChecks && generation === seen; i++)
        generation = Atomics.load(control, GENERATION);
      // Before every wait: the exit is the last change the generation makes.
      if (generation === EXIT_GENERATION) return;
      if (generation === seen) {
        Atomics.wait(control, GENERATION, seen);
        continue;
      }
      seen = generation;
      for (
        let c = takeChunk(control, generation, chunks);
        c >= 0;
        c = takeChunk(control, generation, chunks)
      ) {
        shard.integrate(c * size, Math.min(count, (c + 1) * size));
        Atomics.add(control, WORKER_CHUNKS, 1);
        Atomics.add(control, DONE, 1);
        Atomics.notify(control, DONE);
      }
    }
  } catch (error) {
    log(`quadsim shard worker ${String(data.worker)}: ${String(error)}`);
    reportFailure(control);
  }
}

/** `value` as a `ShardWorkerData`, or why it is not one (a message from another script, a bad clone). */
export function shardDataProblem(value: unknown): string | undefined {
  if (typeof value !== 'object' || value === null) return 'not an object';
  const v = value as Record<string, unknown>;
  if (!(v['control'] instanceof SharedArrayBuffer) || !(v['fleet'] instanceof SharedArrayBuffer))
    return 'control and fleet must be SharedArrayBuffers';
  if (v['control'].byteLength < CONTROL_BYTES) return 'control is smaller than a control block';
  const airframes: unknown = v['airframes'];
  if (!Array.isArray(airframes)) return 'airframes must be an array';
  if (!(airframes as unknown[]).every((a) => typeof a === 'object' && a !== null && !Array.isArray(a)))
    return 'airframes must be an array of objects';
  if (fleetStorageBytes(airframes.length) !== v['fleet'].byteLength)
    return `airframes must be one per drone of the fleet: ${String(airframes.length)} airframes for a fleet of ${String(v['fleet'].byteLength)} bytes`;
  for (const key of ['worker', 'gravityMps2', 'physicsStepS', 'chunkDrones', 'spinChecks'] as const)
    if (typeof v[key] !== 'number' || !Number.isFinite(v[key])) return `${key} must be a finite number`;
  if (!((v['physicsStepS'] as number) > 0)) return 'physicsStepS must be a positive number of seconds';
  for (const key of ['worker', 'spinChecks'] as const) {
    const n = v[key] as number;
    if (!Number.isInteger(n) || n < 0) return `${key} must be a whole number ≥ 0`;
  }
  const chunkDrones = v['chunkDrones'] as number;
  if (!Number.isInteger(chunkDrones) || chunkDrones < 1) return 'chunkDrones must be a whole number ≥ 1';
  return undefined;
}
