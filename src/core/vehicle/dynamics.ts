/**
 * Newton–Euler rigid-body dynamics of a quadrotor (paper §3.2) and its RK4 step, on typed arrays,
 * allocating nothing. The fleet's step (integrator.ts) calls `rigidStep` on strided buffers that hold
 * every drone (a drone's state at `so`, its rotor block at `bo`: rotorBlock.ts); `derivativeAt` is
 * its derivative alone.
 *
 * Forces (world ENU): rotor thrust along body z (paper eqs. 4, 11), rotor side thrust and edgewise extra
 * lift in wind (§3.2.2, Table 1), linear drag relative to the air (eqs. 10, 13), gravity (eq. 8);
 * together the paper's eqs. 14–16. Moments (body FLU, about the CoG): arm moments of every rotor force
 * (eq. 7), counter-torques (eqs. 5, 12), the gyroscopic moment of each spinning rotor (eq. 6), the drag
 * acting at the geometric centre, and — through the CoG offset of the arms — the paper's eq. 9 (the
 * paper writes d × G about the geometric centre; taken about the CoG the same offset shifts every
 * lever arm instead, which balances identically in hover and is the right rigid-body form in flight).
 */
import type { VehicleModel } from './model.ts';
import {
  columnSums,
  FRACTION,
  FX,
  FY,
  FZ,
  H,
  IN_PLANE,
  MX,
  MY,
  MZ,
  R_COLUMN,
  R_COLUMN_EXACT,
  R_COLUMN_SUMS,
  R_LIFT_GAIN,
  R_LIFT_LIMIT,
  R_SUMS,
  rotorSums,
  UX,
  UY,
} from './rotorBlock.ts';
import { sideThrustColumn } from './sideThrust.ts';
import { QW, QX, QY, QZ, VX, VY, VZ, WX, WY, WZ } from './state.ts';

const _plane = new Float64Array(4);
const _sums = new Float64Array(7);

/** Magnitudes below this are physically zero in every state entry (m, m/s, rad/s, quaternion). */
const TINY = 1e-30;

/** Where `rigidStep` reads the step: dt, dt/2, dt/6, s (set once per fleet step by the integrator). */
export const STEP_DT = 0;
export const STEP_HALF = 1;
export const STEP_SIXTH = 2;

/**
 * d(state)/dt of one drone (paper eqs. 4–16, see the module comment), written into `out[0 … ROTOR0 − 1]` (state.ts)
 * (the rigid part: position, velocity, quaternion, body rates; the rotor speeds are the integrator's).
 * The same arithmetic as one stage of `rigidStep`, which the integrator runs.
 *
 * @param s holds the state at `so` (layout in state.ts): world ENU position m and velocity m/s,
 *   quaternion body FLU → world ENU, body rates rad/s
 * @param b holds the drone's rotor block at `bo`, prepared for this step (`prepareRotors`)
 * @param m the vehicle model
 * @param air the air velocity at each drone, world ENU, m/s (drone `d` at `3d`)
 * @param density ρ/ρ0 at each drone
 * @param gravity the acceleration of gravity at each drone, m/s² (paper eq. 8)
 * @param d the drone's index in `air`, `density` and `gravity`
 * @param out receives d(state)/dt: m/s, m/s², 1/s, rad/s²
 */
export function derivativeAt(
  s: Float64Array,
  so: number,
  b: Float64Array,
  bo: number,
  m: VehicleModel,
  air: Float64Array,
  density: Float64Array,
  gravity: Float64Array,
  d: number,
  out: Float64Array,
): void {
  rigidStep(s, so, b, bo, m, air, density, gravity, d, NO_STEP, 1, out);
}

const NO_STEP = new Float64Array(3);

/**
 * One classical RK4 step of drone `d`'s rigid-body state at `s[so …]`, in place (`stages` 4; the step
 * in `step`: `STEP_DT` …), or with `stages` 1 only d(state)/dt into `out` (`derivativeAt`). The inputs
 * are held over the step (zero-order hold): the rotor block, the air, ρ/ρ0 and gravity. Each stage's
 * derivative is evaluated on locals and folded into the RK4 sums at once, so the step keeps no stage
 * vectors: the same operations in the same order as k1…k4 on arrays, so the same bits. Values that
 * decay below 1e-30 are flushed to 0 (subnormal arithmetic is many times slower on common CPUs), then
 * the quaternion is renormalised.
 */
