/**
 * A simulation: the drones of a scene in one shared environment, advanced by fixed physics steps with
 * the controller every control period (paper Figure 5). Commands go in as text; replies and events come
 * out of outboxes the host drains. Pure and deterministic: the same scene, seed and timed commands give
 * the same states bit for bit.
 */
import {
  isEnvironmentCommand,
  type DroneCommand,
  type EnvironmentCommand,
  type ParsedCommand,
} from '../commands/command.ts';
import { parseCommandLine } from '../commands/parse.ts';
import { Environment } from '../environment/environment.ts';
import type { Atmosphere } from '../environment/types.ts';
import { REFERENCE_DENSITY_KG_PER_M3 } from '../vehicle/airframe.ts';
import type { PhysicsInput } from '../vehicle/dynamics.ts';
import type { Scene } from '../scene/scene.ts';
import { checkDroneCommand, projectQueue } from './checks.ts';
import { Drone, type QueuedCommand } from './drone.ts';
import { createTask, type TaskContext } from './tasks.ts';

/** The answer to one submitted command line. */
export interface Reply {
  readonly ticket: number;
  /** Simulated time of the answer, s. */
  readonly timeS: number;
  /** The drone addressed, `all`, or `env` for environment commands. */
  readonly id: string;
  /** The line as submitted (trimmed). */
  readonly command: string;
  /** `ok`, a value, or `error <reason>`. */
  readonly reply: string;
}

export type SimEventKind = 'takeoff' | 'touchdown' | 'crash' | 'battery-empty';

export interface SimEvent {
  readonly timeS: number;
  readonly kind: SimEventKind;
  readonly droneId: string;
  readonly detail: string;
}

export interface SimulationOptions {
  /** Overrides the scene's seed (the CLI's --seed). */
  readonly seed?: number;
}

interface Submission {
  readonly ticket: number;
  readonly id: string;
  readonly command: string;
  readonly parts: Map<string, string | undefined>;
}

/** The view of the simulation that tasks and read commands get. */
class LiveContext implements TaskContext {
  constructor(private readonly sim: Simulation) {}
  get timeS(): number {
    return this.sim.timeS;
  }
  get controlPeriodS(): number {
    return this.sim.controlPeriodS;
  }
  get atmosphere(): Atmosphere {
    return this.sim.environment.atmosphere;
  }
  surfaceBelow(x: number, y: number, z: number): number {
    return this.sim.surfaceBelow(x, y, z);
  }
}

export class Simulation {
  readonly scene: Scene;
  readonly environment: Environment;
  readonly drones: readonly Drone[];
  readonly physicsStepS: number;
  readonly controlPeriodS: number;
  private readonly stepsPerControl: number;
  private readonly byId = new Map<string, Drone>();
  private stepIndex = 0;
  private nextTicket = 1;
  private readonly submissions = new Map<number, Submission>();
  private replies: Reply[] = [];
  private events: SimEvent[] = [];
  private readonly input: PhysicsInput = {
    densityRatio: 1,
    windX: 0,
    windY: 0,
    windZ: 0,
    rotorCommand: new Float64Array(4),
  };
  private readonly wind = new Float64Array(3);
  private readonly context: TaskContext;
  private readonly surfaceQuery = (x: number, y: number, z: number): number => this.surfaceBelow(x, y, z);

  constructor(scene: Scene, options: SimulationOptions = {}) {
    this.scene = scene;
    this.physicsStepS = scene.simulation.physicsStepS;
    this.stepsPerControl = Math.max(1, Math.round(scene.simulation.controlPeriodS / this.physicsStepS));
    this.controlPeriodS = this.stepsPerControl * this.physicsStepS;
    this.environment = new Environment(
      scene.atmosphere,
      scene.weather,
      scene.wind,
      options.seed ?? scene.simulation.seed,
    );
    const density = this.environment.densityKgPerM3;
    this.drones = scene.drones.map((d) => new Drone(d.id, d.airframe, d.positionWorldM, d.yawRad, density));
    for (const d of this.drones) this.byId.set(d.id, d);
    this.context = new LiveContext(this);
  }

  /** Simulated time, s. */
  get timeS(): number {
    return this.stepIndex * this.physicsStepS;
  }

  drone(id: string): Drone | undefined {
    return this.byId.get(id);
  }

  /** True when no drone has anything running or waiting. */
  get idle(): boolean {
    return this.drones.every((d) => d.idle);
  }

  /** Whether the submission of `ticket` has been answered. */
  answered(ticket: number): boolean {
    return !this.submissions.has(ticket);
  }

  /** Height of the surface under a point, m: the ground plane (obstacles come with scenes that have them). */
  surfaceBelow(_x: number, _y: number, _z: number): number {
    return 0;
  }

