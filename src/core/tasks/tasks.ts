/**
 * What each drone command does in flight (the Task contract is in task.ts): straight moves, turns,
 * arcs, takeoff and landing through the setpoint; `rc` sticks; open-loop `motors`; flips (flip.ts);
 * instant answers (reads, `speed`). Units SI (the parser converted the Tello text), world ENU,
 * body FLU.
 */
import { MOVE_AXES, type DroneCommand } from '../commands/command.ts';
import { jumpTask, padCurveTask, padGoTask } from '../pads/tasks.ts';
import { RAD_PER_DEG } from '../math/angles.ts';
import type { Drone } from '../sim/drone.ts';
import { ARRIVAL, arrivedAt, yawArrived } from './arrival.ts';
import { curvePath, type CurvePath } from './curve.ts';
import { flipManeuver } from './flip.ts';
import { stillAirDragMps2 } from '../vehicle/model.ts';
import { readValue } from './readings.ts';
import { straightProfile, type ProfilePoint, type StraightProfile } from './trajectory.ts';
import type { Task, TaskContext } from './task.ts';
import { hypot2, hypot3 } from '../math/hypot.ts';

/** Lowest height above the surface that a move may aim for, m. */
const MIN_TARGET_HEIGHT_M = 0.1;
/** Yaw rate at full `rc` yaw stick, rad/s. */
const RC_MAX_YAW_RATE_RAD_PER_S = 90 * RAD_PER_DEG;

const instant = (reply: (drone: Drone, ctx: TaskContext) => string): Task => ({
  start: reply,
  update: reply,
});

/**
 * Flies to a world point at a speed and waits for arrival (all straight moves). With the airframe's
 * `step` profile the setpoint jumps to the target (the paper, §3.3.5); with `trajectory` it travels
 * there on the straight-move profile of trajectory.ts (speed up, cruise at the commanded speed, slow
 * down), its velocity and acceleration fed forward to the controller, so the move answers about
 * distance/speed + one ramp after it began, as on a Tello.
 */
function flyTo(target: (drone: Drone) => [number, number, number], speedMps: number | undefined): Task {
  let deadline = 0;
  const from: [number, number, number] = [0, 0, 0];
  const unit: [number, number, number] = [0, 0, 0];
  const point: ProfilePoint = { distanceM: 0, speedMps: 0, accelerationMps2: 0 };
  let profile: StraightProfile | undefined;
  let startS = 0;
  return {
    start(drone, ctx) {
      const [x, y, z] = target(drone);
      if (z < ctx.surfaceBelow(x, y, drone.z) + MIN_TARGET_HEIGHT_M)
        return 'error out of range: target is below the surface';
      const sp = drone.setpoint;
      const speed = speedMps ?? drone.speedMps;
      const distance = hypot3(x - sp.targetX, y - sp.targetY, z - sp.targetZ);
      from[0] = sp.targetX;
      from[1] = sp.targetY;
      from[2] = sp.targetZ;
      const scale = distance > 0 ? 1 / distance : 0;
      unit[0] = (x - from[0]) * scale;
      unit[1] = (y - from[1]) * scale;
      unit[2] = (z - from[2]) * scale;
      startS = ctx.timeS;
      profile =
        drone.airframe.moveProfile === 'trajectory' && distance > 0
          ? straightProfile(distance, speed)
          : undefined;
      sp.mode = 'position';
      sp.speedLimitMps = speed;
      sp.descentRateMps = 0;
      sp.feedForwardVelocityX = sp.feedForwardVelocityY = sp.feedForwardVelocityZ = 0;
      sp.feedForwardAccelerationX = sp.feedForwardAccelerationY = sp.feedForwardAccelerationZ = 0;
      if (profile === undefined) {
        sp.targetX = x;
        sp.targetY = y;
        sp.targetZ = z;
      }
      deadline =
        ctx.timeS +
        (profile?.durationS ?? 0) +
        (distance / Math.min(speed, 2.5)) * ARRIVAL.timeoutFactor +
        ARRIVAL.timeoutMarginS;
      return undefined;
    },
    update(drone, ctx) {
      const sp = drone.setpoint;
      if (profile !== undefined) {
        const elapsedS = ctx.timeS - startS;
        const { distanceM, speedMps, accelerationMps2 } = profile.at(elapsedS, point);
        sp.targetX = from[0] + distanceM * unit[0];
        sp.targetY = from[1] + distanceM * unit[1];
        sp.targetZ = from[2] + distanceM * unit[2];
        sp.feedForwardVelocityX = speedMps * unit[0];
        sp.feedForwardVelocityY = speedMps * unit[1];
        sp.feedForwardVelocityZ = speedMps * unit[2];
        // The profile's acceleration plus what holds its speed against still air (body drag and side thrust).
        const density = ctx.atmosphere.densityKgPerM3;
        const level = hypot2(unit[0], unit[1]);
        const dragLevel =
          level > 0 ? stillAirDragMps2(drone.model, speedMps * level, density, true) / level : 0;
        const dragUp = stillAirDragMps2(drone.model, speedMps * Math.abs(unit[2]), density, false);
        sp.feedForwardAccelerationX = (accelerationMps2 + dragLevel) * unit[0];
        sp.feedForwardAccelerationY = (accelerationMps2 + dragLevel) * unit[1];
        sp.feedForwardAccelerationZ = accelerationMps2 * unit[2] + Math.sign(unit[2]) * dragUp;
        // The feed-forward carries the drone; the position loop only trims (as for `curve`).
        sp.speedLimitMps = Math.max(drone.speedMps, profile.cruiseMps) + 0.5;
        if (elapsedS < profile.durationS) return ctx.timeS > deadline ? 'error Run timeout' : undefined;
      }
      if (arrivedAt(drone, sp.targetX, sp.targetY, sp.targetZ) && yawArrived(drone)) return 'ok';
      return ctx.timeS > deadline ? 'error Run timeout' : undefined;
    },
  };
}