export function rigidStep(
  s: Float64Array,
  so: number,
  b: Float64Array,
  bo: number,
  m: VehicleModel,
  air: Float64Array,
  density: Float64Array,
  gravity: Float64Array,
  d: number,
  step: Float64Array,
  stages: number,
  out: Float64Array,
): void {
  const densityRatio = density[d] ?? 1;
  const windX = air[3 * d] ?? 0;
  const windY = air[3 * d + 1] ?? 0;
  const windZ = air[3 * d + 2] ?? 0;
  const g = gravity[d] ?? 0;
  // The rotor sums in still air are the step's (`prepareRotors`): with the side thrust off (scale 0:
  // no H-force, thrust × (1 + 0·gain) = thrust) they are the answer.
  const at = bo + R_SUMS;
  const stillFx = b[at + FX] ?? 0;
  const stillFy = b[at + FY] ?? 0;
  const stillFz = b[at + FZ] ?? 0;
  const stillMx = b[at + MX] ?? 0;
  const stillMy = b[at + MY] ?? 0;
  const stillMz = b[at + MZ] ?? 0;
  const rotorMomentum = b[at + H] ?? 0;
  const sideOn = m.sideThrustScale !== 0;
  const dragK = densityRatio * m.dragCoefficient;
  const centreX = m.centreX;
  const centreY = m.centreY;
  const centreZ = m.centreZ;
  // Without a CoG offset the drag has no moment, and without side thrust the body-frame air is unused
  // (then only the zeros those terms would add are skipped: the same values).
  const offCentre = centreX !== 0 || centreY !== 0 || centreZ !== 0;
  const bodyAir = sideOn || offCentre;
  const invMass = 1 / m.massKg;
  const jx = m.jx;
  const jy = m.jy;
  const jz = m.jz;
  const jzy = jz - jy;
  const jxz = jx - jz;
  const jyx = jy - jx;
  // With side thrust: the step's edgewise-lift gains, and the Table 1 column whose rotor sums are in
  // the locals below (`columnSums`; NaN: none yet).
  const liftLimit = sideOn ? (b[bo + R_LIFT_LIMIT] ?? 0) : 0;
  const liftGain = sideOn ? (b[bo + R_LIFT_GAIN] ?? 0) : 0;
  const liftGainX = sideOn ? (b[bo + R_LIFT_GAIN + 1] ?? 0) : 0;
  const liftGainY = sideOn ? (b[bo + R_LIFT_GAIN + 2] ?? 0) : 0;
  let sumsColumn = Number.NaN;
  let sumsExact = false;
  let sideA = 0;
  let sideB = 0;
  let sideZA = 0;
  let sideZB = 0;
  let sideXA = 0;
  let sideXB = 0;
  let sideYA = 0;
  let sideYB = 0;
  const dt = step[STEP_DT] ?? 0;
  const half = step[STEP_HALF] ?? 0;
  const sixth = step[STEP_SIXTH] ?? 0;

  // The state at the step's start, and the stage's (k1's stage is the start).
  const vx0 = s[so + VX] ?? 0;
  const vy0 = s[so + VY] ?? 0;
  const vz0 = s[so + VZ] ?? 0;
  const qw0 = s[so + QW] ?? 1;
  const qx0 = s[so + QX] ?? 0;
  const qy0 = s[so + QY] ?? 0;
  const qz0 = s[so + QZ] ?? 0;
  const p0 = s[so + WX] ?? 0;
  const q0 = s[so + WY] ?? 0;
  const r0 = s[so + WZ] ?? 0;
  let vx = vx0;
  let vy = vy0;
  let vz = vz0;
  let qw = qw0;
  let qx = qx0;
  let qy = qy0;
  let qz = qz0;
  let p = p0;
  let q = q0;
  let r = r0;
  // k1 + 2·k2 + 2·k3 so far, per state entry (position's derivative is the stage's velocity).
  let sumPx = 0;
  let sumPy = 0;
  let sumPz = 0;
  let sumVx = 0;
  let sumVy = 0;
  let sumVz = 0;
  let sumQw = 0;
  let sumQx = 0;
  let sumQy = 0;
  let sumQz = 0;
  let sumP = 0;
  let sumQ = 0;
  let sumR = 0;

  for (let k = 0; k < stages; k++) {
    // Body → world rotation matrix of the unit quaternion (the paper's eq. 3 in ENU/FLU).
    const r00 = 1 - 2 * (qy * qy + qz * qz);
    const r01 = 2 * (qx * qy - qw * qz);
    const r02 = 2 * (qx * qz + qw * qy);
    const r10 = 2 * (qx * qy + qw * qz);
    const r11 = 1 - 2 * (qx * qx + qz * qz);
    const r12 = 2 * (qy * qz - qw * qx);
    const r20 = 2 * (qx * qz - qw * qy);
    const r21 = 2 * (qy * qz + qw * qx);
    const r22 = 1 - 2 * (qx * qx + qy * qy);

    // Velocity of the air relative to the drone, world and body.
    const ax = windX - vx;
    const ay = windY - vy;
    const az = windZ - vz;
    const abx = bodyAir ? r00 * ax + r10 * ay + r20 * az : 0;
    const aby = bodyAir ? r01 * ax + r11 * ay + r21 * az : 0;

    let fx = stillFx;
    let fy = stillFy;
    let fz = stillFz;
    let mx = stillMx;
    let my = stillMy;
    let mz = stillMz;
    if (sideOn) {
      // Side thrust and edgewise lift depend on this stage's in-plane airspeed (Table 1, §3.2.2).
      const inPlane = Math.sqrt(abx * abx + aby * aby);
      const ux = inPlane > 1e-9 ? abx / inPlane : 0;
      const uy = inPlane > 1e-9 ? aby / inPlane : 0;
      // Every rotor sees the same in-plane airspeed: find its place among Table 1's columns once.
      const column = sideThrustColumn(inPlane);
      const fraction = inPlane - column;
      if (column !== sumsColumn) {
        if (b[bo + R_COLUMN] !== column) columnSums(b, bo, m, column);
        const o = bo + R_COLUMN_SUMS;
        sumsColumn = column;
        sumsExact = b[bo + R_COLUMN_EXACT] === 1;
        sideA = b[o] ?? 0;
        sideB = b[o + 1] ?? 0;
        sideZA = b[o + 2] ?? 0;
        sideZB = b[o + 3] ?? 0;
        sideXA = b[o + 4] ?? 0;
        sideXB = b[o + 5] ?? 0;
        sideYA = b[o + 6] ?? 0;
        sideYB = b[o + 7] ?? 0;
      }
      if (inPlane <= liftLimit && sumsExact) {
        // The rotor-only parts summed once per step (`prepareRotors`, `columnSums`): per stage, a few
        // products instead of each rotor's interpolation and gain (the same sums, in another order).
        const side = sideA + sideB * fraction;
        const sideZ = sideZA + sideZB * fraction;
        const sideX = sideXA + sideXB * fraction;
        const sideY = sideYA + sideYB * fraction;
        const v2 = inPlane * inPlane;
        fx = side * ux;
        fy = side * uy;
        fz += v2 * liftGain;
        // Arm moments R_i × F_i of the side forces and the extra lift (paper eq. 7).
        mx += v2 * liftGainX - sideZ * uy;
        my += v2 * liftGainY + sideZ * ux;
        mz += sideX * uy - sideY * ux;
      } else {
        // Past the advance-ratio cap (tens of m/s) or a clipped rotor: each rotor on its own.
        const plane = _plane;
        plane[IN_PLANE] = inPlane;
        plane[UX] = ux;
        plane[UY] = uy;
        plane[FRACTION] = fraction;
        const sums = _sums;
        rotorSums(b, bo, m, true, plane, sums, 0);
        fx = sums[FX] ?? 0;
        fy = sums[FY] ?? 0;
        fz = sums[FZ] ?? 0;
        mx = sums[MX] ?? 0;
        my = sums[MY] ?? 0;
        mz = sums[MZ] ?? 0;
      }
    }
    // Gyroscopic moment of the rotors, −Ω × h (paper eq. 6).
    mx -= q * rotorMomentum;
    my += p * rotorMomentum;

    if (offCentre) {
      // Body drag at the geometric centre (paper eq. 13), body frame: its moment about the CoG.
      const abz = r02 * ax + r12 * ay + r22 * az;
      const dbx = dragK * abx;
      const dby = dragK * aby;
      const dbz = dragK * abz;
      mx += centreY * dbz - centreZ * dby;
      my += centreZ * dbx - centreX * dbz;
      mz += centreX * dby - centreY * dbx;
    }

    // Translational acceleration, world (paper eqs. 14–16); without side thrust the rotor force is
    // along body z only (fx = fy = 0).
    const tx = sideOn ? r00 * fx + r01 * fy + r02 * fz : r02 * fz;
    const ty = sideOn ? r10 * fx + r11 * fy + r12 * fz : r12 * fz;
    const tz = sideOn ? r20 * fx + r21 * fy + r22 * fz : r22 * fz;
    const dvx = (tx + dragK * ax) * invMass;
    const dvy = (ty + dragK * ay) * invMass;
    const dvz = (tz + dragK * az) * invMass - g;

    // Quaternion kinematics q̇ = ½·q ⊗ (0, Ω) (the paper's eq. 2 without its singularity).
    const dqw = -0.5 * (qx * p + qy * q + qz * r);
    const dqx = 0.5 * (qw * p + qy * r - qz * q);
    const dqy = 0.5 * (qw * q + qz * p - qx * r);
    const dqz = 0.5 * (qw * r + qx * q - qy * p);

    // Euler's rotation equations, principal axes.
    const dp = (mx - jzy * q * r) / jx;
    const dq = (my - jxz * r * p) / jy;
    const dr = (mz - jyx * p * q) / jz;

    if (stages === 1) {
      out[0] = vx;
      out[1] = vy;
      out[2] = vz;
      out[VX] = dvx;
      out[VY] = dvy;
      out[VZ] = dvz;
      out[QW] = dqw;
      out[QX] = dqx;
      out[QY] = dqy;
      out[QZ] = dqz;
      out[WX] = dp;
      out[WY] = dq;
      out[WZ] = dr;
      return;
    }
    if (k === 3) {
      // state + dt/6·(k1 + 2·k2 + 2·k3 + k4), each entry flushed.
      s[so] = flush((s[so] ?? 0) + sixth * (sumPx + vx));
      s[so + 1] = flush((s[so + 1] ?? 0) + sixth * (sumPy + vy));
      s[so + 2] = flush((s[so + 2] ?? 0) + sixth * (sumPz + vz));
      s[so + VX] = flush(vx0 + sixth * (sumVx + dvx));
      s[so + VY] = flush(vy0 + sixth * (sumVy + dvy));
      s[so + VZ] = flush(vz0 + sixth * (sumVz + dvz));
      const w = flush(qw0 + sixth * (sumQw + dqw));
      const x = flush(qx0 + sixth * (sumQx + dqx));
      const y = flush(qy0 + sixth * (sumQy + dqy));
      const z = flush(qz0 + sixth * (sumQz + dqz));
      s[so + WX] = flush(p0 + sixth * (sumP + dp));
      s[so + WY] = flush(q0 + sixth * (sumQ + dq));
      s[so + WZ] = flush(r0 + sixth * (sumR + dr));
      const norm = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
      s[so + QW] = w * norm;
      s[so + QX] = x * norm;
      s[so + QY] = y * norm;
      s[so + QZ] = z * norm;
      return;
    }
    if (k === 0) {
      sumPx = vx;
      sumPy = vy;
      sumPz = vz;
      sumVx = dvx;
      sumVy = dvy;
      sumVz = dvz;
      sumQw = dqw;
      sumQx = dqx;
      sumQy = dqy;
      sumQz = dqz;
      sumP = dp;
      sumQ = dq;
      sumR = dr;
    } else {
      sumPx += 2 * vx;
      sumPy += 2 * vy;
      sumPz += 2 * vz;
      sumVx += 2 * dvx;
      sumVy += 2 * dvy;
      sumVz += 2 * dvz;
      sumQw += 2 * dqw;
      sumQx += 2 * dqx;
      sumQy += 2 * dqy;
      sumQz += 2 * dqz;
      sumP += 2 * dp;
      sumQ += 2 * dq;
      sumR += 2 * dr;
    }
    // The next stage's state: start + dt/2·k1, start + dt/2·k2, start + dt·k3.
    const c = k === 2 ? dt : half;
    vx = vx0 + c * dvx;
    vy = vy0 + c * dvy;
    vz = vz0 + c * dvz;
    qw = qw0 + c * dqw;
    qx = qx0 + c * dqx;
    qy = qy0 + c * dqy;
    qz = qz0 + c * dqz;
    p = p0 + c * dp;
    q = q0 + c * dq;
    r = r0 + c * dr;
  }
}

/** 0 for what is physically zero (`TINY`), before it becomes subnormal; else `x`. */
function flush(x: number): number {
  return x > TINY || x < -TINY ? x : 0;
}
