/** math/hypot.ts: the same bits as Math.hypot (which the control period no longer calls). */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hypot2, hypot3 } from '../../../src/core/math/hypot.ts';

const SPECIAL = [Number.NaN, Infinity, -Infinity, 0, -0, 1, -1, 1e308, -1e308, 5e-324, 2.2e-308, 0.1, 3];

describe('hypot2 and hypot3', () => {
  it('give Math.hypot bit for bit on special values', () => {
    for (const a of SPECIAL)
      for (const b of SPECIAL) {
        expect(Object.is(hypot2(a, b), Math.hypot(a, b))).toBe(true);
        for (const c of SPECIAL) expect(Object.is(hypot3(a, b, c), Math.hypot(a, b, c))).toBe(true);
      }
  });

  it('give Math.hypot bit for bit on any doubles', () => {
    const d = fc.double();
    fc.assert(
      fc.property(d, d, d, (a, b, c) => {
        expect(Object.is(hypot2(a, b), Math.hypot(a, b))).toBe(true);
        expect(Object.is(hypot3(a, b, c), Math.hypot(a, b, c))).toBe(true);
      }),
      { numRuns: 20_000 },
    );
  });

  it('give Math.hypot bit for bit on a million values of flight scale (mm to km)', () => {
    let seed = 12345;
    const next = (): number => {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      return seed / 2147483648;
    };
    const value = (): number => (next() - 0.5) * 10 ** Math.floor(next() * 7 - 3);
    let mismatches = 0;
    for (let i = 0; i < 1_000_000; i++) {
      const a = value();
      const b = value();
      const c = value();
      if (!Object.is(hypot2(a, b), Math.hypot(a, b))) mismatches++;
      if (!Object.is(hypot3(a, b, c), Math.hypot(a, b, c))) mismatches++;
    }
    expect(mismatches).toBe(0);
  });
});
