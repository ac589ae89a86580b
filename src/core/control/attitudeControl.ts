/**
 * Attitude → body rates, the paper's angle loops (§3.3.6, eqs. 26–28): proportional in degrees and
 * deg/s as Table 4 is; the yaw error is saturated to ±90° so a long turn goes the commanded way. In
 * sticks mode a nonzero yaw stick gives the yaw rate directly.
 */
import { clamp, DEG_PER_RAD } from '../math/angles.ts';
import { CASCADE_LIMITS } from './gains.ts';

/**
 * Where `desiredRatesFrom` reads its numbers in `args`: the gains ((deg/s)/deg), the desired roll
 * and pitch (deg), the measured roll and pitch (rad), the yaw target and the measured heading (both
 * unwrapped, rad) and the commanded yaw rate (rad/s; 0: hold the target).
 */
export const DR_KP_TILT = 0;
export const DR_KP_YAW = 1;
export const DR_ROLL_DESIRED = 2;
export const DR_PITCH_DESIRED = 3;
export const DR_ROLL = 4;
export const DR_PITCH = 5;
export const DR_YAW_TARGET = 6;
export const DR_HEADING = 7;
export const DR_YAW_RATE = 8;
export const DR_ARGS = 9;
/** Where `desiredRatesFrom` writes: roll, pitch and yaw rates, deg/s. */
export const RATE_ROLL = 0;
export const RATE_PITCH = 1;
export const RATE_YAW = 2;

/**
 * The desired body rates (deg/s, at `out[o + RATE_…]`) from the desired tilt (deg), the measured roll and
 * pitch (rad), and the yaw target and measured heading (both unwrapped, rad) or a commanded yaw rate
 * (rad/s; 0 holds the target), all at `args[a + DR_…]`.
 */
export function desiredRatesFrom(args: Float64Array, a: number, out: Float64Array, o: number): void {
  const tiltPerS = args[a + DR_KP_TILT] ?? 0;
  out[o + RATE_ROLL] = tiltPerS * ((args[a + DR_ROLL_DESIRED] ?? 0) - (args[a + DR_ROLL] ?? 0) * DEG_PER_RAD);
  out[o + RATE_PITCH] =
    tiltPerS * ((args[a + DR_PITCH_DESIRED] ?? 0) - (args[a + DR_PITCH] ?? 0) * DEG_PER_RAD);
  const commandedYawRateRadPerS = args[a + DR_YAW_RATE] ?? 0;
  if (commandedYawRateRadPerS === 0) {
    const maxYaw = CASCADE_LIMITS.maxYawErrorDeg;
    const yawError = (args[a + DR_YAW_TARGET] ?? 0) - (args[a + DR_HEADING] ?? 0);
    const yawErrorDeg = clamp(yawError * DEG_PER_RAD, -maxYaw, maxYaw);
    out[o + RATE_YAW] = (args[a + DR_KP_YAW] ?? 0) * yawErrorDeg;
  } else {
    out[o + RATE_YAW] = commandedYawRateRadPerS * DEG_PER_RAD;
  }
}