  /** Replies since the last call, in order. */
  takeReplies(): Reply[] {
    const out = this.replies;
    this.replies = [];
    return out;
  }

  /** Events since the last call, in order. */
  takeEvents(): SimEvent[] {
    const out = this.events;
    this.events = [];
    return out;
  }

  /**
   * Submits one line of the command language. Returns its ticket; the reply comes through
   * `takeReplies` — at once for errors, environment and instant commands' validation failures, when
   * the command has finished otherwise.
   */
  submit(line: string): number {
    const ticket = this.nextTicket++;
    const text = line.trim();
    const parsed = parseCommandLine(line);
    if (!parsed.ok) {
      this.replies.push({ ticket, timeS: this.timeS, id: '', command: text, reply: `error ${parsed.error}` });
      return ticket;
    }
    this.dispatch(ticket, text, parsed.value);
    return ticket;
  }

  /** Submits an already parsed command (scripts parse every line before anything runs). */
  submitParsed(parsed: ParsedCommand, text: string): number {
    const ticket = this.nextTicket++;
    this.dispatch(ticket, text, parsed);
    return ticket;
  }

  private dispatch(ticket: number, text: string, parsed: ParsedCommand): void {
    const answer = (id: string, reply: string): void => {
      this.replies.push({ ticket, timeS: this.timeS, id, command: text, reply });
    };
    const command = parsed.command;
    if (isEnvironmentCommand(command)) {
      answer('env', this.applyEnvironment(command));
      return;
    }
    const target = parsed.target;
    let drones: readonly Drone[];
    let id: string;
    if (target.kind === 'all') {
      drones = this.drones;
      id = 'all';
    } else if (target.kind === 'id') {
      const drone = this.byId.get(target.id);
      if (drone === undefined) return answer(target.id, `error no such drone '${target.id}'`);
      drones = [drone];
      id = drone.id;
    } else {
      const only = this.drones[0];
      if (this.drones.length !== 1 || only === undefined) {
        return answer('', "error several drones: prefix the command with a drone id or 'all:'");
      }
      drones = [only];
      id = only.id;
    }
    // All or nothing: a command for several drones is refused if any one of them refuses it.
    const problems: string[] = [];
    for (const drone of drones) {
      const problem = checkDroneCommand(command, drone, projectQueue(drone));
      if (problem !== undefined) problems.push(drones.length > 1 ? `${drone.id}: ${problem}` : problem);
    }
    if (problems.length > 0) return answer(id, `error ${problems.join('; ')}`);
    const submission: Submission = { ticket, id, command: text, parts: new Map() };
    this.submissions.set(ticket, submission);
    for (const drone of drones) submission.parts.set(drone.id, undefined);
    for (const drone of drones) {
      if (command.kind === 'emergency' || command.kind === 'stop')
        this.actAtOnce(drone, command.kind, ticket);
      else drone.queue.push({ ticket, command, task: createTask(command) });
    }
    // Instant commands on idle drones answer in this same call.
    for (const drone of drones) this.runQueue(drone);
  }

  private applyEnvironment(command: EnvironmentCommand): string {
    const env = this.environment;
    let result: { ok: boolean; error?: string };
    switch (command.kind) {
      case 'wind':
        result = env.setWind(command.speedMps, command.fromDeg);
        break;
      case 'windOff':
        env.windOff();
        result = { ok: true };
        break;
      case 'weather':
        result = env.setWeather(command.weather, command.intensity);
        break;
      case 'env':
        result = env.setQuantity(command.quantity, command.value);
        break;
    }
    return result.ok ? 'ok' : `error ${result.error ?? 'rejected'}`;
  }

  /** `stop` and `emergency` act at once and clear the queue (Tello semantics). */
  private actAtOnce(drone: Drone, kind: 'stop' | 'emergency', ticket: number): void {
    this.cancelAll(drone, `error interrupted by ${kind}`);
    if (kind === 'emergency') {
      drone.motorsOff();
      if (drone.phase !== 'crashed') drone.phase = drone.onSurface ? 'grounded' : 'falling';
    } else if (drone.phase === 'flying' || drone.phase === 'openLoop') {
      if (drone.phase === 'openLoop') drone.controller.reset(drone.state);
      drone.phase = 'flying';
      drone.holdHere();
    }
    this.finishPart(ticket, drone.id, 'ok');
  }

  private cancelAll(drone: Drone, reply: string): void {
    const cancelled =
      drone.active === undefined ? drone.queue.splice(0) : [drone.active, ...drone.queue.splice(0)];
    drone.active = undefined;
    for (const item of cancelled)
      if (item.ticket !== undefined) this.finishPart(item.ticket, drone.id, reply);
  }

