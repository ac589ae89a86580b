/**
 * One simulated drone: its physics state, its controller, its flight phase, its battery and the
 * setpoint its command tasks steer (paper §4.4, Figure 5). Its instruction queue is beside it
 * (tasks/queue.ts). The simulation calls `control` every control period; every physics step it steps
 * the fleet's drones (sim/droneSteps.ts: the integration and the per-drone bookkeeping on the fleet's
 * buffers, of which the drone's state, rotor commands, battery, phase code, surface flag, motor time
 * and acceleration are views) and calls `surfaceContact` for a drone at or below the highest surface.
 */
import { createCommandSetpoint, type CommandSetpoint } from '../tasks/setpoint.ts';
import { CascadeController } from '../control/cascade.ts';
import type { BuiltController } from './controllers.ts';
import { FlightControl } from './flightControl.ts';
import { hypot3 } from '../math/hypot.ts';
import { eulerFromQuaternion, type EulerZyx } from '../math/quaternion.ts';
import type { Airframe } from '../vehicle/airframe.ts';
import { buildVehicleModel, hoverRotorSpeedRadPerS, type VehicleModel } from '../vehicle/model.ts';
import {
  initialState,
  PX,
  PY,
  PZ,
  QW,
  QX,
  QY,
  QZ,
  ROTOR0,
  VX,
  VY,
  VZ,
  WX,
  WY,
  WZ,
} from '../vehicle/state.ts';
import { Battery } from '../vehicle/battery.ts';
import { Fleet } from '../vehicle/fleet.ts';
import { FLIGHT_PHASES } from './droneSteps.ts';
import type { DroneEventSink } from './events.ts';
import { createPadDetectionSettings, type PadDetectionSettings } from '../pads/types.ts';

/**
 * The flight phase of a drone, which decides what drives its rotors (`Drone.setPhase` changes it).
 * grounded: resting on a surface, motors off. flying: airborne (or spinning up) under control.
 * openLoop: rotor speeds set by `motors`, no controller. falling: motors cut in the air (emergency).
 * crashed: hit something too hard; motors off for good.
 */
export type FlightPhase = (typeof FLIGHT_PHASES)[number];

/** Where a drone may rest: the height of the highest surface under a point (world ENU, m), m (ground = 0). */
export type SurfaceQuery = (x: number, y: number, z: number) => number;

/** What drones rest on, for the physics step (sim/contacts.ts). */
export interface Surfaces {
  /** Height of the highest surface under the point `p[o … o + 2]` (world ENU, m), m (ground = 0). */
  surfaceUnder(p: Float64Array, o: number): number;
  /** The highest surface anywhere (the ground or the highest top), m: a drone above it rests on none. */
  readonly highestSurfaceM: number;
}

/**
 * One drone of a simulation (internal: hosts read a `DroneView`). Its `state` is the rigid-body state
 * (state.ts: world ENU position m and velocity m/s, quaternion body FLU → world ENU, body rates and
 * rotor speeds rad/s); its `setpoint` (world ENU, SI) is what the command tasks steer and its
 * `controller` flies while the phase is `flying`.
 */
export class Drone {
  /** The airframe's numbers for the physics. */
  readonly model: VehicleModel;
  /** The rigid-body state (layout in vehicle/state.ts), integrated in place (a view of the fleet's). */
  readonly state: Float64Array;
  /** The controller and its plumbing (control/controller.ts). */
  /** Replaced only by `powerCycle` (a reset drone gets its scene's controller back). */
  flight: FlightControl;
  readonly setpoint: CommandSetpoint = createCommandSetpoint();
  /** Rotor speed commands ω1…ω4, rad/s, held over the control period (a view of the fleet's). */
  readonly rotorCommand: Float64Array;
  readonly battery: Battery;
  /** Scratch for `attitude()`: ZYX Euler angles, rad. */
  readonly euler: EulerZyx = { roll: 0, pitch: 0, yaw: 0 };
  /** Horizontal speed limit of moves, m/s (the `speed` command). */
  speedMps: number;
  /** Last world acceleration, m/s² (for `acceleration?`; a view of the fleet's). */
  readonly accelerationWorld: Float64Array;
  /** The formation this drone flies in, if any (it then takes no motion commands of its own). */
  formationId: string | undefined = undefined;
  /** Height of the surface the drone took off from, m (`height?` is measured from it). */
  takeoffSurfaceM = 0;
  /** Mission pad detection (`mon`/`moff`, `mdirection`); off at power-on. */
  readonly padDetection: PadDetectionSettings = createPadDetectionSettings();
  private currentPhase: FlightPhase;
  /** The fleet whose buffers hold this drone's physics, and its index there. */
  private readonly fleet: Fleet;
  private readonly index: number;

