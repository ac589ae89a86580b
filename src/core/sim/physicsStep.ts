/**
 * The simulation's physics step, in three phases (paper Figure 5):
 *
 * 1. `begin()` — every control period the formations, the command queues and the controllers (and
 *    the effects' per-period inputs); then every step each drone's inputs to the fleet (air velocity,
 *    density, effect factors).
 * 2. `integrate(fromDrone, toDrone)` — `stepDrones` (sim/droneSteps.ts) over the drone indices
 *    [fromDrone, toDrone): which drones are integrated, the RK4 step (vehicle/integrator.ts), the
 *    batteries, motor times, accelerations and what each drone has to report. It reads and writes
 *    nothing but those drones' slices of the fleet's buffers, so disjoint ranges may run in any order,
 *    or at once on other threads on the same buffers (`Fleet` built on shared storage,
 *    vehicle/fleet.ts; sim/fleetShard.ts), with the same result to the bit.
 * 3. `end()` — for the drones whose report is not empty (near a surface or an obstacle, taking off, an
 *    empty battery), in drone order, the surface and obstacle contacts and the events; the drone
 *    contacts; then the step index and the environment's time move on.
 *
 * `step()` is the three over every drone. Nothing is allocated per step.
 */
import type { Environment } from '../environment/environment.ts';
import type { FormationSet } from '../formation/formationSet.ts';
import type { CommandQueue } from '../tasks/queue.ts';
import { REFERENCE_DENSITY_KG_PER_M3 } from '../vehicle/airframe.ts';
import type { Fleet } from '../vehicle/fleet.ts';
import { DRONE_CONTACT_EVERY_STEPS, type Contacts } from './contacts.ts';
import type { SimulationContext } from './context.ts';
import type { Drone, SurfaceQuery } from './drone.ts';
import {
  REPORT_BATTERY_EMPTY,
  REPORT_NEAR_OBSTACLE,
  REPORT_NEAR_SURFACE,
  REPORT_TOOK_OFF,
  stepDrones,
} from './droneSteps.ts';
import type { PhysicsEffects } from './effects.ts';
import type { SimEventKind } from './events.ts';
import type { ReplyBook } from './replies.ts';

/** What the step works on: the simulation's parts (built by `Simulation`, shared, not copied). */
export interface PhysicsStepParts {
  readonly env: Environment;
  readonly fleet: Fleet;
  /** Each drone's queue, index for index with the fleet (`queue.drone` is drone `i`). */
  readonly queues: readonly CommandQueue[];
  readonly drones: readonly Drone[];
  readonly formations: FormationSet;
  readonly contacts: Contacts;
  readonly effects: PhysicsEffects;
  readonly context: SimulationContext;
  readonly replyBook: ReplyBook;
  readonly surfaceQuery: SurfaceQuery;
  /** Physics step, s. */
  readonly physicsStepS: number;
  /** Physics steps per control period (≥ 1). */
  readonly stepsPerControl: number;
  /** Reports an event at the current time. */
  readonly emit: (kind: SimEventKind, drone: Drone, detail: string) => void;
}

/** The physics step of one simulation, in phases (module comment). */
export class PhysicsStep {
  /** Physics steps done so far. */
  stepIndex = 0;
  private readonly wind = new Float64Array(3);
  private readonly controlPeriodS: number;

  constructor(private readonly parts: PhysicsStepParts) {
    this.controlPeriodS = parts.stepsPerControl * parts.physicsStepS;
  }

  /** Simulated time, s. */
  get timeS(): number {
    return this.stepIndex * this.parts.physicsStepS;
  }

  /** Phase 1: the control period's work (when one starts) and every drone's inputs to the fleet. */
  begin(): void {
    const parts = this.parts;
    const env = parts.env;
    const densityRatio = env.densityKgPerM3 / REFERENCE_DENSITY_KG_PER_M3;
    if (this.stepIndex % parts.stepsPerControl === 0) {
      parts.formations.update(parts.context);
      const timeS = this.timeS;
      for (const queue of parts.queues) {
        queue.run(parts.context, parts.replyBook);
        queue.drone.control(densityRatio, timeS);
        const fault = queue.drone.flight.takeFault();
        if (fault !== undefined) this.controllerFault(queue, fault);
      }
      // Beyond the paper: per-drone air, downwash, Dryden gusts, rotor surfaces (once per period).
      parts.effects.controlPeriod(parts.drones, this.controlPeriodS, parts.surfaceQuery);
    }
    const effects = parts.effects.active ? parts.effects : undefined;
    const fleet = parts.fleet;
    const air = fleet.airVelocityWorldMps;
    const density = fleet.densityRatio;
    const n = fleet.count;
    const wind = this.wind;
    const windModel = env.wind;
    if (windModel.uniformInSpace === true) {
      windModel.velocityWorld(wind, fleet.state);
      const wx = wind[0] ?? 0;
      const wy = wind[1] ?? 0;
      const wz = wind[2] ?? 0;
      for (let i = 0; i < n; i++) {
        air[3 * i] = wx;
        air[3 * i + 1] = wy;
        air[3 * i + 2] = wz;
        density[i] = densityRatio;
      }
    } else {
      const drones = parts.drones;
      for (let i = 0; i < n; i++) {
        const drone = drones[i];
        if (drone === undefined) continue;
        // The state starts with the position (PX = 0), so it is the position argument: no view allocated.
        windModel.velocityWorld(wind, drone.state);
        air[3 * i] = wind[0] ?? 0;
        air[3 * i + 1] = wind[1] ?? 0;
        air[3 * i + 2] = wind[2] ?? 0;
        density[i] = densityRatio;
      }
    }
    if (effects === undefined) return;
    const drones = parts.drones;
    for (let i = 0; i < n; i++) {
      const drone = drones[i];
      if (drone !== undefined) effects.apply(i, drone, fleet); // beyond the paper: per-drone density, air, rotor factors
    }
  }

