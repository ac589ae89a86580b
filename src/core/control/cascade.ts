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
 * loop's numbers in one Float64Array per controller (the loops' `…Into`/`…Loop` functions work on it).
 * Units follow docs/control.md. For airframes other than Table 2 the outputs are rescaled so each loop
 * keeps the bandwidth Table 4 gives the Table 2 airframe (see `loopScales`).
 */
import { EULER_PITCH, EULER_ROLL, EULER_YAW, eulerFromQuaternionInto } from '../math/quaternion.ts';
import { APC_450_AIRFRAME, REFERENCE_DENSITY_KG_PER_M3, type FrameLayout } from '../vehicle/airframe.ts';
import { buildVehicleModel, hoverRotorSpeedRadPerS, type VehicleModel } from '../vehicle/model.ts';
import { desiredRatesInto, RATE_PITCH, RATE_ROLL, RATE_YAW } from './attitudeControl.ts';
import type { Controller, ControllerInput, ControllerOutput } from './controller.ts';
import { TABLE_4_GAINS, type CascadeGains } from './gains.ts';
import { mixRotorSpeeds } from './mixer.ts';
import { desiredVelocityInto } from './positionControl.ts';
import {
  initRateLoop,
  OFFSET_PITCH,
  OFFSET_ROLL,
  OFFSET_YAW,
  RATE_LOOP_SIZE,
  rateLimitRadPerS,
  rateLoop,
  resetRateLoop,
} from './rateControl.ts';
import {
  initVelocityLoop,
  resetVelocityLoop,
  TILT_LIFT,
  TILT_PITCH,
  TILT_ROLL,
  VELOCITY_LOOP_SIZE,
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

// The cascade's block (one Float64Array per controller: the loops' PIDs, the constants it reads every
// period and its scratch, so a control period reads one object instead of one per loop and gain).
const VELOCITY = 0;
const RATES = VELOCITY + VELOCITY_LOOP_SIZE;
const KP_HORIZONTAL = RATES + RATE_LOOP_SIZE;
const KP_VERTICAL = KP_HORIZONTAL + 1;
const KP_TILT = KP_HORIZONTAL + 2;
const KP_YAW = KP_HORIZONTAL + 3;
/** The angle loop's lag 1/K_P, s (`leadCompensated`). */
const LAG_S = KP_HORIZONTAL + 4;
const SCALE_LIFT = KP_HORIZONTAL + 5;
const SCALE_ROLL = KP_HORIZONTAL + 6;
const SCALE_PITCH = KP_HORIZONTAL + 7;
const SCALE_YAW = KP_HORIZONTAL + 8;
const GRAVITY = KP_HORIZONTAL + 9;
const MAX_ROTOR_SPEED = KP_HORIZONTAL + 10;
const MAX_HORIZONTAL_SPEED = KP_HORIZONTAL + 11;
const MAX_VERTICAL_SPEED = KP_HORIZONTAL + 12;
const RATE_LIMIT = KP_HORIZONTAL + 13;
/** The air density the hover speed below is for, kg/m³ (NaN: none yet). */
const HOVER_DENSITY = KP_HORIZONTAL + 14;
const HOVER = KP_HORIZONTAL + 15;
/** The acceleration feed-forward of the last period, east and north, m/s² (for its rate of change). */
const LAST_FEED_FORWARD = KP_HORIZONTAL + 16;
/** Scratch: desired velocity (3), tilt and lift (3), desired rates (3), rotor-speed offsets (3), Euler angles (3). */
const DESIRED_VELOCITY = LAST_FEED_FORWARD + 2;
const TILT = DESIRED_VELOCITY + 3;
const DESIRED_RATES = TILT + 3;
const OFFSETS = DESIRED_RATES + 3;
const EULER = OFFSETS + 3;
const BLOCK_SIZE = EULER + 3;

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
    s[KP_TILT] = gains.tiltAngle.kp;
    s[KP_YAW] = gains.yawAngle.kp;
    s[LAG_S] = 1 / gains.tiltAngle.kp;
    s[SCALE_LIFT] = scales.lift;
    s[SCALE_ROLL] = scales.roll;
    s[SCALE_PITCH] = scales.pitch;
    s[SCALE_YAW] = scales.yaw;
    s[GRAVITY] = model.gravityMps2;
    s[MAX_ROTOR_SPEED] = model.maxRotorSpeedRadPerS;
    s[MAX_HORIZONTAL_SPEED] = model.airframe.maxHorizontalSpeedMps;
    s[MAX_VERTICAL_SPEED] = model.airframe.maxVerticalSpeedMps;
    s[RATE_LIMIT] = rateLimitRadPerS(model.maxRotorSpeedRadPerS);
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

  /**
   * The acceleration feed-forward passed through the inverse of the angle loop's lag: the angle loop
   * (K_P of Table 4's tilt angle, 1/s) makes the tilt follow its demand as a first-order lag of
   * τ = 1/K_P (0.6 s for Table 4), so demanding a + τ·da/dt makes the tilt — and the acceleration —
   * follow a itself. Zero when there is no feed-forward (the paper's step moves), so those fly as
   * before bit for bit. World ENU, m/s²; `axis` 0 east, 1 north.
   */
  private leadCompensated(axis: 0 | 1, accelerationMps2: number, periodS: number): number {
    const s = this.s;
    const last = s[LAST_FEED_FORWARD + axis] ?? 0;
    s[LAST_FEED_FORWARD + axis] = accelerationMps2;
    return accelerationMps2 + ((s[LAG_S] ?? 0) * (accelerationMps2 - last)) / periodS;
  }

  /** One control period: writes the four rotor speed commands (rad/s). */
  update(input: ControllerInput, out: ControllerOutput): void {
    const s = this.s;
    const state = input.state;
    const sp = input.setpoint;
    eulerFromQuaternionInto(state.attitudeWxyz, 0, s, EULER);
    const heading = state.headingUnwrappedRad;
    desiredVelocityInto(
      s[KP_HORIZONTAL] ?? 0,
      s[KP_VERTICAL] ?? 0,
      s[MAX_HORIZONTAL_SPEED] ?? 0,
      s[MAX_VERTICAL_SPEED] ?? 0,
      sp,
      state.positionWorldM,
      heading,
      s,
      DESIRED_VELOCITY,
    );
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
    const hover = climbRatio === 0 ? hoverInAir : hoverInAir * Math.sqrt(Math.max(0, 1 + climbRatio));
    const wMax = s[MAX_ROTOR_SPEED] ?? 0;
    const accelEast = this.leadCompensated(0, feedForward ? (accel[0] ?? 0) : 0, input.periodS);
    const accelNorth = this.leadCompensated(1, feedForward ? (accel[1] ?? 0) : 0, input.periodS);
    velocityLoop(
      s,
      VELOCITY,
      s,
      DESIRED_VELOCITY,
      state.velocityWorldMps,
      accelEast,
      accelNorth,
      s[EULER + EULER_YAW] ?? 0,
      gravity,
      hover,
      wMax,
      s[SCALE_LIFT] ?? 0,
      s,
      TILT,
    );
    desiredRatesInto(
      s[KP_TILT] ?? 0,
      s[KP_YAW] ?? 0,
      s[TILT + TILT_ROLL] ?? 0,
      s[TILT + TILT_PITCH] ?? 0,
      s[EULER + EULER_ROLL] ?? 0,
      s[EULER + EULER_PITCH] ?? 0,
      sp.yawRad,
      heading,
      feedForward ? 0 : sp.yawRateRadPerS,
      s,
      DESIRED_RATES,
    );
    rateLoop(
      s,
      RATES,
      s[RATE_LIMIT] ?? 0,
      s[DESIRED_RATES + RATE_ROLL] ?? 0,
      s[DESIRED_RATES + RATE_PITCH] ?? 0,
      s[DESIRED_RATES + RATE_YAW] ?? 0,
      state.bodyRatesRadPerS,
      s[SCALE_ROLL] ?? 0,
      s[SCALE_PITCH] ?? 0,
      s[SCALE_YAW] ?? 0,
      s,
      OFFSETS,
    );
    mixRotorSpeeds(
      this.frame,
      s[TILT + TILT_LIFT] ?? 0,
      s[OFFSETS + OFFSET_ROLL] ?? 0,
      s[OFFSETS + OFFSET_PITCH] ?? 0,
      s[OFFSETS + OFFSET_YAW] ?? 0,
      wMax,
      out.rotorSpeedsRadPerS,
    );
    out.kind = 'rotorSpeeds';
  }
}
