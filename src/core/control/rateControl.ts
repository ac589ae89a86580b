/**
 * Body rates → rotor-speed offsets, the paper's innermost loops (§3.3.6, eqs. 26–28): one PID per axis
 * on the rate error in deg/s, whose output is an offset of the rotor speeds in rad/s (what the paper
 * calls a torque command), scaled to the airframe (cascade.ts `loopScales`) and bounded to ±25 % of
 * ω_max (§3.3.7). The mixer adds the offsets to the lift.
 */
import { clamp, DEG_PER_RAD } from '../math/angles.ts';
import { CASCADE_LIMITS } from './gains.ts';
import { initPid, PID_SIZE, pidUpdate, resetPid, type PidGains } from './pid.ts';
import type { DesiredRatesDegPerS } from './attitudeControl.ts';

/** Rotor-speed offsets per axis, rad/s (roll right side down +, pitch nose down +, yaw counter-clockwise +). */
export interface RotorOffsetsRadPerS {
  rollRadPerS: number;
  pitchRadPerS: number;
  yawRadPerS: number;
}

/** Multipliers that map Table 4's rate gains onto an airframe (see cascade.ts). */
export interface AxisScales {
  readonly roll: number;
  readonly pitch: number;
  readonly yaw: number;
}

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
 * One control period of the rate loop stored in `s` at `o`, from the desired rates (deg/s) and the
 * measured body rates (rad/s), scaled per axis (`AxisScales`), bounded to ±`limitRadPerS`; writes the offsets (rad/s) at
 * `out[r + OFFSET_ROLL]`, `[r + OFFSET_PITCH]`, `[r + OFFSET_YAW]`.
 */
export function rateLoop(
  s: Float64Array,
  o: number,
  limitRadPerS: number,
  rollDegPerS: number,
  pitchDegPerS: number,
  yawDegPerS: number,
  bodyRatesRadPerS: ArrayLike<number>,
  rollScale: number,
  pitchScale: number,
  yawScale: number,
  out: Float64Array,
  r: number,
): void {
  const l = limitRadPerS;
  const roll = pidUpdate(s, o, rollDegPerS - (bodyRatesRadPerS[0] ?? 0) * DEG_PER_RAD) * rollScale;
  const pitch =
    pidUpdate(s, o + PID_SIZE, pitchDegPerS - (bodyRatesRadPerS[1] ?? 0) * DEG_PER_RAD) * pitchScale;
  const yaw =
    pidUpdate(s, o + 2 * PID_SIZE, yawDegPerS - (bodyRatesRadPerS[2] ?? 0) * DEG_PER_RAD) * yawScale;
  out[r + OFFSET_ROLL] = clamp(roll, -l, l);
  out[r + OFFSET_PITCH] = clamp(pitch, -l, l);
  out[r + OFFSET_YAW] = clamp(yaw, -l, l);
}

/** The rate loop with a block of its own (`rateLoop`). */
export class RateControl {
  private readonly s = new Float64Array(RATE_LOOP_SIZE);
  private readonly result = new Float64Array(3);
  private readonly limitRadPerS: number;

  constructor(tilt: PidGains, yaw: PidGains, maxRotorSpeedRadPerS: number) {
    this.limitRadPerS = rateLimitRadPerS(maxRotorSpeedRadPerS);
    initRateLoop(this.s, 0, tilt, yaw, maxRotorSpeedRadPerS);
  }

  reset(): void {
    resetRateLoop(this.s, 0);
  }

  /** One control period from the desired rates (deg/s) and the measured body rates (rad/s). */
  update(
    desired: DesiredRatesDegPerS,
    bodyRatesRadPerS: ArrayLike<number>,
    scales: AxisScales,
    out: RotorOffsetsRadPerS,
  ): RotorOffsetsRadPerS {
    const r = this.result;
    rateLoop(
      this.s,
      0,
      this.limitRadPerS,
      desired.rollDegPerS,
      desired.pitchDegPerS,
      desired.yawDegPerS,
      bodyRatesRadPerS,
      scales.roll,
      scales.pitch,
      scales.yaw,
      r,
      0,
    );
    out.rollRadPerS = r[OFFSET_ROLL] ?? 0;
    out.pitchRadPerS = r[OFFSET_PITCH] ?? 0;
    out.yawRadPerS = r[OFFSET_YAW] ?? 0;
    return out;
  }
}
