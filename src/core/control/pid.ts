/**
 * The paper's discrete PID (paper eqs. 19–20). Eq. 20 is the incremental (velocity) form
 *   u_k = u_{k−1} + Kp·(e_k − e_{k−1}) + Ki·e_k + Kd·(e_k − 2e_{k−1} + e_{k−2}),
 * which step for step equals the positional form of eq. 19, u_k = Kp·e_k + Ki·Σe + Kd·(e_k − e_{k−1}).
 * Sums and differences per control step, no dt inside: the gains belong to the 20 ms period
 * (docs/control.md).
 *
 * We evaluate it in the positional form because of saturation: clamping the stored output of the
 * velocity form throws away the proportional term's memory, so a loop that saturated on a large error
 * swings to the opposite sign when the error shrinks (measured: a flip's recovery stuck at 47° of
 * roll). Here the output is clamped and the sum only grows while that does not push further into the
 * limit (conditional integration): identical to eq. 20 whenever nothing saturates.
 */

/** Gains of one discrete PID, per control step (no dt inside: they belong to the 20 ms period). */
export interface PidGains {
  readonly kp: number;
  readonly ki: number;
  readonly kd: number;
}

/**
 * Where one PID keeps its numbers in a `Float64Array` block (`PID_SIZE` slots from an offset): the
 * gains, the output limits, the integral band, the error sum and the previous error, and the error in
 * and the output out of `pidStep`. The cascade keeps all its loops in one block (one object to read per
 * control period instead of one per loop), and its numbers pass through the block rather than as
 * arguments and return values, which V8 boxes (allocates) in calls it does not inline.
 */
export const PID_KP = 0;
export const PID_KI = 1;
export const PID_KD = 2;
export const PID_MIN = 3;
export const PID_MAX = 4;
export const PID_BAND = 5;
export const PID_SUM = 6;
export const PID_PREVIOUS = 7;
/** `pidStep`'s input, e = desired − actual. */
export const PID_ERROR = 8;
/** `pidStep`'s output. */
export const PID_OUTPUT = 9;
export const PID_SIZE = 10;

/** Writes a fresh PID into `s` at `o` (layout above): sums cleared. */
export function initPid(
  s: Float64Array,
  o: number,
  gains: PidGains,
  minOutput = -Infinity,
  maxOutput = Infinity,
  integralBand = Infinity,
): void {
  s[o + PID_KP] = gains.kp;
  s[o + PID_KI] = gains.ki;
  s[o + PID_KD] = gains.kd;
  s[o + PID_MIN] = minOutput;
  s[o + PID_MAX] = maxOutput;
  s[o + PID_BAND] = integralBand;
  s[o + PID_SUM] = 0;
  s[o + PID_PREVIOUS] = 0;
  s[o + PID_ERROR] = 0;
  s[o + PID_OUTPUT] = 0;
}

/**
 * One control step of the PID stored in `s` at `o` with the error e = desired − actual at
 * `s[o + PID_ERROR]`; writes the new output to `s[o + PID_OUTPUT]` (positional form with conditional
 * integration and integral separation, module comment).
 */
export function pidStep(s: Float64Array, o: number): void {
  const error = s[o + PID_ERROR] ?? 0;
  const e = Number.isFinite(error) ? error : 0;
  const kp = s[o + PID_KP] ?? 0;
  const ki = s[o + PID_KI] ?? 0;
  const kd = s[o + PID_KD] ?? 0;
  const minOutput = s[o + PID_MIN] ?? -Infinity;
  const maxOutput = s[o + PID_MAX] ?? Infinity;
  const errorSum = s[o + PID_SUM] ?? 0;
  const sum = Math.abs(e) <= (s[o + PID_BAND] ?? Infinity) ? errorSum + e : errorSum;
  const unclamped = kp * e + ki * sum + kd * (e - (s[o + PID_PREVIOUS] ?? 0));
  let u = unclamped;
  if (u > maxOutput) u = maxOutput;
  else if (u < minOutput) u = minOutput;
  // Anti-windup: keep the sum only if the output is not pushed further into its limit by it.
  const winding = (unclamped > maxOutput && e > 0) || (unclamped < minOutput && e < 0);
  if (!winding) s[o + PID_SUM] = Math.abs(sum) > 1e-30 ? sum : 0;
  s[o + PID_PREVIOUS] = Math.abs(e) > 1e-30 ? e : 0; // never subnormal (slow arithmetic)
  s[o + PID_OUTPUT] = u;
}

/** Clears the sums of the PID stored in `s` at `o`. */
export function resetPid(s: Float64Array, o: number): void {
  s[o + PID_SUM] = 0;
  s[o + PID_PREVIOUS] = 0;
}
