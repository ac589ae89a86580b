/**
 * A drone's rotor block: what its rotors do over one physics step, held through the RK4 stages
 * (dynamics.ts `rigidStep` reads it). Without a motor lag the speeds are the command and the
 * accelerations zero; with one, the step's exact mean speed and mean acceleration of the first-order
 * lag (integrator.ts), so any time constant is stable. Everything that depends only on the speeds, the
 * air density and the thrust factors is computed once per step (`prepareRotors`), and under the
 * zero-order hold most steps reuse the last result: thrust and counter-torque (paper eqs. 11, 12), the
 * rotor sums in still air (eqs. 4–7) and, with side thrust, the rotor speeds in rpm for Table 1, its
 * rotor-only sums (per column, `columnSums`) and the edgewise-lift gains (§3.2.2).
 */
import { RAD_PER_S_PER_RPM } from '../math/angles.ts';
import { edgewiseLiftGain, MAX_ADVANCE_RATIO, sideThrustColumnPair } from './sideThrust.ts';
import type { VehicleModel } from './model.ts';

const RPM_PER_RAD_PER_S = 1 / RAD_PER_S_PER_RPM;

/** Mean rotor speeds over the step, rad/s (4 entries). */
export const R_SPEED = 0;
/** Mean rotor accelerations over the step, rad/s² (4). */
export const R_ACCELERATION = 4;
/** Thrust in still air, factor·(ρ/ρ0)·K_T·ω², N (paper eq. 11) (4). */
export const R_THRUST = 8;
/** Counter-torque about body z, signed by spin, (ρ/ρ0)·K_Q·ω², N·m (paper eq. 12) (4). */
export const R_TORQUE = 12;
/** 1 / (ω·R_prop), s/m (0 for a stopped rotor), for the advance ratio (4; set only with side thrust). */
export const R_INVERSE_TIP_SPEED = 16;
/** The rotor sums of this step with the side thrust off (layout `FX` … `H` below) (7). */
export const R_SUMS = 20;
/** Rotor speeds in rpm, for Table 1 (4; set only with side thrust). */
export const R_RPM = 27;
/** ρ/ρ0 times the airframe's side-thrust factor, scaling Table 1 (1; set only with side thrust). */
export const R_SIDE_SCALE = R_RPM + 4;
/** What the block was last prepared from: speeds (4), accelerations (4), ρ/ρ0 (1), thrust factors (4). */
export const R_KEY = R_SIDE_SCALE + 1;
/** Rotor speeds at the end of the step, rad/s (4; the integrator writes them into the state). */
export const R_END = R_KEY + 13;
/**
 * The edgewise-lift gains summed over the rotors per (in-plane airspeed)², N·s²/m² (3: Σ g_i, Σ y_i·g_i,
 * −Σ x_i·g_i with g_i = 1.5·scale·thrust_i/(ω_i·R)²), valid while no rotor's advance ratio is capped.
 */
export const R_LIFT_GAIN = R_END + 4;
/** The in-plane airspeed up to which no rotor's advance ratio reaches the cap, m/s (1). */
export const R_LIFT_LIMIT = R_LIFT_GAIN + 3;
/** The Table 1 column whose rotor sums `R_COLUMN_SUMS` holds (NaN: none yet this step) (1). */
export const R_COLUMN = R_LIFT_LIMIT + 1;
/** 1 when the column's sums are exact (no rotor's side thrust clipped at 0 in it), else 0 (1). */
export const R_COLUMN_EXACT = R_COLUMN + 1;
/**
 * Side thrust of column `R_COLUMN` summed over the rotors as a + b·(fraction): Σ a_i, Σ b_i, then the
 * same weighted by each rotor's z, x and y arm (8).
 */
export const R_COLUMN_SUMS = R_COLUMN_EXACT + 1;
/**
 * Side thrust of each rotor at columns `R_COLUMN` and `R_COLUMN` + 1 of Table 1 (0 … 5 m/s), scaled by
 * `R_SIDE_SCALE`, N (4 × 2; `columnSums` writes them, the per-rotor fallback of `rotorSums` reads them).
 */
export const R_SIDE_PAIRS = R_COLUMN_SUMS + 8;
/** Entries per drone in a rotor block buffer. */
export const ROTOR_BLOCK = R_SIDE_PAIRS + 8;

