import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { Environment, parseEnvQuantity } from '../../../src/core/environment/environment.ts';
import { pressureFromAltitudeKPa } from '../../../src/core/environment/atmosphere.ts';
import type { EnvQuantity, WindSpec } from '../../../src/core/environment/types.ts';

const CALM: WindSpec = { speedMps: 0, fromDeg: 0, changes: [], turbulence: undefined };
const clear = () => new Environment({}, { kind: 'clear', intensity: 0 }, CALM, 1);

describe('Environment', () => {
  it('starts from the estimate of what was given', () => {
    const env = new Environment(
      { temperatureC: 25, pressureKPa: 101.325, humidityPercent: 0 },
      { kind: 'clear', intensity: 0 },
      CALM,
      1,
    );
    expect(Math.abs(env.densityKgPerM3 - 1.1839)).toBeLessThan(0.001);
    expect(env.atmosphere.estimated).toEqual(['altitude', 'density']);
    expect(env.weather).toEqual({ kind: 'clear', intensity: 0 });
    expect(Math.abs(clear().densityKgPerM3 - 1.1769)).toBeLessThan(0.001);
  });

  it('setWeather re-estimates only what the user did not give', () => {
    const env = new Environment({ humidityPercent: 40 }, { kind: 'clear', intensity: 0 }, CALM, 1);
    const r = env.setWeather('snow', 1);
    expect(r.ok).toBe(true);
    expect(env.atmosphere.temperatureC).toBe(-10);
    expect(env.atmosphere.humidityPercent).toBe(40);
    expect(env.weather).toEqual({ kind: 'snow', intensity: 1 });
    expect(env.densityKgPerM3).toBeGreaterThan(1.3);
  });

  it('setWeather with a bad intensity returns an error and changes nothing', () => {
    const env = clear();
    const before = env.atmosphere;
    const r = env.setWeather('rain', 2);
    expect(r).toEqual({ ok: false, error: 'weather intensity must be between 0 and 1 (got 2)' });
    expect(env.atmosphere).toBe(before);
    expect(env.weather.kind).toBe('clear');
  });

  it('setting altitude re-derives pressure unless pressure was given', () => {
    const env = clear();
    const r = env.setQuantity('altitude', 1000);
    expect(r.ok).toBe(true);
    expect(Math.abs(env.atmosphere.pressureKPa - 89.87)).toBeLessThan(0.01);
    expect(env.atmosphere.temperatureC).toBeCloseTo(18.5, 9);
    expect(env.densityKgPerM3).toBeLessThan(1.1);
    env.setQuantity('pressure', 95);
    env.setQuantity('altitude', 3000);
    expect(env.atmosphere.pressureKPa).toBe(95);
    expect(env.atmosphere.altitudeM).toBe(3000);
  });

  it('setting pressure alone derives the altitude', () => {
    const env = clear();
    env.setQuantity('pressure', pressureFromAltitudeKPa(1500));
    expect(Math.abs(env.atmosphere.altitudeM - 1500)).toBeLessThan(1e-6);
    expect(env.atmosphere.estimated).toEqual(['temperature', 'humidity', 'altitude', 'density']);
  });

  it('setting density pins it through weather changes; unsetQuantity estimates it again', () => {
    const env = clear();
    env.setQuantity('density', 0.8);
    expect(env.densityKgPerM3).toBe(0.8);
    expect(env.atmosphere.estimated).not.toContain('density');
    env.setWeather('fog', 1);
    expect(env.densityKgPerM3).toBe(0.8);
    expect(env.input).toEqual({ densityKgPerM3: 0.8 });
    env.unsetQuantity('density');
    expect(env.densityKgPerM3).toBeGreaterThan(1.2);
    expect(env.input).toEqual({});
  });

  it('property: setQuantity with a bad value returns an error and leaves the atmosphere unchanged', () => {
    const bad: Record<EnvQuantity, fc.Arbitrary<number>> = {
      temperature: fc.oneof(
        fc.double({ max: -60.0001, noNaN: true }),
        fc.double({ min: 60.0001, noNaN: true }),
      ),
      pressure: fc.oneof(fc.double({ max: 29.999, noNaN: true }), fc.double({ min: 110.001, noNaN: true })),
      humidity: fc.oneof(fc.double({ max: -0.001, noNaN: true }), fc.double({ min: 100.001, noNaN: true })),
      altitude: fc.oneof(fc.double({ max: -500.01, noNaN: true }), fc.double({ min: 10000.01, noNaN: true })),
      density: fc.oneof(fc.double({ max: 0.2999, noNaN: true }), fc.double({ min: 1.6001, noNaN: true })),
    };
    const quantityAndValue = fc.oneof(
      ...(Object.keys(bad) as EnvQuantity[]).map((q) =>
        fc.tuple(fc.constant(q), fc.oneof(bad[q], fc.constantFrom(Number.NaN, Infinity, -Infinity))),
      ),
    );
    const env = new Environment({ temperatureC: 12 }, { kind: 'rain', intensity: 0.4 }, CALM, 1);
    const snapshot = structuredClone(env.atmosphere);
    fc.assert(
      fc.property(quantityAndValue, ([quantity, value]) => {
        const before = env.atmosphere;
        const r = env.setQuantity(quantity, value);
        expect(r.ok).toBe(false);
        if (!r.ok) expect(r.error).toContain(quantity);
        expect(env.atmosphere).toBe(before);
      }),
      { numRuns: 1000 },
    );
    expect(env.atmosphere).toEqual(snapshot);
    expect(env.input).toEqual({ temperatureC: 12 });
  });

  it('setWind validates and sets the mean wind; windOff stills the air', () => {
    const env = new Environment(
      {},
      { kind: 'clear', intensity: 0 },
      { speedMps: 2, fromDeg: 0, changes: [], turbulence: { intensityMps: 1, lengthScaleM: 20 } },
      7,
    );
    expect(env.setWind(61, 90)).toEqual({
      ok: false,
      error: 'wind speed must be between 0 and 60 m/s (got 61)',
    });
    expect(env.setWind(5, -1)).toEqual({
      ok: false,
      error: 'wind direction must be between 0 and 360 degrees (got -1)',
    });
    expect(env.meanWind).toEqual({ speedMps: 2, fromDeg: 0 });
    expect(env.setWind(5, 360)).toEqual({ ok: true, value: { speedMps: 5, fromDeg: 0 } });
    env.windOff();
    env.advance(0.001, 0.001);
    const v = new Float64Array(3);
    env.wind.velocityWorld(v, new Float64Array(3));
    expect(Array.from(v)).toEqual([0, 0, 0]);
    expect(env.meanWind).toEqual({ speedMps: 0, fromDeg: 0 });
  });

  it('parseEnvQuantity accepts the five names', () => {
    expect(parseEnvQuantity('density')).toEqual({ ok: true, value: 'density' });
    const r = parseEnvQuantity('rho');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toContain('temperature, pressure, humidity, altitude, density');
  });
});