  /**
   * Phase 2: one physics step of drones [fromDrone, toDrone) (vehicle/integrator.ts). Touches only
   * those drones' slices of the fleet's buffers: see the module comment.
   */
  integrate(fromDrone: number, toDrone: number): void {
    stepDrones(this.parts.fleet, this.parts.physicsStepS, fromDrone, toDrone);
  }

  /** Phase 3: contacts and events of the step just integrated; then time moves on. */
  end(): void {
    const parts = this.parts;
    const report = parts.fleet.report;
    const n = parts.queues.length;
    // Most drones, most steps, fly clear of everything: nothing to report, no call.
    for (let i = 0; i < n; i++) if (report[i] !== 0) this.reported(i, report[i] ?? 0);
    if (n > 1 && this.stepIndex % DRONE_CONTACT_EVERY_STEPS === 0) this.droneContacts();
    this.stepIndex++;
    parts.env.advance(this.timeS, parts.physicsStepS);
  }

  /** Drone `i`'s contacts and events of the step, from its `report` bits (sim/droneSteps.ts). */
  private reported(i: number, bits: number): void {
    const parts = this.parts;
    const queue = parts.queues[i];
    if (queue === undefined) return;
    const drone = queue.drone;
    const contacts = parts.contacts;
    if ((bits & REPORT_TOOK_OFF) !== 0)
      parts.emit('takeoff', drone, `left the surface at z=${drone.z.toFixed(2)} m`);
    if ((bits & REPORT_NEAR_SURFACE) !== 0) {
      const wasOnSurface = drone.onSurface;
      const contact = drone.surfaceContact(contacts);
      if (wasOnSurface && !drone.onSurface)
        parts.emit('takeoff', drone, `left the surface at z=${drone.z.toFixed(2)} m`);
      if (contact === 'crash') this.crash(queue, 'hit a surface too fast');
      else if (contact === 'touchdown') {
        parts.emit('touchdown', drone, `at z=${drone.z.toFixed(2)} m`);
        // A landing cuts the motors on contact, not at the next control period (no bounce).
        if (drone.phase === 'falling' || queue.active?.command.kind === 'land') drone.setPhase('grounded');
      }
    }
    if ((bits & REPORT_NEAR_OBSTACLE) !== 0 && !drone.onSurface) {
      const obstacle = contacts.obstacleTouched(drone, i);
      if (obstacle !== undefined) {
        if (drone.phase !== 'crashed') this.crash(queue, `hit obstacle '${obstacle.name ?? obstacle.kind}'`);
        // Solid: a crashed drone falls down the side it hit, it does not coast into it.
        drone.stopHorizontal();
      }
    }
    if (
      (bits & REPORT_BATTERY_EMPTY) !== 0 &&
      drone.battery.empty &&
      drone.phase === 'flying' &&
      queue.active?.command.kind !== 'land'
    ) {
      parts.emit('battery-empty', drone, 'landing by itself');
      queue.cancel('error battery empty', parts.replyBook);
      queue.enqueue(undefined, { kind: 'land' });
      // Started now, not at the next control period: the landing is active, so this happens once.
      queue.run(parts.context, parts.replyBook);
    }
  }

  /** A whole step: the three phases over every drone. */
  step(): void {
    this.begin();
    this.integrate(0, this.parts.fleet.count);
    this.end();
  }

  /**
   * A drone's controller failed: report it, and land the drone with the cascade that now flies it (a
   * safe stop), cancelling what it was doing. A drone on the ground just keeps the cascade.
   */
  private controllerFault(queue: CommandQueue, reason: string): void {
    const drone = queue.drone;
    this.parts.emit('controller-fault', drone, `${reason}; flying on with ${drone.flight.kind} and landing`);
    if (drone.phase !== 'flying') return;
    queue.cancel('error controller failed', this.parts.replyBook);
    drone.holdHere();
    queue.enqueue(undefined, { kind: 'land' });
  }

  private droneContacts(): void {
    const queues = this.parts.queues;
    const contacts = this.parts.contacts;
    const count = contacts.dronePairs();
    const pairs = contacts.pairs;
    for (let k = 0; k < count; k++) {
      const qa = queues[pairs[2 * k] ?? -1];
      const qb = queues[pairs[2 * k + 1] ?? -1];
      if (qa === undefined || qb === undefined) continue;
      const a = qa.drone;
      const b = qb.drone;
      if (a.phase !== 'crashed') this.crash(qa, `hit drone '${b.id}'`);
      if (b.phase !== 'crashed') this.crash(qb, `hit drone '${a.id}'`);
      a.stopHorizontal();
      b.stopHorizontal();
    }
  }

  /** A crash (the drone reports the `crash` event): its commands are cancelled, its slot dropped. */
  private crash(queue: CommandQueue, detail: string): void {
    queue.drone.setPhase('crashed', detail);
    queue.cancel('error crashed', this.parts.replyBook);
    this.parts.formations.memberCrashed(queue.drone);
  }
}
