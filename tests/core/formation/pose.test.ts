import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { interpolatePose, lerpPoint, slotWorld, worldToFormation } from '../../../src/core/formation/pose.ts';
import type { ReferencePose } from '../../../src/core/formation/pose.ts';

const expectVec = (actual: ArrayLike<number>, expected: readonly number[], digits = 12): void => {
  expected.forEach((e, i) => expect(actual[i]).toBeCloseTo(e, digits));
};

describe('slotWorld (formation frame → world ENU)', () => {
  it('heading 0: forward = east, left = north', () => {
    expectVec(slotWorld([10, 20, 1], 0, [1, 2, 3], new Float64Array(3)), [11, 22, 4]);
  });

  it('heading +90° (facing north): forward = north, left = west', () => {
    const out = new Float64Array(3);
    expectVec(slotWorld([0, 0, 0], Math.PI / 2, [1, 0, 0], out), [0, 1, 0]);
    expectVec(slotWorld([0, 0, 0], Math.PI / 2, [0, 1, 0], out), [-1, 0, 0]);
  });

  it('heading 180°: a column trails to the east', () => {
    expectVec(slotWorld([0, 0, 0], Math.PI, [-3, 0, 0], [0, 0, 0]), [3, 0, 0]);
  });

  it('writes into out and returns it; out may alias the offset', () => {
    const v = [1, 0, 0];
    const r = slotWorld([1, 1, 1], Math.PI / 2, v, v);
    expect(r).toBe(v);
    expectVec(v, [1, 2, 1]);
  });

  it('keeps distances (rigid motion) and inverts with worldToFormation (fast-check)', () => {
    const c = fc.double({ min: -100, max: 100, noNaN: true });
    const p3 = fc.tuple(c, c, c);
    fc.assert(
      fc.property(p3, fc.double({ min: -10, max: 10, noNaN: true }), p3, p3, (ref, heading, a, b) => {
        const wa = slotWorld(ref, heading, a, new Float64Array(3));
        const wb = slotWorld(ref, heading, b, new Float64Array(3));
        const dWorld = Math.hypot(
          (wa[0] ?? 0) - (wb[0] ?? 0),
          (wa[1] ?? 0) - (wb[1] ?? 0),
          (wa[2] ?? 0) - (wb[2] ?? 0),
        );
        expect(dWorld).toBeCloseTo(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 8);
        expectVec(worldToFormation(ref, heading, wa, wa), a, 8);
      }),
    );
  });
});

describe('lerpPoint and interpolatePose', () => {
  it('lerpPoint: start at 0, goal at 1, midpoint at ½', () => {
    const out = [0, 0, 0];
    expectVec(lerpPoint([0, 0, 0], [2, 4, 6], 0, out), [0, 0, 0]);
    expectVec(lerpPoint([0, 0, 0], [2, 4, 6], 0.5, out), [1, 2, 3]);
    expectVec(lerpPoint([0, 0, 0], [2, 4, 6], 1, out), [2, 4, 6]);
  });

  const pose = (x: number, y: number, z: number, headingRad: number): ReferencePose => ({
    x,
    y,
    z,
    headingRad,
  });

  it('positions linear, heading the short way round', () => {
    const from = pose(0, 0, 1, 3);
    const to = pose(10, -10, 3, -3); // short way: +(2π − 6) through π
    const mid = interpolatePose(from, to, 0.5);
    expect(mid.x).toBeCloseTo(5, 12);
    expect(mid.y).toBeCloseTo(-5, 12);
    expect(mid.z).toBeCloseTo(2, 12);
    expect(Math.abs(mid.headingRad)).toBeCloseTo(Math.PI, 12);
    const end = interpolatePose(from, to, 1);
    expect(end.headingRad).toBeCloseTo(-3, 12);
    expect(interpolatePose(from, to, 0)).toEqual(from);
  });

  it('a half turn goes counter-clockwise; out may alias from', () => {
    const p = pose(0, 0, 0, 0);
    const r = interpolatePose(p, pose(0, 0, 0, Math.PI), 0.5, p);
    expect(r).toBe(p);
    expect(p.headingRad).toBeCloseTo(Math.PI / 2, 12);
  });
});
