/**
 * Body rates → rotor-speed offsets, the paper's innermost loops (§3.3.6, eqs. 26–28): one PID per axis
 * on the rate error in deg/s, whose output is an offset of the rotor speeds in rad/s (what the paper
 * calls a torque command), scaled to the airframe (cascade.ts `loopScales`) and bounded to ±25 % of
 * ω_max (§3.3.7). The mixer adds the offsets to the lift.
 */
import { clamp, DEG_PER_RAD } from '../math/angles.ts';
import { CASCADE_LIMITS } from './gains.ts';
import { initPid, PID_ERROR, PID_OUTPUT, PID_SIZE, pidStep, resetPid, type PidGains } from './pid.ts';

/** Slots of the rate loop in a block (`rateLoop`): three PIDs (roll, pitch, yaw). */
export const RATE_LOOP_SIZE = 3 * PID_SIZE;
/** Where `rateLoop` writes its offsets in `out`: roll, pitch, yaw, rad/s. */
export const OFFSET_ROLL = 0;
export const OFFSET_PITCH = 1;
export const OFFSET_YAW = 2;

/** The bound of each offset, rad/s (±25 % of ω_max, §3.3.7). */
export function rateLimitRadPerS(maxRotorSpeedRadPerS: number): number {
  return CASCADE_LIMITS.maxTorqueFraction * maxRotorSpeedRadPerS;
}

/** Writes the rate loop's PIDs into `s` at `o` (layout: `RATE_LOOP_SIZE`). */
export function initRateLoop(
  s: Float64Array,
  o: number,
  tilt: PidGains,
  yaw: PidGains,
  maxRotorSpeedRadPerS: number,
): void {
  const l = rateLimitRadPerS(maxRotorSpeedRadPerS);
  initPid(s, o, tilt, -l, l);
  initPid(s, o + PID_SIZE, tilt, -l, l);
  initPid(s, o + 2 * PID_SIZE, yaw, -l, l);
}

/** Clears the rate loop's sums in `s` at `o`. */
export function resetRateLoop(s: Float64Array, o: number): void {
  resetPid(s, o);
  resetPid(s, o + PID_SIZE);
  resetPid(s, o + 2 * PID_SIZE);
}

/**
 * Where `rateLoop` reads its numbers in `args`: the bound of each offset (rad/s), the desired roll,
 * pitch and yaw rates (deg/s) and the three axis scales that map Table 4's rate gains onto the airframe
 * (cascade.ts).
 */
export const RL_LIMIT = 0;
export const RL_ROLL = 1;
export const RL_PITCH = 2;
export const RL_YAW = 3;
export const RL_ROLL_SCALE = 4;
export const RL_PITCH_SCALE = 5;
export const RL_YAW_SCALE = 6;
export const RL_ARGS = 7;

/**
 * One control period of the rate loop stored in `s` at `o`, from the desired rates (deg/s, at
 * `args[a + RL_…]`) and the measured body rates (rad/s), scaled per axis and bounded to ±the limit;
 * writes the offsets (rad/s) at `out[r + OFFSET_ROLL]`, `[r + OFFSET_PITCH]`, `[r + OFFSET_YAW]`.
 */
export function rateLoop(
  s: Float64Array,
  o: number,
  args: Float64Array,
  a: number,
  bodyRatesRadPerS: ArrayLike<number>,
  out: Float64Array,
  r: number,
): void {
  const l = args[a + RL_LIMIT] ?? 0;
  const rollPid = o;
  const pitchPid = o + PID_SIZE;
  const yawPid = o + 2 * PID_SIZE;
  s[rollPid + PID_ERROR] = (args[a + RL_ROLL] ?? 0) - (bodyRatesRadPerS[0] ?? 0) * DEG_PER_RAD;
  pidStep(s, rollPid);
  s[pitchPid + PID_ERROR] = (args[a + RL_PITCH] ?? 0) - (bodyRatesRadPerS[1] ?? 0) * DEG_PER_RAD;
  pidStep(s, pitchPid);
  s[yawPid + PID_ERROR] = (args[a + RL_YAW] ?? 0) - (bodyRatesRadPerS[2] ?? 0) * DEG_PER_RAD;
  pidStep(s, yawPid);
  const roll = (s[rollPid + PID_OUTPUT] ?? 0) * (args[a + RL_ROLL_SCALE] ?? 0);
  const pitch = (s[pitchPid + PID_OUTPUT] ?? 0) * (args[a + RL_PITCH_SCALE] ?? 0);
  const yaw = (s[yawPid + PID_OUTPUT] ?? 0) * (args[a + RL_YAW_SCALE] ?? 0);
  out[r + OFFSET_ROLL] = clamp(roll, -l, l);
  out[r + OFFSET_PITCH] = clamp(pitch, -l, l);
  out[r + OFFSET_YAW] = clamp(yaw, -l, l);
}
