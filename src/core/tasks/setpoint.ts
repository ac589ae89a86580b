/**
 * The command layer's setpoint: what the running task (a move, a turn, `rc`, a landing) asks of the
 * drone's controller, written by the tasks and read into the controller contract's
 * `ControllerSetpoint` every control period (sim/drone.ts).
 */

/**
 * What the running task asks of the drone's controller: targets, limits and feed-forwards. World ENU,
 * SI; yaw unwrapped (may pass ±π). A velocity that is world ENU in one mode and heading-relative in
 * the other has two fields.
 */
export interface CommandSetpoint {
  /** `position`: fly to the target. `sticks` (`rc`): fly at the stick velocities, turning at the yaw rate. */
  mode: 'position' | 'sticks';
  /** Target position (position mode), or where centred stick axes hold (sticks mode), world ENU, m. */
  targetX: number;
  targetY: number;
  targetZ: number;
  /** Target heading, rad, counter-clockwise from east, unwrapped. */
  targetYawRad: number;
  /** Horizontal speed limit of this motion, m/s (capped by v_h,max). */
  speedLimitMps: number;
  /** When > 0, the vertical channel descends at this rate instead of holding targetZ, m/s (landing). */
  descentRateMps: number;
  /** Velocity feed-forward of a move profile or a curve, world ENU, m/s (position mode). */
  feedForwardVelocityX: number;
  feedForwardVelocityY: number;
  feedForwardVelocityZ: number;
  /** Acceleration feed-forward of a trajectory, world ENU, m/s² (position mode). */
  feedForwardAccelerationX: number;
  feedForwardAccelerationY: number;
  feedForwardAccelerationZ: number;
  /** Stick velocities, m/s: forward and left of the heading, and up (sticks mode; 0 holds that axis). */
  stickForwardMps: number;
  stickLeftMps: number;
  stickUpMps: number;
  /** Yaw rate, rad/s, counter-clockwise (sticks mode; 0 holds targetYawRad). */
  yawRateRadPerS: number;
}

/**
 * The setpoint of one drone: its numbers in one private Float64Array (`values`, in the order of the
 * interface's fields), so the control period reads two cache lines instead of a boxed number per field
 * (V8 keeps a double field of an object in a box of its own, allocated wherever the heap was when the
 * field first held a fraction). The fields are accessors: `toJSON` gives them by name; a spread or a
 * structured clone sees `mode` and the block, so hosts hand out a copy (copyCommandSetpoint,
 * sim/droneView.ts). TypeScript-private, not `#values`: with `#values` the control period allocated
 * 16 bytes per call when the pure test files share a worker (tests/core/control/allocation-free.test.ts).
 */
