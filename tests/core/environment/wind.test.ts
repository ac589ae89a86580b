import { describe, it, expect } from 'vitest';
import type { WindSpec } from '../../../src/core/environment/types.ts';
import {
  checkWindDirection,
  checkWindSpec,
  checkWindSpeed,
  normaliseCompassDeg,
  TimelineWind,
  windVelocityFromCompass,
} from '../../../src/core/environment/wind.ts';

const v = new Float64Array(3);
const here = new Float64Array(3);
const sample = (wind: TimelineWind): [number, number, number] => {
  wind.velocityWorld(v, here);
  return [v[0] ?? NaN, v[1] ?? NaN, v[2] ?? NaN];
};
const expectVec = (actual: ArrayLike<number>, expected: readonly number[], digits = 12): void => {
  expected.forEach((e, i) => expect(actual[i]).toBeCloseTo(e, digits));
};
const steady = (speedMps: number, fromDeg: number, extra: Partial<WindSpec> = {}): WindSpec => ({
  speedMps,
  fromDeg,
  changes: [],
  turbulence: undefined,
  ...extra,
});

describe('windVelocityFromCompass (world ENU, direction the wind blows FROM)', () => {
  it('maps the four cardinal directions', () => {
    const out = new Float64Array(3);
    windVelocityFromCompass(3, 0, out); // from north → toward south
    expectVec(out, [0, -3, 0]);
    windVelocityFromCompass(3, 90, out); // from east → toward west
    expectVec(out, [-3, 0, 0]);
    windVelocityFromCompass(3, 180, out); // from south → toward north
    expectVec(out, [0, 3, 0]);
    windVelocityFromCompass(3, 270, out); // from west → toward east
    expectVec(out, [3, 0, 0]);
    windVelocityFromCompass(Math.SQRT2, 45, out); // from north-east → toward south-west
    expectVec(out, [-1, -1, 0]);
  });

  it('normalises compass degrees to [0, 360)', () => {
    expect(normaliseCompassDeg(360)).toBe(0);
    expect(normaliseCompassDeg(-90)).toBe(270);
    expect(normaliseCompassDeg(450)).toBe(90);
  });
});

describe('TimelineWind: steady wind and timeline', () => {
  it('blows the steady wind everywhere with no turbulence', () => {
    const wind = new TimelineWind(steady(4, 270), 1);
    wind.advance(0.001, 0.001);
    expectVec(sample(wind), [4, 0, 0]);
    wind.velocityWorld(v, new Float64Array([100, -50, 20]));
    expectVec(v, [4, 0, 0]);
    expect(wind.meanSpeedMps).toBe(4);
    expect(wind.meanFromDeg).toBe(270);
  });

  it('applies each change at the step whose end time reaches atS (dt = 1 ms, accumulated time)', () => {
    const spec = steady(2, 270, {
      changes: [
        { atS: 3, speedMps: 0, fromDeg: 0 },
        { atS: 2, speedMps: 6, fromDeg: 180 }, // unsorted on purpose
      ],
    });
    const wind = new TimelineWind(spec, 1);
    const dt = 0.001;
    let t = 0;
    const changedAt: number[] = [];
    let last = sample(wind)[0] + 10 * sample(wind)[1];
    for (let k = 1; k <= 3500; k++) {
      t += dt;
      wind.advance(t, dt);
      const [x, y] = sample(wind);
      const key = x + 10 * y;
      if (key !== last) changedAt.push(k);
      last = key;
    }
    expect(changedAt).toEqual([2000, 3000]);
    expectVec(sample(wind), [0, 0, 0]);
  });

  it('applies several changes due in one large step, the latest last', () => {
    const wind = new TimelineWind(
      steady(0, 0, {
        changes: [
          { atS: 0.2, speedMps: 1, fromDeg: 90 },
          { atS: 0.4, speedMps: 5, fromDeg: 0 },
        ],
      }),
      1,
    );
    wind.advance(0.5, 0.5);
    expectVec(sample(wind), [0, -5, 0]);
  });

  it('setSteady and off act now; later scheduled changes still apply at their times', () => {
    const wind = new TimelineWind(steady(2, 270, { changes: [{ atS: 1, speedMps: 3, fromDeg: 180 }] }), 1);
    wind.setSteady(5, 90);
    wind.advance(0.5, 0.5);
    expectVec(sample(wind), [-5, 0, 0]);
    wind.off();
    expectVec(sample(wind), [0, 0, 0]);
    wind.advance(1, 0.5);
    expectVec(sample(wind), [0, 3, 0]);
  });
});

