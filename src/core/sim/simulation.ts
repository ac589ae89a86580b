/**
 * A simulation: the drones, obstacles and formations of a scene in one shared environment, advanced by
 * fixed physics steps with the controllers every control period (paper Figure 5). Commands go in as
 * text; replies and events come out of outboxes the host drains. Pure and deterministic: the same
 * scene, seed and timed commands give the same states bit for bit.
 */
import type { ParsedCommand, ReadQuery } from '../commands/command.ts';
import { parseCommandLine } from '../commands/parse.ts';
import { Environment, type EnvironmentView } from '../environment/environment.ts';
import type { Scene } from '../scene/scene.ts';
import { Fleet, type FleetStorage } from '../vehicle/fleet.ts';
import { buildVehicleModel, type VehicleModel } from '../vehicle/model.ts';
import { Contacts } from './contacts.ts';
import { PhysicsStep } from './physicsStep.ts';
import { CommandDispatcher } from './dispatch.ts';
import { PhysicsEffects } from './effects.ts';
import { Drone } from './drone.ts';
import { buildController } from './controllers.ts';
import { resetProblem } from './reset.ts';
import type { ControllerRegistry } from '../control/kinds.ts';
import { LiveDroneView, type DroneView } from './droneView.ts';
import type { SimEvent, SimEventKind } from './events.ts';
import type { Formation } from '../formation/formation.ts';
import { FormationSet } from '../formation/formationSet.ts';
import { SimulationContext } from './context.ts';
import { ReplyBook, type Reply } from './replies.ts';
import { CommandQueue } from '../tasks/queue.ts';
import { readValue } from '../tasks/readings.ts';

export type { Reply, SimEvent, SimEventKind };

/** Options of a simulation beyond its scene. */
export interface SimulationOptions {
  /** Overrides the scene's seed of the turbulence generator (the CLI's --seed). */
  readonly seed?: number;
  /**
   * Controller kinds the scene's drones may name besides the built-ins (user controllers); pass the
   * same registry to `parseScene` so their gains are checked at load.
   */
  readonly controllers?: ControllerRegistry;
  /**
   * Memory for the fleet's physics buffers (vehicle/fleet.ts): called once with the bytes needed; give
   * a `SharedArrayBuffer` so other threads can attach the same fleet (`new Fleet(models, { attach:
   * buffer })`, the same models in scene order; `FleetShard`) and run `stepDrones` (sim/droneSteps.ts)
   * over their drone ranges between `stepBegin` and `stepEnd`. Default: a plain `ArrayBuffer`.
   */
  readonly fleetBuffer?: (byteLength: number) => ArrayBuffer | SharedArrayBuffer;
}

/** The fleet's storage from the `fleetBuffer` option (a fresh buffer: the fleet initialises it). */
function fleetStorage(
  make: ((byteLength: number) => ArrayBuffer | SharedArrayBuffer) | undefined,
): FleetStorage | undefined {
  return make === undefined ? undefined : { allocate: make };
}

/**
 * One simulated world: the drones, obstacles, formations and environment of a scene, stepped together
 * (paper Figure 5). Build it from a parsed scene (`parseScene`); submit command lines (`submit`, Tello
 * units as in the SDK); advance it by fixed physics steps (`step`, `advance`; the host decides how fast
 * simulated time passes); drain `takeReplies` and `takeEvents`; read drones through `drones` /
 * `drone(id)` and the Tello read commands through `read`. SI units, world ENU, body FLU. Pure and
 * deterministic: the same scene, seed and timed commands give the same states bit for bit.
 */
export class Simulation {
  /** The scene it was built from (resolved: SI units, world ENU). */
  readonly scene: Scene;
  /** Physics step, s (the scene's `simulation.physicsStepS`). */
  readonly physicsStepS: number;
  /** Control period, s: a whole number of physics steps (the scene's, rounded; paper: 20 ms). */
  readonly controlPeriodS: number;
  /** Every drone, in scene order, as live read-only views. */
  readonly drones: readonly DroneView[];
  /** @internal The drones themselves, for the core's modules and white-box tests; hosts read `drones`. */
  readonly internalDrones: readonly Drone[];
  private readonly env: Environment;
  private readonly formations: FormationSet;
  private readonly contacts: Contacts;
  private readonly replyBook: ReplyBook;
  private readonly stepsPerControl: number;
  /** Each drone's instruction queue, index for index with `internalDrones`. */
  private readonly queues: readonly CommandQueue[];
  private readonly byId = new Map<string, Drone>();
  private readonly queueById = new Map<string, CommandQueue>();
  private readonly viewById = new Map<string, DroneView>();
  private events: SimEvent[] = [];
  /**
   * @internal Every drone's physics buffers (vehicle/fleet.ts), index for index with `internalDrones`:
   * for the core and for hosts that integrate them on other threads (`stepIntegrate`).
   */
  readonly internalFleet: Fleet;
  /** Beyond the paper: per-drone effect inputs (sim/effects.ts); inactive with every effect off. */
  private readonly effects: PhysicsEffects;
  private readonly context: SimulationContext;
  private readonly physics: PhysicsStep;
  private readonly dispatcher: CommandDispatcher;
  private readonly surfaceQuery = (x: number, y: number, z: number): number => this.surfaceBelow(x, y, z);

