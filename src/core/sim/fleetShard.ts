/**
 * A shard of a simulation's physics on another thread: a `Fleet` that views the buffers of the
 * simulation's own (`SimulationOptions.fleetBuffer`, a `SharedArrayBuffer`) and runs a range of its
 * drones' share of the step (sim/droneSteps.ts: integration, batteries, motor times, accelerations,
 * reports) when the simulation's thread says so, between `Simulation.stepBegin` and `stepEnd`. It
 * holds no controller, queue or environment: only the vehicle models, built from the same airframes
 * the same way, so its drones' steps are the simulation's own to the bit.
 */
import type { Airframe } from '../vehicle/airframe.ts';
import { Fleet, fleetByteLength } from '../vehicle/fleet.ts';
import { buildVehicleModel, type VehicleModel } from '../vehicle/model.ts';
import { stepDrones } from './droneSteps.ts';

/** Bytes of the buffer `SimulationOptions.fleetBuffer` is asked for by a simulation of `droneCount` drones. */
export function fleetStorageBytes(droneCount: number): number {
  return fleetByteLength(droneCount);
}

/** The physics of a simulation's drones, on the simulation's shared buffers (module comment). */
export class FleetShard {
  private readonly fleet: Fleet;

  /**
   * @param airframes every drone's airframe, in scene order (the scene's `drones[i].airframe`)
   * @param gravityMps2 the scene's `physics.gravityMps2`, m/s²
   * @param physicsStepS the simulation's `physicsStepS`, s
   * @param storage the buffer the simulation's `fleetBuffer` gave it, already set up by it (nothing is written here)
   */
  constructor(
    airframes: readonly Airframe[],
    gravityMps2: number,
    private readonly physicsStepS: number,
    storage: ArrayBuffer | SharedArrayBuffer,
  ) {
    const models = new Map<string, VehicleModel>();
    const droneModels = airframes.map((a) => {
      const key = JSON.stringify(a);
      const model = models.get(key) ?? buildVehicleModel(a, gravityMps2);
      models.set(key, model);
      return model;
    });
    this.fleet = new Fleet(droneModels, { attach: storage });
  }

  /** Number of drones. */
  get droneCount(): number {
    return this.fleet.count;
  }

  /**
   * Drones `fromDrone` ≤ d < `toDrone`'s share of one physics step (`Simulation.stepIntegrate`,
   * sim/droneSteps.ts): the integration, batteries, motor times, accelerations and their reports.
   */
  integrate(fromDrone: number, toDrone: number): void {
    stepDrones(this.fleet, this.physicsStepS, fromDrone, toDrone);
  }
}
