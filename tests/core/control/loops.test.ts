/**
 * The cascade's units one by one (src/core/control: positionControl, velocityControl, attitudeControl,
 * rateControl), each against the paper's equation it implements, in our frames (world ENU, REP-103).
 */
import { describe, expect, it } from 'vitest';
import { desiredRates, desiredVelocity, RateControl, VelocityControl } from '../../support/controlLoops.ts';
import type { ControllerSetpoint } from '../../../src/core/control/controller.ts';
import { CASCADE_LIMITS, TABLE_4_GAINS } from '../../../src/core/control/gains.ts';
import { APC_450_AIRFRAME } from '../../../src/core/index.ts';

const RAD = Math.PI / 180;
const POSITION_GAINS = {
  horizontalPerS: TABLE_4_GAINS.horizontalPosition.kp,
  verticalPerS: TABLE_4_GAINS.verticalPosition.kp,
};

function setpoint(over: Partial<ControllerSetpoint> = {}): ControllerSetpoint {
  return {
    mode: 'position',
    positionWorldM: [0, 0, 0],
    velocityFeedForwardWorldMps: [0, 0, 0],
    accelerationFeedForwardWorldMps2: [0, 0, 0],
    stickVelocityHeadingMps: [0, 0, 0],
    yawRad: 0,
    yawRateRadPerS: 0,
    speedLimitMps: 10,
    descentRateMps: 0,
    ...over,
  };
}

describe('position → velocity (paper eqs. 22, 24)', () => {
  const out = new Float64Array(3);
  it('demands P_hv·error horizontally and P_vv·error vertically, plus the feed-forward', () => {
    desiredVelocity(
      POSITION_GAINS,
      setpoint({ positionWorldM: [1, -2, 0.5], velocityFeedForwardWorldMps: [0.1, 0, 0] }),
      [0, 0, 0],
      0,
      APC_450_AIRFRAME,
      out,
    );
    expect(out[0]).toBeCloseTo(0.28 * 1 + 0.1, 12);
    expect(out[1]).toBeCloseTo(0.28 * -2, 12);
    expect(out[2]).toBeCloseTo(1.4 * 0.5, 12);
  });
  it('caps the horizontal demand at the commanded speed, keeping its direction, and the vertical at ±v_max', () => {
    desiredVelocity(
      POSITION_GAINS,
      setpoint({ positionWorldM: [30, 40, 100], speedLimitMps: 2 }),
      [0, 0, 0],
      0,
      APC_450_AIRFRAME,
      out,
    );
    expect(Math.hypot(out[0] ?? 0, out[1] ?? 0)).toBeCloseTo(2, 12);
    expect((out[1] ?? 0) / (out[0] ?? 1)).toBeCloseTo(40 / 30, 12);
    expect(out[2]).toBe(APC_450_AIRFRAME.maxVerticalSpeedMps);
  });
  it('turns stick velocities with the heading (forward at 90° is north) and descends at the landing rate', () => {
    desiredVelocity(
      POSITION_GAINS,
      setpoint({ mode: 'sticks', stickVelocityHeadingMps: [1, 0, 0] }),
      [0, 0, 0],
      90 * RAD,
      APC_450_AIRFRAME,
      out,
    );
    expect(out[0]).toBeCloseTo(0, 12);
    expect(out[1]).toBeCloseTo(1, 12);
    desiredVelocity(POSITION_GAINS, setpoint({ descentRateMps: 0.7 }), [0, 0, 3], 0, APC_450_AIRFRAME, out);
    expect(out[2]).toBe(-0.7);
  });
});

