/**
 * Every drone's physics in structure-of-arrays form: one strided buffer per quantity, drone `d` at
 * `d × stride`. The simulation fills the per-drone inputs (air velocity, air density, thrust factors)
 * and the rotor commands, then `stepDrones` (sim/droneSteps.ts) decides which drones to integrate and
 * `integrateFleet` (integrator.ts) advances them in one loop. Each `Drone` keeps views (`subarray`) of its own slices, so the controllers, the
 * tasks and the hosts read the same memory the step writes.
 *
 * The inputs are plain numbers per drone or per rotor, set before each physics step, so effects that
 * vary over the fleet (air that changes with height, downwash from a drone above, ground effect)
 * write them without the step knowing how they were computed.
 *
 * What the step's per-drone bookkeeping reads and writes lives here too (sim/droneSteps.ts): the
 * flight phase's code, whether the drone is on a surface and spinning, its motor time, velocity before
 * the step and acceleration, the heights it is compared with, and what it reports to the simulation's
 * thread. So the whole per-drone share of a step is flat loops over these buffers, on any thread.
 */
import { initRotorBlocks, ROTOR_BLOCK } from './rotorBlock.ts';
import type { VehicleModel } from './model.ts';
import { STATE_SIZE } from './state.ts';

/** Entries per drone in `Fleet.batteryPower`: the rotor speeds (4) and ρ/ρ0 it was computed at, the power W. */
export const BATTERY_POWER_ENTRIES = 6;

/** Entries per drone in `Fleet.motorLag`: τ, dt, e^(−dt/τ), τ/dt, 1 − e^(−dt/τ). */
export const MOTOR_LAG_ENTRIES = 5;

/**
 * Where a fleet's buffers live. All of them are views of one buffer of `fleetByteLength(count)` bytes;
 * by default a new `ArrayBuffer`. A `SharedArrayBuffer` lets other threads build a `Fleet` on the same
 * memory (`attach`) and run `stepDrones` over their own drone ranges: the step reads and writes only
 * those drones' slices (sim/droneSteps.ts, integrator.ts), so disjoint ranges never touch the same bytes.
 */
export interface FleetStorage {
  /** Memory for a new fleet: called once with the bytes needed; the fleet initialises it. */
  readonly allocate?: (byteLength: number) => ArrayBuffer | SharedArrayBuffer;
  /**
   * Or the `buffer` of an existing fleet built from the same models in the same order (another
   * thread's): used as it is, not initialised. Takes precedence over `allocate`.
   */
  readonly attach?: ArrayBuffer | SharedArrayBuffer;
}

/** Float64 entries per drone over all of a fleet's Float64 buffers (their order in `Fleet`). */
const FLOATS_PER_DRONE =
  STATE_SIZE +
  4 +
  3 +
  1 +
  4 +
  1 +
  ROTOR_BLOCK +
  1 +
  BATTERY_POWER_ENTRIES +
  MOTOR_LAG_ENTRIES +
  1 +
  3 +
  3 +
  1;

/** Float64 entries of the fleet as a whole (`highestSurfaceM`). */
const FLEET_FLOATS = 1;

/** Byte flags per drone (`integrate`, `onSurface`, `spinning`, `phase`, `report`). */
const BYTES_PER_DRONE = 5;

/** Bytes of the one buffer behind a fleet of `count` drones (its Float64 buffers, then its byte flags). */
export function fleetByteLength(count: number): number {
  return 8 * (FLOATS_PER_DRONE * count + FLEET_FLOATS) + BYTES_PER_DRONE * count;
}

/** The physics buffers of a simulation's drones (see the module comment). */
export class Fleet {
  /** Number of drones. */
  readonly count: number;
  /** The memory behind every buffer below (`FleetStorage`). */
  readonly buffer: ArrayBuffer | SharedArrayBuffer;
  /** Every drone's state, `STATE_SIZE` entries each (layout in state.ts). */
  readonly state: Float64Array;
  /** Commanded rotor speeds ω1…ω4 per drone, rad/s, held over the control period (zero-order hold). */
  readonly rotorCommandRadPerS: Float64Array;
  /** Input: air velocity at each drone, world ENU, m/s (3 per drone: wind, gusts, any added flow). */
  readonly airVelocityWorldMps: Float64Array;
  /** Input: ρ/ρ0 at each drone (paper §3.2.3). */
  readonly densityRatio: Float64Array;
  /** Input: each rotor's thrust factor (4 per drone; 1 out of ground effect), multiplying eq. 11's thrust. */
  readonly rotorThrustFactor: Float64Array;
  /** 1 where the drone is integrated this step, 0 where it rests (skipped); set by `beginDrones` (sim/droneSteps.ts). */
  readonly integrate: Uint8Array;
  /** Input: the acceleration of gravity at each drone, m/s² (paper eq. 8; the model's: the scene's `physics.gravityMps2`, default Table 2's 9.8). */
  readonly gravityMps2: Float64Array;
  /** Each drone's vehicle model (drones with equal airframes share one). */
  readonly models: readonly VehicleModel[];
  /** @internal The rotor quantities of each drone's last step (rotorBlock.ts, `ROTOR_BLOCK` each). */
  readonly rotorBlocks: Float64Array;
  /** Each drone's battery energy left, J (vehicle/battery.ts). */
  readonly batteryEnergyJ: Float64Array;
  /** @internal Each drone's battery power and what it was computed from (`BATTERY_POWER_ENTRIES` each). */
  readonly batteryPower: Float64Array;
  /** @internal Each drone's motor-lag constants of its last step (`MOTOR_LAG_ENTRIES` each). */
  readonly motorLag: Float64Array;
  /** Seconds each drone's motors have run (`time?`). */
  readonly motorTimeS: Float64Array;
  /** Each drone's world acceleration over its last integrated step, m/s² (3 per drone). */
  readonly accelerationWorld: Float64Array;
  /** @internal Each drone's velocity before the step being taken, world ENU, m/s (3 per drone). */
  readonly previousVelocity: Float64Array;
  /**
   * Above this height, m, drone `d` touches no obstacle (the highest top + its radius + a margin);
   * −∞ without obstacles. Set by the simulation's contacts (sim/contacts.ts), constant.
   */
  readonly clearOfObstaclesM: Float64Array;
  /** The highest surface anywhere (the ground or the highest top), m: one entry, set by the contacts. */
  readonly highestSurfaceM: Float64Array;
  /** 1 where the drone touched a surface in its last physics step. */
  readonly onSurface: Uint8Array;
  /** @internal 1 where a rotor of the drone turns or is commanded to in this physics step. */
  readonly spinning: Uint8Array;
  /** Each drone's flight phase, as a code (sim/droneSteps.ts; `Drone.phase` is its name). */
  readonly phase: Uint8Array;
  /** @internal What each drone's step has for the simulation's thread to look at (sim/droneSteps.ts). */
  readonly report: Uint8Array;