  /**
   * @param id the scene's drone id
   * @param airframe the airframe (with the scene's overrides)
   * @param positionWorldM start position of the centre of gravity, world ENU, m (z > 0: hovering there)
   * @param yawRad start heading, rad, counter-clockwise from east
   * @param densityKgPerM3 air density at the start, kg/m³ (sets the hover rotor speed of an airborne start)
   * @param events where it reports a crash
   * @param controller its controller (default: the paper's cascade)
   * @param model the vehicle model of `airframe`, when the caller shares one between drones with equal
   *   airframes (fewer objects for the step to read with many drones); built from `airframe` otherwise
   * @param slot the fleet whose buffers hold its physics and its index there (a fleet of its own if
   *   absent)
   */
  constructor(
    readonly id: string,
    airframe: Airframe,
    positionWorldM: readonly [number, number, number],
    yawRad: number,
    densityKgPerM3: number,
    private readonly events: DroneEventSink = () => undefined,
    controller?: BuiltController,
    /** A vehicle model to share with drones of the same airframe (built from `airframe` if absent). */
    model?: VehicleModel,
    slot?: { readonly fleet: Fleet; readonly index: number },
  ) {
    this.model = model ?? buildVehicleModel(airframe);
    this.fleet = slot?.fleet ?? new Fleet([this.model]);
    const i = slot?.index ?? 0;
    this.index = i;
    this.state = this.fleet.stateOf(i);
    this.state.set(initialState(positionWorldM, yawRad));
    this.rotorCommand = this.fleet.rotorCommandOf(i);
    this.rotorCommand.fill(0);
    this.accelerationWorld = this.fleet.accelerationOf(i);
    this.flight = this.flightControl(controller);
    this.battery = new Battery(airframe, this.fleet.batteryOf(i));
    this.speedMps = airframe.defaultSpeedMps;
    this.currentPhase = 'grounded';
    this.fleet.phase[i] = 0;
    this.onSurface = true;
    this.start(positionWorldM, densityKgPerM3);
  }

  /** Seconds the motors have run (`time?`). */
  get motorTimeS(): number {
    return this.fleet.motorTimeS[this.index] ?? 0;
  }
  set motorTimeS(seconds: number) {
    this.fleet.motorTimeS[this.index] = seconds;
  }

  /** Whether the drone touched a surface in the last physics step. */
  get onSurface(): boolean {
    return this.fleet.onSurface[this.index] === 1;
  }
  set onSurface(on: boolean) {
    this.fleet.onSurface[this.index] = on ? 1 : 0;
  }

  /** The phase, named and as the fleet's code (`FLIGHT_PHASES`). */
  private set phaseValue(next: FlightPhase) {
    this.currentPhase = next;
    this.fleet.phase[this.index] = FLIGHT_PHASES.indexOf(next);
  }

  /**
   * Back to a fresh start at `positionWorldM`/`yawRad` as if carried there and powered off and on
   * (`Simulation.resetDrone`): full battery, motor time 0, default speed, `controller` flying it.
   */
  powerCycle(
    positionWorldM: readonly [number, number, number],
    yawRad: number,
    densityKgPerM3: number,
    controller: BuiltController,
  ): void {
    this.state.set(initialState(positionWorldM, yawRad));
    this.flight = this.flightControl(controller);
    this.battery.energyJ = this.battery.capacityJ;
    this.speedMps = this.airframe.defaultSpeedMps;
    this.motorTimeS = 0;
    this.accelerationWorld.fill(0);
    this.takeoffSurfaceM = 0;
    Object.assign(this.padDetection, createPadDetectionSettings());
    this.rotorCommand.fill(0);
    this.phaseValue = 'grounded';
    this.onSurface = true;
    this.start(positionWorldM, densityKgPerM3);
  }

  private flightControl(controller: BuiltController | undefined): FlightControl {
    const flight = new FlightControl(
      this.model,
      this.state,
      controller?.controller ?? new CascadeController(this.model),
      controller?.kind ?? 'paper-table4',
      controller?.periodS ?? 0.02,
    );
    flight.reset(this.setpoint);
    if (controller?.fault !== undefined) flight.reportFault(controller.fault);
    return flight;
  }

  /** The phase and rotors of a drone placed at `positionWorldM` (z > 0: hovering there). */
  private start(positionWorldM: readonly [number, number, number], densityKgPerM3: number): void {
    const airborne = positionWorldM[2] > 0;
    this.phaseValue = airborne ? 'flying' : 'grounded';
    this.onSurface = !airborne;
    this.holdHere();
    if (airborne) this.rotorCommand.fill(hoverRotorSpeedRadPerS(this.model, densityKgPerM3));
    this.state.set(this.rotorCommand, ROTOR0);
  }

  /** The airframe it flies with. */
  get airframe(): Airframe {
    return this.model.airframe;
  }

  /** The flight phase; it changes only through `setPhase`. */
  get phase(): FlightPhase {
    return this.currentPhase;
  }