describe('velocity → tilt and lift (paper eqs. 23, 25)', () => {
  const tilt = { pitchDeg: 0, rollDeg: 0, liftRadPerS: 0 };
  const hover = 541.57;
  const wMax = APC_450_AIRFRAME.maxRotorSpeedRadPerS;
  it('tilts nose down to speed up forward, right side down to go right, by a = g·θ, within ±30°', () => {
    const v = new VelocityControl({ kp: 1, ki: 0, kd: 0 }, { kp: 0, ki: 0, kd: 0 });
    // 0.98 m/s² forward (east, heading east): pitch +5.73°; no roll.
    v.update([0.98, 0, 0], [0, 0, 0], 0, 0, 0, 9.8, hover, wMax, 1, tilt);
    expect(tilt.pitchDeg).toBeCloseTo(0.1 / RAD, 9);
    expect(tilt.rollDeg).toBeCloseTo(0, 12);
    // Heading north, the same demand east is to the right: roll right side down (+).
    v.update([0.98, 0, 0], [0, 0, 0], 0, 0, 90 * RAD, 9.8, hover, wMax, 1, tilt);
    expect(tilt.rollDeg).toBeGreaterThan(5);
    v.update([100, 0, 0], [0, 0, 0], 0, 0, 0, 9.8, hover, wMax, 1, tilt);
    expect(tilt.pitchDeg).toBe(CASCADE_LIMITS.maxTiltDeg);
  });
  it('lifts around the hover rotor speed, bounded to 5–95 % of ω_max', () => {
    const v = new VelocityControl({ kp: 0, ki: 0, kd: 0 }, { kp: 80, ki: 0, kd: 0 });
    v.update([0, 0, 0.5], [0, 0, 0], 0, 0, 0, 9.8, hover, wMax, 1, tilt);
    expect(tilt.liftRadPerS).toBeCloseTo(hover + 80 * 0.5, 9);
    v.update([0, 0, 100], [0, 0, 0], 0, 0, 0, 9.8, hover, wMax, 1, tilt);
    expect(tilt.liftRadPerS).toBeCloseTo(CASCADE_LIMITS.maxLiftFraction * wMax, 9);
  });
});

describe('attitude → rates (paper eqs. 26–28)', () => {
  const out = { rollDegPerS: 0, pitchDegPerS: 0, yawDegPerS: 0 };
  const gains = { tiltPerS: 1.6, yawPerS: 1.4 };
  it('is proportional in degrees, and saturates a long yaw error to 90° so the turn goes the commanded way', () => {
    desiredRates(gains, 10, -5, 0, 0, 0, 0, undefined, out);
    expect(out.rollDegPerS).toBeCloseTo(16, 12);
    expect(out.pitchDegPerS).toBeCloseTo(-8, 12);
    // cw 270 from heading 0: the target is −270°; the loop turns clockwise at its 90° saturation.
    desiredRates(gains, 0, 0, 0, 0, -270 * RAD, 0, undefined, out);
    expect(out.yawDegPerS).toBeCloseTo(-1.4 * 90, 9);
  });
  it('follows a commanded yaw rate (rc) instead of the yaw target', () => {
    desiredRates(gains, 0, 0, 0, 0, 0, 0, 0.5, out);
    expect(out.yawDegPerS).toBeCloseTo(0.5 / RAD, 9);
  });
});

describe('rates → rotor-speed offsets (paper eqs. 26–28, §3.3.7)', () => {
  it('is a PID on the rate error in deg/s, scaled, each offset within ±25 % of ω_max', () => {
    const wMax = APC_450_AIRFRAME.maxRotorSpeedRadPerS;
    const r = new RateControl({ kp: 0.7, ki: 0, kd: 0 }, { kp: 12, ki: 0, kd: 0 }, wMax);
    const out = { rollRadPerS: 0, pitchRadPerS: 0, yawRadPerS: 0 };
    const scales = { roll: 1, pitch: 2, yaw: 1 };
    r.update({ rollDegPerS: 10, pitchDegPerS: 10, yawDegPerS: 0 }, [0, 0, 0], scales, out);
    expect(out.rollRadPerS).toBeCloseTo(7, 9);
    expect(out.pitchRadPerS).toBeCloseTo(14, 9);
    r.update({ rollDegPerS: 0, pitchDegPerS: 0, yawDegPerS: 1000 }, [0, 0, 0], scales, out);
    expect(out.yawRadPerS).toBeCloseTo(CASCADE_LIMITS.maxTorqueFraction * wMax, 9);
    // A measured rate reduces the error: 10 deg/s measured against 10 desired gives no offset.
    const fresh = new RateControl({ kp: 0.7, ki: 0, kd: 0 }, { kp: 12, ki: 0, kd: 0 }, wMax);
    fresh.update({ rollDegPerS: 10, pitchDegPerS: 0, yawDegPerS: 0 }, [10 * RAD, 0, 0], scales, out);
    expect(out.rollRadPerS).toBeCloseTo(0, 9);
  });
});
