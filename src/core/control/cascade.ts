/**
 * The paper's cascaded PID (§3.3.5–3.3.7), run every control period (default 20 ms):
 *   horizontal position → desired velocity (saturated to the commanded speed and v_h,max; eq. 22)
 *   → desired acceleration → desired pitch/roll rotated by yaw (small angles, §3.3.2; ±30°; eq. 23);
 *   vertical position → vertical speed (±v_max) → lift (eqs. 24–25);
 *   angle → rate → torque for pitch/roll (eqs. 26–27) and yaw (error saturated to ±90°, eq. 28);
 *   then the mixer (eqs. 29–32).
 * Split as PX4 splits its controllers, one small unit per loop: positionControl.ts (position →
 * velocity), velocityControl.ts (velocity → tilt and lift), attitudeControl.ts (attitude → rates),
 * rateControl.ts (rates → rotor-speed offsets) and mixer.ts; this file wires them, keeping every
 * loop's state in one Float64Array per controller and their arguments in one scratch block all
 * controllers share (the loops' `…From`/`…Loop` functions work on them).
 * Units follow docs/control.md. For airframes other than Table 2 the outputs are rescaled so each loop
 * keeps the bandwidth Table 4 gives the Table 2 airframe (see `loopScales`).
 */
import { EULER_PITCH, EULER_ROLL, EULER_YAW, eulerFromQuaternionInto } from '../math/quaternion.ts';
import { APC_450_AIRFRAME, REFERENCE_DENSITY_KG_PER_M3, type FrameLayout } from '../vehicle/airframe.ts';
import { buildVehicleModel, hoverRotorSpeedRadPerS, type VehicleModel } from '../vehicle/model.ts';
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
} from './attitudeControl.ts';
import type { Controller, ControllerInput, ControllerOutput } from './controller.ts';
import { TABLE_4_GAINS, type CascadeGains } from './gains.ts';
import { MIX_ARGS, MIX_LIFT, MIX_MAX_ROTOR_SPEED, MIX_ROLL, mixRotorSpeedsFrom } from './mixer.ts';
import {
  DV_ARGS,
  DV_HEADING,
  DV_KP_HORIZONTAL,
  DV_KP_VERTICAL,
  DV_MAX_HORIZONTAL,
  DV_MAX_VERTICAL,
  desiredVelocityFrom,
} from './positionControl.ts';
import {
  initRateLoop,
  RATE_LOOP_SIZE,
  rateLimitRadPerS,
  rateLoop,
  resetRateLoop,
  RL_ARGS,
  RL_LIMIT,
  RL_PITCH_SCALE,
  RL_ROLL,
  RL_ROLL_SCALE,
  RL_YAW_SCALE,
} from './rateControl.ts';
import {
  initVelocityLoop,
  resetVelocityLoop,
  TILT_LIFT,
  TILT_PITCH,
  TILT_ROLL,
  VELOCITY_LOOP_SIZE,
  VL_ARGS,
  VL_FEED_FORWARD_X,
  VL_FEED_FORWARD_Y,
  VL_GRAVITY,
  VL_HOVER,
  VL_LIFT_SCALE,
  VL_MAX_ROTOR_SPEED,
  VL_YAW,
  velocityLoop,
} from './velocityControl.ts';

/** Output multipliers that map Table 4 (tuned on Table 2 at ρ0) onto another airframe. */
export interface LoopScales {
  readonly lift: number;
  readonly roll: number;
  readonly pitch: number;
  readonly yaw: number;
}

/**
 * What one control period of command does, per unit (rad/s of rotor speed), at hover in ρ0: the lift
 * and tilt accelerations, and the yaw-rate change over the period. With a motor lag the yaw channel
 * also feels the reaction of spinning the rotors up (J_M·ω̇, see dynamics.ts), which over a 20 ms
 * period outweighs the counter-torque many times for Table 2's J_M; counting it keeps the yaw loop's
 * gain per period what Table 4 tuned it for.
 */
