import { describe, expect, it } from 'vitest';
import {
  fallSpeedMps,
  fogDensity,
  overcast,
  particleCount,
  particleOpacity,
  visibilityM,
} from '../../src/view/weatherMath.ts';
import { arrowLengthM, windToward } from '../../src/view/windIndicator.ts';

describe('weather display mapping', () => {
  it('maps fog intensity to visibility, 1000 m at 0 → 50 m at 1, monotonically', () => {
    expect(visibilityM('fog', 0)).toBeCloseTo(1000, 9);
    expect(visibilityM('fog', 1)).toBeCloseTo(50, 9);
    let last = Infinity;
    for (let i = 0; i <= 1; i += 0.05) {
      const v = visibilityM('fog', i);
      expect(v).toBeLessThan(last);
      last = v;
    }
    expect(visibilityM('fog', 7)).toBeCloseTo(50, 9); // clamped
  });

  it('leaves 5 % contrast at the visibility distance with FogExp2', () => {
    for (const v of [50, 166, 1000, 20000]) {
      const rho = fogDensity(v);
      expect(Math.exp(-((rho * v) ** 2))).toBeCloseTo(0.05, 12);
    }
  });

  it('scales live particles and opacity with intensity, none in clear air or fog', () => {
    expect(particleCount('clear', 1, 1000)).toBe(0);
    expect(particleCount('fog', 1, 1000)).toBe(0);
    expect(particleCount('rain', 0, 1000)).toBe(0);
    expect(particleCount('rain', 0.5, 1000)).toBe(500);
    expect(particleCount('snow', 1, 1000)).toBe(1000);
    expect(particleOpacity(1)).toBeGreaterThan(particleOpacity(0.2));
    expect(overcast('clear', 1)).toBe(0);
    expect(overcast('rain', 1)).toBe(1);
    expect(fallSpeedMps('rain')).toBeGreaterThan(fallSpeedMps('snow'));
  });

  it('points the wind arrow where the wind blows to', () => {
    const [e, n] = windToward(270); // a west wind blows toward the east
    expect(e).toBeCloseTo(1, 12);
    expect(n).toBeCloseTo(0, 12);
    const [e2, n2] = windToward(0); // a north wind blows toward the south
    expect(e2).toBeCloseTo(0, 12);
    expect(n2).toBeCloseTo(-1, 12);
    expect(arrowLengthM(10)).toBeGreaterThan(arrowLengthM(1));
    expect(arrowLengthM(1000)).toBe(8);
  });
});