  private finishPart(ticket: number, droneId: string, reply: string): void {
    const submission = this.submissions.get(ticket);
    if (submission === undefined) return;
    submission.parts.set(droneId, reply);
    const parts = [...submission.parts.entries()];
    if (parts.some(([, r]) => r === undefined)) return;
    this.submissions.delete(ticket);
    let combined: string;
    if (parts.length === 1) combined = parts[0]?.[1] ?? 'ok';
    else if (parts.every(([, r]) => r === 'ok')) combined = 'ok';
    else {
      const anyError = parts.some(([, r]) => r?.startsWith('error') === true);
      const list = parts
        .map(([id, r]) => `${id}: ${anyError ? (r ?? '').replace(/^error /, '') : r}`)
        .join('; ');
      combined = anyError ? `error ${list}` : list;
    }
    this.replies.push({
      ticket,
      timeS: this.timeS,
      id: submission.id,
      command: submission.command,
      reply: combined,
    });
  }

  /** Starts queued commands until one keeps running (instant ones finish in the same tick). */
  private runQueue(drone: Drone): void {
    for (;;) {
      if (drone.active === undefined) {
        const next = drone.queue.shift();
        if (next === undefined) return;
        drone.active = next;
        const reply = this.checkedStart(drone, next);
        if (reply === undefined) return;
        this.complete(drone, reply);
      } else {
        const reply = drone.active.task.update(drone, this.context);
        if (reply === undefined) return;
        this.complete(drone, reply);
      }
    }
  }

  private checkedStart(drone: Drone, item: QueuedCommand): string | undefined {
    // The state may have changed since the command was queued (a crash, an emergency landing).
    const problem = checkDroneCommand(item.command, drone, {
      airborne: drone.phase === 'flying' || drone.phase === 'openLoop',
    });
    if (problem !== undefined && item.command.kind !== 'read') return `error ${problem}`;
    return item.task.start(drone, this.context);
  }

  private complete(drone: Drone, reply: string): void {
    const item = drone.active;
    drone.active = undefined;
    if (item?.ticket !== undefined) this.finishPart(item.ticket, drone.id, reply);
  }

  private emit(kind: SimEventKind, drone: Drone, detail: string): void {
    this.events.push({ timeS: this.timeS, kind, droneId: drone.id, detail });
  }

  /** One physics step (and, every control period, the controllers and the command queues). */
  step(): void {
    const env = this.environment;
    const densityRatio = env.densityKgPerM3 / REFERENCE_DENSITY_KG_PER_M3;
    if (this.stepIndex % this.stepsPerControl === 0) {
      for (const drone of this.drones) {
        this.runQueue(drone);
        drone.control(densityRatio);
      }
    }
    const dt = this.physicsStepS;
    const input = this.input;
    input.densityRatio = densityRatio;
    for (const drone of this.drones) {
      // The state starts with the position (PX = 0), so it is the position argument: no view allocated.
      env.wind.velocityWorld(this.wind, drone.state);
      input.windX = this.wind[0] ?? 0;
      input.windY = this.wind[1] ?? 0;
      input.windZ = this.wind[2] ?? 0;
      input.rotorCommand.set(drone.rotorCommand);
      const wasOnSurface = drone.onSurface;
      const contact = drone.integrate(input, dt, this.surfaceQuery);
      if (wasOnSurface && !drone.onSurface)
        this.emit('takeoff', drone, `left the surface at z=${drone.z.toFixed(2)} m`);
      if (contact === 'crash') this.crash(drone, 'hit the surface too fast');
      else if (contact === 'touchdown') {
        this.emit('touchdown', drone, `at z=${drone.z.toFixed(2)} m`);
        if (drone.phase === 'falling') drone.phase = 'grounded';
      }
      if (drone.battery.empty && drone.phase === 'flying' && drone.active?.command.kind !== 'land') {
        this.emit('battery-empty', drone, 'landing by itself');
        this.cancelAll(drone, 'error battery empty');
        drone.queue.push({
          ticket: undefined,
          command: { kind: 'land' },
          task: createTask({ kind: 'land' }),
        });
      }
    }
    this.stepIndex++;
    env.advance(this.timeS, dt);
  }

  private crash(drone: Drone, detail: string): void {
    drone.phase = 'crashed';
    drone.motorsOff();
    this.cancelAll(drone, 'error crashed');
    this.emit('crash', drone, detail);
  }

  /** Advances by whole physics steps covering `seconds` of simulated time. */
  advance(seconds: number): void {
    const steps = Math.round(seconds / this.physicsStepS);
    for (let i = 0; i < steps; i++) this.step();
  }
}

export type { DroneCommand };
