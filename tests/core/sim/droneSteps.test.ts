/**
 * The per-drone array work of a step (sim/droneSteps.ts): which drones are integrated, and what each
 * reports to the simulation's thread — nothing for a drone flying clear of everything, a bit for a
 * take-off, a drone near a surface or an obstacle, an empty battery in flight.
 */
import { describe, expect, it } from 'vitest';
import {
  beginDrones,
  endDrones,
  PHASE_FLYING,
  REPORT_BATTERY_EMPTY,
  REPORT_NEAR_OBSTACLE,
  REPORT_NEAR_SURFACE,
  REPORT_TOOK_OFF,
  stepDrones,
} from '../../../src/core/sim/droneSteps.ts';
import { APC_450_AIRFRAME } from '../../../src/core/vehicle/airframe.ts';
import { Fleet } from '../../../src/core/vehicle/fleet.ts';
import { buildVehicleModel, hoverRotorSpeedRadPerS } from '../../../src/core/vehicle/model.ts';
import { PZ, QW, ROTOR0, VX, VZ } from '../../../src/core/vehicle/state.ts';

const DT_S = 0.001;
const model = buildVehicleModel(APC_450_AIRFRAME);
const hover = hoverRotorSpeedRadPerS(model, 1.293);

/** `count` level drones at height `z`, hovering (rotors at hover) and flying, a full battery each. */
function hovering(count: number, z: number): Fleet {
  const fleet = new Fleet(Array.from({ length: count }, () => model));
  for (let d = 0; d < count; d++) {
    const s = fleet.stateOf(d);
    s[PZ] = z;
    s[QW] = 1;
    s.fill(hover, ROTOR0, ROTOR0 + 4);
    fleet.rotorCommandOf(d).fill(hover);
    fleet.phase[d] = PHASE_FLYING;
    fleet.batteryEnergyJ[d] = 1000;
  }
  fleet.highestSurfaceM[0] = 2;
  return fleet;
}

describe('the per-drone step on the fleet', () => {
  it('reports nothing for drones flying clear of every surface and obstacle', () => {
    const fleet = hovering(3, 5);
    fleet.clearOfObstaclesM.fill(2.5);
    stepDrones(fleet, DT_S, 0, 3);
    expect(Array.from(fleet.report)).toEqual([0, 0, 0]);
    expect(Array.from(fleet.integrate)).toEqual([1, 1, 1]);
    expect(fleet.motorTimeS[0]).toBe(DT_S);
    expect(fleet.batteryEnergyJ[0] ?? 0).toBeLessThan(1000);
  });

  it('reports a take-off above every surface, a drone at or below the highest one, and one near an obstacle', () => {
    const fleet = hovering(3, 5);
    fleet.onSurface[0] = 1; // was resting: now 5 m up
    fleet.stateOf(1)[PZ] = 1.5; // below the highest surface (2 m)
    fleet.clearOfObstaclesM[2] = 6; // low enough to touch an obstacle
    stepDrones(fleet, DT_S, 0, 3);
    expect(fleet.report[0]).toBe(REPORT_TOOK_OFF);
    expect(fleet.onSurface[0]).toBe(0);
    expect(fleet.report[1]).toBe(REPORT_NEAR_SURFACE);
    expect(fleet.report[2]).toBe(REPORT_NEAR_OBSTACLE);
  });

  it('skips a drone resting with its motors off, and reports an empty battery only in flight', () => {
    const fleet = hovering(3, 0);
    for (let d = 0; d < 3; d++) {
      fleet.onSurface[d] = 1;
      fleet.stateOf(d).fill(0, ROTOR0, ROTOR0 + 4);
      fleet.rotorCommandOf(d).fill(0);
      fleet.batteryEnergyJ[d] = 0;
    }
    fleet.phase[1] = 0; // grounded
    fleet.stateOf(2)[VZ] = -0.1; // still moving: integrated
    beginDrones(fleet, 0, 3);
    expect(Array.from(fleet.integrate)).toEqual([0, 0, 1]);
    endDrones(fleet, DT_S, 0, 3);
    expect(fleet.report[0]).toBe(REPORT_BATTERY_EMPTY);
    expect(fleet.report[1]).toBe(0);
    expect((fleet.report[2] ?? 0) & REPORT_BATTERY_EMPTY).toBe(REPORT_BATTERY_EMPTY);
    expect(fleet.motorTimeS[2]).toBe(0); // not spinning
  });

  it('gives the acceleration of the step, and the same bits over any split of the drones', () => {
    const whole = hovering(5, 5);
    const split = hovering(5, 5);
    for (const f of [whole, split]) for (let d = 0; d < 5; d++) f.airVelocityWorldMps[3 * d] = d;
    for (let k = 0; k < 50; k++) {
      stepDrones(whole, DT_S, 0, 5);
      stepDrones(split, DT_S, 3, 5);
      stepDrones(split, DT_S, 0, 3);
    }
    expect(Array.from(split.state)).toEqual(Array.from(whole.state));
    expect(Array.from(split.accelerationWorld)).toEqual(Array.from(whole.accelerationWorld));
    expect(Array.from(split.batteryEnergyJ)).toEqual(Array.from(whole.batteryEnergyJ));
    // The air pushes drone 4 east: its acceleration is the velocity it gained in the last step over dt.
    expect(whole.accelerationWorld[12] ?? 0).toBeGreaterThan(0);
    const v = whole.stateOf(4)[VX] ?? 0;
    stepDrones(whole, DT_S, 0, 5);
    expect(whole.accelerationWorld[12]).toBe(((whole.stateOf(4)[VX] ?? 0) - v) / DT_S);
  });
});