  /**
   * The one place the flight phase changes. Entering `flying` from another phase resets the controller
   * to the current state (a bumpless start after takeoff, a flip or `motors`); entering `grounded`,
   * `falling` or `crashed` cuts the motors. Entering `crashed` reports the `crash` event with `detail`.
   */
  setPhase(next: FlightPhase, detail = ''): void {
    const previous = this.currentPhase;
    if (next === 'flying' && previous !== 'flying') this.flight.reset(this.setpoint);
    if (next === 'grounded' || next === 'falling' || next === 'crashed') this.motorsOff();
    this.phaseValue = next;
    if (next === 'crashed' && previous !== 'crashed') this.events(this.id, 'crash', detail);
  }

  /** Position of the centre of gravity, world ENU, m (east, north, up). */
  get x(): number {
    return this.state[PX] ?? 0;
  }
  get y(): number {
    return this.state[PY] ?? 0;
  }
  get z(): number {
    return this.state[PZ] ?? 0;
  }

  /** Sets the position setpoint to where the drone is now, keeping its heading. */
  holdHere(): void {
    const sp = this.setpoint;
    sp.mode = 'position';
    sp.targetX = this.x;
    sp.targetY = this.y;
    sp.targetZ = this.z;
    this.flight.syncHeading();
    sp.targetYawRad = this.flight.headingUnwrappedRad;
    sp.speedLimitMps = this.speedMps;
    sp.descentRateMps = 0;
    sp.feedForwardVelocityX = 0;
    sp.feedForwardVelocityY = 0;
    sp.feedForwardVelocityZ = 0;
    sp.feedForwardAccelerationX = 0;
    sp.feedForwardAccelerationY = 0;
    sp.feedForwardAccelerationZ = 0;
    sp.yawRateRadPerS = 0;
  }

  /** Cuts the motors. */
  motorsOff(): void {
    this.rotorCommand.fill(0);
  }

  /** Measured heading, unwrapped in the turns count of the setpoint's yaw, rad. */
  get headingUnwrappedRad(): number {
    return this.flight.headingUnwrappedRad;
  }

  /** One control period at simulated time `timeS`: the flight phase decides what drives the rotors. */
  control(densityRatio: number, timeS: number): void {
    if (this.phase === 'flying') this.flight.update(this.setpoint, timeS, densityRatio, this.rotorCommand);
    else if (this.phase !== 'openLoop') this.rotorCommand.fill(0);
  }

  /**
   * After a physics step that left the drone at or below the highest surface (sim/droneSteps.ts has
   * done its motor time, acceleration and battery): its contact with the surface under it. Returns
   * 'crash' when this step hit it too hard, 'touchdown' when it came to rest on it, undefined otherwise.
   */
  surfaceContact(surfaces: Surfaces): 'crash' | 'touchdown' | undefined {
    const s = this.state;
    const surfaceZ = surfaces.surfaceUnder(s, PX);
    if ((s[PZ] ?? 0) > surfaceZ) {
      this.onSurface = false;
      return undefined;
    }
    const impactSpeed = hypot3(s[VX] ?? 0, s[VY] ?? 0, s[VZ] ?? 0);
    const wasAirborne = !this.onSurface;
    this.restOn(surfaceZ);
    if (this.phase === 'crashed') return undefined;
    if (wasAirborne && impactSpeed > this.airframe.crashSpeedMps) return 'crash';
    return wasAirborne ? 'touchdown' : undefined;
  }

  /** Starts the drone resting on a surface (a scene that places it on an obstacle top). */
  placeOnSurface(surfaceZ: number): void {
    this.setPhase('grounded');
    this.state.fill(0, ROTOR0, ROTOR0 + 4);
    this.restOn(surfaceZ);
    this.takeoffSurfaceM = surfaceZ;
    this.holdHere();
  }

  /** A crash stops the drone's horizontal motion where it hit; it then falls (and rests). */
  stopHorizontal(): void {
    this.state[VX] = 0;
    this.state[VY] = 0;
  }

  /** Puts the drone at rest on a surface: level, keeping its heading, no motion. */
  private restOn(surfaceZ: number): void {
    const s = this.state;
    eulerFromQuaternion(s, QW, this.euler);
    s[PZ] = surfaceZ;
    s[VX] = 0;
    s[VY] = 0;
    s[VZ] = 0;
    s[WX] = 0;
    s[WY] = 0;
    s[WZ] = 0;
    s[QW] = Math.cos(this.euler.yaw / 2);
    s[QX] = 0;
    s[QY] = 0;
    s[QZ] = Math.sin(this.euler.yaw / 2);
    this.accelerationWorld.fill(0);
    this.onSurface = true;
  }

  /** Current ZYX Euler angles, rad. */
  attitude(): EulerZyx {
    return eulerFromQuaternion(this.state, QW, this.euler);
  }
}
