/**
 * A shard worker (worker_threads): views the simulation's fleet buffers and, on every bump of the
 * control block's generation, takes chunks of the step's drones and runs their share of the step
 * (`FleetShard.integrate`: integration, batteries, motor times, accelerations, reports) until none is
 * left (protocol.ts). Returns when the generation becomes `EXIT_GENERATION`.
 */
import { workerData } from 'node:worker_threads';
import type { Airframe } from '../../core/index.ts';
import {
  DONE,
  EXIT_GENERATION,
  FAILED,
  GENERATION,
  READY,
  takeChunk,
  WORKER_CHUNKS,
  type ShardWorkerData,
} from './protocol.ts';

const data = workerData as ShardWorkerData;
const control = new Int32Array(data.control);
try {
  // Loaded here, not by a static import: a core that fails to load is reported as a failure below
  // (the simulation's thread waits on the control block and cannot hear a worker's 'error' event).
  const { FleetShard } = await import('../../core/index.ts');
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
  Atomics.add(control, READY, 1);
  Atomics.notify(control, READY);
  for (;;) {
    let generation = Atomics.load(control, GENERATION);
    for (let i = 0; i < data.spinChecks && generation === seen; i++)
      generation = Atomics.load(control, GENERATION);
    if (generation === seen) {
      Atomics.wait(control, GENERATION, seen);
      continue;
    }
    if (generation === EXIT_GENERATION) break;
    seen = generation;
    for (let c = takeChunk(control, generation, chunks); c >= 0; c = takeChunk(control, generation, chunks)) {
      shard.integrate(c * size, Math.min(count, (c + 1) * size));
      Atomics.add(control, WORKER_CHUNKS, 1);
      Atomics.add(control, DONE, 1);
      Atomics.notify(control, DONE);
    }
  }
} catch (error) {
  console.error(`quadsim shard worker ${String(data.worker)}: ${String(error)}`);
  Atomics.add(control, FAILED, 1);
  Atomics.notify(control, READY);
  Atomics.notify(control, DONE);
}
