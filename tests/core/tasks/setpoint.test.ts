/** tasks/setpoint.ts: the command setpoint's fields, each its own number in the block behind them. */
import { describe, expect, it } from 'vitest';
import { createCommandSetpoint, type CommandSetpoint } from '../../../src/core/tasks/setpoint.ts';
import { command, simOf } from '../../support/sim.ts';

type NumberField = Exclude<keyof CommandSetpoint, 'mode'>;
const FIELDS: readonly NumberField[] = [
  'targetX',
  'targetY',
  'targetZ',
  'targetYawRad',
  'speedLimitMps',
  'descentRateMps',
  'feedForwardVelocityX',
  'feedForwardVelocityY',
  'feedForwardVelocityZ',
  'feedForwardAccelerationX',
  'feedForwardAccelerationY',
  'feedForwardAccelerationZ',
  'stickForwardMps',
  'stickLeftMps',
  'stickUpMps',
  'yawRateRadPerS',
];

describe('command setpoint', () => {
  it('starts holding the origin at 1 m/s in position mode', () => {
    const sp = createCommandSetpoint();
    expect(sp.mode).toBe('position');
    for (const f of FIELDS) expect(sp[f]).toBe(f === 'speedLimitMps' ? 1 : 0);
  });

  it('keeps every field apart, to the bit (−0, fractions, infinities)', () => {
    const sp = createCommandSetpoint();
    const values = FIELDS.map((_, i) => (i === 3 ? -0 : i === 7 ? Infinity : (i + 1) * 0.1 - 1e-17 * i));
    FIELDS.forEach((f, i) => (sp[f] = values[i] ?? 0));
    FIELDS.forEach((f, i) => expect(Object.is(sp[f], values[i])).toBe(true));
    sp.mode = 'sticks';
    expect(sp.mode).toBe('sticks');
    const other = createCommandSetpoint();
    for (const f of FIELDS) expect(other[f]).toBe(f === 'speedLimitMps' ? 1 : 0);
  });

  it('writes its named fields to JSON, not the block behind them', () => {
    const sp = createCommandSetpoint();
    sp.targetX = 1.25;
    const json = JSON.parse(JSON.stringify(sp)) as Record<string, unknown>;
    expect(Object.keys(json).sort()).toEqual(['mode', ...FIELDS].sort());
    expect(json['targetX']).toBe(1.25);
    expect(json['speedLimitMps']).toBe(1);
  });

  it("a DroneView's setpoint spreads, serialises and clones with every named field", () => {
    const sim = simOf('default');
    const view = sim.drones[0];
    if (view === undefined) throw new Error('no drone');
    expect(command(sim, 'takeoff')).toBe('ok');
    sim.submit('forward 100');
    sim.step();
    const sp = view.setpoint;
    const expected = Object.fromEntries([['mode', sp.mode], ...FIELDS.map((f) => [f, sp[f]])]);
    expect(sp.targetX).not.toBe(0);
    expect({ ...sp }).toEqual(expected);
    expect(JSON.parse(JSON.stringify(sp))).toEqual(expected);
    expect(structuredClone(sp)).toEqual(expected);
    expect(Object.keys(sp)).not.toContain('values');
  });
});