  /**
   * @param models each drone's vehicle model, in drone order
   * @param storage where the buffers live (default: a new `ArrayBuffer`, initialised)
   */
  constructor(models: readonly VehicleModel[], storage: FleetStorage = {}) {
    const n = models.length;
    this.count = n;
    this.models = models;
    const bytes = fleetByteLength(n);
    const buffer = storage.attach ?? storage.allocate?.(bytes) ?? new ArrayBuffer(bytes);
    if (buffer.byteLength < bytes)
      throw new RangeError(
        `a fleet of ${String(n)} drones needs ${String(bytes)} bytes, got ${String(buffer.byteLength)}`,
      );
    this.buffer = buffer;
    let at = 0;
    const floats = (perDrone: number): Float64Array => {
      const view = new Float64Array(buffer, at, perDrone * n);
      at += 8 * perDrone * n;
      return view;
    };
    this.state = floats(STATE_SIZE);
    this.rotorCommandRadPerS = floats(4);
    this.airVelocityWorldMps = floats(3);
    this.densityRatio = floats(1);
    this.rotorThrustFactor = floats(4);
    this.gravityMps2 = floats(1);
    this.rotorBlocks = floats(ROTOR_BLOCK);
    this.batteryEnergyJ = floats(1);
    this.batteryPower = floats(BATTERY_POWER_ENTRIES);
    this.motorLag = floats(MOTOR_LAG_ENTRIES);
    this.motorTimeS = floats(1);
    this.accelerationWorld = floats(3);
    this.previousVelocity = floats(3);
    this.clearOfObstaclesM = floats(1);
    this.highestSurfaceM = new Float64Array(buffer, at, FLEET_FLOATS);
    at += 8 * FLEET_FLOATS;
    const bytes1 = (): Uint8Array => {
      const view = new Uint8Array(buffer, at, n);
      at += n;
      return view;
    };
    this.integrate = bytes1();
    this.onSurface = bytes1();
    this.spinning = bytes1();
    this.phase = bytes1();
    this.report = bytes1();
    if (storage.attach !== undefined) return;
    // A fresh buffer (a caller's may be reused memory): every entry set.
    this.state.fill(0);
    this.rotorCommandRadPerS.fill(0);
    this.airVelocityWorldMps.fill(0);
    this.densityRatio.fill(1);
    this.rotorThrustFactor.fill(1);
    models.forEach((m, d) => (this.gravityMps2[d] = m.gravityMps2));
    initRotorBlocks(this.rotorBlocks, n);
    this.batteryEnergyJ.fill(0);
    this.batteryPower.fill(Number.NaN);
    this.motorLag.fill(Number.NaN);
    this.motorTimeS.fill(0);
    this.accelerationWorld.fill(0);
    this.previousVelocity.fill(0);
    this.clearOfObstaclesM.fill(Number.NEGATIVE_INFINITY);
    this.highestSurfaceM.fill(0);
    this.integrate.fill(0);
    this.onSurface.fill(0);
    this.spinning.fill(0);
    this.phase.fill(0);
    this.report.fill(0);
  }

  /** Drone `d`'s state, as a view of `state`. */
  stateOf(d: number): Float64Array {
    return this.state.subarray(d * STATE_SIZE, (d + 1) * STATE_SIZE);
  }

  /** Drone `d`'s battery energy, J, as a view of `batteryEnergyJ` (one entry). */
  batteryOf(d: number): Float64Array {
    return this.batteryEnergyJ.subarray(d, d + 1);
  }

  /** Drone `d`'s world acceleration, m/s², as a view of `accelerationWorld`. */
  accelerationOf(d: number): Float64Array {
    return this.accelerationWorld.subarray(3 * d, 3 * d + 3);
  }

  /** Drone `d`'s rotor commands, as a view of `rotorCommandRadPerS`. */
  rotorCommandOf(d: number): Float64Array {
    return this.rotorCommandRadPerS.subarray(4 * d, 4 * d + 4);
  }
}
