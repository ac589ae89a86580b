/**
 * The cascade's loops with an object each, for tests that drive one loop alone: the product runs the
 * block functions (src/core/control: `pidStep`, `velocityLoop`, `desiredRatesFrom`, `rateLoop`,
 * `desiredVelocityFrom`) over one `Float64Array` per controller (cascade.ts); these wrap the same
 * functions around a block of their own, so a test of a wrapper is a test of the code that flies.
 */
import {
  DR_ARGS,
  DR_HEADING,
  DR_KP_TILT,
  DR_KP_YAW,
  DR_PITCH,
  DR_PITCH_DESIRED,
  DR_ROLL,
  DR_ROLL_DESIRED,
  DR_YAW_RATE,
  DR_YAW_TARGET,
  desiredRatesFrom,
  RATE_PITCH,
  RATE_ROLL,
  RATE_YAW,
} from '../../src/core/control/attitudeControl.ts';
import type { ControllerSetpoint } from '../../src/core/control/controller.ts';
import {
  initPid,
  PID_ERROR,
  PID_OUTPUT,
  PID_SIZE,
  pidStep,
  resetPid,
  type PidGains,
} from '../../src/core/control/pid.ts';
import {
  desiredVelocityFrom,
  DV_ARGS,
  DV_HEADING,
  DV_KP_HORIZONTAL,
  DV_KP_VERTICAL,
  DV_MAX_HORIZONTAL,
  DV_MAX_VERTICAL,
} from '../../src/core/control/positionControl.ts';
import {
  initRateLoop,
  OFFSET_PITCH,
  OFFSET_ROLL,
  OFFSET_YAW,
  RATE_LOOP_SIZE,
  rateLimitRadPerS,
  rateLoop,
  resetRateLoop,
  RL_ARGS,
  RL_LIMIT,
  RL_PITCH,
  RL_PITCH_SCALE,
  RL_ROLL,
  RL_ROLL_SCALE,
  RL_YAW,
  RL_YAW_SCALE,
} from '../../src/core/control/rateControl.ts';
import {
  initVelocityLoop,
  resetVelocityLoop,
  TILT_LIFT,
  TILT_PITCH,
  TILT_ROLL,
  VELOCITY_LOOP_SIZE,
  velocityLoop,
  VL_ARGS,
  VL_FEED_FORWARD_X,
  VL_FEED_FORWARD_Y,
  VL_GRAVITY,
  VL_HOVER,
  VL_LIFT_SCALE,
  VL_MAX_ROTOR_SPEED,
  VL_YAW,
} from '../../src/core/control/velocityControl.ts';
import type { Airframe } from '../../src/core/vehicle/airframe.ts';

/**
 * One loop of the cascade: the paper's discrete PID (eqs. 19–20), evaluated in the positional form
 * with output limits, conditional integration and optional integral separation (see pid.ts's
 * header; it equals the paper's incremental eq. 20 whenever nothing saturates). Call
 * `update` once per control period with error = desired − actual, in the loop's own units.
 * (A block of its own for `pidStep`.)
 */
export class PositionalPid {
  private readonly s = new Float64Array(PID_SIZE);

  constructor(
    readonly gains: PidGains,
    minOutput = -Infinity,
    maxOutput = Infinity,
    /** Integral separation: the sum only grows while |e| ≤ this (Infinity: always). */
    integralBand = Infinity,
  ) {
    initPid(this.s, 0, gains, minOutput, maxOutput, integralBand);
  }

  /** One control step with error e = desired − actual; returns the new output. */
  update(error: number): number {
    this.s[PID_ERROR] = error;
    pidStep(this.s, 0);
    return this.s[PID_OUTPUT] ?? 0;
  }

  reset(): void {
    resetPid(this.s, 0);
  }
}

/** Proportional gains of the position loop, 1/s. */
export interface PositionGains {
  readonly horizontalPerS: number;
  readonly verticalPerS: number;
}

/**
 * Writes the desired velocity (world ENU, m/s) into `out` for the drone at `positionWorldM` whose
 * unwrapped heading is `headingRad` (sticks are turned with it).
 */
