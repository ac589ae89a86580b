/**
 * When a motion has arrived: the tolerances motion commands answer `ok` within (drones and every
 * member of a formation alike), and the `error Run timeout` allowance.
 */
import { RAD_PER_DEG } from '../math/angles.ts';
import type { Drone } from '../sim/drone.ts';
import { VX, VY, VZ, WZ } from '../vehicle/state.ts';
import { hypot3 } from '../math/hypot.ts';

/** Arrival tolerances of motion commands. */
export const ARRIVAL = {
  /** Distance from the target, m. */
  positionM: 0.05,
  /** Speed, m/s. */
  speedMps: 0.1,
  /** Heading error, rad (1°). */
  yawRad: 1 * RAD_PER_DEG,
  /** Yaw rate, rad/s (5°/s). */
  yawRateRadPerS: 5 * RAD_PER_DEG,
  /** A motion that has not arrived after (expected time × factor + margin) answers `error Run timeout`. */
  timeoutFactor: 3,
  /** s */
  timeoutMarginS: 15,
} as const;

/** Speed of a drone, world ENU, m/s. */
function speedOf(drone: Drone): number {
  return hypot3(drone.state[VX] ?? 0, drone.state[VY] ?? 0, drone.state[VZ] ?? 0);
}

/** Whether a drone is within ARRIVAL of a world point (ENU, m) and slow. */
export function arrivedAt(drone: Drone, x: number, y: number, z: number): boolean {
  return (
    hypot3(drone.x - x, drone.y - y, drone.z - z) < ARRIVAL.positionM && speedOf(drone) < ARRIVAL.speedMps
  );
}

/** Whether a drone has arrived at its position setpoint (ARRIVAL tolerances). */
export function atSetpoint(drone: Drone): boolean {
  const sp = drone.setpoint;
  return arrivedAt(drone, sp.targetX, sp.targetY, sp.targetZ);
}

/** Whether a drone faces its target heading and has stopped turning (ARRIVAL tolerances). */
export function yawArrived(drone: Drone): boolean {
  const error = drone.setpoint.targetYawRad - drone.headingUnwrappedRad;
  return Math.abs(error) < ARRIVAL.yawRad && Math.abs(drone.state[WZ] ?? 0) < ARRIVAL.yawRateRadPerS;
}
