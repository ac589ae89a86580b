/**
 * The control period allocates nothing in steady flight (issue 11): the paper's cascade through the
 * drone's FlightControl (setpoint copy, heading, the guarded controller call, the output checks); the
 * tasks that write the setpoint are not measured here. Measured as the heap's growth over many periods
 * (no GC can hide it: a window during which V8 ran a collection, as its GCProfiler reports, is
 * dropped); the old code allocated about 950 bytes per drone and period.
 */
import { GCProfiler } from 'node:v8';
import { describe, expect, it } from 'vitest';
import { CascadeController } from '../../../src/core/control/cascade.ts';
import { FlightControl } from '../../../src/core/sim/flightControl.ts';
import { createCommandSetpoint } from '../../../src/core/tasks/setpoint.ts';
import { APC_450_AIRFRAME } from '../../../src/core/vehicle/airframe.ts';
import { buildVehicleModel, hoverRotorSpeedRadPerS } from '../../../src/core/vehicle/model.ts';
import { initialState, ROTOR0, STATE_SIZE } from '../../../src/core/vehicle/state.ts';

/**
 * Fewest bytes the heap grew by over `periods` calls of `run`, over windows during which no GC ran
 * (a collection frees what the window allocated, so its heap growth would understate it).
 */
function bytesPer(run: (i: number) => void, periods: number): number {
  for (let i = 0; i < 20_000; i++) run(i); // warm-up: every function optimised
  let best = Infinity;
  for (let window = 0; window < 16; window++) {
    const gcs = new GCProfiler();
    gcs.start();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < periods; i++) run(i);
    const grown = process.memoryUsage().heapUsed - before;
    const collected = gcs.stop().statistics.length > 0;
    if (!collected && grown >= 0) best = Math.min(best, grown);
  }
  if (best === Infinity) throw new Error('a GC ran during every window: no window measures the heap');
  return best / periods;
}

describe('the control period', () => {
  it('allocates nothing per period with the paper cascade', () => {
    const model = buildVehicleModel(APC_450_AIRFRAME);
    const state = new Float64Array(STATE_SIZE);
    state.set(initialState([0, 0, 2], 0.3));
    state.fill(hoverRotorSpeedRadPerS(model, 1.225), ROTOR0, ROTOR0 + 4);
    const flight = new FlightControl(model, state, new CascadeController(model), 'paper-table4', 0.02);
    const sp = createCommandSetpoint();
    sp.targetX = 1.5;
    sp.targetY = -0.7;
    sp.targetZ = 2.2;
    sp.targetYawRad = 0.9;
    sp.speedLimitMps = 1;
    sp.feedForwardAccelerationZ = 0.1;
    flight.reset(sp);
    const rotors = new Float64Array(4);
    const perPeriod = bytesPer((i) => {
      state[0] = 0.001 * (i % 100); // the state moves a little
      // Constant time and density: a number computed here would be boxed for the call (the simulation
      // boxes them once per period for all drones, not per drone).
      flight.update(sp, 0.5, 0.98, rotors);
    }, 5000);
    expect(flight.takeFault()).toBeUndefined();
    expect(Number.isFinite(rotors[0])).toBe(true);
    expect(perPeriod).toBeLessThan(8); // bytes; the old path allocated ~950
  });
});