export function desiredVelocity(
  gains: PositionGains,
  sp: ControllerSetpoint,
  positionWorldM: ArrayLike<number>,
  headingRad: number,
  airframe: Airframe,
  out: Float64Array,
): void {
  const args = new Float64Array(DV_ARGS);
  args[DV_KP_HORIZONTAL] = gains.horizontalPerS;
  args[DV_KP_VERTICAL] = gains.verticalPerS;
  args[DV_MAX_HORIZONTAL] = airframe.maxHorizontalSpeedMps;
  args[DV_MAX_VERTICAL] = airframe.maxVerticalSpeedMps;
  args[DV_HEADING] = headingRad;
  desiredVelocityFrom(args, 0, sp, positionWorldM, out, 0);
}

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
  const r = new Float64Array(DR_ARGS + 3);
  r[DR_KP_TILT] = gains.tiltPerS;
  r[DR_KP_YAW] = gains.yawPerS;
  r[DR_ROLL_DESIRED] = rollDesiredDeg;
  r[DR_PITCH_DESIRED] = pitchDesiredDeg;
  r[DR_ROLL] = rollRad;
  r[DR_PITCH] = pitchRad;
  r[DR_YAW_TARGET] = yawTargetRad;
  r[DR_HEADING] = headingUnwrappedRad;
  r[DR_YAW_RATE] = commandedYawRateRadPerS ?? 0;
  desiredRatesFrom(r, 0, r, DR_ARGS);
  out.rollDegPerS = r[DR_ARGS + RATE_ROLL] ?? 0;
  out.pitchDegPerS = r[DR_ARGS + RATE_PITCH] ?? 0;
  out.yawDegPerS = r[DR_ARGS + RATE_YAW] ?? 0;
  return out;
}

/** What the velocity loop asks of the attitude loop and the mixer. */
export interface TiltAndLift {
  /** Desired pitch (nose down +) and roll (right side down +), REP-103, degrees. */
  pitchDeg: number;
  rollDeg: number;
  /** Collective rotor speed, rad/s. */
  liftRadPerS: number;
}

/** The velocity loop with a block of its own (`velocityLoop`). */
export class VelocityControl {
  private readonly s = new Float64Array(VELOCITY_LOOP_SIZE);
  private readonly args = new Float64Array(VL_ARGS + 6);

  constructor(horizontal: PidGains, vertical: PidGains, horizontalIntegralBandMps = Infinity) {
    initVelocityLoop(this.s, 0, horizontal, vertical, horizontalIntegralBandMps);
  }

  reset(): void {
    resetVelocityLoop(this.s, 0);
  }

  /**
   * One control period. Velocities world ENU, m/s; `accelerationFeedForward` world ENU, m/s² (zero in
   * sticks mode); `yawRad` the measured heading; `hoverRadPerS` the hover rotor speed in this air;
   * `liftScale` maps Table 4's lift gains onto this airframe (cascade.ts `loopScales`).
   */
  update(
    desiredWorldMps: ArrayLike<number>,
    velocityWorldMps: ArrayLike<number>,
    accelerationFeedForwardX: number,
    accelerationFeedForwardY: number,
    yawRad: number,
    gravityMps2: number,
    hoverRadPerS: number,
    maxRotorSpeedRadPerS: number,
    liftScale: number,
    out: TiltAndLift,
  ): TiltAndLift {
    const r = this.args;
    r[VL_FEED_FORWARD_X] = accelerationFeedForwardX;
    r[VL_FEED_FORWARD_Y] = accelerationFeedForwardY;
    r[VL_YAW] = yawRad;
    r[VL_GRAVITY] = gravityMps2;
    r[VL_HOVER] = hoverRadPerS;
    r[VL_MAX_ROTOR_SPEED] = maxRotorSpeedRadPerS;
    r[VL_LIFT_SCALE] = liftScale;
    const d = VL_ARGS + 3;
    r[d] = desiredWorldMps[0] ?? 0;
    r[d + 1] = desiredWorldMps[1] ?? 0;
    r[d + 2] = desiredWorldMps[2] ?? 0;
    velocityLoop(this.s, 0, r, d, velocityWorldMps, r, 0, r, VL_ARGS);
    out.pitchDeg = r[VL_ARGS + TILT_PITCH] ?? 0;
    out.rollDeg = r[VL_ARGS + TILT_ROLL] ?? 0;
    out.liftRadPerS = r[VL_ARGS + TILT_LIFT] ?? 0;
    return out;
  }
}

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

/** The rate loop with a block of its own (`rateLoop`). */
export class RateControl {
  private readonly s = new Float64Array(RATE_LOOP_SIZE);
  private readonly args = new Float64Array(RL_ARGS + 3);

  constructor(tilt: PidGains, yaw: PidGains, maxRotorSpeedRadPerS: number) {
    this.args[RL_LIMIT] = rateLimitRadPerS(maxRotorSpeedRadPerS);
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
    const r = this.args;
    r[RL_ROLL] = desired.rollDegPerS;
    r[RL_PITCH] = desired.pitchDegPerS;
    r[RL_YAW] = desired.yawDegPerS;
    r[RL_ROLL_SCALE] = scales.roll;
    r[RL_PITCH_SCALE] = scales.pitch;
    r[RL_YAW_SCALE] = scales.yaw;
    rateLoop(this.s, 0, r, 0, bodyRatesRadPerS, r, RL_ARGS);
    out.rollRadPerS = r[RL_ARGS + OFFSET_ROLL] ?? 0;
    out.pitchRadPerS = r[RL_ARGS + OFFSET_PITCH] ?? 0;
    out.yawRadPerS = r[RL_ARGS + OFFSET_YAW] ?? 0;
    return out;
  }
}
