import { describe, expect, it } from 'vitest';
import {
  distanceToSolidM,
  footprintContains,
  obstacleBoundsXY,
  obstacleTopM,
} from '../../../src/core/world/geometry.ts';
import { box, cylinder } from './fixtures.ts';

const DEG = Math.PI / 180;

/** World point at local box-frame coordinates (u, v) of a box centred at (cx, cy) with yaw. */
function local(cx: number, cy: number, yaw: number, u: number, v: number): [number, number] {
  return [cx + u * Math.cos(yaw) - v * Math.sin(yaw), cy + u * Math.sin(yaw) + v * Math.cos(yaw)];
}

describe('obstacleTopM', () => {
  it('adds the height to the base', () => {
    expect(obstacleTopM(box(0, 0, 0, 4, 2, 3))).toBe(3);
    expect(obstacleTopM(box(0, 0, 5, 2, 2, 1))).toBe(6);
    expect(obstacleTopM(cylinder(1, 1, 0.5, 1, 2))).toBe(2.5);
  });
});

describe('footprintContains, axis-aligned box 4 × 2 m at the origin', () => {
  const b = box(0, 0, 0, 4, 2, 3);
  it('inside, on edges and corners (inclusive)', () => {
    expect(footprintContains(b, 0, 0, 0)).toBe(true);
    expect(footprintContains(b, 1.99, 0.99, 0)).toBe(true);
    expect(footprintContains(b, 2, 0, 0)).toBe(true);
    expect(footprintContains(b, 2, 1, 0)).toBe(true);
    expect(footprintContains(b, -2, -1, 0)).toBe(true);
  });
  it('outside', () => {
    expect(footprintContains(b, 2.01, 0, 0)).toBe(false);
    expect(footprintContains(b, 0, -1.01, 0)).toBe(false);
    expect(footprintContains(b, 2.01, 1.01, 0)).toBe(false);
  });
  it('a margin grows the rectangle (corners stay square)', () => {
    expect(footprintContains(b, 2.05, 0, 0.1)).toBe(true);
    expect(footprintContains(b, 2.1, 1.1, 0.1)).toBe(true);
    expect(footprintContains(b, 2.11, 0, 0.1)).toBe(false);
    expect(footprintContains(b, 1.95, 0, -0.1)).toBe(false);
  });
});

describe('footprintContains, yawed boxes', () => {
  it('yaw 90° swaps the extents', () => {
    const b = box(0, 0, 0, 4, 2, 3, 90 * DEG);
    expect(footprintContains(b, 0, 1.9, 0)).toBe(true);
    expect(footprintContains(b, 0.9, -1.9, 0)).toBe(true);
    expect(footprintContains(b, 1.9, 0, 0)).toBe(false);
    expect(footprintContains(b, 0, 2.1, 0)).toBe(false);
  });
  it('yaw 30°, off the origin: along and across the box axes', () => {
    const yaw = 30 * DEG;
    const b = box(5, -3, 0, 4, 2, 3, yaw);
    const at = (u: number, v: number, m = 0): boolean => {
      const [x, y] = local(5, -3, yaw, u, v);
      return footprintContains(b, x, y, m);
    };
    expect(at(1.9, 0)).toBe(true);
    expect(at(2.1, 0)).toBe(false);
    expect(at(0, 0.9)).toBe(true);
    expect(at(0, -1.1)).toBe(false);
    expect(at(1.95, 0.95)).toBe(true);
    expect(at(2.05, 1.05)).toBe(false);
    expect(at(2.05, 1.05, 0.1)).toBe(true);
    // An unrotated test would accept this point (|x − cx| < 2, |y − cy| < 1) but the yawed box does not.
    expect(footprintContains(b, 5 + 1.9, -3 - 0.9, 0)).toBe(false);
  });
});

describe('footprintContains, cylinder', () => {
  const c = cylinder(1, 1, 0, 1, 2);
  it('disc with the edge included', () => {
    expect(footprintContains(c, 1, 1, 0)).toBe(true);
    expect(footprintContains(c, 1, 2, 0)).toBe(true);
    expect(footprintContains(c, 0, 1, 0)).toBe(true);
    expect(footprintContains(c, 1.8, 1.8, 0)).toBe(false);
    expect(footprintContains(c, 1.8, 1.8, 0.2)).toBe(true);
  });
});

