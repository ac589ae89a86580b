/**
 * The control distributor (paper §3.3.7, eqs. 29–32), written in our FLU frame: roll positive right
 * side down, pitch positive nose down, yaw positive counter-clockwise. The paper's signs become, for
 * the X frame (1 front-right, 2 rear-right, 3 rear-left, 4 front-left; 1 and 3 clockwise):
 *   ω1 = f − τr − τp + τy,  ω2 = f − τr + τp − τy,  ω3 = f + τr + τp + τy,  ω4 = f + τr − τp − τy
 * (the paper's τx is our pitch, its τz our −roll, its τy our −yaw). For the + frame (1 front, 2 right,
 * 3 rear, 4 left) two rotors carry each tilt axis on a full arm, so the tilt terms are scaled by √2
 * to give the same moment per unit command as the X frame.
 *
 * The inputs are rotor speeds, rad/s: the collective `liftRadPerS` and per-axis offsets (what the
 * paper calls torque commands) added to and taken from the rotors that turn the body about that axis.
 *
 * Saturation keeps attitude authority: if a rotor would pass ω_max (or 0) the collective is shifted
 * first; only what still does not fit is clipped.
 */
import type { FrameLayout } from '../vehicle/airframe.ts';

/**
 * The four rotor speed commands of a collective and three attitude commands (paper eqs. 29–32, signs
 * as in the module comment). The paper calls the attitude commands torques τ; in its eqs. 29–32, and
 * here, they are offsets of rotor speed, rad/s, that make those torques.
 *
 * @param frame X or + layout (rotor numbering in the module comment)
 * @param lift the collective rotor speed f, rad/s
 * @param rollTorque roll command τr (positive: right side down), rad/s of rotor speed
 * @param pitchTorque pitch command τp (positive: nose down), rad/s of rotor speed
 * @param yawTorque yaw command τy (positive: counter-clockwise from above), rad/s of rotor speed
 * @param maxRotorSpeed ω_max, rad/s; results stay in [0, ω_max] (the collective moves first)
 * @param out receives ω1…ω4, rad/s
 */
export function mixRotorSpeeds(
  frame: FrameLayout,
  liftRadPerS: number,
  rollOffsetRadPerS: number,
  pitchOffsetRadPerS: number,
  yawOffsetRadPerS: number,
  maxRotorSpeedRadPerS: number,
  out: Float64Array,
): void {
  const args = scratch;
  args[MIX_LIFT] = liftRadPerS;
  args[MIX_ROLL] = rollOffsetRadPerS;
  args[MIX_PITCH] = pitchOffsetRadPerS;
  args[MIX_YAW] = yawOffsetRadPerS;
  args[MIX_MAX_ROTOR_SPEED] = maxRotorSpeedRadPerS;
  mixRotorSpeedsFrom(frame, args, 0, out);
}

/** Where `mixRotorSpeedsFrom` reads its numbers in `args` (rad/s; as `mixRotorSpeeds`'s arguments). */
export const MIX_LIFT = 0;
export const MIX_ROLL = 1;
export const MIX_PITCH = 2;
export const MIX_YAW = 3;
export const MIX_MAX_ROTOR_SPEED = 4;
export const MIX_ARGS = 5;
const scratch = new Float64Array(MIX_ARGS);

/** `mixRotorSpeeds` with its numbers at `args[a + MIX_…]` (no boxed arguments). */
export function mixRotorSpeedsFrom(
  frame: FrameLayout,
  args: Float64Array,
  a: number,
  out: Float64Array,
): void {
  const liftRadPerS = args[a + MIX_LIFT] ?? 0;
  const rollOffsetRadPerS = args[a + MIX_ROLL] ?? 0;
  const pitchOffsetRadPerS = args[a + MIX_PITCH] ?? 0;
  const yawOffsetRadPerS = args[a + MIX_YAW] ?? 0;
  const maxRotorSpeedRadPerS = args[a + MIX_MAX_ROTOR_SPEED] ?? 0;
  let w1: number;
  let w2: number;
  let w3: number;
  let w4: number;
  if (frame === 'x') {
    w1 = liftRadPerS - rollOffsetRadPerS - pitchOffsetRadPerS + yawOffsetRadPerS;
    w2 = liftRadPerS - rollOffsetRadPerS + pitchOffsetRadPerS - yawOffsetRadPerS;
    w3 = liftRadPerS + rollOffsetRadPerS + pitchOffsetRadPerS + yawOffsetRadPerS;
    w4 = liftRadPerS + rollOffsetRadPerS - pitchOffsetRadPerS - yawOffsetRadPerS;
  } else {
    const r = Math.SQRT2 * rollOffsetRadPerS;
    const p = Math.SQRT2 * pitchOffsetRadPerS;
    w1 = liftRadPerS - p + yawOffsetRadPerS;
    w2 = liftRadPerS - r - yawOffsetRadPerS;
    w3 = liftRadPerS + p + yawOffsetRadPerS;
    w4 = liftRadPerS + r - yawOffsetRadPerS;
  }
  const high = Math.max(w1, w2, w3, w4);
  const low = Math.min(w1, w2, w3, w4);
  let shift = 0;
  if (high > maxRotorSpeedRadPerS && low > 0) shift = -Math.min(high - maxRotorSpeedRadPerS, low);
  else if (low < 0 && high < maxRotorSpeedRadPerS) shift = Math.min(-low, maxRotorSpeedRadPerS - high);
  out[0] = clampRotor(w1 + shift, maxRotorSpeedRadPerS);
  out[1] = clampRotor(w2 + shift, maxRotorSpeedRadPerS);
  out[2] = clampRotor(w3 + shift, maxRotorSpeedRadPerS);
  out[3] = clampRotor(w4 + shift, maxRotorSpeedRadPerS);
}

function clampRotor(w: number, max: number): number {
  return w > max ? max : w > 0 ? w : 0;
}