/** Sets `count` drones' rotor blocks in `b` to match no speeds yet (zeros, the key NaN). */
export function initRotorBlocks(b: Float64Array, count: number): void {
  b.fill(0, 0, ROTOR_BLOCK * count);
  for (let d = 0; d < count; d++) b.fill(Number.NaN, d * ROTOR_BLOCK + R_KEY, d * ROTOR_BLOCK + R_END);
}

// Hot-path functions take arrays and indices, not loose floating-point numbers: a call that is not
// inlined passes each such number boxed (a heap allocation), which cost more than the arithmetic.

/**
 * Whether drone `d`'s rotor block at `bo` is prepared for its speeds and accelerations, its ρ/ρ0
 * (`density[d]`) and its thrust factors (`factors[4d …]`): then `prepareRotors` has nothing to do.
 * Small enough to inline, so the step's common case — the rotors held under the zero-order hold —
 * costs no call.
 */
export function rotorsPrepared(
  b: Float64Array,
  bo: number,
  density: Float64Array,
  factors: Float64Array,
  d: number,
): boolean {
  const key = bo + R_KEY;
  const fo = 4 * d;
  return (
    b[bo + R_SPEED] === b[key] &&
    b[bo + R_SPEED + 1] === b[key + 1] &&
    b[bo + R_SPEED + 2] === b[key + 2] &&
    b[bo + R_SPEED + 3] === b[key + 3] &&
    b[bo + R_ACCELERATION] === b[key + 4] &&
    b[bo + R_ACCELERATION + 1] === b[key + 5] &&
    b[bo + R_ACCELERATION + 2] === b[key + 6] &&
    b[bo + R_ACCELERATION + 3] === b[key + 7] &&
    density[d] === b[key + 8] &&
    factors[fo] === b[key + 9] &&
    factors[fo + 1] === b[key + 10] &&
    factors[fo + 2] === b[key + 11] &&
    factors[fo + 3] === b[key + 12]
  );
}

/**
 * Fills the per-step quantities of drone `d`'s rotor block at `bo` from its speeds and accelerations
 * (set by the integrator first), its air's ρ/ρ0 (`density[d]`) and its rotors' thrust factors
 * (`factors[4d … 4d + 3]`, 1 out of ground effect). Returns at once when none of them changed since the
 * last call.
 */