  /** @param scene a scene from `parseScene` / `parseSceneText` (already validated). */
  constructor(
    scene: Scene,
    private readonly options: SimulationOptions = {},
  ) {
    this.scene = scene;
    this.physicsStepS = scene.simulation.physicsStepS;
    this.stepsPerControl = Math.max(1, Math.round(scene.simulation.controlPeriodS / this.physicsStepS));
    this.controlPeriodS = this.stepsPerControl * this.physicsStepS;
    this.env = new Environment(
      scene.atmosphere,
      scene.weather,
      scene.wind,
      options.seed ?? scene.simulation.seed,
    );
    const density = this.env.densityKgPerM3;
    const report = (droneId: string, kind: SimEventKind, detail: string): void => {
      this.events.push({ timeS: this.timeS, kind, droneId, detail });
    };
    const registry = options.controllers;
    const periodS = this.controlPeriodS;
    // Drones with equal airframes share one vehicle model (read-only): a thousand drones then read a
    // few models in the physics step instead of a thousand copies.
    const models = new Map<string, VehicleModel>();
    const droneModels = scene.drones.map((d) => {
      const key = JSON.stringify(d.airframe);
      const model = models.get(key) ?? buildVehicleModel(d.airframe, scene.physics.gravityMps2);
      models.set(key, model);
      return model;
    });
    const fleet = new Fleet(droneModels, fleetStorage(options.fleetBuffer));
    this.internalFleet = fleet;
    this.internalDrones = scene.drones.map((d, i) => {
      const built = buildController(d.controller, d.airframe, periodS, registry, scene.physics.gravityMps2);
      const slot = { fleet, index: i };
      const model = droneModels[i];
      return new Drone(d.id, d.airframe, d.positionWorldM, d.yawRad, density, report, built, model, slot);
    });
    this.queues = this.internalDrones.map((d) => new CommandQueue(d));
    this.drones = this.queues.map((q) => new LiveDroneView(q.drone, q, this.surfaceQuery));
    for (const q of this.queues) {
      this.byId.set(q.drone.id, q.drone);
      this.queueById.set(q.drone.id, q);
    }
    for (const v of this.drones) this.viewById.set(v.id, v);
    this.contacts = new Contacts(scene.obstacles, this.internalDrones, fleet);
    this.effects = new PhysicsEffects(
      scene.physics,
      this.internalDrones,
      this.env,
      scene.wind.turbulence?.model === 'dryden',
      options.seed ?? scene.simulation.seed,
    );
    this.formations = new FormationSet(scene.formations, this.byId);
    this.replyBook = new ReplyBook(() => this.timeS);
    this.context = new SimulationContext(
      () => this.timeS,
      this.controlPeriodS,
      this.env,
      this.surfaceQuery,
      this.queueById,
      this.replyBook,
      (drone) => this.effects.temperatureC(drone),
      scene.missionPads,
    );
    this.dispatcher = new CommandDispatcher({
      env: this.env,
      formations: this.formations,
      context: this.context,
      replyBook: this.replyBook,
      queues: this.queues,
      queueById: this.queueById,
    });
    this.physics = new PhysicsStep({
      env: this.env,
      fleet,
      queues: this.queues,
      drones: this.internalDrones,
      formations: this.formations,
      contacts: this.contacts,
      effects: this.effects,
      context: this.context,
      replyBook: this.replyBook,
      surfaceQuery: this.surfaceQuery,
      physicsStepS: this.physicsStepS,
      stepsPerControl: this.stepsPerControl,
      emit: (kind, drone, detail) => report(drone.id, kind, detail),
    });
    // A drone placed on a surface (the ground, an obstacle top) rests there from the start.
    for (const d of this.internalDrones) {
      const surface = this.surfaceBelow(d.x, d.y, d.z);
      if (d.z <= surface + 1e-3) d.placeOnSurface(surface);
    }
  }

  /** Simulated time, s. */
  get timeS(): number {
    return this.physics.timeS;
  }

  /** The shared environment (atmosphere, weather, wind), read-only: commands change it. */
  get environment(): EnvironmentView {
    return this.env;
  }

  /** The drone with this id, as a live read-only view; undefined if the scene has none. */
  drone(id: string): DroneView | undefined {
    return this.viewById.get(id);
  }

  /** @internal The drone itself (core modules and white-box tests); hosts use `drone(id)`. */
  internalDrone(id: string): Drone | undefined {
    return this.byId.get(id);
  }

  /** @internal A formation of the scene by id (white-box tests). */
  formation(id: string): Formation | undefined {
    return this.formations.get(id);
  }

  /** True when no drone or formation has anything running or waiting. */
  get idle(): boolean {
    return this.queues.every((q) => q.idle) && this.formations.idle;
  }

