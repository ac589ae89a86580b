/**
 * Attitude as a unit quaternion (w, x, y, z) rotating body FLU vectors into world ENU.
 * Euler angles are derived (ZYX yaw-pitch-roll, REP-103): yaw counter-clockwise from east, pitch
 * positive nose down, roll positive right side down. The paper's eqs. 2–3 are the same kinematics in
 * Unity's left-handed y-up frame (tests/core/math/quaternion.test.ts checks the agreement).
 */
import { quat } from 'gl-matrix';

/**
 * ZYX Euler angles (REP-103), rad: yaw about world z (counter-clockwise from east), then pitch about
 * the new y (positive nose down), then roll about body x (positive right side down).
 */
export interface EulerZyx {
  roll: number;
  pitch: number;
  yaw: number;
}

/** Where `eulerFromQuaternionInto` writes roll, pitch and yaw, rad. */
export const EULER_ROLL = 0;
export const EULER_PITCH = 1;
export const EULER_YAW = 2;

const _euler = new Float64Array(3);

/**
 * ZYX Euler angles (rad, see EulerZyx) of the attitude quaternion (w, x, y, z), body FLU → world ENU,
 * stored at `offset` of `q` (a state vector with `QW`, or a quaternion at 0). Writes and returns `out`
 * (through `eulerFromQuaternionInto`: the same bits).
 */
export function eulerFromQuaternion(q: ArrayLike<number>, offset: number, out: EulerZyx): EulerZyx {
  eulerFromQuaternionInto(q, offset, _euler, 0);
  out.roll = _euler[EULER_ROLL] ?? 0;
  out.pitch = _euler[EULER_PITCH] ?? 0;
  out.yaw = _euler[EULER_YAW] ?? 0;
  return out;
}

/**
 * The ZYX Euler angles of `eulerFromQuaternion` writing roll, pitch and yaw (rad) at
 * `out[o + EULER_ROLL]`, `[o + EULER_PITCH]`, `[o + EULER_YAW]`.
 */
export function eulerFromQuaternionInto(
  q: ArrayLike<number>,
  offset: number,
  out: Float64Array,
  o: number,
): void {
  const w = q[offset] ?? 1;
  const x = q[offset + 1] ?? 0;
  const y = q[offset + 2] ?? 0;
  const z = q[offset + 3] ?? 0;
  const sinPitch = 2 * (w * y - x * z);
  out[o + EULER_ROLL] = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  out[o + EULER_PITCH] = Math.asin(sinPitch > 1 ? 1 : sinPitch < -1 ? -1 : sinPitch);
  out[o + EULER_YAW] = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

/**
 * The yaw of `eulerFromQuaternionInto` alone (the same expression, the same bits), rad: its own copy
 * of the expression, so the heading costs one atan2, not three.
 */
export function yawFromQuaternion(q: ArrayLike<number>, offset: number): number {
  const w = q[offset] ?? 1;
  const x = q[offset + 1] ?? 0;
  const y = q[offset + 2] ?? 0;
  const z = q[offset + 3] ?? 0;
  return Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

const _glQuat = new Float64Array(4);

/**
 * Writes the quaternion of ZYX Euler angles (rad) at `offset` of `out` as (w, x, y, z).
 * gl-matrix composes in the paper's yaw-pitch-roll order and stores (x, y, z, w).
 */
export function quaternionFromEuler(
  rollRad: number,
  pitchRad: number,
  yawRad: number,
  out: Float64Array,
  offset: number,
): void {
  const deg = 180 / Math.PI;
  quat.fromEuler(_glQuat, rollRad * deg, pitchRad * deg, yawRad * deg, 'zyx');
  out[offset] = _glQuat[3] ?? 1;
  out[offset + 1] = _glQuat[0] ?? 0;
  out[offset + 2] = _glQuat[1] ?? 0;
  out[offset + 3] = _glQuat[2] ?? 0;
}
