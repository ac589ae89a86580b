import { describe, it, expect } from 'vitest';
import { Rng } from '../../../src/core/math/rng.ts';

const draw = (rng: Rng, n: number): number[] => Array.from({ length: n }, () => rng.nextFloat());

describe('Rng (xoshiro128**)', () => {
  it('matches the reference C implementation from state {1, 2, 3, 4}', () => {
    const rng = Rng.fromState(1, 2, 3, 4);
    const out = Array.from({ length: 5 }, () => rng.nextUint32());
    expect(out).toEqual([11520, 0, 5927040, 70819200, 2031721883]);
  });

  it('is deterministic for a seed and differs between seeds', () => {
    expect(draw(new Rng(42), 1000)).toEqual(draw(new Rng(42), 1000));
    expect(draw(new Rng(42), 10)).not.toEqual(draw(new Rng(43), 10));
    // both 32-bit halves of a large integer seed matter
    expect(draw(new Rng(1), 10)).not.toEqual(draw(new Rng(2 ** 32 + 1), 10));
  });

  it('reseed restarts the sequence, including the cached Gaussian', () => {
    const rng = new Rng(7);
    const first = [rng.nextGaussian(), rng.nextGaussian(), rng.nextGaussian()];
    rng.reseed(7);
    expect([rng.nextGaussian(), rng.nextGaussian(), rng.nextGaussian()]).toEqual(first);
  });

  it('nextFloat is in [0, 1) with mean 0.5 ± 0.005 over 1e5 draws', () => {
    const rng = new Rng(1);
    let sum = 0;
    let outside = 0;
    for (let i = 0; i < 100_000; i++) {
      const u = rng.nextFloat();
      if (!(u >= 0 && u < 1)) outside++;
      sum += u;
    }
    expect(outside).toBe(0);
    expect(Math.abs(sum / 100_000 - 0.5)).toBeLessThan(0.005);
  });

  it('nextGaussian has mean 0 ± 0.01 and std 1 ± 0.01 over 2e5 draws', () => {
    const rng = new Rng(2022);
    const n = 200_000;
    let sum = 0;
    let sumSq = 0;
    let nonFinite = 0;
    for (let i = 0; i < n; i++) {
      const g = rng.nextGaussian();
      if (!Number.isFinite(g)) nonFinite++;
      sum += g;
      sumSq += g * g;
    }
    expect(nonFinite).toBe(0);
    const mean = sum / n;
    expect(Math.abs(mean)).toBeLessThan(0.01);
    expect(Math.abs(Math.sqrt(sumSq / n - mean * mean) - 1)).toBeLessThan(0.01);
  });

  it('treats a non-finite seed as 0', () => {
    expect(draw(new Rng(Number.NaN), 5)).toEqual(draw(new Rng(0), 5));
  });
});