  /**
   * The answer drone `id` gives to a Tello read command now (`height?` → `query: 'height'`), in the
   * SDK's units (cm, degrees, cm/s, …), without queueing it; `error no such drone '…'` for an unknown id.
   */
  read(id: string, query: ReadQuery): string {
    const drone = this.byId.get(id);
    return drone === undefined ? `error no such drone '${id}'` : readValue(query, drone, this.context);
  }

  /** Whether the submission of `ticket` has been answered. */
  answered(ticket: number): boolean {
    return this.replyBook.answered(ticket);
  }

  /** Height of the highest surface under a point (world ENU, m), m: the ground plane or an obstacle top. */
  surfaceBelow(x: number, y: number, z: number): number {
    return this.contacts.surfaceBelow(x, y, z);
  }

  /** Replies since the last call, in order. */
  takeReplies(): Reply[] {
    return this.replyBook.take();
  }

  /** Events since the last call, in order. */
  takeEvents(): SimEvent[] {
    const out = this.events;
    this.events = [];
    return out;
  }

  /**
   * Submits one line of the command language. Returns its ticket; the reply comes through
   * `takeReplies`: at once for refused, environment and instant commands, when finished otherwise.
   */
  submit(line: string): number {
    const ticket = this.replyBook.newTicket();
    const parsed = parseCommandLine(line);
    if (!parsed.ok) this.replyBook.answer(ticket, '', line.trim(), `error ${parsed.error}`);
    else this.dispatcher.dispatch(ticket, line.trim(), parsed.value);
    return ticket;
  }

  /**
   * Submits an already parsed command (scripts parse every line before anything runs; the Tello bridge
   * parses each datagram once). `text` is the line as the replies should echo it. Returns its ticket.
   */
  submitParsed(parsed: ParsedCommand, text: string): number {
    const ticket = this.replyBook.newTicket();
    this.dispatcher.dispatch(ticket, text, parsed);
    return ticket;
  }

  /**
   * One physics step (and, every control period, the formations, the queues and the controllers):
   * `stepBegin()`, `stepIntegrate(0, drones.length)`, `stepEnd()` (sim/physicsStep.ts).
   */
  step(): void {
    this.physics.step();
  }

  /**
   * Phase 1 of a step: the control period's work when one starts (formations, queues, controllers,
   * the effects' per-period inputs), then every drone's inputs to the fleet (air velocity, density,
   * rotor factors). Then `stepIntegrate` over every drone, then `stepEnd`.
   */
  stepBegin(): void {
    this.physics.begin();
  }

  /**
   * Phase 2 of a step: drones [fromDrone, toDrone)'s own share of it, in scene order (`stepDrones`,
   * sim/droneSteps.ts): which are integrated, the RK4 integration (`integrateFleet`), the batteries,
   * motor times, accelerations and what each has to report to `stepEnd`. It reads and writes nothing
   * but those drones' slices of the fleet's buffers, so a host may split [0, drones.length) into
   * disjoint ranges and integrate them in any order or on other threads that attach the same shared
   * buffers (`SimulationOptions.fleetBuffer`), bit-identically.
   */
  stepIntegrate(fromDrone: number, toDrone: number): void {
    this.physics.integrate(fromDrone, toDrone);
  }

  /**
   * Phase 3 of a step: the surface and obstacle contacts and the events of the drones with something to
   * report, in drone order, then the drone contacts; then the step index and the environment move on.
   */
  stepEnd(): void {
    this.physics.end();
  }

  /**
   * Puts the drone `id` back at its scene start (sim/reset.ts): a crashed, landed or emptied drone
   * flies again while the others go on. Returns why it cannot be reset now (flying, falling, in a
   * formation, its start taken), changing nothing, or undefined when done.
   */
  resetDrone(id: string): string | undefined {
    const start = this.scene.drones.find((d) => d.id === id);
    const problem = resetProblem(id, { drones: this.drones, start, drone: this.viewById.get(id) });
    const drone = this.byId.get(id);
    const queue = this.queueById.get(id);
    if (problem !== undefined || start === undefined || drone === undefined || queue === undefined)
      return problem ?? `no such drone '${id}'`;
    queue.cancel('error interrupted by reset', this.replyBook);
    const built = buildController(
      start.controller,
      start.airframe,
      this.controlPeriodS,
      this.options.controllers,
      this.scene.physics.gravityMps2,
    );
    drone.powerCycle(start.positionWorldM, start.yawRad, this.env.densityKgPerM3, built);
    // As a new drone is placed: one on a surface rests there.
    const surface = this.surfaceBelow(drone.x, drone.y, drone.z);
    if (drone.z <= surface + 1e-3) drone.placeOnSurface(surface);
    return undefined;
  }

  /** Advances by whole physics steps covering `seconds` of simulated time. */
  advance(seconds: number): void {
    const steps = Math.round(seconds / this.physicsStepS);
    for (let i = 0; i < steps; i++) this.step();
  }
}
