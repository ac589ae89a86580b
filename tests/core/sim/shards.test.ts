/**
 * A simulation stepped in parts (`stepBegin`, `stepIntegrate` over drone ranges, `stepEnd`) with a
 * `FleetShard` integrating some ranges on the simulation's own fleet storage gives the same states to
 * the bit as `step()`: the basis of running one simulation on several threads (src/host/shards/).
 * Here everything runs on this thread; tests/node/shards.test.ts runs the shards on worker threads.
 */
import { describe, expect, it } from 'vitest';
import { FleetShard, fleetStorageBytes, Simulation, type Scene } from '../../../src/core/index.ts';
import { buildScene, onGrid, withDrones } from '../../support/scenes.ts';
import { stateFingerprint } from '../../support/sim.ts';

/** turbulence.json with `count` drones on a 3 m grid at 2 m, every one addressed by `all:`. */
function gridScene(count: number): Scene {
  return buildScene(withDrones('turbulence', count, onGrid(4, 3, 2)));
}

/** A `FleetShard` of `scene` on `sim`'s fleet storage. */
function attachedShard(scene: Scene, sim: Simulation, storage: ArrayBuffer): FleetShard {
  return new FleetShard(
    scene.drones.map((d) => d.airframe),
    scene.physics.gravityMps2,
    sim.physicsStepS,
    storage,
  );
}

/** A simulation on its own fleet storage and a `FleetShard` attached to it. */
function attached(scene: Scene): { parts: Simulation; shard: FleetShard } {
  const storage = new ArrayBuffer(fleetStorageBytes(scene.drones.length));
  const parts = new Simulation(scene, { fleetBuffer: () => storage });
  return { parts, shard: attachedShard(scene, parts, storage) };
}

describe('a simulation stepped in shards', () => {
  it('gives the same bits as step() when ranges are integrated by a FleetShard on its storage', () => {
    const scene = gridScene(10);
    const whole = new Simulation(scene);
    const { parts, shard } = attached(scene);
    for (const sim of [whole, parts]) sim.submit('all: forward 200');
    for (let k = 0; k < 1500; k++) {
      whole.step();
      parts.stepBegin();
      // Uneven, changing ranges: the split must not matter.
      const cut = 1 + (k % 9);
      shard.integrate(cut, 10);
      parts.stepIntegrate(0, cut);
      parts.stepEnd();
    }
    // They flew (and the wind pushed them): a still fleet would match trivially.
    expect(Math.hypot(whole.drones[0]?.x ?? 0, whole.drones[0]?.y ?? 0)).toBeGreaterThan(0.3);
    expect(stateFingerprint(parts)).toBe(stateFingerprint(whole));
  });

  it('gives the same bits when another thread integrates every drone of every step (none here)', () => {
    // This thread's fleet then never runs a step itself: the batteries and the drones' end of step
    // must take the simulation's dt, not one its fleet would only have set by integrating.
    const scene = gridScene(4);
    const whole = new Simulation(scene);
    const { parts, shard } = attached(scene);
    for (const sim of [whole, parts]) sim.submit('all: forward 200');
    for (let k = 0; k < 500; k++) {
      whole.step();
      parts.stepBegin();
      shard.integrate(0, 4);
      parts.stepEnd();
    }
    expect(whole.drones[0]?.batteryPercent ?? 100).toBeLessThan(100);
    expect(stateFingerprint(parts)).toBe(stateFingerprint(whole));
    const accelerations = (sim: Simulation): string =>
      sim.internalDrones.map((d) => [...d.accelerationWorld].join(',')).join(';');
    expect(accelerations(parts)).toBe(accelerations(whole));
  });

  it('a FleetShard attached to a simulation changes nothing in its storage by being built', () => {
    const scene = gridScene(3);
    const storage = new ArrayBuffer(fleetStorageBytes(3));
    const sim = new Simulation(scene, { fleetBuffer: () => storage });
    sim.advance(0.1);
    const before = new Uint8Array(storage.slice(0));
    const shard = attachedShard(scene, sim, storage);
    expect(shard.droneCount).toBe(3);
    expect(new Uint8Array(storage)).toEqual(before);
  });

  it('refuses a storage too small for the drones', () => {
    const scene = gridScene(3);
    expect(() => new Simulation(scene, { fleetBuffer: () => new ArrayBuffer(fleetStorageBytes(2)) })).toThrow(
      /a fleet of 3 drones needs \d+ bytes, got \d+/,
    );
  });
});
