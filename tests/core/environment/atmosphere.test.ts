import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import {
  airDensityKgPerM3,
  altitudeFromPressureM,
  checkAtmosphereInput,
  checkAtmosphereValue,
  estimateAtmosphere,
  pressureFromAltitudeKPa,
  R_SPECIFIC_J_PER_KG_K,
  saturationVapourPressureKPa,
} from '../../../src/core/environment/atmosphere.ts';
import type { AtmosphereInput, Weather } from '../../../src/core/environment/types.ts';
import { checkWeather, weatherDefaults } from '../../../src/core/environment/weather.ts';

const CLEAR: Weather = { kind: 'clear', intensity: 0 };

describe('density (paper §3.4, Table 5)', () => {
  it('R_specific from Table 5 is 287.06 ± 0.01 J/(kg·K)', () => {
    expect(Math.abs(R_SPECIFIC_J_PER_KG_K - 287.06)).toBeLessThan(0.01);
  });

  it('Table 5 air (25 °C, 101.325 kPa, dry) is 1.1839 ± 0.001 kg/m³', () => {
    expect(Math.abs(airDensityKgPerM3(25, 101.325, 0) - 1.1839)).toBeLessThan(0.001);
    const a = estimateAtmosphere({ temperatureC: 25, pressureKPa: 101.325, humidityPercent: 0 }, CLEAR);
    expect(Math.abs(a.densityKgPerM3 - 1.1839)).toBeLessThan(0.001);
  });

  it('Table 5 temperature/pressure at the clear default 50 % is 1.1769 ± 0.001 (within 1 % of 1.1839)', () => {
    const a = estimateAtmosphere({ temperatureC: 25, pressureKPa: 101.325 }, CLEAR);
    expect(a.humidityPercent).toBe(50);
    expect(Math.abs(a.densityKgPerM3 - 1.1769)).toBeLessThan(0.001);
    expect(Math.abs(a.densityKgPerM3 / 1.1839 - 1)).toBeLessThan(0.01);
  });

  it('0 °C, 1 atm, dry ≈ 1.2923 ± 0.001 kg/m³ (the paper’s ρ0 = 1.293)', () => {
    expect(Math.abs(airDensityKgPerM3(0, 101.325, 0) - 1.2923)).toBeLessThan(0.001);
  });

  it('35 °C, 90 kPa, dry ≈ 1.0175 ± 0.001 kg/m³', () => {
    expect(Math.abs(airDensityKgPerM3(35, 90, 0) - 1.0175)).toBeLessThan(0.001);
  });

  it('Magnus saturation pressure at 25 °C is 3.17 ± 0.02 kPa, at 0 °C 0.611 ± 0.001', () => {
    expect(Math.abs(saturationVapourPressureKPa(25) - 3.17)).toBeLessThan(0.02);
    expect(Math.abs(saturationVapourPressureKPa(0) - 0.611)).toBeLessThan(0.001);
  });

  it('moist air is lighter: density falls monotonically with humidity', () => {
    let previous = Infinity;
    for (let h = 0; h <= 100; h += 10) {
      const rho = airDensityKgPerM3(30, 100, h);
      expect(rho).toBeLessThan(previous);
      previous = rho;
    }
  });
});

describe('barometric formula', () => {
  it('gives 101.325 kPa at 0 m and 89.9 ± 0.1 kPa at 1000 m', () => {
    expect(pressureFromAltitudeKPa(0)).toBeCloseTo(101.325, 9);
    expect(Math.abs(pressureFromAltitudeKPa(1000) - 89.9)).toBeLessThan(0.1);
  });

  it('inverts to within 1e-6 m over −500…10 000 m', () => {
    for (let h = -500; h <= 10000; h += 500) {
      expect(Math.abs(altitudeFromPressureM(pressureFromAltitudeKPa(h)) - h)).toBeLessThan(1e-6);
    }
  });
});