class BlockSetpoint implements CommandSetpoint {
  mode: 'position' | 'sticks' = 'position';
  private readonly values = new Float64Array(16);
  get targetX(): number {
    return this.values[0] ?? 0;
  }
  set targetX(v: number) {
    this.values[0] = v;
  }
  get targetY(): number {
    return this.values[1] ?? 0;
  }
  set targetY(v: number) {
    this.values[1] = v;
  }
  get targetZ(): number {
    return this.values[2] ?? 0;
  }
  set targetZ(v: number) {
    this.values[2] = v;
  }
  get targetYawRad(): number {
    return this.values[3] ?? 0;
  }
  set targetYawRad(v: number) {
    this.values[3] = v;
  }
  get speedLimitMps(): number {
    return this.values[4] ?? 0;
  }
  set speedLimitMps(v: number) {
    this.values[4] = v;
  }
  get descentRateMps(): number {
    return this.values[5] ?? 0;
  }
  set descentRateMps(v: number) {
    this.values[5] = v;
  }
  get feedForwardVelocityX(): number {
    return this.values[6] ?? 0;
  }
  set feedForwardVelocityX(v: number) {
    this.values[6] = v;
  }
  get feedForwardVelocityY(): number {
    return this.values[7] ?? 0;
  }
  set feedForwardVelocityY(v: number) {
    this.values[7] = v;
  }
  get feedForwardVelocityZ(): number {
    return this.values[8] ?? 0;
  }
  set feedForwardVelocityZ(v: number) {
    this.values[8] = v;
  }
  get feedForwardAccelerationX(): number {
    return this.values[9] ?? 0;
  }
  set feedForwardAccelerationX(v: number) {
    this.values[9] = v;
  }
  get feedForwardAccelerationY(): number {
    return this.values[10] ?? 0;
  }
  set feedForwardAccelerationY(v: number) {
    this.values[10] = v;
  }
  get feedForwardAccelerationZ(): number {
    return this.values[11] ?? 0;
  }
  set feedForwardAccelerationZ(v: number) {
    this.values[11] = v;
  }
  get stickForwardMps(): number {
    return this.values[12] ?? 0;
  }
  set stickForwardMps(v: number) {
    this.values[12] = v;
  }
  get stickLeftMps(): number {
    return this.values[13] ?? 0;
  }
  set stickLeftMps(v: number) {
    this.values[13] = v;
  }
  get stickUpMps(): number {
    return this.values[14] ?? 0;
  }
  set stickUpMps(v: number) {
    this.values[14] = v;
  }
  get yawRateRadPerS(): number {
    return this.values[15] ?? 0;
  }
  set yawRateRadPerS(v: number) {
    this.values[15] = v;
  }
  /** The named fields, as JSON.stringify should write them (not the block behind them). */
  toJSON(): CommandSetpoint {
    return copyCommandSetpoint(this, createPlainSetpoint());
  }
}

/** A setpoint as a plain object of data fields (spreads, JSON and structured clones keep every field). */
export function createPlainSetpoint(): CommandSetpoint {
  return {
    mode: 'position',
    targetX: 0,
    targetY: 0,
    targetZ: 0,
    targetYawRad: 0,
    speedLimitMps: 0,
    descentRateMps: 0,
    feedForwardVelocityX: 0,
    feedForwardVelocityY: 0,
    feedForwardVelocityZ: 0,
    feedForwardAccelerationX: 0,
    feedForwardAccelerationY: 0,
    feedForwardAccelerationZ: 0,
    stickForwardMps: 0,
    stickLeftMps: 0,
    stickUpMps: 0,
    yawRateRadPerS: 0,
  };
}

/** Copies every field of `from` into `into` (allocates nothing) and returns `into`. */
export function copyCommandSetpoint(from: Readonly<CommandSetpoint>, into: CommandSetpoint): CommandSetpoint {
  into.mode = from.mode;
  into.targetX = from.targetX;
  into.targetY = from.targetY;
  into.targetZ = from.targetZ;
  into.targetYawRad = from.targetYawRad;
  into.speedLimitMps = from.speedLimitMps;
  into.descentRateMps = from.descentRateMps;
  into.feedForwardVelocityX = from.feedForwardVelocityX;
  into.feedForwardVelocityY = from.feedForwardVelocityY;
  into.feedForwardVelocityZ = from.feedForwardVelocityZ;
  into.feedForwardAccelerationX = from.feedForwardAccelerationX;
  into.feedForwardAccelerationY = from.feedForwardAccelerationY;
  into.feedForwardAccelerationZ = from.feedForwardAccelerationZ;
  into.stickForwardMps = from.stickForwardMps;
  into.stickLeftMps = from.stickLeftMps;
  into.stickUpMps = from.stickUpMps;
  into.yawRateRadPerS = from.yawRateRadPerS;
  return into;
}

/** A setpoint holding the origin, heading east, at 1 m/s (the drone overwrites it before flying). */
export function createCommandSetpoint(): CommandSetpoint {
  const sp = new BlockSetpoint();
  sp.speedLimitMps = 1;
  return sp;
}