describe('distanceToSolidM', () => {
  const b = box(0, 0, 0, 4, 2, 3);
  it('box: 0 inside and on the surface', () => {
    expect(distanceToSolidM(b, 0, 0, 1)).toBe(0);
    expect(distanceToSolidM(b, 2, 0, 1)).toBe(0);
    expect(distanceToSolidM(b, 0, 0, 3)).toBe(0);
  });
  it('box: faces, edges and corners', () => {
    expect(distanceToSolidM(b, 3, 0, 1)).toBeCloseTo(1, 12);
    expect(distanceToSolidM(b, 0, -1.5, 1)).toBeCloseTo(0.5, 12);
    expect(distanceToSolidM(b, 0, 0, 3.25)).toBeCloseTo(0.25, 12);
    expect(distanceToSolidM(b, 3, 2, 1)).toBeCloseTo(Math.SQRT2, 12);
    expect(distanceToSolidM(b, 3, 2, 5)).toBeCloseTo(Math.sqrt(6), 12);
    expect(distanceToSolidM(b, -3, -2, -1)).toBeCloseTo(Math.sqrt(3), 12);
  });
  it('box yawed 30°: distances measured in the box frame', () => {
    const yaw = 30 * DEG;
    const y30 = box(5, -3, 0, 4, 2, 3, yaw);
    const [x1, y1] = local(5, -3, yaw, 3, 0);
    expect(distanceToSolidM(y30, x1, y1, 1)).toBeCloseTo(1, 12);
    const [x2, y2] = local(5, -3, yaw, 3, 2);
    expect(distanceToSolidM(y30, x2, y2, 1)).toBeCloseTo(Math.SQRT2, 12);
    const [x3, y3] = local(5, -3, yaw, 1, 0.5);
    expect(distanceToSolidM(y30, x3, y3, 1)).toBe(0);
  });
  it('elevated box: the underside is solid too', () => {
    const e = box(0, 0, 5, 2, 2, 1);
    expect(distanceToSolidM(e, 0, 0, 4)).toBe(1);
    expect(distanceToSolidM(e, 0, 0, 7)).toBe(1);
    expect(distanceToSolidM(e, 0, 0, 5.5)).toBe(0);
  });
  it('cylinder: side, top, rim and inside', () => {
    const c = cylinder(1, 1, 0, 1, 2);
    expect(distanceToSolidM(c, 4, 1, 1)).toBeCloseTo(2, 12);
    expect(distanceToSolidM(c, 1, 1, 2.5)).toBeCloseTo(0.5, 12);
    expect(distanceToSolidM(c, 3, 1, 5)).toBeCloseTo(Math.sqrt(10), 12);
    expect(distanceToSolidM(c, 1.5, 1, 1)).toBe(0);
  });
});

describe('obstacleBoundsXY', () => {
  it('axis-aligned box and cylinder', () => {
    expect(obstacleBoundsXY(box(1, 2, 0, 4, 2, 3))).toEqual([-1, 1, 3, 3]);
    expect(obstacleBoundsXY(cylinder(1, 1, 0, 1, 2))).toEqual([0, 0, 2, 2]);
  });
  it('yawed boxes bound their rotated rectangle', () => {
    const b90 = obstacleBoundsXY(box(0, 0, 0, 4, 2, 3, 90 * DEG));
    [-1, -2, 1, 2].forEach((v, k) => expect(b90[k]).toBeCloseTo(v, 12));
    const ex = 2 * Math.cos(30 * DEG) + Math.sin(30 * DEG);
    const ey = 2 * Math.sin(30 * DEG) + Math.cos(30 * DEG);
    const b30 = obstacleBoundsXY(box(0, 0, 0, 4, 2, 3, 30 * DEG));
    [-ex, -ey, ex, ey].forEach((v, k) => expect(b30[k]).toBeCloseTo(v, 12));
  });
});
