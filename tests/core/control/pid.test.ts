/** The discrete PID of paper eqs. 19–20 (src/core/control/pid.ts). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { PidGains } from '../../../src/core/control/pid.ts';
import { PositionalPid } from '../../support/controlLoops.ts';
import { TABLE_4_GAINS } from '../../../src/core/control/gains.ts';

/** Paper eq. 20, taken literally: u_k = u_{k−1} + Kp·Δe_k + Ki·e_k + Kd·(e_k − 2e_{k−1} + e_{k−2}). */
function incremental(gains: PidGains, errors: readonly number[]): number[] {
  let u = 0;
  let e1 = 0;
  let e2 = 0;
  return errors.map((e) => {
    u = u + gains.kp * (e - e1) + gains.ki * e + gains.kd * (e - 2 * e1 + e2);
    e2 = e1;
    e1 = e;
    return u;
  });
}

const gain = fc.double({ min: 0, max: 100, noNaN: true });
const gainsArb = fc.record({ kp: gain, ki: fc.double({ min: 0, max: 5, noNaN: true }), kd: gain });
const errorsArb = fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 1, maxLength: 200 });

describe('PositionalPid', () => {
  it('equals the incremental form (eq. 20) step for step when no limit is hit', () => {
    fc.assert(
      fc.property(gainsArb, errorsArb, (gains, errors) => {
        const pid = new PositionalPid(gains);
        const expected = incremental(gains, errors);
        errors.forEach((e, k) => {
          const u = pid.update(e);
          const want = expected[k] ?? Number.NaN;
          // Rounding: the two forms sum the same terms in a different order (≤ 200 steps of ≤ 1e5).
          expect(Math.abs(u - want)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(want)) + 1e-7);
        });
      }),
      { numRuns: 200 },
    );
  });

  it('equals it with the Table 4 gains and wide limits that are never reached', () => {
    fc.assert(
      fc.property(errorsArb, (errors) => {
        for (const gains of Object.values(TABLE_4_GAINS)) {
          const pid = new PositionalPid(gains, -1e12, 1e12);
          const expected = incremental(gains, errors);
          errors.forEach((e, k) => {
            const want = expected[k] ?? Number.NaN;
            expect(Math.abs(pid.update(e) - want)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(want)));
          });
        }
      }),
      { numRuns: 50 },
    );
  });

  it('never leaves its output limits', () => {
    const limits = fc
      .tuple(fc.double({ min: -500, max: 500, noNaN: true }), fc.double({ min: 0, max: 500, noNaN: true }))
      .map(([lo, width]) => [lo, lo + width] as const);
    fc.assert(
      fc.property(gainsArb, limits, errorsArb, (gains, [lo, hi], errors) => {
        const pid = new PositionalPid(gains, lo, hi);
        for (const e of errors) {
          const u = pid.update(e);
          expect(u).toBeGreaterThanOrEqual(lo);
          expect(u).toBeLessThanOrEqual(hi);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('does not wind up while saturated: the output after saturation does not depend on how long', () => {
    const after = (saturatedSteps: number): number => {
      const pid = new PositionalPid({ kp: 1, ki: 0.5, kd: 0 }, -10, 10);
      for (let i = 0; i < saturatedSteps; i++) pid.update(50);
      return pid.update(-5);
    };
    // Exact: with conditional integration the sum stops growing at the limit.
    expect(after(1000)).toBe(after(10));
    expect(after(1000)).toBeLessThan(10); // leaves the limit at once when the error turns
  });

  it('treats a non-finite error as zero and resets to zero', () => {
    const pid = new PositionalPid({ kp: 2, ki: 1, kd: 0.5 });
    expect(pid.update(Number.NaN)).toBe(0);
    expect(pid.update(Number.POSITIVE_INFINITY)).toBe(0);
    pid.update(3);
    pid.reset();
    expect(pid.update(0)).toBe(0);
  });
});
