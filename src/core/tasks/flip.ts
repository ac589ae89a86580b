/**
 * The Tello `flip l|r|f|b`: a real 360° roll or pitch flown open loop, then a recovery to the point
 * where it began. Phases: a short climb at high thrust; a spin with one side of the rotors high and
 * the other low until half a turn; the same differential reversed to brake until the turn is nearly
 * complete; then the cascade takes over, levels the drone and returns it to its starting point.
 */
import type { FlipDirection } from '../commands/command.ts';
import { mixRotorSpeeds } from '../control/mixer.ts';
import { wrapPi } from '../math/angles.ts';
import { WX, WY } from '../vehicle/state.ts';
import type { Drone } from '../sim/drone.ts';
import type { Task, TaskContext } from './task.ts';
import { hypot2, hypot3 } from '../math/hypot.ts';

const BOOST_S = 0.2;
const BOOST_FRACTION = 0.9;
const SPIN_LIFT_FRACTION = 0.6;
const SPIN_TORQUE_FRACTION = 0.35;
/** The cascade takes over this short of a full turn, rad (it levels the rest). */
const HAND_BACK_BEFORE_RAD = 0.35;
/** Flips need room to lose some height, m above the surface. */
export const MIN_FLIP_HEIGHT_M = 2;
const TIMEOUT_S = 20;

/** Body axis and sense of each flip: roll right is +x (right side down), forward is +y (nose down). */
const FLIP_AXIS: Record<FlipDirection, { readonly axis: 'roll' | 'pitch'; readonly sign: 1 | -1 }> = {
  r: { axis: 'roll', sign: 1 },
  l: { axis: 'roll', sign: -1 },
  f: { axis: 'pitch', sign: 1 },
  b: { axis: 'pitch', sign: -1 },
};

/** The task of `flip l|r|f|b` (see the module comment); refused below MIN_FLIP_HEIGHT_M. */
export function flipManeuver(direction: FlipDirection): Task {
  const { axis, sign } = FLIP_AXIS[direction];
  let phase: 'boost' | 'spin' | 'brake' | 'recover' = 'boost';
  let phaseStartS = 0;
  let startedS = 0;
  let turnedRad = 0;
  let previousRate = 0;
  const home: [number, number, number] = [0, 0, 0];
  let homeYawRad = 0;

  const rate = (drone: Drone): number => sign * (drone.state[axis === 'roll' ? WX : WY] ?? 0);
  const drive = (drone: Drone, liftFraction: number, torqueSign: number): void => {
    const wMax = drone.model.maxRotorSpeedRadPerS;
    const torque = torqueSign * sign * SPIN_TORQUE_FRACTION * wMax;
    mixRotorSpeeds(
      drone.airframe.frame,
      liftFraction * wMax,
      axis === 'roll' ? torque : 0,
      axis === 'pitch' ? torque : 0,
      0,
      wMax,
      drone.rotorCommand,
    );
  };

  return {
    start(drone: Drone, ctx: TaskContext) {
      const height = drone.z - ctx.surfaceBelow(drone.x, drone.y, drone.z);
      if (height < MIN_FLIP_HEIGHT_M)
        return `error too low to flip: need ${MIN_FLIP_HEIGHT_M} m above the surface`;
      const sp = drone.setpoint;
      home[0] = sp.targetX;
      home[1] = sp.targetY;
      home[2] = sp.targetZ;
      homeYawRad = sp.targetYawRad;
      phase = 'boost';
      phaseStartS = startedS = ctx.timeS;
      turnedRad = 0;
      previousRate = rate(drone);
      drone.setPhase('openLoop');
      drone.rotorCommand.fill(BOOST_FRACTION * drone.model.maxRotorSpeedRadPerS);
      return undefined;
    },
    update(drone: Drone, ctx: TaskContext) {
      if (drone.phase !== 'openLoop' && phase !== 'recover') return 'error flip interrupted';
      const now = rate(drone);
      turnedRad += 0.5 * (now + previousRate) * ctx.controlPeriodS;
      previousRate = now;
      if (phase === 'boost' && ctx.timeS - phaseStartS >= BOOST_S) {
        phase = 'spin';
        turnedRad = 0;
      }
      if (phase === 'spin' && turnedRad >= Math.PI) phase = 'brake';
      if (phase === 'brake' && (turnedRad >= 2 * Math.PI - HAND_BACK_BEFORE_RAD || now <= 0)) {
        phase = 'recover';
        drone.setPhase('flying');
        const sp = drone.setpoint;
        sp.mode = 'position';
        sp.targetX = home[0];
        sp.targetY = home[1];
        sp.targetZ = home[2];
        // Back to the heading it had, by the short way (the Euler yaw is re-read after the flip).
        const yaw = drone.headingUnwrappedRad;
        sp.targetYawRad = yaw + wrapPi(homeYawRad - yaw);
        sp.feedForwardVelocityX = sp.feedForwardVelocityY = sp.feedForwardVelocityZ = 0;
      }
      if (phase === 'spin') drive(drone, SPIN_LIFT_FRACTION, 1);
      else if (phase === 'brake') drive(drone, SPIN_LIFT_FRACTION, -1);
      else if (phase === 'recover') {
        const sp = drone.setpoint;
        const still = hypot3(drone.x - sp.targetX, drone.y - sp.targetY, drone.z - sp.targetZ) < 0.05;
        if (still && hypot2(drone.state[WX] ?? 0, drone.state[WY] ?? 0) < 0.05) return 'ok';
      }
      return ctx.timeS - startedS > TIMEOUT_S ? 'error Run timeout' : undefined;
    },
  };
}
