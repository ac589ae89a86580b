/**
 * Exact geometry of one obstacle (world ENU, m): top height, footprint membership, Euclidean distance
 * from a point to the solid and the axis-aligned footprint bounds. Pure; the per-query functions
 * allocate nothing and return numbers.
 *
 * The `box*` / `cylinder*` primitives take the obstacle as plain numbers (with the box's yaw given as
 * its precomputed cosine and sine) so that {@link ObstacleIndex} can run the very same arithmetic on
 * flat typed arrays: the index and these functions therefore agree bit for bit.
 */
import type { Obstacle } from './types.ts';

/**
 * Vertical tolerance, m, for "at or above the top": a drone centre within 1 cm below an obstacle's top
 * (with its horizontal position inside the footprint) still counts as resting on that top, so the
 * numerical sag of a resting drone is neither a fall-through nor a side contact.
 */
export const SUPPORT_TOLERANCE_M = 0.01;

/** Height of an obstacle's top above the ground plane's zero, world z, m. */
export function obstacleTopM(o: Obstacle): number {
  return o.baseCentreM[2] + (o.kind === 'box' ? o.sizeM[2] : o.heightM);
}

/**
 * Whether the horizontal point (x, y), world ENU m, lies inside the box footprint grown by `marginM`
 * on every side (a rectangle, edges included). The point is rotated by −yaw into the box frame:
 * `cosYaw`, `sinYaw` are `Math.cos(yawRad)`, `Math.sin(yawRad)`; `halfX`, `halfY` half extents, m.
 */
export function boxFootprintContains(
  cx: number,
  cy: number,
  halfX: number,
  halfY: number,
  cosYaw: number,
  sinYaw: number,
  x: number,
  y: number,
  marginM: number,
): boolean {
  const dx = x - cx;
  const dy = y - cy;
  const lx = cosYaw * dx + sinYaw * dy;
  const ly = cosYaw * dy - sinYaw * dx;
  return Math.abs(lx) <= halfX + marginM && Math.abs(ly) <= halfY + marginM;
}

/** Whether (x, y), m, lies inside the disc of radius `radiusM + marginM` about (cx, cy), edge included. */
export function cylinderFootprintContains(
  cx: number,
  cy: number,
  radiusM: number,
  x: number,
  y: number,
  marginM: number,
): boolean {
  const dx = x - cx;
  const dy = y - cy;
  const r = radiusM + marginM;
  return r >= 0 && dx * dx + dy * dy <= r * r;
}

/** Distance, m, from height z to the vertical interval [baseZ, topZ]; 0 inside it. */
function verticalGap(z: number, baseZ: number, topZ: number): number {
  if (z < baseZ) return baseZ - z;
  if (z > topZ) return z - topZ;
  return 0;
}

/**
 * Euclidean distance, m, from the point (x, y, z) to a (possibly yawed) solid box; 0 inside or on it.
 * Box given by its base centre (cx, cy, baseZ), top height `topZ`, half extents and yaw cosine/sine.
 */
export function boxDistanceM(
  cx: number,
  cy: number,
  baseZ: number,
  topZ: number,
  halfX: number,
  halfY: number,
  cosYaw: number,
  sinYaw: number,
  x: number,
  y: number,
  z: number,
): number {
  const dx = x - cx;
  const dy = y - cy;
  const ex = Math.max(Math.abs(cosYaw * dx + sinYaw * dy) - halfX, 0);
  const ey = Math.max(Math.abs(cosYaw * dy - sinYaw * dx) - halfY, 0);
  const ez = verticalGap(z, baseZ, topZ);
  return Math.sqrt(ex * ex + ey * ey + ez * ez);
}

/** Euclidean distance, m, from (x, y, z) to a solid vertical cylinder; 0 inside or on it. */
export function cylinderDistanceM(
  cx: number,
  cy: number,
  baseZ: number,
  topZ: number,
  radiusM: number,
  x: number,
  y: number,
  z: number,
): number {
  const dx = x - cx;
  const dy = y - cy;
  const er = Math.max(Math.sqrt(dx * dx + dy * dy) - radiusM, 0);
  const ez = verticalGap(z, baseZ, topZ);
  return Math.sqrt(er * er + ez * ez);
}

/**
 * Whether the horizontal point (x, y), world ENU m, is inside the obstacle's footprint grown by
 * `marginM` (edges included). A box grows into a larger rectangle (its own axes, yaw respected: the
 * point is rotated into the box frame), a cylinder into a larger disc. `marginM = 0`: the footprint.
 */
export function footprintContains(o: Obstacle, x: number, y: number, marginM: number): boolean {
  const [cx, cy] = o.baseCentreM;
  if (o.kind === 'cylinder') return cylinderFootprintContains(cx, cy, o.radiusM, x, y, marginM);
  return boxFootprintContains(
    cx,
    cy,
    o.sizeM[0] / 2,
    o.sizeM[1] / 2,
    Math.cos(o.yawRad),
    Math.sin(o.yawRad),
    x,
    y,
    marginM,
  );
}

/** Euclidean distance, m, from the point (x, y, z), world ENU, to the obstacle's solid; 0 inside or on it. */
export function distanceToSolidM(o: Obstacle, x: number, y: number, z: number): number {
  const [cx, cy, baseZ] = o.baseCentreM;
  const topZ = obstacleTopM(o);
  if (o.kind === 'cylinder') return cylinderDistanceM(cx, cy, baseZ, topZ, o.radiusM, x, y, z);
  return boxDistanceM(
    cx,
    cy,
    baseZ,
    topZ,
    o.sizeM[0] / 2,
    o.sizeM[1] / 2,
    Math.cos(o.yawRad),
    Math.sin(o.yawRad),
    x,
    y,
    z,
  );
}

/**
 * Axis-aligned bounds of the obstacle's footprint, world ENU m, as `[minX, minY, maxX, maxY]` (a yawed
 * box gives the bounds of its rotated rectangle). Allocates: meant for set-up, not per-step queries.
 */
export function obstacleBoundsXY(o: Obstacle): [number, number, number, number] {
  const [cx, cy] = o.baseCentreM;
  let ex: number;
  let ey: number;
  if (o.kind === 'cylinder') {
    ex = o.radiusM;
    ey = o.radiusM;
  } else {
    const c = Math.abs(Math.cos(o.yawRad));
    const s = Math.abs(Math.sin(o.yawRad));
    const hx = o.sizeM[0] / 2;
    const hy = o.sizeM[1] / 2;
    ex = c * hx + s * hy;
    ey = s * hx + c * hy;
  }
  return [cx - ex, cy - ey, cx + ex, cy + ey];
}