export function prepareRotors(
  b: Float64Array,
  bo: number,
  m: VehicleModel,
  density: Float64Array,
  factors: Float64Array,
  d: number,
): void {
  const key = bo + R_KEY;
  const densityRatio = density[d] ?? 1;
  const fo = 4 * d;
  const sameRotors =
    b[bo + R_SPEED] === b[key] &&
    b[bo + R_SPEED + 1] === b[key + 1] &&
    b[bo + R_SPEED + 2] === b[key + 2] &&
    b[bo + R_SPEED + 3] === b[key + 3] &&
    b[bo + R_ACCELERATION] === b[key + 4] &&
    b[bo + R_ACCELERATION + 1] === b[key + 5] &&
    b[bo + R_ACCELERATION + 2] === b[key + 6] &&
    b[bo + R_ACCELERATION + 3] === b[key + 7] &&
    densityRatio === b[key + 8];
  if (
    sameRotors &&
    factors[fo] === b[key + 9] &&
    factors[fo + 1] === b[key + 10] &&
    factors[fo + 2] === b[key + 11] &&
    factors[fo + 3] === b[key + 12]
  ) {
    return;
  }
  for (let i = 0; i < 4; i++) {
    b[key + i] = b[bo + R_SPEED + i] ?? 0;
    b[key + 4 + i] = b[bo + R_ACCELERATION + i] ?? 0;
    b[key + 9 + i] = factors[fo + i] ?? 1;
  }
  b[key + 8] = densityRatio;
  const scale = densityRatio * m.sideThrustScale;
  for (let i = 0; i < 4; i++) {
    const w = b[bo + R_SPEED + i] ?? 0;
    // The factor multiplies last: at 1 the thrust is (ρ/ρ0)·K_T·ω² to the bit.
    b[bo + R_THRUST + i] = densityRatio * m.thrustCoefficient * w * w * (factors[fo + i] ?? 1);
    // Only the thrust factors changed (ground effect changes them every step near a surface): the rest
    // of the block depends on the speeds and the density alone and stays.
    if (sameRotors) continue;
    b[bo + R_TORQUE + i] = (m.spin[i] ?? 0) * densityRatio * m.torqueCoefficient * w * w;
    // The side thrust's rotor speeds and tip speeds are read only with the side thrust on (the Table 1
    // columns from the speed: `columnSums`, for the column a stage needs).
    if (m.sideThrustScale === 0) continue;
    b[bo + R_RPM + i] = w * RPM_PER_RAD_PER_S;
    const tip = w * m.propellerRadiusM;
    b[bo + R_INVERSE_TIP_SPEED + i] = tip > 1 ? 1 / tip : 0;
  }
  // The sums in still air (all `rigidStep` needs with the side thrust off: no in-plane airspeed).
  rotorSums(b, bo, m, false, NO_WIND_IN_PLANE, b, bo + R_SUMS);
  if (m.sideThrustScale === 0) return;
  // With side thrust: what its stage-dependent terms need, summed over the rotors once per step.
  if (!sameRotors) b[bo + R_COLUMN] = Number.NaN;
  let gain = 0;
  let gainX = 0;
  let gainY = 0;
  let maxInverseTip = 0;
  for (let i = 0; i < 4; i++) {
    const inverseTip = b[bo + R_INVERSE_TIP_SPEED + i] ?? 0;
    // lift_i = T_i·(1 + scale·1.5·μ_i²) = T_i + V²·g_i with μ_i = V/(ω_i·R) below the cap.
    const g = 1.5 * m.sideThrustScale * (b[bo + R_THRUST + i] ?? 0) * inverseTip * inverseTip;
    gain += g;
    gainX += (m.rotorY[i] ?? 0) * g;
    gainY -= (m.rotorX[i] ?? 0) * g;
    if (inverseTip > maxInverseTip) maxInverseTip = inverseTip;
  }
  b[bo + R_LIFT_GAIN] = gain;
  b[bo + R_LIFT_GAIN + 1] = gainX;
  b[bo + R_LIFT_GAIN + 2] = gainY;
  b[bo + R_SIDE_SCALE] = scale;
  b[bo + R_LIFT_LIMIT] = maxInverseTip > 0 ? MAX_ADVANCE_RATIO / maxInverseTip : Number.POSITIVE_INFINITY;
}

/**
 * The side thrust of Table 1 column `column` summed over drone `bo`'s rotors (`R_COLUMN_SUMS`): rotor
 * i gives a_i + (b_i − a_i)·fraction; exact when no rotor's value can go below 0 (then clipped).
 */
export function columnSums(b: Float64Array, bo: number, m: VehicleModel, column: number): void {
  let a = 0;
  let slope = 0;
  let za = 0;
  let zb = 0;
  let xa = 0;
  let xb = 0;
  let ya = 0;
  let yb = 0;
  let exact = 1;
  const scale = b[bo + R_SIDE_SCALE] ?? 0;
  for (let i = 0; i < 4; i++) {
    // Table 1 at this rotor's speed, columns `column` and `column + 1`, scaled (`sideThrustColumnPair`).
    const pair = bo + R_SIDE_PAIRS + 2 * i;
    sideThrustColumnPair(b, bo + R_RPM + i, column, b, pair);
    const low = (b[pair] ?? 0) * scale;
    const high = (b[pair + 1] ?? 0) * scale;
    b[pair] = low;
    b[pair + 1] = high;
    const rise = high - low;
    // The fraction is ≥ 0, so a rotor's value stays ≥ 0 (never clipped) when both of these hold.
    if (!(low >= 0 && rise >= 0)) exact = 0;
    const rx = m.rotorX[i] ?? 0;
    const ry = m.rotorY[i] ?? 0;
    const rz = m.rotorZ[i] ?? 0;
    a += low;
    slope += rise;
    za += rz * low;
    zb += rz * rise;
    xa += rx * low;
    xb += rx * rise;
    ya += ry * low;
    yb += ry * rise;
  }
  const o = bo + R_COLUMN_SUMS;
  b[o] = a;
  b[o + 1] = slope;
  b[o + 2] = za;
  b[o + 3] = zb;
  b[o + 4] = xa;
  b[o + 5] = xb;
  b[o + 6] = ya;
  b[o + 7] = yb;
  b[bo + R_COLUMN] = column;
  b[bo + R_COLUMN_EXACT] = exact;
}

