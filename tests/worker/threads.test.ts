/**
 * How the page's simulation worker chooses its threads (src/worker/shardPool.ts, workerName.ts): the
 * page's `threads` option travels in the worker's name; without cross-origin isolation, with one core
 * or when the page asks for one thread it is one worker; a name it did not write is refused, not
 * trusted. And the shard worker's message check (src/host/shards/shardLoop.ts) refuses what is not a
 * shard's data.
 */
import { describe, expect, it } from 'vitest';
import { fleetStorageBytes } from '../../src/core/index.ts';
import { CONTROL_BYTES } from '../../src/host/shards/protocol.ts';
import { shardDataProblem } from '../../src/host/shards/shardLoop.ts';
import { MAX_AUTO_THREADS, MIN_SHARDED_DRONES, threadsPlan } from '../../src/worker/threadsPlan.ts';
import { pageThreads, simulationWorkerName, threadsOfWorkerName } from '../../src/worker/workerName.ts';
import { buildScene, sceneFile } from '../support/scenes.ts';

describe('the simulation worker name', () => {
  it('carries the thread count and reads it back', () => {
    expect(threadsOfWorkerName(simulationWorkerName(undefined))).toBeUndefined();
    expect(threadsOfWorkerName('')).toBeUndefined();
    for (const n of [1, 2, 16]) expect(threadsOfWorkerName(simulationWorkerName(n))).toBe(n);
  });

  it('refuses a name it did not write', () => {
    for (const name of [
      'quadsim-simulation threads=0',
      'quadsim-simulation threads=17',
      'x',
      'quadsim-simulation threads=2.5',
    ])
      expect(threadsOfWorkerName(name)).toHaveProperty('problem');
  });

  it('takes as a page option only whole numbers 1–16', () => {
    expect(pageThreads(4)).toBe(4);
    for (const bad of [0, 17, 2.5, Number.NaN, Number.POSITIVE_INFINITY, '2', undefined, null])
      expect(pageThreads(bad)).toBeUndefined();
  });
});

describe('threadsPlan', () => {
  it('is one worker without cross-origin isolation, whatever the page asks', () => {
    expect(threadsPlan({ isolated: false, cores: 8, asked: 4 })).toEqual({
      why: 'the page is not cross-origin isolated (COOP and COEP headers: docs/browser.md, Threads)',
    });
  });

  it('takes the cores, at most 8, for scenes of 200 drones or more', () => {
    expect(threadsPlan({ isolated: true, cores: 4, asked: undefined })).toEqual({
      threads: 4,
      minDrones: MIN_SHARDED_DRONES,
    });
    expect(threadsPlan({ isolated: true, cores: 64, asked: undefined })).toEqual({
      threads: MAX_AUTO_THREADS,
      minDrones: MIN_SHARDED_DRONES,
    });
  });

  it('is one worker on one core, or none said, or when the page asks for one', () => {
    expect(threadsPlan({ isolated: true, cores: 1, asked: undefined })).toHaveProperty('why');
    expect(threadsPlan({ isolated: true, cores: undefined, asked: undefined })).toHaveProperty('why');
    expect(threadsPlan({ isolated: true, cores: 8, asked: 1 })).toEqual({
      why: 'the page asked for one thread',
    });
  });

  it('shards every scene of at least as many drones as the threads the page asks', () => {
    expect(threadsPlan({ isolated: true, cores: 4, asked: 3 })).toEqual({ threads: 3, minDrones: 3 });
    expect(threadsPlan({ isolated: true, cores: undefined, asked: 16 })).toEqual({
      threads: 16,
      minDrones: 16,
    });
  });

  it('caps the threads the page asks at the cores, saying so', () => {
    expect(threadsPlan({ isolated: true, cores: 2, asked: 16 })).toEqual({
      threads: 2,
      minDrones: 2,
      capped: 'the page asked for 16 threads, the browser reports 2 cores: 2 threads',
    });
    expect(threadsPlan({ isolated: true, cores: 2, asked: 3 })).toMatchObject({ threads: 2 });
    expect(threadsPlan({ isolated: true, cores: 1, asked: 4 })).toEqual({
      why: 'the page asked for 4 threads, the browser reports 1 core',
    });
  });
});

describe('a shard worker message', () => {
  const airframes = buildScene(sceneFile('default')).drones.map((d) => d.airframe);
  const good = {
    worker: 0,
    control: new SharedArrayBuffer(CONTROL_BYTES),
    fleet: new SharedArrayBuffer(fleetStorageBytes(airframes.length)),
    airframes,
    gravityMps2: 9.81,
    physicsStepS: 0.001,
    chunkDrones: 4,
    spinChecks: 10,
  };

  it('is taken when it holds a shard', () => {
    expect(shardDataProblem(good)).toBeUndefined();
  });

  it('is refused, naming why, when it does not', () => {
    expect(shardDataProblem(null)).toBe('not an object');
    expect(shardDataProblem({ ...good, fleet: new ArrayBuffer(64) })).toMatch(/SharedArrayBuffers/);
    expect(shardDataProblem({ ...good, control: new SharedArrayBuffer(4) })).toMatch(/control block/);
    expect(shardDataProblem({ ...good, airframes: 'x' })).toMatch(/airframes/);
    expect(shardDataProblem({ ...good, physicsStepS: Number.NaN })).toMatch(/physicsStepS/);
    expect(shardDataProblem({ ...good, chunkDrones: 0 })).toMatch(/chunkDrones/);
  });

  it('is refused when its numbers or airframes cannot be a shard of its fleet', () => {
    for (const physicsStepS of [0, -0.001])
      expect(shardDataProblem({ ...good, physicsStepS })).toBe(
        'physicsStepS must be a positive number of seconds',
      );
    expect(shardDataProblem({ ...good, physicsStepS: Number.POSITIVE_INFINITY })).toBe(
      'physicsStepS must be a finite number',
    );
    for (const key of ['worker', 'spinChecks'])
      for (const bad of [-1, 1.5])
        expect(shardDataProblem({ ...good, [key]: bad })).toBe(`${key} must be a whole number ≥ 0`);
    for (const bad of [null, 3, 'x', [good.airframes[0]]])
      expect(shardDataProblem({ ...good, airframes: [bad] })).toBe('airframes must be an array of objects');
    const bytes = fleetStorageBytes(airframes.length);
    expect(shardDataProblem({ ...good, airframes: [...airframes, ...airframes] })).toBe(
      `airframes must be one per drone of the fleet: ${String(2 * airframes.length)} airframes for a fleet of ${String(bytes)} bytes`,
    );
    expect(shardDataProblem({ ...good, airframes: [] })).toMatch(/one per drone of the fleet/);
  });
});
