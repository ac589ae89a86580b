/**
 * The per-drone work of a physics step that reads and writes only that drone's slices of the fleet's
 * buffers (vehicle/fleet.ts), as flat loops over a drone range: before the integration whether each
 * drone is integrated, after it the battery, the motor time, the acceleration and whether the drone
 * left every surface or may touch one. `stepDrones(fleet, dt, from, to)` is that range's whole share
 * of a step (the simulation's `stepIntegrate`, a shard's on another thread: sim/fleetShard.ts), so
 * disjoint ranges may run in any order or at once, with the same result to the bit.
 *
 * What needs the simulation's objects (the surface under a drone near one, obstacle contacts, events,
 * the queues) is left to the simulation's thread: each drone's `report` byte says which of it the
 * drone needs this step, and is 0 for a drone flying clear of everything (most of them, most steps),
 * which `PhysicsStep.end` then passes over without a call.
 */
import { drainBattery } from '../vehicle/battery.ts';
import type { Fleet } from '../vehicle/fleet.ts';
import { integrateFleet } from '../vehicle/integrator.ts';
import { PZ, ROTOR0, STATE_SIZE, VX, VY, VZ } from '../vehicle/state.ts';

/** The flight phases in the order of their codes in `Fleet.phase` (sim/drone.ts, `FlightPhase`). */
export const FLIGHT_PHASES = ['grounded', 'flying', 'openLoop', 'falling', 'crashed'] as const;

/** `Fleet.phase` of a flying drone. */
export const PHASE_FLYING = FLIGHT_PHASES.indexOf('flying');

/** `Fleet.report` bit: the drone left the surface it was on and is above every surface (`takeoff`). */
export const REPORT_TOOK_OFF = 1;
/** `Fleet.report` bit: the drone is at or below the highest surface: look up the one under it. */
export const REPORT_NEAR_SURFACE = 2;
/** `Fleet.report` bit: the drone is low enough to touch an obstacle: test them. */
export const REPORT_NEAR_OBSTACLE = 4;
/** `Fleet.report` bit: the drone's battery is empty while it flies. */
export const REPORT_BATTERY_EMPTY = 8;

/**
 * Before the integration, drones [from, to): which ones are integrated (a drone resting on a surface
 * with its motors off and still stays put and is skipped); their velocities before the step.
 */
export function beginDrones(fleet: Fleet, from: number, to: number): void {
  const s = fleet.state;
  const c = fleet.rotorCommandRadPerS;
  const onSurface = fleet.onSurface;
  const spinning = fleet.spinning;
  const integrate = fleet.integrate;
  const previous = fleet.previousVelocity;
  for (let d = from; d < to; d++) {
    const so = d * STATE_SIZE;
    const co = 4 * d;
    const spin =
      (c[co] ?? 0) + (c[co + 1] ?? 0) + (c[co + 2] ?? 0) + (c[co + 3] ?? 0) > 0 || (s[so + ROTOR0] ?? 0) > 0;
    spinning[d] = spin ? 1 : 0;
    if (onSurface[d] === 1 && !spin && (s[so + VZ] ?? 0) === 0) {
      integrate[d] = 0;
      continue;
    }
    integrate[d] = 1;
    previous[3 * d] = s[so + VX] ?? 0;
    previous[3 * d + 1] = s[so + VX + 1] ?? 0;
    previous[3 * d + 2] = s[so + VX + 2] ?? 0;
  }
}

/**
 * After the integration of `dtS` seconds, drones [from, to): per integrated drone the battery
 * (vehicle/battery.ts), the motor time, the acceleration and, above every surface, that it is on none;
 * each drone's `report` for the simulation's thread (module comment).
 */
export function endDrones(fleet: Fleet, dtS: number, from: number, to: number): void {
  const s = fleet.state;
  const onSurface = fleet.onSurface;
  const integrate = fleet.integrate;
  const spinning = fleet.spinning;
  const previous = fleet.previousVelocity;
  const acceleration = fleet.accelerationWorld;
  const motorTime = fleet.motorTimeS;
  const clear = fleet.clearOfObstaclesM;
  const energy = fleet.batteryEnergyJ;
  const phase = fleet.phase;
  const report = fleet.report;
  const highest = fleet.highestSurfaceM[0] ?? 0;
  for (let d = from; d < to; d++) {
    let r = 0;
    if (integrate[d] === 1) {
      drainBattery(fleet, d, dtS);
      const so = d * STATE_SIZE;
      const vo = 3 * d;
      if (spinning[d] === 1) motorTime[d] = (motorTime[d] ?? 0) + dtS;
      acceleration[vo] = ((s[so + VX] ?? 0) - (previous[vo] ?? 0)) / dtS;
      acceleration[vo + 1] = ((s[so + VY] ?? 0) - (previous[vo + 1] ?? 0)) / dtS;
      acceleration[vo + 2] = ((s[so + VZ] ?? 0) - (previous[vo + 2] ?? 0)) / dtS;
      const z = s[so + PZ] ?? 0;
      // Above every surface (most of a flight): above the one under it too, without looking it up.
      if (z > highest) {
        if (onSurface[d] === 1) {
          r = REPORT_TOOK_OFF;
          onSurface[d] = 0;
        }
      } else r = REPORT_NEAR_SURFACE;
      if (z <= (clear[d] ?? Number.NEGATIVE_INFINITY)) r |= REPORT_NEAR_OBSTACLE;
    }
    if (phase[d] === PHASE_FLYING && (energy[d] ?? 0) <= 0) r |= REPORT_BATTERY_EMPTY;
    report[d] = r;
  }
}

/** Drones [from, to)'s whole share of a physics step of `dtS` seconds (module comment). */
export function stepDrones(fleet: Fleet, dtS: number, from: number, to: number): void {
  const start = from > 0 ? from : 0;
  const end = to < fleet.count ? to : fleet.count;
  beginDrones(fleet, start, end);
  integrateFleet(fleet, dtS, start, end);
  endDrones(fleet, dtS, start, end);
}