describe('TimelineWind: turbulence', () => {
  const turbulent = (seed: number, intensityMps = 1, lengthScaleM = 5) =>
    new TimelineWind(steady(5, 270, { turbulence: { intensityMps, lengthScaleM } }), seed);
  const run = (wind: TimelineWind, steps: number, dt: number): number[] => {
    const out: number[] = [];
    for (let k = 1; k <= steps; k++) {
      wind.advance(k * dt, dt);
      out.push(...sample(wind));
    }
    return out;
  };

  it('is deterministic: same seed → identical sequence, different seed → different', () => {
    expect(run(turbulent(11), 1000, 0.001)).toEqual(run(turbulent(11), 1000, 0.001));
    expect(run(turbulent(11), 1000, 0.001)).not.toEqual(run(turbulent(12), 1000, 0.001));
    const w = turbulent(11);
    const first = run(w, 500, 0.001);
    w.reset();
    expect(run(w, 500, 0.001)).toEqual(first);
  });

  const stats = (wind: TimelineWind, steps: number, dt: number) => {
    const sum = [0, 0, 0];
    const sumSq = [0, 0, 0];
    for (let k = 1; k <= steps; k++) {
      wind.advance(k * dt, dt);
      wind.velocityWorld(v, here);
      for (let i = 0; i < 3; i++) {
        const x = v[i] ?? 0;
        sum[i] = (sum[i] ?? 0) + x;
        sumSq[i] = (sumSq[i] ?? 0) + x * x;
      }
    }
    const mean = sum.map((s) => s / steps);
    const std = sumSq.map((s, i) => Math.sqrt(s / steps - (mean[i] ?? 0) ** 2));
    return { mean, std };
  };

  it('1 ms steps, 600 s (τ = L/V = 1 s): std of each component within 10 % of σ, mean ≈ steady ± 0.25 m/s', () => {
    const sigma = 1.5;
    const { mean, std } = stats(turbulent(2022, sigma), 600_000, 0.001);
    for (const s of std) expect(Math.abs(s / sigma - 1)).toBeLessThan(0.1);
    mean.forEach((m, i) => expect(Math.abs(m - ([5, 0, 0][i] ?? 0))).toBeLessThan(0.25));
  });

  it('exact discretisation: the variance is right for a coarse 50 ms step too', () => {
    const { std } = stats(turbulent(5, 2), 20_000, 0.05);
    for (const s of std) expect(Math.abs(s / 2 - 1)).toBeLessThan(0.1);
  });

  it('lag-one autocorrelation matches exp(−dt·V/L) ± 0.03 (dt 0.1 s, τ 1 s)', () => {
    const wind = turbulent(9, 1, 5);
    const xs = run(wind, 20_000, 0.1)
      .filter((_, i) => i % 3 === 0)
      .map((x) => x - 5);
    let num = 0;
    let den = 0;
    for (let i = 1; i < xs.length; i++) {
      num += (xs[i] ?? 0) * (xs[i - 1] ?? 0);
      den += (xs[i - 1] ?? 0) ** 2;
    }
    expect(Math.abs(num / den - Math.exp(-0.1))).toBeLessThan(0.03);
  });

  it('off() silences turbulence', () => {
    const wind = turbulent(3);
    wind.off();
    wind.advance(0.001, 0.001);
    expectVec(sample(wind), [0, 0, 0]);
    expect(wind.turbulenceIntensityMps).toBe(0);
  });
});

describe('wind validation', () => {
  it('checks speed 0…60 m/s and direction 0…360°', () => {
    expect(checkWindSpeed(60)).toEqual({ ok: true, value: 60 });
    expect(checkWindSpeed(-1)).toEqual({
      ok: false,
      error: 'wind speed must be between 0 and 60 m/s (got -1)',
    });
    expect(checkWindSpeed(Number.NaN).ok).toBe(false);
    expect(checkWindDirection(360)).toEqual({ ok: true, value: 360 });
    expect(checkWindDirection(361)).toEqual({
      ok: false,
      error: 'wind direction must be between 0 and 360 degrees (got 361)',
    });
  });

  it('checkWindSpec reports every problem with where it is', () => {
    const r = checkWindSpec({
      speedMps: 70,
      fromDeg: 10,
      changes: [{ atS: -1, speedMps: 1, fromDeg: 400 }],
      turbulence: { intensityMps: 1, lengthScaleM: 0 },
    });
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.error).toContain('wind: wind speed');
      expect(r.error).toContain('wind change 0: atS');
      expect(r.error).toContain('wind change 0: wind direction');
      expect(r.error).toContain('turbulence length scale');
    }
    expect(checkWindSpec(steady(3, 90, { turbulence: { intensityMps: 1, lengthScaleM: 50 } })).ok).toBe(true);
  });
});