function loopAuthority(model: VehicleModel, controlPeriodS: number): [number, number, number, number] {
  const wh = hoverRotorSpeedRadPerS(model, REFERENCE_DENSITY_KG_PER_M3);
  const dThrust = 2 * model.thrustCoefficient * wh; // N per rad/s, one rotor
  // X frame: four rotors at R/√2; the + frame mixer's √2 makes it the same.
  const arm = (4 * model.airframe.armLengthM) / Math.SQRT2;
  const tau = model.motorTimeConstantS;
  const reached = tau > 0 ? 1 - Math.exp(-controlPeriodS / tau) : 1; // share of a step reached in one period
  const dragImpulse =
    2 * model.torqueCoefficient * wh * (tau > 0 ? controlPeriodS - tau * reached : controlPeriodS);
  const reactionImpulse = tau > 0 ? model.rotorInertiaKgM2 * reached : 0;
  return [
    (4 * dThrust) / model.massKg,
    (arm * dThrust) / model.jx,
    (arm * dThrust) / model.jy,
    (4 * (dragImpulse + reactionImpulse)) / model.jz,
  ];
}

const REFERENCE_PERIOD_S = 0.02;
const REFERENCE_AUTHORITY = loopAuthority(buildVehicleModel(APC_450_AIRFRAME), REFERENCE_PERIOD_S);

/**
 * How much to scale each loop's output on `model` so it keeps the authority per control period that
 * Table 4 gives the Table 2 airframe at a 20 ms period (1 for Table 2 itself).
 */
export function loopScales(model: VehicleModel, controlPeriodS = REFERENCE_PERIOD_S): LoopScales {
  const a = loopAuthority(model, controlPeriodS);
  const ratio = (i: 0 | 1 | 2 | 3): number => REFERENCE_AUTHORITY[i] / a[i];
  return { lift: ratio(0), roll: ratio(1), pitch: ratio(2), yaw: ratio(3) };
}

// The cascade's numbers. Each controller's block (`s`, one Float64Array) holds what is its own: the
// loops' PIDs, its constants and the hover speed and feed-forward it remembers — a control period
// reads one object instead of one per loop and gain. The loops' arguments and outputs (the `…_ARGS`
// layouts of the loop files; one loop's outputs written where the next reads them) are scratch that
// every cascade shares (`work`: an update runs to its end before another starts), so it stays in
// the cache however many drones fly. No number is passed as an argument: V8 boxes (allocates) those
// in calls it does not inline.
const VELOCITY = 0;
const RATES = VELOCITY + VELOCITY_LOOP_SIZE;
const KP_HORIZONTAL = RATES + RATE_LOOP_SIZE;
const KP_VERTICAL = KP_HORIZONTAL + 1;
const MAX_HORIZONTAL_SPEED = KP_HORIZONTAL + 2;
const MAX_VERTICAL_SPEED = KP_HORIZONTAL + 3;
const GRAVITY = KP_HORIZONTAL + 4;
const MAX_ROTOR_SPEED = KP_HORIZONTAL + 5;
const LIFT_SCALE = KP_HORIZONTAL + 6;
const KP_TILT = KP_HORIZONTAL + 7;
const KP_YAW = KP_HORIZONTAL + 8;
const RATE_LIMIT = KP_HORIZONTAL + 9;
const ROLL_SCALE = KP_HORIZONTAL + 10;
const PITCH_SCALE = KP_HORIZONTAL + 11;
const YAW_SCALE = KP_HORIZONTAL + 12;
/** The angle loop's lag 1/K_P, s (see the feed-forward's lead in `update`). */
const LAG_S = KP_HORIZONTAL + 13;
/** The air density the hover speed below is for, kg/m³ (NaN: none yet). */
const HOVER_DENSITY = KP_HORIZONTAL + 14;
const HOVER = KP_HORIZONTAL + 15;
/** The acceleration feed-forward of the last period, east and north, m/s² (for its rate of change). */
const LAST_FEED_FORWARD = KP_HORIZONTAL + 16;
const BLOCK_SIZE = LAST_FEED_FORWARD + 2;
// The shared scratch.
const POSITION_ARGS = 0;
const DESIRED_VELOCITY = POSITION_ARGS + DV_ARGS;
const VELOCITY_ARGS = DESIRED_VELOCITY + 3;
const TILT = VELOCITY_ARGS + VL_ARGS;
const ATTITUDE_ARGS = TILT + 3;
const RATE_ARGS = ATTITUDE_ARGS + DR_ARGS;
const MIX_ARGS_AT = RATE_ARGS + RL_ARGS;
const EULER = MIX_ARGS_AT + MIX_ARGS;
const work = new Float64Array(EULER + 3);

