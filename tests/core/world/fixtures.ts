/** Builders for obstacle fixtures shared by the world tests. */
import type { BoxObstacle, CylinderObstacle } from '../../../src/core/world/types.ts';

/** A box with base centre (x, y, z), full size (sx, sy, sz) m and yaw, rad. */
export function box(
  x: number,
  y: number,
  z: number,
  sx: number,
  sy: number,
  sz: number,
  yawRad = 0,
): BoxObstacle {
  return {
    kind: 'box',
    name: undefined,
    colour: undefined,
    baseCentreM: [x, y, z],
    sizeM: [sx, sy, sz],
    yawRad,
  };
}

/** A cylinder with base centre (x, y, z), radius r and height h, m. */
export function cylinder(x: number, y: number, z: number, r: number, h: number): CylinderObstacle {
  return {
    kind: 'cylinder',
    name: undefined,
    colour: undefined,
    baseCentreM: [x, y, z],
    radiusM: r,
    heightM: h,
  };
}