/** Body-frame offset (x forward, y left, z up, m) added to the current setpoint, rotated by its yaw. */
function relative(xM: number, yM: number, zM: number): (drone: Drone) => [number, number, number] {
  return (drone) => {
    const sp = drone.setpoint;
    const c = Math.cos(sp.targetYawRad);
    const s = Math.sin(sp.targetYawRad);
    return [sp.targetX + c * xM - s * yM, sp.targetY + s * xM + c * yM, sp.targetZ + zM];
  };
}

function takeoff(): Task {
  let deadline = 0;
  return {
    start(drone, ctx) {
      drone.takeoffSurfaceM = ctx.surfaceBelow(drone.x, drone.y, drone.z);
      drone.holdHere();
      drone.setpoint.targetZ = drone.takeoffSurfaceM + drone.airframe.takeoffHeightM;
      drone.setPhase('flying');
      deadline = ctx.timeS + 20;
      return undefined;
    },
    update(drone, ctx) {
      const sp = drone.setpoint;
      if (arrivedAt(drone, sp.targetX, sp.targetY, sp.targetZ)) return 'ok';
      return ctx.timeS > deadline ? 'error Run timeout' : undefined;
    },
  };
}

function land(): Task {
  return {
    start(drone) {
      if (drone.phase === 'openLoop') drone.setPhase('flying');
      drone.holdHere();
      return undefined;
    },
    update(drone, ctx) {
      if (drone.onSurface) {
        // The simulation already cut the motors at touchdown; this covers a drone that was resting.
        drone.setPhase('grounded');
        return 'ok';
      }
      const height = drone.z - ctx.surfaceBelow(drone.x, drone.y, drone.z);
      // Descend quickly when high, gently near the surface (well below the crash speed).
      drone.setpoint.descentRateMps = Math.min(1.5, Math.max(0.4, 0.7 * height));
      return undefined;
    },
  };
}

/** The turn rate a rotation's timeout allows for, rad/s (30°/s). */
const ROTATE_TIMEOUT_RATE_RAD_PER_S = 30 * RAD_PER_DEG;

function rotate(clockwise: boolean, angleRad: number): Task {
  let deadline = 0;
  return {
    start(drone, ctx) {
      // ENU yaw is counter-clockwise, so clockwise turns lower it.
      drone.setpoint.targetYawRad += (clockwise ? -1 : 1) * angleRad;
      deadline =
        ctx.timeS +
        (angleRad / ROTATE_TIMEOUT_RATE_RAD_PER_S) * ARRIVAL.timeoutFactor +
        ARRIVAL.timeoutMarginS;
      return undefined;
    },
    update(drone, ctx) {
      if (yawArrived(drone)) return 'ok';
      return ctx.timeS > deadline ? 'error Run timeout' : undefined;
    },
  };
}

function curve(command: Extract<DroneCommand, { kind: 'curve' }>): Task {
  let path: CurvePath | undefined;
  let travelledM = 0;
  let deadline = 0;
  return {
    start(drone, ctx) {
      const toWorld = (x: number, y: number, z: number): [number, number, number] => relative(x, y, z)(drone);
      const sp = drone.setpoint;
      const result = curvePath(
        [sp.targetX, sp.targetY, sp.targetZ],
        toWorld(command.x1M, command.y1M, command.z1M),
        toWorld(command.x2M, command.y2M, command.z2M),
      );
      if (!result.ok) return `error ${result.error}`;
      path = result.value;
      travelledM = 0;
      sp.speedLimitMps = command.speedMps;
      deadline =
        ctx.timeS + (path.lengthM / sp.speedLimitMps) * ARRIVAL.timeoutFactor + ARRIVAL.timeoutMarginS;
      return undefined;
    },
    update(drone, ctx) {
      if (path === undefined) return 'error no path';
      const sp = drone.setpoint;
      const speed = command.speedMps;
      travelledM = Math.min(path.lengthM, travelledM + speed * ctx.controlPeriodS);
      const moving = travelledM < path.lengthM;
      // The carrot moves along the arc; its velocity is fed forward so the soft position loop keeps up.
      path.pointAt(travelledM, sp, moving ? speed : 0);
      sp.speedLimitMps = speed * 1.5;
      if (!moving && arrivedAt(drone, sp.targetX, sp.targetY, sp.targetZ)) return 'ok';
      return ctx.timeS > deadline ? 'error Run timeout' : undefined;
    },
  };
}