/**
 * The paper's Table 4 cascade as a `Controller` (kinds `paper-table4` and, with other gains,
 * `cascade-tuned`; see the module comment): every control period `update` reads the state (world ENU
 * position m and velocity m/s, attitude body FLU → world ENU, body rates rad/s) and the setpoint, and
 * writes the four rotor speed commands, rad/s. Angles and rates inside the attitude loops are in
 * degrees and deg/s, as Table 4's gains are. Nothing is allocated per period.
 */
export class CascadeController implements Controller {
  private readonly s = new Float64Array(BLOCK_SIZE);
  private readonly frame: FrameLayout;

  constructor(
    private readonly model: VehicleModel,
    gains: CascadeGains = TABLE_4_GAINS,
  ) {
    const s = this.s;
    initVelocityLoop(
      s,
      VELOCITY,
      gains.horizontalVelocity,
      gains.verticalVelocity,
      gains.horizontalVelocityIntegralBandMps,
    );
    initRateLoop(s, RATES, gains.tiltRate, gains.yawRate, model.maxRotorSpeedRadPerS);
    const scales = loopScales(model);
    s[KP_HORIZONTAL] = gains.horizontalPosition.kp;
    s[KP_VERTICAL] = gains.verticalPosition.kp;
    s[MAX_HORIZONTAL_SPEED] = model.airframe.maxHorizontalSpeedMps;
    s[MAX_VERTICAL_SPEED] = model.airframe.maxVerticalSpeedMps;
    s[GRAVITY] = model.gravityMps2;
    s[MAX_ROTOR_SPEED] = model.maxRotorSpeedRadPerS;
    s[LIFT_SCALE] = scales.lift;
    s[KP_TILT] = gains.tiltAngle.kp;
    s[KP_YAW] = gains.yawAngle.kp;
    s[RATE_LIMIT] = rateLimitRadPerS(model.maxRotorSpeedRadPerS);
    s[ROLL_SCALE] = scales.roll;
    s[PITCH_SCALE] = scales.pitch;
    s[YAW_SCALE] = scales.yaw;
    s[LAG_S] = 1 / gains.tiltAngle.kp;
    s[HOVER_DENSITY] = Number.NaN;
    this.frame = model.airframe.frame;
  }

  /** Clears every integrator (the drone left the ground). */
  reset(): void {
    resetVelocityLoop(this.s, VELOCITY);
    resetRateLoop(this.s, RATES);
    this.s[LAST_FEED_FORWARD] = 0;
    this.s[LAST_FEED_FORWARD + 1] = 0;
  }

