import { describe, expect, it } from 'vitest';
import { Float64Ring } from '../../../src/app/ui/ring.ts';

function contents(ring: Float64Ring): number[] {
  return Array.from({ length: ring.length }, (_, i) => ring.data[ring.offsetOf(i)] ?? NaN);
}

describe('Float64Ring', () => {
  it('grows by doubling up to its capacity, then overwrites the oldest', () => {
    const ring = new Float64Ring(2, 5, 1);
    for (let i = 0; i < 12; i++) {
      const o = ring.push();
      ring.data[o] = i;
      ring.data[o + 1] = -i;
      expect(ring.allocatedRecords).toBeLessThanOrEqual(5);
    }
    expect(ring.length).toBe(5);
    expect(ring.allocatedRecords).toBe(5);
    expect(contents(ring)).toEqual([7, 8, 9, 10, 11]);
    expect(ring.data[ring.offsetOf(0) + 1]).toBe(-7);
  });

  it('keeps order across growth and clears', () => {
    const ring = new Float64Ring(1, 100, 2);
    for (let i = 0; i < 9; i++) {
      const o = ring.push();
      ring.data[o] = i;
    }
    expect(contents(ring)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    ring.clear();
    expect(ring.length).toBe(0);
    const o = ring.push();
    ring.data[o] = 42;
    expect(contents(ring)).toEqual([42]);
  });
});
