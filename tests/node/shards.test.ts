/**
 * One simulation on several threads (src/node/shards/): `quadsim run` with `threads` 2, 3 or 4 writes
 * the same bytes (CSV and stdout) as with one thread — with turbulence, with the effects beyond the
 * paper (downwash from a drone of another shard), and when drones of different shards collide.
 */
import { Worker } from 'node:worker_threads';
import { describe, expect, it, vi } from 'vitest';
import { fleetStorageBytes, parseScene } from '../../src/core/index.ts';
import {
  CONTROL_BYTES,
  EXIT_GENERATION,
  FAILED,
  GENERATION,
  READY,
  type ShardWorkerData,
} from '../../src/host/shards/protocol.ts';
import { runHeadless, prepareRun } from '../../src/node/run.ts';
import type { HeadlessSimulator } from '../../src/host/headless.ts';
import { createHeadlessSimulatorOnThreads } from '../../src/node/shards/headless.ts';
import { createShardedSimulation, type ShardedSimulation } from '../../src/node/shards/shardedSimulation.ts';
import { workerEntry } from '../../src/node/workerEntry.ts';
import type { SceneFile } from '../../src/core/scene/schema.ts';
import { onGrid, sceneText, withDrones } from '../support/scenes.ts';

interface Output {
  readonly csv: string;
  readonly stdout: string;
}

function run(scene: string, script: string, durationS: number, threads: number): Output {
  const rows: string[] = [];
  const out: string[] = [];
  const result = runHeadless({
    sceneText: scene,
    scriptText: script,
    durationS,
    rateHz: 100,
    seed: undefined,
    threads,
    out: (l) => out.push(l),
    csv: (l) => rows.push(l),
  });
  expect(result).toMatchObject({ ok: true });
  return { csv: rows.join('\n'), stdout: out.join('\n') };
}

/** Drones on a line along x at 2 m height, `spacingM` apart, the first facing east and the last west. */
function lineScene(count: number, spacingM: number): string {
  const file = withDrones(
    'default',
    count,
    (i) => ({ x: i * spacingM, y: 0, z: 2 }),
    (i) => ({ yawDeg: i === count - 1 ? 180 : 0 }),
  );
  return JSON.stringify(file);
}

/** Every drone's state, acceleration, battery and motor time as the bytes of their float64s. */
function physicsBytes(s: ShardedSimulation): Buffer {
  const values = s.sim.internalDrones.flatMap((d) => [
    ...d.state,
    ...d.accelerationWorld,
    d.battery.energyJ,
    d.motorTimeS,
  ]);
  return Buffer.from(Float64Array.from(values).buffer);
}

/** The same to the bit (−0 is not 0, unlike text), and the same surfaces and phases. */
function sameBits(a: ShardedSimulation, b: ShardedSimulation): boolean {
  const flags = (s: ShardedSimulation): string =>
    s.sim.internalDrones.map((d) => `${String(d.onSurface)} ${d.phase}`).join(';');
  return physicsBytes(a).equals(physicsBytes(b)) && flags(a) === flags(b);
}