  /** One control period: writes the four rotor speed commands (rad/s). */
  update(input: ControllerInput, out: ControllerOutput): void {
    const s = this.s;
    const w = work;
    const state = input.state;
    const sp = input.setpoint;
    eulerFromQuaternionInto(state.attitudeWxyz, 0, w, EULER);
    const heading = state.headingUnwrappedRad;
    w[POSITION_ARGS + DV_KP_HORIZONTAL] = s[KP_HORIZONTAL] ?? 0;
    w[POSITION_ARGS + DV_KP_VERTICAL] = s[KP_VERTICAL] ?? 0;
    w[POSITION_ARGS + DV_MAX_HORIZONTAL] = s[MAX_HORIZONTAL_SPEED] ?? 0;
    w[POSITION_ARGS + DV_MAX_VERTICAL] = s[MAX_VERTICAL_SPEED] ?? 0;
    w[POSITION_ARGS + DV_HEADING] = heading;
    desiredVelocityFrom(w, POSITION_ARGS, sp, state.positionWorldM, w, DESIRED_VELOCITY);
    const feedForward = sp.mode === 'position';
    const accel = sp.accelerationFeedForwardWorldMps2;
    const gravity = s[GRAVITY] ?? 0;
    // A vertical acceleration feed-forward a_z asks for thrust m·(g + a_z): the hover speed × √(1 + a_z/g)
    // (thrust ∝ ω², paper eq. 4); 1 × hover exactly when there is none (then skipped: the same bits).
    const climbRatio = (feedForward ? (accel[2] ?? 0) : 0) / gravity;
    const density = input.airDensityKgPerM3;
    if (density !== s[HOVER_DENSITY]) {
      s[HOVER_DENSITY] = density;
      s[HOVER] = hoverRotorSpeedRadPerS(this.model, density);
    }
    const hoverInAir = s[HOVER] ?? 0;
    w[VELOCITY_ARGS + VL_HOVER] =
      climbRatio === 0 ? hoverInAir : hoverInAir * Math.sqrt(Math.max(0, 1 + climbRatio));
    // The acceleration feed-forward passed through the inverse of the angle loop's lag: the angle loop
    // (K_P of Table 4's tilt angle, 1/s) makes the tilt follow its demand as a first-order lag of
    // τ = 1/K_P (0.6 s for Table 4), so demanding a + τ·da/dt makes the tilt — and the acceleration —
    // follow a itself. Zero when there is no feed-forward (the paper's step moves), so those fly as
    // before bit for bit. World ENU, m/s².
    const lagS = s[LAG_S] ?? 0;
    const periodS = input.periodS;
    const east = feedForward ? (accel[0] ?? 0) : 0;
    const lastEast = s[LAST_FEED_FORWARD] ?? 0;
    s[LAST_FEED_FORWARD] = east;
    w[VELOCITY_ARGS + VL_FEED_FORWARD_X] = east + (lagS * (east - lastEast)) / periodS;
    const north = feedForward ? (accel[1] ?? 0) : 0;
    const lastNorth = s[LAST_FEED_FORWARD + 1] ?? 0;
    s[LAST_FEED_FORWARD + 1] = north;
    w[VELOCITY_ARGS + VL_FEED_FORWARD_Y] = north + (lagS * (north - lastNorth)) / periodS;
    w[VELOCITY_ARGS + VL_YAW] = w[EULER + EULER_YAW] ?? 0;
    w[VELOCITY_ARGS + VL_GRAVITY] = gravity;
    w[VELOCITY_ARGS + VL_MAX_ROTOR_SPEED] = s[MAX_ROTOR_SPEED] ?? 0;
    w[VELOCITY_ARGS + VL_LIFT_SCALE] = s[LIFT_SCALE] ?? 0;
    velocityLoop(s, VELOCITY, w, DESIRED_VELOCITY, state.velocityWorldMps, w, VELOCITY_ARGS, w, TILT);
    w[ATTITUDE_ARGS + DR_KP_TILT] = s[KP_TILT] ?? 0;
    w[ATTITUDE_ARGS + DR_KP_YAW] = s[KP_YAW] ?? 0;
    w[ATTITUDE_ARGS + DR_ROLL_DESIRED] = w[TILT + TILT_ROLL] ?? 0;
    w[ATTITUDE_ARGS + DR_PITCH_DESIRED] = w[TILT + TILT_PITCH] ?? 0;
    w[ATTITUDE_ARGS + DR_ROLL] = w[EULER + EULER_ROLL] ?? 0;
    w[ATTITUDE_ARGS + DR_PITCH] = w[EULER + EULER_PITCH] ?? 0;
    w[ATTITUDE_ARGS + DR_YAW_TARGET] = sp.yawRad;
    w[ATTITUDE_ARGS + DR_HEADING] = heading;
    w[ATTITUDE_ARGS + DR_YAW_RATE] = feedForward ? 0 : sp.yawRateRadPerS;
    // The desired rates land where the rate loop reads them, its offsets where the mixer reads them
    // (the layouts line up axis by axis: tests/core/control/layouts.test.ts).
    desiredRatesFrom(w, ATTITUDE_ARGS, w, RATE_ARGS + RL_ROLL);
    w[RATE_ARGS + RL_LIMIT] = s[RATE_LIMIT] ?? 0;
    w[RATE_ARGS + RL_ROLL_SCALE] = s[ROLL_SCALE] ?? 0;
    w[RATE_ARGS + RL_PITCH_SCALE] = s[PITCH_SCALE] ?? 0;
    w[RATE_ARGS + RL_YAW_SCALE] = s[YAW_SCALE] ?? 0;
    rateLoop(s, RATES, w, RATE_ARGS, state.bodyRatesRadPerS, w, MIX_ARGS_AT + MIX_ROLL);
    w[MIX_ARGS_AT + MIX_LIFT] = w[TILT + TILT_LIFT] ?? 0;
    w[MIX_ARGS_AT + MIX_MAX_ROTOR_SPEED] = s[MAX_ROTOR_SPEED] ?? 0;
    mixRotorSpeedsFrom(this.frame, w, MIX_ARGS_AT, out.rotorSpeedsRadPerS);
    out.kind = 'rotorSpeeds';
  }
}
