import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { attitudeToThree, enuToThree, rotorLayout, threeToEnu } from '../../src/view/frames.ts';
import { buildVehicleModel } from '../../src/core/vehicle/model.ts';
import { APC_450_AIRFRAME } from '../../src/core/vehicle/airframe.ts';

const unit = fc.double({ min: -1, max: 1, noNaN: true });

describe('ENU ↔ three.js', () => {
  it('maps east, north, up to +x, −z, +y', () => {
    expect(enuToThree(1, 0, 0, new Vector3()).toArray()).toEqual([1, 0, -0]);
    expect(enuToThree(0, 1, 0, new Vector3()).toArray()).toEqual([0, 0, -1]);
    expect(enuToThree(0, 0, 1, new Vector3()).toArray()).toEqual([0, 1, -0]);
    const back = [0, 0, 0] as [number, number, number];
    threeToEnu(enuToThree(3, -4, 5, new Vector3()), back);
    expect(back).toEqual([3, -4, 5]);
  });

  it('rotates attitudes consistently with positions', () => {
    fc.assert(
      fc.property(unit, unit, unit, unit, unit, unit, unit, (w, x, y, z, bx, by, bz) => {
        const n = Math.hypot(w, x, y, z);
        fc.pre(n > 0.1);
        const q = { w: w / n, x: x / n, y: y / n, z: z / n };
        // A body vector rotated to ENU by q, then converted, equals the body vector rotated by the
        // three.js orientation (models are built in body FLU coordinates).
        const enu = new Vector3(bx, by, bz).applyQuaternion(new Quaternion(q.x, q.y, q.z, q.w));
        const expected = enuToThree(enu.x, enu.y, enu.z, new Vector3());
        const got = new Vector3(bx, by, bz).applyQuaternion(
          attitudeToThree(q.w, q.x, q.y, q.z, new Quaternion()),
        );
        expect(got.distanceTo(expected)).toBeLessThan(1e-9);
      }),
    );
  });

  it('a level drone facing east has its nose along three +x and its top along +y', () => {
    const q = attitudeToThree(1, 0, 0, 0, new Quaternion());
    const nose = new Vector3(1, 0, 0).applyQuaternion(q);
    const top = new Vector3(0, 0, 1).applyQuaternion(q);
    expect(nose.distanceTo(new Vector3(1, 0, 0))).toBeLessThan(1e-12);
    expect(top.distanceTo(new Vector3(0, 1, 0))).toBeLessThan(1e-12);
  });

  it('places the rotors where the core puts them', () => {
    for (const frame of ['x', 'plus'] as const) {
      const airframe = { ...APC_450_AIRFRAME, frame, cogOffsetM: [0, 0, 0] as const };
      const model = buildVehicleModel(airframe);
      const layout = rotorLayout(frame);
      for (let i = 0; i < 4; i++) {
        expect((layout[2 * i] ?? 0) * airframe.armLengthM).toBeCloseTo(model.rotorX[i] ?? NaN, 12);
        expect((layout[2 * i + 1] ?? 0) * airframe.armLengthM).toBeCloseTo(model.rotorY[i] ?? NaN, 12);
      }
    }
  });
});
