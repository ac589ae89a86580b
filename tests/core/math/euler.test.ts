/**
 * math/quaternion.ts: `eulerFromQuaternion` (now through `eulerFromQuaternionInto`) and
 * `yawFromQuaternion` give the bits of the expressions the object version held before, at any offset.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_PITCH,
  EULER_ROLL,
  EULER_YAW,
  eulerFromQuaternion,
  eulerFromQuaternionInto,
  yawFromQuaternion,
  type EulerZyx,
} from '../../../src/core/math/quaternion.ts';

/** The object version's body before it called the `Into` one. */
function reference(w: number, x: number, y: number, z: number): EulerZyx {
  const sinPitch = 2 * (w * y - x * z);
  return {
    roll: Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
    pitch: Math.asin(sinPitch > 1 ? 1 : sinPitch < -1 ? -1 : sinPitch),
    yaw: Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)),
  };
}

describe('Euler angles of a quaternion', () => {
  it('are the same bits in the object, Into and yaw-only versions, at any offset', () => {
    const c = fc.double({ min: -1.5, max: 1.5, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, fc.nat(3), (w, x, y, z, offset) => {
        const q = new Float64Array(offset + 4);
        q.set([w, x, y, z], offset);
        const want = reference(w, x, y, z);
        const got = eulerFromQuaternion(q, offset, { roll: 0, pitch: 0, yaw: 0 });
        const into = new Float64Array(5);
        eulerFromQuaternionInto(q, offset, into, 2);
        for (const [k, i] of [
          ['roll', EULER_ROLL],
          ['pitch', EULER_PITCH],
          ['yaw', EULER_YAW],
        ] as const) {
          expect(Object.is(got[k], want[k])).toBe(true);
          expect(Object.is(into[2 + i], want[k])).toBe(true);
        }
        expect(Object.is(yawFromQuaternion(q, offset), want.yaw)).toBe(true);
      }),
      { numRuns: 20_000 },
    );
  });

  it('writes and returns the object it is given', () => {
    const out = { roll: 1, pitch: 1, yaw: 1 };
    expect(eulerFromQuaternion([1, 0, 0, 0], 0, out)).toBe(out);
    expect(out).toEqual({ roll: 0, pitch: 0, yaw: 0 });
  });
});
