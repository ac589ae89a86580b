/**
 * The simulation's side of the sharded step (src/host/shards/shards.ts) with stand-in workers on this
 * thread: a worker that took a chunk and never finishes it fails the step after the per-step timeout
 * (`stepTimeoutMs`), and every step after it throws.
 */
import { describe, expect, it, vi } from 'vitest';
import type { Scene } from '../../src/core/index.ts';
import {
  CLAIM,
  claimGeneration,
  READY,
  takeChunk,
  type ShardWorkerData,
} from '../../src/host/shards/protocol.ts';
import { createShardedSimulationWith, type StartShardWorkers } from '../../src/host/shards/shards.ts';
import { buildScene, withDrones } from '../support/scenes.ts';

function scene(count: number): Scene {
  return buildScene(withDrones('default', count, (i) => ({ x: i * 2, y: 0, z: 0 })));
}

describe('the per-step timeout', () => {
  it('fails a step whose worker chunk never finishes, after stepTimeoutMs', () => {
    let given: readonly ShardWorkerData[] = [];
    const start: StartShardWorkers = (data) => {
      given = data;
      for (const d of data) Atomics.add(new Int32Array(d.control), READY, 1);
      return { release: () => undefined };
    };
    expect(() => createShardedSimulationWith(scene(4), {}, { threads: 2, stepTimeoutMs: 0 }, start)).toThrow(
      /stepTimeoutMs must be a positive number of ms/,
    );
    const sharded = createShardedSimulationWith(
      scene(4),
      {},
      { threads: 2, chunkDrones: 1, spinChecks: 0, stepTimeoutMs: 1 },
      start,
    );
    sharded.step(); // the stand-in takes no chunk: this thread does them all
    const control = new Int32Array(given[0]?.control ?? new SharedArrayBuffer(32));
    // In the next step the "worker" takes one chunk (as if it had just woken) and dies on it.
    let taken = false;
    const original = sharded.sim.stepIntegrate.bind(sharded.sim);
    vi.spyOn(sharded.sim, 'stepIntegrate').mockImplementation((from, to) => {
      if (!taken) {
        taken = true;
        takeChunk(control, claimGeneration(Atomics.load(control, CLAIM)), 4);
      }
      original(from, to);
    });
    expect(() => sharded.step()).toThrow('shard workers did not finish a step in 0.001 s');
    expect(() => sharded.step()).toThrow(/the sharded simulation failed/);
  });
});