describe('estimateAtmosphere (paper §4.7, Figure 9)', () => {
  it('with nothing given: clear defaults, altitude 0, pressure 101.325, all estimated', () => {
    const a = estimateAtmosphere({}, CLEAR);
    expect(a.temperatureC).toBe(25);
    expect(a.humidityPercent).toBe(50);
    expect(a.altitudeM).toBe(0);
    expect(a.pressureKPa).toBeCloseTo(101.325, 9);
    expect(a.estimated).toEqual(['temperature', 'pressure', 'humidity', 'altitude', 'density']);
  });

  it('uses each weather default (sea level)', () => {
    const at = (kind: Weather['kind'], intensity: number) => estimateAtmosphere({}, { kind, intensity });
    expect([at('clear', 1).temperatureC, at('clear', 1).humidityPercent]).toEqual([25, 50]);
    expect([at('rain', 0).temperatureC, at('rain', 0).humidityPercent]).toEqual([20, 85]);
    expect([at('rain', 1).temperatureC, at('rain', 1).humidityPercent]).toEqual([15, 100]);
    expect([at('snow', 0).temperatureC, at('snow', 0).humidityPercent]).toEqual([-2, 80]);
    expect([at('snow', 1).temperatureC, at('snow', 1).humidityPercent]).toEqual([-10, 90]);
    expect([at('fog', 0).temperatureC, at('fog', 0).humidityPercent]).toEqual([10, 95]);
    expect([at('fog', 1).temperatureC, at('fog', 1).humidityPercent]).toEqual([10, 100]);
    expect(weatherDefaults({ kind: 'rain', intensity: 0.5 })).toEqual({
      temperatureC: 17.5,
      humidityPercent: 92.5,
    });
    // cold snow air is denser than clear air; every default is a plausible density
    expect(at('snow', 1).densityKgPerM3).toBeGreaterThan(at('clear', 0).densityKgPerM3);
    for (const kind of ['clear', 'rain', 'snow', 'fog'] as const) {
      const rho = at(kind, 1).densityKgPerM3;
      expect(rho > 1.15 && rho < 1.35).toBe(true);
    }
  });

  it('cools the weather temperature with altitude (6.5 K/km) and derives pressure from altitude', () => {
    const a = estimateAtmosphere({ altitudeM: 1000 }, CLEAR);
    expect(a.temperatureC).toBeCloseTo(18.5, 9);
    expect(Math.abs(a.pressureKPa - 89.87)).toBeLessThan(0.01);
    expect(a.estimated).toEqual(['temperature', 'pressure', 'humidity', 'density']);
  });

  it('derives altitude from a given pressure', () => {
    const a = estimateAtmosphere({ pressureKPa: pressureFromAltitudeKPa(2500) }, CLEAR);
    expect(Math.abs(a.altitudeM - 2500)).toBeLessThan(1e-6);
    expect(a.estimated).toEqual(['temperature', 'humidity', 'altitude', 'density']);
  });

  it('a given density wins; the others are still estimated for display', () => {
    const a = estimateAtmosphere({ densityKgPerM3: 0.9 }, { kind: 'snow', intensity: 1 });
    expect(a.densityKgPerM3).toBe(0.9);
    expect(a.temperatureC).toBe(-10);
    expect(a.estimated).toEqual(['temperature', 'pressure', 'humidity', 'altitude']);
  });

  it('property: never NaN/Infinity, density > 0, for any valid inputs and weather', () => {
    const opt = (min: number, max: number) =>
      fc.option(fc.double({ min, max, noNaN: true }), { nil: undefined });
    const inputArb = fc.record({
      temperatureC: opt(-60, 60),
      pressureKPa: opt(30, 110),
      humidityPercent: opt(0, 100),
      altitudeM: opt(-500, 10000),
      densityKgPerM3: opt(0.3, 1.6),
    });
    const weatherArb = fc.record({
      kind: fc.constantFrom('clear', 'rain', 'snow', 'fog' as const),
      intensity: fc.double({ min: 0, max: 1, noNaN: true }),
    });
    fc.assert(
      fc.property(inputArb, weatherArb, (raw, weather) => {
        const input: AtmosphereInput = Object.fromEntries(
          Object.entries(raw).filter(([, v]) => v !== undefined),
        ) as AtmosphereInput;
        const a = estimateAtmosphere(input, weather);
        for (const v of [a.temperatureC, a.pressureKPa, a.humidityPercent, a.altitudeM, a.densityKgPerM3]) {
          expect(Number.isFinite(v)).toBe(true);
        }
        expect(a.densityKgPerM3).toBeGreaterThan(0);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('checkAtmosphereValue', () => {
  const cases = [
    ['temperature', -60, 60, '°C'],
    ['pressure', 30, 110, 'kPa'],
    ['humidity', 0, 100, '%'],
    ['altitude', -500, 10000, 'm'],
    ['density', 0.3, 1.6, 'kg/m³'],
  ] as const;

  for (const [quantity, min, max, unit] of cases) {
    it(`${quantity}: accepts ${min}…${max} ${unit}, rejects outside and non-finite`, () => {
      expect(checkAtmosphereValue(quantity, min)).toEqual({ ok: true, value: min });
      expect(checkAtmosphereValue(quantity, max)).toEqual({ ok: true, value: max });
      const low = checkAtmosphereValue(quantity, min - 1);
      expect(low.ok).toBe(false);
      if (!low.ok)
        expect(low.error).toBe(`${quantity} must be between ${min} and ${max} ${unit} (got ${min - 1})`);
      expect(checkAtmosphereValue(quantity, max + 1).ok).toBe(false);
      const nan = checkAtmosphereValue(quantity, Number.NaN);
      expect(nan.ok).toBe(false);
      if (!nan.ok) expect(nan.error).toContain('finite');
      expect(checkAtmosphereValue(quantity, Infinity).ok).toBe(false);
    });
  }

  it('checkAtmosphereInput reports every problem', () => {
    const r = checkAtmosphereInput({ temperatureC: 99, humidityPercent: -1, pressureKPa: 100 });
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.error).toContain('temperature');
      expect(r.error).toContain('humidity');
      expect(r.error).not.toContain('pressure');
    }
    expect(checkAtmosphereInput({ altitudeM: 100 }).ok).toBe(true);
  });

  it('checkWeather validates kind and intensity', () => {
    expect(checkWeather('rain', 0.3)).toEqual({ ok: true, value: { kind: 'rain', intensity: 0.3 } });
    expect(checkWeather('hail', 0.3).ok).toBe(false);
    expect(checkWeather('fog', 1.5).ok).toBe(false);
    expect(checkWeather('fog', Number.NaN).ok).toBe(false);
  });
});