describe('a run on several threads', () => {
  it('writes the same bytes as one thread with turbulence (turbulence.json, 12 drones)', () => {
    const scene = JSON.stringify(withDrones('turbulence', 12, onGrid(4, 3, 3)));
    const script = ['all: forward 150 &', 'wait 1', 'd5: cw 90', 'all: land'].join('\n');
    const one = run(scene, script, 8, 1);
    expect(one.csv.split('\n').length).toBe(1 + 12 * 801); // the header and 8 s at 100 Hz
    for (const threads of [2, 3]) expect(run(scene, script, 8, threads)).toEqual(one);
  });

  it('writes the same bytes with every effect on and the downwash blowing across shards (effects.json)', () => {
    // Three drones on two threads: 'lower' on this one, 'upper' (its downwash) and 'ground' on the worker.
    const scene = sceneText('effects');
    const script = ['ground: takeoff', 'upper: down 20 &', 'lower: up 30', 'wait 1'].join('\n');
    const one = run(scene, script, 10, 1);
    expect(run(scene, script, 10, 2)).toEqual(one);
  });

  it('finds a collision between drones of different shards, as one thread does', () => {
    // Four drones, two threads: d0 and d1 are this thread's, d2 and d3 the worker's. d1 flies east into
    // d2, which hovers 2 m away; d0 and d3 stay put.
    const scene = lineScene(4, 2);
    const script = 'd1: forward 300';
    const one = run(scene, script, 6, 1);
    expect(one.stdout).toContain("hit drone 'd2'");
    expect(one.stdout).toContain("hit drone 'd1'");
    expect(run(scene, script, 6, 2)).toEqual(one);
    expect(run(scene, script, 6, 4)).toEqual(one);
  });

  it('shares the chunks with the worker, and matches one thread to the bit after every step', () => {
    const parsed = parseScene(JSON.parse(lineScene(16, 2)));
    if (!parsed.ok) throw new Error('line scene');
    const one = createShardedSimulation(parsed.value, {}, { threads: 1 });
    const two = createShardedSimulation(parsed.value, {}, { threads: 2, chunkDrones: 1 });
    try {
      expect(two.threads).toBe(2);
      const stateOf = (s: typeof one): string =>
        s.sim.drones.map((d) => `${String(d.x)} ${String(d.y)} ${String(d.z)} ${d.phase}`).join(';');
      for (const s of [one, two]) s.sim.submit('d14: forward 300');
      let differences = 0;
      for (let k = 0; k < 4000; k++) {
        one.step();
        two.step();
        if (stateOf(one) !== stateOf(two) || !sameBits(one, two)) differences++;
      }
      expect(differences).toBe(0);
      expect(two.sim.drone('d15')?.phase).toBe('crashed'); // d14 flew into it
      const shares = two.shares();
      expect(shares.chunks).toBe(4000 * 16);
      expect(shares.byWorkers).toBeGreaterThan(0);
      expect(shares.byWorkers).toBeLessThan(shares.chunks);
      // Disposed, it steps on alone, still the same.
      two.dispose();
      one.advance(0.5);
      two.advance(0.5);
      expect(stateOf(two)).toBe(stateOf(one));
      expect(sameBits(one, two)).toBe(true);
    } finally {
      for (const s of [one, two]) s.dispose();
    }
  });

  it('takes off, drains, lands and reports on the workers as on one thread, to the bit after every step', () => {
    // The workers now do each drone's bookkeeping too (sim/droneSteps.ts): which drones are integrated,
    // batteries, motor times, accelerations, take-offs above every surface. A small battery empties in
    // flight, so the battery-empty landing and the touchdowns come from the workers' reports.
    const file = JSON.parse(lineScene(12, 2)) as SceneFile;
    file.initial.drones.forEach((d, i) => {
      d.position = { x: 2 * i, y: 0, z: 0 };
      d.overrides = { ...d.overrides, batteryWh: 0.02 + 0.002 * i };
    });
    const parsed = parseScene(file);
    if (!parsed.ok) throw new Error('line scene');
    const one = createShardedSimulation(parsed.value, {}, { threads: 1 });
    const two = createShardedSimulation(parsed.value, {}, { threads: 2, chunkDrones: 1 });
    try {
      for (const s of [one, two]) s.sim.submit('all: takeoff');
      let differences = 0;
      const events: string[][] = [[], []];
      for (let k = 0; k < 3000; k++) {
        one.step();
        two.step();
        if (!sameBits(one, two)) differences++;
        events[0]?.push(...one.sim.takeEvents().map((e) => `${String(e.timeS)} ${e.droneId} ${e.kind}`));
        events[1]?.push(...two.sim.takeEvents().map((e) => `${String(e.timeS)} ${e.droneId} ${e.kind}`));
      }
      expect(differences).toBe(0);
      expect(events[1]).toEqual(events[0]);
      const kinds = new Set(events[0]?.map((e) => e.split(' ')[2]));
      expect([...kinds].sort()).toEqual(['battery-empty', 'takeoff', 'touchdown']);
      expect(two.shares().byWorkers).toBeGreaterThan(0);
    } finally {
      for (const s of [one, two]) s.dispose();
    }
  });

  it('the headless simulator on 2 threads answers and flies as on one, across a scene reload', async () => {
    const scene = lineScene(8, 2);
    const flight = async (sim: HeadlessSimulator): Promise<string> => {
      const replies = await Promise.all([sim.command('d6: forward 300'), sim.command('d0: up 100')]);
      const before = sim.telemetryRows().join('\n');
      await sim.reset();
      const again = await sim.command('d3: cw 90');
      const after = sim.telemetryRows().join('\n');
      sim.dispose();
      return [...replies, before, again, after].join('\n');
    };
    const one = await flight(createHeadlessSimulatorOnThreads(scene));
    expect(one).toContain('error crashed'); // d6 flew into d7
    expect(await flight(createHeadlessSimulatorOnThreads(scene, { threads: 2 }))).toBe(one);
    expect(() => createHeadlessSimulatorOnThreads(scene, { threads: 0 })).toThrow(/threads must be/);
  });

  it('refuses threads out of range before anything runs', () => {
    const input = {
      sceneText: sceneText('default'),
      scriptText: '',
      durationS: 1,
      rateHz: 50,
      seed: undefined,
    };
    for (const threads of [0, 1.5, 65]) {
      const prepared = prepareRun({ ...input, threads });
      expect(prepared.ok).toBe(false);
      if (!prepared.ok)
        expect(prepared.problems.join('\n')).toMatch(/--threads: threads must be a whole number 1–64/);
    }
  });

  it('refuses a chunk size that is not a whole number of drones, starting no worker', () => {
    const parsed = parseScene(JSON.parse(lineScene(16, 2)));
    if (!parsed.ok) throw new Error('line scene');
    for (const chunkDrones of [1.5, 0, Number.NaN])
      expect(() => createShardedSimulation(parsed.value, {}, { threads: 2, chunkDrones })).toThrow(
        /chunkDrones must be a whole number of drones ≥ 1/,
      );
  });

  it('uses no worker with fewer drones than threads allow sharing, and steps alike', () => {
    const parsed = parseScene(JSON.parse(sceneText('default')));
    if (!parsed.ok) throw new Error('default.json');
    const single = createShardedSimulation(parsed.value, {}, { threads: 4 });
    expect(single.threads).toBe(1);
    single.sim.submit('takeoff');
    single.advance(1);
    expect(single.sim.drones[0]?.z ?? 0).toBeGreaterThan(0.1);
    single.dispose();
  });

  it('a shard worker started after its simulation ended returns at once', async () => {
    // The simulation wrote EXIT_GENERATION before this worker loaded: it must not wait for a step.
    const parsed = parseScene(JSON.parse(lineScene(2, 2)));
    if (!parsed.ok) throw new Error('line scene');
    const control = new SharedArrayBuffer(CONTROL_BYTES);
    const block = new Int32Array(control);
    Atomics.store(block, GENERATION, EXIT_GENERATION);
    const workerData: ShardWorkerData = {
      worker: 0,
      control,
      fleet: new SharedArrayBuffer(fleetStorageBytes(2)),
      airframes: parsed.value.drones.map((d) => d.airframe),
      gravityMps2: parsed.value.physics.gravityMps2,
      physicsStepS: 0.001,
      chunkDrones: 1,
      spinChecks: 0,
      failedIndex: FAILED,
      readyIndex: READY,
    };
    const entry = workerEntry(
      new URL('../../src/node/shards/shardedSimulation.ts', import.meta.url).href,
      'shardWorker',
    );
    const worker = new Worker(entry, { workerData });
    let timer: ReturnType<typeof setTimeout> | undefined;
    try {
      const ended = await new Promise<string>((resolve) => {
        timer = setTimeout(() => resolve('still running after 20 s'), 20_000);
        worker.once('exit', (code) => resolve(`exited ${String(code)}`));
        worker.once('error', (error) => resolve(String(error)));
      });
      expect(ended).toBe('exited 0');
      expect(Atomics.load(block, FAILED)).toBe(0);
    } finally {
      clearTimeout(timer);
      await worker.terminate();
    }
  });

  it('fails for good when a step throws on the simulation thread while the workers may be busy', () => {
    const parsed = parseScene(JSON.parse(lineScene(16, 2)));
    if (!parsed.ok) throw new Error('line scene');
    const two = createShardedSimulation(parsed.value, {}, { threads: 2, chunkDrones: 1 });
    try {
      const integrate = vi.spyOn(two.sim, 'stepIntegrate').mockImplementation(() => {
        throw new Error('boom');
      });
      let thrown: unknown;
      // The simulation's thread takes a chunk in almost every step; a few tries make sure.
      for (let k = 0; k < 100 && thrown === undefined; k++) {
        try {
          two.step();
        } catch (error) {
          thrown = error;
        }
      }
      expect(String(thrown)).toMatch(/a step failed on the simulation's thread: Error: boom/);
      integrate.mockRestore();
      // No step after it: the workers may still be writing the failed step's drones.
      expect(() => two.step()).toThrow(/the sharded simulation failed/);
      expect(() => two.advance(0.1)).toThrow(/the sharded simulation failed/);
    } finally {
      two.dispose();
    }
  });
});