/**
 * `rc` sticks. An axis whose stick is deflected flies at the stick's velocity; an axis released by
 * this packet holds where the drone is now; an axis that was already centred keeps the target it
 * had, so a stream of centred sticks (clients send `rc 0 0 0 0` many times a second) holds the
 * position and height the drone had when its sticks were centred — even while it still settles
 * after a takeoff or a move — instead of re-targeting wherever it sags to.
 */
function rc(command: Extract<DroneCommand, { kind: 'rc' }>): Task {
  return instant((drone) => {
    const { leftRightFraction, forwardBackFraction, upDownFraction, yawFraction } = command;
    const sp = drone.setpoint;
    const wasSticks = sp.mode === 'sticks';
    const horizontalWasDeflected = wasSticks && (sp.stickForwardMps !== 0 || sp.stickLeftMps !== 0);
    const verticalWasDeflected = wasSticks && sp.stickUpMps !== 0;
    const yawWasDeflected = wasSticks && sp.yawRateRadPerS !== 0;
    const horizontalCentred = leftRightFraction === 0 && forwardBackFraction === 0;
    if (horizontalCentred && horizontalWasDeflected) {
      sp.targetX = drone.x;
      sp.targetY = drone.y;
    }
    if (upDownFraction === 0 && verticalWasDeflected) sp.targetZ = drone.z;
    if (yawFraction === 0 && yawWasDeflected) sp.targetYawRad = drone.headingUnwrappedRad;
    sp.descentRateMps = 0;
    const horizontal = Math.min(drone.speedMps, drone.airframe.maxHorizontalSpeedMps);
    if (horizontalCentred && upDownFraction === 0 && yawFraction === 0) {
      if (wasSticks) {
        sp.mode = 'position';
        sp.feedForwardVelocityX = sp.feedForwardVelocityY = sp.feedForwardVelocityZ = 0;
        sp.feedForwardAccelerationX = sp.feedForwardAccelerationY = sp.feedForwardAccelerationZ = 0;
        sp.speedLimitMps = drone.speedMps;
      }
      sp.stickForwardMps = sp.stickLeftMps = sp.stickUpMps = sp.yawRateRadPerS = 0;
      return 'ok';
    }
    sp.mode = 'sticks';
    sp.stickForwardMps = forwardBackFraction * horizontal;
    sp.stickLeftMps = -leftRightFraction * horizontal;
    sp.stickUpMps = upDownFraction * Math.min(drone.speedMps, drone.airframe.maxVerticalSpeedMps);
    sp.yawRateRadPerS = -yawFraction * RC_MAX_YAW_RATE_RAD_PER_S;
    sp.speedLimitMps = horizontal;
    return 'ok';
  });
}

/** The task that carries out a drone command (validated beforehand by `checkDroneCommand`). */
export function createTask(command: DroneCommand): Task {
  switch (command.kind) {
    // The video is the Tello bridge's (quadsim serve --video); the simulation itself has no stream.
    case 'command':
    case 'keepalive':
    case 'stream':
    case 'downvision':
      return instant(() => 'ok');
    case 'takeoff':
      return takeoff();
    case 'land':
      return land();
    case 'move': {
      const [ax, ay, az] = MOVE_AXES[command.direction];
      const d = command.distanceM;
      return flyTo(relative(ax * d, ay * d, az * d), undefined);
    }
    case 'go':
      return flyTo(relative(command.xM, command.yM, command.zM), command.speedMps);
    case 'goto':
      return flyTo(() => [command.xM, command.yM, command.zM], command.speedMps);
    case 'rotate':
      return rotate(command.clockwise, command.angleRad);
    case 'curve':
      return curve(command);
    case 'flip':
      return flipManeuver(command.direction);
    case 'speed':
      return instant((drone) => {
        drone.speedMps = command.speedMps;
        return 'ok';
      });
    case 'rc':
      return rc(command);
    case 'read':
      return instant((drone, ctx) => readValue(command.query, drone, ctx));
    case 'motors':
      return instant((drone) => {
        drone.setPhase('openLoop');
        drone.rotorCommand.set(command.rotorSpeedsRadPerS);
        return 'ok';
      });
    case 'missionPads':
      return instant((drone) => {
        drone.padDetection.enabled = command.enabled;
        return 'ok';
      });
    case 'missionPadDirection':
      return instant((drone) => {
        // SDK 2.0/3.0: "Perform mon command before performing this command".
        if (!drone.padDetection.enabled) return 'error mission pad detection is off: send mon first';
        drone.padDetection.direction = command.direction;
        return 'ok';
      });
    case 'padGo':
      return padGoTask(command, createTask);
    case 'padCurve':
      return padCurveTask(command, createTask);
    case 'jump':
      return jumpTask(command, createTask);
    case 'emergency':
    case 'stop':
      // Handled at once by the simulation, never queued.
      return instant(() => 'ok');
  }
}
