/**
 * From the formation frame to the world: a formation is a virtual rigid body with a reference point
 * (world ENU, m) and a heading (rad, counter-clockwise from east about +z). A slot offset (formation
 * frame: x forward along the heading, y left, z up, m) maps to world ENU by a rotation about the
 * vertical by the heading, then a translation by the reference point.
 */

import { wrapPi } from '../math/angles.ts';

/** A writable 3-vector: a `Float64Array`, a `number[]` or a `[number, number, number]`. */
export type Vec3Out = { [index: number]: number };

/** The pose of a formation's reference: position world ENU, m; heading rad, CCW from east. */
export interface ReferencePose {
  x: number;
  y: number;
  z: number;
  headingRad: number;
}

/**
 * World position of a slot: `reference + Rz(heading)·offset`, world ENU, m. Writes `out[0..2]` and
 * returns `out`; allocates nothing. `out` may alias `offset` or `referenceM`.
 *
 * @param referenceM the formation's reference point, world ENU, m.
 * @param headingRad the formation's heading, rad, counter-clockwise from east.
 * @param offset the slot, formation frame (x forward, y left, z up), m.
 * @param out receives the slot's world position, m.
 */
export function slotWorld<T extends Vec3Out>(
  referenceM: ArrayLike<number>,
  headingRad: number,
  offset: ArrayLike<number>,
  out: T,
): T {
  const c = Math.cos(headingRad);
  const s = Math.sin(headingRad);
  const ox = offset[0] ?? 0;
  const oy = offset[1] ?? 0;
  const oz = offset[2] ?? 0;
  const rx = referenceM[0] ?? 0;
  const ry = referenceM[1] ?? 0;
  const rz = referenceM[2] ?? 0;
  out[0] = rx + c * ox - s * oy;
  out[1] = ry + s * ox + c * oy;
  out[2] = rz + oz;
  return out;
}

/**
 * Inverse of {@link slotWorld}: a world ENU point (m) expressed in the formation frame of a reference
 * (x forward, y left, z up, m). Writes and returns `out`; allocates nothing; `out` may alias `pointM`.
 */
export function worldToFormation<T extends Vec3Out>(
  referenceM: ArrayLike<number>,
  headingRad: number,
  pointM: ArrayLike<number>,
  out: T,
): T {
  const c = Math.cos(headingRad);
  const s = Math.sin(headingRad);
  const dx = (pointM[0] ?? 0) - (referenceM[0] ?? 0);
  const dy = (pointM[1] ?? 0) - (referenceM[1] ?? 0);
  const dz = (pointM[2] ?? 0) - (referenceM[2] ?? 0);
  out[0] = c * dx + s * dy;
  out[1] = -s * dx + c * dy;
  out[2] = dz;
  return out;
}

/**
 * Synchronised straight-line motion (CAPT): `start + progress·(goal − start)`, m, any frame. Every
 * member of a reshape uses the same `progress` at the same time. Writes and returns `out`; allocates
 * nothing.
 *
 * @param progress s ∈ [0, 1] (not clamped: the caller owns the timing law).
 */
export function lerpPoint<T extends Vec3Out>(
  start: ArrayLike<number>,
  goal: ArrayLike<number>,
  progress: number,
  out: T,
): T {
  for (let k = 0; k < 3; k++) {
    const a = start[k] ?? 0;
    out[k] = a + progress * ((goal[k] ?? 0) - a);
  }
  return out;
}

/**
 * A reference pose between two others: position linear in `progress`, heading along the shorter turn
 * (a turn of exactly π goes counter-clockwise). `progress` 0 gives `from`, 1 gives `to` (up to rounding;
 * headings modulo 2π: the result is always wrapped to (−π, π]).
 *
 * @param progress s ∈ [0, 1] (not clamped).
 * @param out receives the pose (allocated when omitted); may alias `from` or `to`.
 */
export function interpolatePose(
  from: Readonly<ReferencePose>,
  to: Readonly<ReferencePose>,
  progress: number,
  out: ReferencePose = { x: 0, y: 0, z: 0, headingRad: 0 },
): ReferencePose {
  const turn = wrapPi(to.headingRad - from.headingRad);
  const heading = wrapPi(from.headingRad + progress * turn);
  const x = from.x + progress * (to.x - from.x);
  const y = from.y + progress * (to.y - from.y);
  const z = from.z + progress * (to.z - from.z);
  out.x = x;
  out.y = y;
  out.z = z;
  out.headingRad = heading;
  return out;
}
