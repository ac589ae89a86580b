/**
 * Velocity → tilt and lift, the middle loop of the paper's cascade (§3.3.5): horizontal velocity PIDs
 * give a desired acceleration (plus the move profile's feed-forward), turned into the heading frame and
 * into desired pitch and roll by the small-angle relation a = g·tan θ ≈ g·θ (§3.3.2, eq. 23), each
 * saturated to ±30°; the vertical velocity PID gives the lift around the hover rotor speed (eq. 25),
 * bounded to 5–95 % of ω_max. Angles in degrees and lift in rad/s of rotor speed, the units of the
 * Table 4 gains (docs/control.md).
 */
import { clamp, DEG_PER_RAD } from '../math/angles.ts';
import { CASCADE_LIMITS } from './gains.ts';
import {
  initPid,
  PID_ERROR,
  PID_MAX,
  PID_MIN,
  PID_OUTPUT,
  PID_SIZE,
  pidStep,
  resetPid,
  type PidGains,
} from './pid.ts';

/** Slots of the velocity loop in a block (velocityLoop): three PIDs (east, north, up). */
export const VELOCITY_LOOP_SIZE = 3 * PID_SIZE;
/**
 * Where `velocityLoop` reads its numbers in `args`: the acceleration feed-forward east and north
 * (world ENU, m/s², zero in sticks mode), the measured heading (rad), gravity (m/s²), the hover rotor
 * speed in this air (rad/s), ω_max (rad/s) and the lift scale (Table 4's lift gains onto this
 * airframe, cascade.ts `loopScales`).
 */
export const VL_FEED_FORWARD_X = 0;
export const VL_FEED_FORWARD_Y = 1;
export const VL_YAW = 2;
export const VL_GRAVITY = 3;
export const VL_HOVER = 4;
export const VL_MAX_ROTOR_SPEED = 5;
export const VL_LIFT_SCALE = 6;
export const VL_ARGS = 7;
/** Where `velocityLoop` writes its output in `out`: pitch and roll, deg, then the lift, rad/s. */
export const TILT_PITCH = 0;
export const TILT_ROLL = 1;
export const TILT_LIFT = 2;

/** Writes the velocity loop's PIDs into `s` at `o` (layout: `VELOCITY_LOOP_SIZE`). */
export function initVelocityLoop(
  s: Float64Array,
  o: number,
  horizontal: PidGains,
  vertical: PidGains,
  horizontalIntegralBandMps = Infinity,
): void {
  initPid(s, o, horizontal, -Infinity, Infinity, horizontalIntegralBandMps);
  initPid(s, o + PID_SIZE, horizontal, -Infinity, Infinity, horizontalIntegralBandMps);
  // The lift PID works around the hover feed-forward; its limits follow it (set every update).
  initPid(s, o + 2 * PID_SIZE, vertical, -Infinity, Infinity, CASCADE_LIMITS.verticalIntegralBandMps);
}

/** Clears the velocity loop's sums in `s` at `o`. */
export function resetVelocityLoop(s: Float64Array, o: number): void {
  resetPid(s, o);
  resetPid(s, o + PID_SIZE);
  resetPid(s, o + 2 * PID_SIZE);
}

/**
 * One control period of the velocity loop stored in `s` at `o`: velocities world ENU, m/s, the desired
 * at `desired[d … d + 2]`, the other inputs at `args[a + VL_…]`. Writes pitch and roll (deg) and the
 * lift (rad/s) at `out[t + TILT_PITCH]`, `[t + TILT_ROLL]`, `[t + TILT_LIFT]`.
 */
export function velocityLoop(
  s: Float64Array,
  o: number,
  desired: Float64Array,
  d: number,
  velocityWorldMps: ArrayLike<number>,
  args: Float64Array,
  a: number,
  out: Float64Array,
  t: number,
): void {
  const east = o;
  const north = o + PID_SIZE;
  const up = o + 2 * PID_SIZE;
  s[east + PID_ERROR] = (desired[d] ?? 0) - (velocityWorldMps[0] ?? 0);
  pidStep(s, east);
  s[north + PID_ERROR] = (desired[d + 1] ?? 0) - (velocityWorldMps[1] ?? 0);
  pidStep(s, north);
  const accelEast = (s[east + PID_OUTPUT] ?? 0) + (args[a + VL_FEED_FORWARD_X] ?? 0);
  const accelNorth = (s[north + PID_OUTPUT] ?? 0) + (args[a + VL_FEED_FORWARD_Y] ?? 0);
  const yawRad = args[a + VL_YAW] ?? 0;
  const gravityMps2 = args[a + VL_GRAVITY] ?? 0;
  const cy = Math.cos(yawRad);
  const sy = Math.sin(yawRad);
  const accelForward = cy * accelEast + sy * accelNorth;
  const accelLeft = -sy * accelEast + cy * accelNorth;
  const maxTilt = CASCADE_LIMITS.maxTiltDeg;
  out[t + TILT_PITCH] = clamp((accelForward / gravityMps2) * DEG_PER_RAD, -maxTilt, maxTilt);
  out[t + TILT_ROLL] = clamp((-accelLeft / gravityMps2) * DEG_PER_RAD, -maxTilt, maxTilt);
  // The lift limits bound the PID itself, so its sum cannot wind up on long climbs.
  const maxRotorSpeedRadPerS = args[a + VL_MAX_ROTOR_SPEED] ?? 0;
  const hoverRadPerS = args[a + VL_HOVER] ?? 0;
  const liftScale = args[a + VL_LIFT_SCALE] ?? 0;
  const minLift = CASCADE_LIMITS.minLiftFraction * maxRotorSpeedRadPerS;
  const maxLift = CASCADE_LIMITS.maxLiftFraction * maxRotorSpeedRadPerS;
  s[up + PID_MIN] = (minLift - hoverRadPerS) / liftScale;
  s[up + PID_MAX] = (maxLift - hoverRadPerS) / liftScale;
  s[up + PID_ERROR] = (desired[d + 2] ?? 0) - (velocityWorldMps[2] ?? 0);
  pidStep(s, up);
  const climb = s[up + PID_OUTPUT] ?? 0;
  out[t + TILT_LIFT] = clamp(hoverRadPerS + climb * liftScale, minLift, maxLift);
}
