/**
 * What hosts and library users read of one drone of a running simulation: a live, read-only view that
 * reads the drone when asked (only the setpoint is copied, into one object per view, so packing a
 * snapshot of many drones allocates nothing). SI units; positions and velocities world ENU, attitude body FLU → world ENU.
 */
import type { EulerZyx } from '../math/quaternion.ts';
import { copyCommandSetpoint, createPlainSetpoint, type CommandSetpoint } from '../tasks/setpoint.ts';
import type { Airframe } from '../vehicle/airframe.ts';
import { PX, PY, PZ, type StateView } from '../vehicle/state.ts';
import type { CommandQueue } from '../tasks/queue.ts';
import type { Drone, FlightPhase, SurfaceQuery } from './drone.ts';
import type { PadDetectionSettings } from '../pads/types.ts';

/** One drone as hosts see it (`Simulation.drones`, `Simulation.drone(id)`). */
export interface DroneView {
  /** The drone's id in the scene (also its command prefix: `alpha: up 50`). */
  readonly id: string;
  /** The airframe it flies with (paper Table 2 or a Tello-like one, with the scene's overrides). */
  readonly airframe: Airframe;
  /**
   * The rigid-body state, read-only and live; index it with `PX` … `WZ` and `ROTOR0` … `ROTOR0 + 3`:
   * position of the centre of gravity, world ENU, m; velocity, world ENU, m/s; attitude quaternion
   * (w, x, y, z) body FLU → world ENU; body rates p, q, r, rad/s; rotor speeds ω1…ω4, rad/s.
   */
  readonly state: StateView;
  /** East coordinate of the centre of gravity, world ENU, m (`state[PX]`). */
  readonly x: number;
  /** North coordinate of the centre of gravity, world ENU, m (`state[PY]`). */
  readonly y: number;
  /** Height of the centre of gravity above the ground plane, world ENU z, m (`state[PZ]`). */
  readonly z: number;
  readonly phase: FlightPhase;
  /** Charge left, % (0–100). */
  readonly batteryPercent: number;
  /** Height of the centre of gravity above the highest surface below it (ground or obstacle top), m. */
  readonly heightAboveSurfaceM: number;
  /** True when the drone has no command running or waiting. */
  readonly idle: boolean;
  /** The formation it flies in, if any (it then takes no motion commands of its own). */
  readonly formationId: string | undefined;
  /**
   * What the command layer asks of the controller now (world ENU, SI; yaw unwrapped): the target the
   * running task flies to, its speed limit, the sticks of `rc`. A plain object of the named fields
   * (spread, JSON and structured clones keep them all), refreshed each time it is read: read it at once.
   */
  readonly setpoint: Readonly<CommandSetpoint>;
  /** The controller kind flying the drone (`paper-table4` after a controller fault). */
  readonly controllerKind: string;
  /** Its mission pad detection: on or off (`mon`/`moff`) and the cameras (`mdirection`); live. */
  readonly padDetection: Readonly<PadDetectionSettings>;
  /** ZYX Euler angles (REP-103: yaw counter-clockwise from east, pitch nose down, roll right side down), rad; live, read it at once. */
  attitude(): Readonly<EulerZyx>;
}

/** The live view of one drone and its queue; `surfaceBelow` is the simulation's surface query. */
export class LiveDroneView implements DroneView {
  /** The copy `setpoint` refreshes and hands out (one per view, so reading it allocates nothing). */
  readonly #setpoint = createPlainSetpoint();
  constructor(
    private readonly drone: Drone,
    private readonly queue: CommandQueue,
    private readonly surfaceBelow: SurfaceQuery,
  ) {}
  get id(): string {
    return this.drone.id;
  }
  get airframe(): Airframe {
    return this.drone.airframe;
  }
  get state(): StateView {
    return this.drone.state;
  }
  get x(): number {
    return this.drone.state[PX] ?? 0;
  }
  get y(): number {
    return this.drone.state[PY] ?? 0;
  }
  get z(): number {
    return this.drone.state[PZ] ?? 0;
  }
  get phase(): FlightPhase {
    return this.drone.phase;
  }
  get batteryPercent(): number {
    return this.drone.battery.percent;
  }
  get heightAboveSurfaceM(): number {
    const s = this.drone.state;
    const x = s[PX] ?? 0;
    const y = s[PY] ?? 0;
    const z = s[PZ] ?? 0;
    return z - this.surfaceBelow(x, y, z);
  }
  get idle(): boolean {
    return this.queue.idle;
  }
  get setpoint(): Readonly<CommandSetpoint> {
    return copyCommandSetpoint(this.drone.setpoint, this.#setpoint);
  }
  get controllerKind(): string {
    return this.drone.flight.kind;
  }
  get padDetection(): Readonly<PadDetectionSettings> {
    return this.drone.padDetection;
  }
  get formationId(): string | undefined {
    return this.drone.formationId;
  }
  attitude(): Readonly<EulerZyx> {
    return this.drone.attitude();
  }
}
