/** The paper's Table 1 (rotor side thrust in wind): interpolation and the documented extrapolation. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  advanceRatio,
  edgewiseLiftGain,
  SIDE_THRUST_COLUMNS,
  sideThrustColumnPair,
  sideThrustColumns,
  tableSideThrustN,
} from '../../../src/core/vehicle/sideThrust.ts';
import { APC_450_AIRFRAME } from '../../../src/core/vehicle/airframe.ts';

const RPM = [2500, 3000, 3500, 4000, 4500] as const;
/** docs/paper-tables.md, Table 1, N: rows by rpm, columns 1…5 m/s. */
const TABLE = [
  [0.0107, 0.0211, 0.0318, 0.0429, 0.0541],
  [0.0131, 0.0253, 0.038, 0.0511, 0.0645],
  [0.0154, 0.0296, 0.0443, 0.0593, 0.0748],
  [0.0178, 0.034, 0.0506, 0.0676, 0.085],
  [0.0201, 0.0384, 0.057, 0.076, 0.0953],
] as const;
const at = (row: number, col: number): number => TABLE[row]?.[col] ?? Number.NaN;
// Rounding only: the implementation interpolates with a handful of multiplications.
const EPS = 1e-12;

describe('tableSideThrustN (paper Table 1)', () => {
  it('is exact at every node of the table', () => {
    RPM.forEach((rpm, row) => {
      for (let col = 0; col < 5; col++) expect(tableSideThrustN(rpm, col + 1)).toBeCloseTo(at(row, col), 12);
    });
  });

  it('is zero at zero wind and at zero rpm (and for non-positive inputs)', () => {
    for (const rpm of [0, 1000, 2500, 4500, 6000]) expect(tableSideThrustN(rpm, 0)).toBe(0);
    for (const wind of [0, 0.5, 3, 5, 10]) expect(tableSideThrustN(0, wind)).toBe(0);
    expect(tableSideThrustN(-100, 3)).toBe(0);
    expect(tableSideThrustN(3000, -2)).toBe(0);
  });

  it('interpolates linearly inside a cell (the centre is the mean of its corners)', () => {
    const centre = (at(0, 0) + at(0, 1) + at(1, 0) + at(1, 1)) / 4;
    expect(Math.abs(tableSideThrustN(2750, 1.5) - centre)).toBeLessThan(EPS);
    // Below 1 m/s: proportional to wind speed down to the zero column.
    expect(Math.abs(tableSideThrustN(3500, 0.25) - at(2, 0) / 4)).toBeLessThan(EPS);
  });

  it('extrapolates linearly beyond 4500 rpm and beyond 5 m/s from the last row/column', () => {
    for (let col = 0; col < 5; col++) {
      const slope = (at(4, col) - at(3, col)) / 500;
      expect(Math.abs(tableSideThrustN(5400, col + 1) - (at(4, col) + 900 * slope))).toBeLessThan(EPS);
    }
    RPM.forEach((rpm, row) => {
      const slope = at(row, 4) - at(row, 3);
      expect(Math.abs(tableSideThrustN(rpm, 8) - (at(row, 4) + 3 * slope))).toBeLessThan(EPS);
    });
    // Both at once (hover rpm in the paper's 8 m/s gust): bilinear from the last cell.
    const w8 = (row: number) => at(row, 4) + 3 * (at(row, 4) - at(row, 3));
    const expected = w8(4) + (900 / 500) * (w8(4) - w8(3));
    expect(Math.abs(tableSideThrustN(5400, 8) - expected)).toBeLessThan(EPS);
  });

  it('is monotone in rotor speed and in wind speed', () => {
    const rpm = fc.double({ min: 0, max: 9000, noNaN: true });
    const wind = fc.double({ min: 0, max: 20, noNaN: true });
    fc.assert(
      fc.property(rpm, rpm, wind, (a, b, w) => {
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        return tableSideThrustN(lo, w) <= tableSideThrustN(hi, w) + EPS;
      }),
      { numRuns: 500 },
    );
    fc.assert(
      fc.property(rpm, wind, wind, (r, a, b) => {
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        return tableSideThrustN(r, lo) <= tableSideThrustN(r, hi) + EPS;
      }),
      { numRuns: 500 },
    );
  });
});

describe('edgewiseLiftGain', () => {
  it('is 1.5·μ² with μ = V/(ω·R), zero in still air, held above μ = 0.4', () => {
    const radiusM = APC_450_AIRFRAME.propellerRadiusM;
    expect(edgewiseLiftGain(advanceRatio(560, 0, radiusM))).toBe(0);
    const mu = 8 / (560 * radiusM);
    expect(edgewiseLiftGain(advanceRatio(560, 8, radiusM))).toBeCloseTo(1.5 * mu * mu, 12);
    expect(edgewiseLiftGain(advanceRatio(100, 50, radiusM))).toBeCloseTo(1.5 * 0.4 * 0.4, 12);
  });
});

describe('sideThrustColumnPair (the two columns a stage needs)', () => {
  it('gives entries column and column + 1 of sideThrustColumns to the bit, at any rotor speed', () => {
    const all = new Float64Array(SIDE_THRUST_COLUMNS);
    const rpm = new Float64Array(1);
    const pair = new Float64Array(2);
    const speeds = [-5, 0, 1e-9, 700, 2499.9, 2500, 2500.1, 3217.3, 4000, 4499.99, 4500, 5212.6, 9000];
    fc.assert(
      fc.property(
        fc.oneof(fc.constantFrom(...speeds), fc.double({ min: 0, max: 10_000, noNaN: true })),
        fc.integer({ min: 0, max: SIDE_THRUST_COLUMNS - 2 }),
        (rotorRpm, column) => {
          sideThrustColumns(rotorRpm, all, 0);
          rpm[0] = rotorRpm;
          sideThrustColumnPair(rpm, 0, column, pair, 0);
          expect(pair[0]).toBe(all[column]);
          expect(pair[1]).toBe(all[column + 1]);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
