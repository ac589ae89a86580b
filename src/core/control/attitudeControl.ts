/**
 * Attitude → body rates, the paper's angle loops (§3.3.6, eqs. 26–28): proportional in degrees and
 * deg/s as Table 4 is; the yaw error is saturated to ±90° so a long turn goes the commanded way. In
 * sticks mode a nonzero yaw stick gives the yaw rate directly.
 */
import { clamp, DEG_PER_RAD } from '../math/angles.ts';
import { CASCADE_LIMITS } from './gains.ts';

/** Desired body rates, deg/s (roll about x, pitch about y, yaw about z; REP-103 signs). */
export interface DesiredRatesDegPerS {
  rollDegPerS: number;
  pitchDegPerS: number;
  yawDegPerS: number;
}

export interface AttitudeGains {
  /** Roll/pitch angle → rate, (deg/s)/deg. */
  readonly tiltPerS: number;
  /** Yaw angle → rate, (deg/s)/deg. */
  readonly yawPerS: number;
}

/**
 * Desired rates from the desired tilt (degrees), the measured roll and pitch (rad), and the yaw
 * target and measured heading (both unwrapped, rad) or a commanded yaw rate (rad/s; 0 holds the target).
 */
export function desiredRates(
  gains: AttitudeGains,
  rollDesiredDeg: number,
  pitchDesiredDeg: number,
  rollRad: number,
  pitchRad: number,
  yawTargetRad: number,
  headingUnwrappedRad: number,
  commandedYawRateRadPerS: number | undefined,
  out: DesiredRatesDegPerS,
): DesiredRatesDegPerS {
  const r = scratch;
  desiredRatesInto(
    gains.tiltPerS,
    gains.yawPerS,
    rollDesiredDeg,
    pitchDesiredDeg,
    rollRad,
    pitchRad,
    yawTargetRad,
    headingUnwrappedRad,
    commandedYawRateRadPerS ?? 0,
    r,
    0,
  );
  out.rollDegPerS = r[RATE_ROLL] ?? 0;
  out.pitchDegPerS = r[RATE_PITCH] ?? 0;
  out.yawDegPerS = r[RATE_YAW] ?? 0;
  return out;
}

const scratch = new Float64Array(3);
/** Where `desiredRatesInto` writes: roll, pitch and yaw rates, deg/s. */
export const RATE_ROLL = 0;
export const RATE_PITCH = 1;
export const RATE_YAW = 2;

/**
 * `desiredRates` with the gains ((deg/s)/deg) as numbers and the commanded yaw rate 0 when none,
 * writing `out[o + RATE_ROLL]`, `[o + RATE_PITCH]`, `[o + RATE_YAW]` (deg/s).
 */
export function desiredRatesInto(
  tiltPerS: number,
  yawPerS: number,
  rollDesiredDeg: number,
  pitchDesiredDeg: number,
  rollRad: number,
  pitchRad: number,
  yawTargetRad: number,
  headingUnwrappedRad: number,
  commandedYawRateRadPerS: number,
  out: Float64Array,
  o: number,
): void {
  out[o + RATE_ROLL] = tiltPerS * (rollDesiredDeg - rollRad * DEG_PER_RAD);
  out[o + RATE_PITCH] = tiltPerS * (pitchDesiredDeg - pitchRad * DEG_PER_RAD);
  if (commandedYawRateRadPerS === 0) {
    const maxYaw = CASCADE_LIMITS.maxYawErrorDeg;
    const yawErrorDeg = clamp((yawTargetRad - headingUnwrappedRad) * DEG_PER_RAD, -maxYaw, maxYaw);
    out[o + RATE_YAW] = yawPerS * yawErrorDeg;
  } else {
    out[o + RATE_YAW] = commandedYawRateRadPerS * DEG_PER_RAD;
  }
}