/** Where `rotorSums` writes: force (body FLU, N), moment (body FLU, N·m), Σ J_M·ω_i along body z. */
export const FX = 0;
export const FY = 1;
export const FZ = 2;
export const MX = 3;
export const MY = 4;
export const MZ = 5;
export const H = 6;

/** Where `rigidStep` (dynamics.ts) hands `rotorSums` the in-plane air: speed m/s, direction (x, y), column fraction. */
export const IN_PLANE = 0;
export const UX = 1;
export const UY = 2;
export const FRACTION = 3;
const NO_WIND_IN_PLANE = new Float64Array(4);

/**
 * The rotors' forces and moments about the CoG and their angular momentum (paper eqs. 4–7, 11, 12,
 * Table 1), summed over the rotors into `sums[so + FX … so + H]`; the in-plane air is `plane` (layout
 * `IN_PLANE` … above), its Table 1 column's side thrust per rotor `R_SIDE_PAIRS` (`columnSums` first).
 * With the side thrust off they do not depend on the stage's state, so `prepareRotors` runs this once
 * per step instead of once per stage.
 */
export function rotorSums(
  b: Float64Array,
  bo: number,
  m: VehicleModel,
  sideOn: boolean,
  plane: Float64Array,
  sums: Float64Array,
  so: number,
): void {
  const inPlane = plane[IN_PLANE] ?? 0;
  const ux = plane[UX] ?? 0;
  const uy = plane[UY] ?? 0;
  const columnFraction = plane[FRACTION] ?? 0;
  let fx = 0;
  let fy = 0;
  let fz = 0;
  let mx = 0;
  let my = 0;
  let mz = 0;
  let rotorMomentum = 0; // Σ J_M·ω_i along body z, kg·m²/s
  const jm = m.rotorInertiaKgM2;
  for (let i = 0; i < 4; i++) {
    const w = b[bo + R_SPEED + i] ?? 0;
    const spin = m.spin[i] ?? 0;
    let side = 0;
    let lift = b[bo + R_THRUST + i] ?? 0;
    if (sideOn) {
      const base = bo + R_SIDE_PAIRS + 2 * i;
      const a = b[base] ?? 0;
      const sideRaw = inPlane > 0 ? a + ((b[base + 1] ?? 0) - a) * columnFraction : 0;
      side = sideRaw > 0 ? sideRaw : 0; // Table 1, as sideThrustAt
      lift *= 1 + m.sideThrustScale * edgewiseLiftGain(inPlane * (b[bo + R_INVERSE_TIP_SPEED + i] ?? 0));
    }
    const hx = side * ux;
    const hy = side * uy;
    fx += hx;
    fy += hy;
    fz += lift;
    const rx = m.rotorX[i] ?? 0;
    const ry = m.rotorY[i] ?? 0;
    const rz = m.rotorZ[i] ?? 0;
    // Arm moment R_i × F_i (paper eq. 7).
    mx += ry * lift - rz * hy;
    my += rz * hx - rx * lift;
    mz += rx * hy - ry * hx;
    // Counter-torque (paper eq. 12): clockwise rotors (spin +1) push the body counter-clockwise.
    mz += b[bo + R_TORQUE + i] ?? 0;
    // A clockwise rotor's angular momentum points down (−z).
    rotorMomentum -= spin * jm * w;
    // Spinning a rotor up turns the body the other way (only with a motor lag: otherwise the
    // zero-order hold makes the speed a step, and the reaction an impulse we leave out).
    mz += spin * jm * (b[bo + R_ACCELERATION + i] ?? 0);
  }
  sums[so + FX] = fx;
  sums[so + FY] = fy;
  sums[so + FZ] = fz;
  sums[so + MX] = mx;
  sums[so + MY] = my;
  sums[so + MZ] = mz;
  sums[so + H] = rotorMomentum;
}
