/**
 * The formations of a simulation: built from the scene, addressed by their id as a prefix
 * (`f1: forward 200`) or by the `formation <id> …` commands, each running one job at a time from its
 * own queue at every control period. Members take no motion commands of their own while in a formation.
 */
import type { DroneCommand, FormationCommand } from '../commands/command.ts';
import { slotOffsetsForSpec } from './shapes.ts';
import type { FormationSpec } from './types.ts';
import { minFormationSpacingM } from '../vehicle/airframe.ts';
import { speedRangeProblem } from '../tasks/checks.ts';
import type { Drone } from '../sim/drone.ts';
import { Formation, type FormationContext, type FormationJob } from './formation.ts';
import { formationTaskFor, joinTask, leaveTask, reshapeTask } from './tasks.ts';

/** Most jobs that may wait in one formation's queue. */
export const MAX_FORMATION_QUEUE = 64;

/** Motion commands a formation member must leave to its formation. */
const FORMATION_OWNED = new Set<DroneCommand['kind']>([
  'move',
  'go',
  'goto',
  'rotate',
  'curve',
  'flip',
  'rc',
  'motors',
  'padGo',
  'padCurve',
  'jump',
]);

/** Why a drone may not take `command` itself because it flies in a formation, or undefined. */
export function memberRefusal(drone: Drone, command: DroneCommand): string | undefined {
  const id = drone.formationId;
  if (id === undefined || !FORMATION_OWNED.has(command.kind)) return undefined;
  return `in formation ${id}: command the formation or 'formation ${id} leave ${drone.id}'`;
}

/** What the set needs from the simulation. */
export interface FormationHost extends FormationContext {
  drone(id: string): Drone | undefined;
  /** Whether the drone has no command of its own running or waiting. */
  isIdle(drone: Drone): boolean;
  finish(ticket: number, formationId: string, reply: string): void;
}

/** The formations of one simulation, by id (see the module comment). */
export class FormationSet {
  readonly formations: readonly Formation[];
  private readonly byId = new Map<string, Formation>();

  constructor(specs: readonly FormationSpec[], drones: ReadonlyMap<string, Drone>) {
    this.formations = specs.map((spec) => {
      const members = spec.members.map((id) => drones.get(id)).filter((d): d is Drone => d !== undefined);
      const offsets = slotOffsetsForSpec(spec);
      // The scene loader validated the spec; an empty slot list can only come from a caller bug.
      return new Formation(spec, members, offsets.ok ? offsets.value : members.map(() => [0, 0, 0]));
    });
    for (const f of this.formations) this.byId.set(f.id, f);
  }

  get(id: string): Formation | undefined {
    return this.byId.get(id);
  }

  get idle(): boolean {
    return this.formations.every((f) => f.idle);
  }

  /** Whether every member will be airborne once the formation's queue has run. */
  private projectedAirborne(f: Formation): boolean {
    let airborne =
      f.members.length > 0 && f.members.every((m) => m.phase === 'flying' || m.phase === 'openLoop');
    const jobs = f.active === undefined ? f.queue : [f.active, ...f.queue];
    for (const job of jobs) {
      if (job.command.kind === 'takeoff') airborne = true;
      else if (job.command.kind === 'land') airborne = false;
    }
    return airborne;
  }

  /** Queues a drone command addressed to a formation; an error reason if it is refused. */
  submitDroneCommand(f: Formation, command: DroneCommand, ticket: number): string | undefined {
    if (f.queue.length >= MAX_FORMATION_QUEUE)
      return `queue full (${String(MAX_FORMATION_QUEUE)} commands waiting)`;
    const airborne = this.projectedAirborne(f);
    if (command.kind === 'takeoff' && airborne) return 'already flying';
    const moving = ['land', 'move', 'go', 'goto', 'rotate'].includes(command.kind);
    if (moving && !airborne) return 'not flying';
    if (command.kind === 'speed') {
      for (const m of f.members) {
        const problem = speedRangeProblem(command.speedMps, m.airframe, m.id);
        if (problem !== undefined) return problem;
      }
    }
    const task = formationTaskFor(command);
    if (typeof task === 'string') return task;
    f.queue.push({ ticket, command, task, started: false });
    return undefined;
  }

  /** Queues a `formation <id> …` command; an error reason if it is refused. */
  submitFormationCommand(command: FormationCommand, ticket: number, host: FormationHost): string | undefined {
    const f = this.byId.get(command.formationId);
    if (f === undefined) return `no such formation '${command.formationId}'`;
    if (!this.projectedAirborne(f)) return 'not flying';
    const minSpacing = (drones: readonly Drone[]): number =>
      Math.max(0, ...drones.map((d) => minFormationSpacingM(d.airframe)));
    let task;
    if (command.kind === 'formationShape') {
      const spacing = command.spacingM ?? f.spacingM;
      const least = minSpacing(f.members);
      if (spacing < least) {
        return `spacing too small for the airframe: ${spacing.toFixed(2)} m < ${least.toFixed(2)} m`;
      }
      task = reshapeTask(command.shape, spacing);
    } else if (command.kind === 'formationJoin') {
      const drones: Drone[] = [];
      for (const id of command.droneIds) {
        const d = host.drone(id);
        if (d === undefined) return `no such drone '${id}'`;
        if (d.formationId !== undefined) return `${id} is already in formation ${d.formationId}`;
        if (d.phase !== 'flying' || !host.isIdle(d)) return `${id} must be flying and idle to join`;
        drones.push(d);
      }
      if (f.spacingM < minSpacing([...f.members, ...drones]))
        return 'spacing too small for the joining airframe';
      task = joinTask(drones);
    } else {
      const d = host.drone(command.droneId);
      if (d === undefined || !f.members.includes(d)) return `${command.droneId} is not in formation ${f.id}`;
      task = leaveTask(d);
    }
    f.queue.push({ ticket, command: { kind: 'reshape' }, task, started: false });
    return undefined;
  }

  /** Cancels every job of a formation (stop, emergency), answering them with `reply`. */
  cancel(f: Formation, reply: string, host: FormationHost): void {
    const jobs = f.active === undefined ? f.queue.splice(0) : [f.active, ...f.queue.splice(0)];
    f.active = undefined;
    for (const job of jobs) if (job.ticket !== undefined) host.finish(job.ticket, f.id, reply);
  }

  /** A member crashed: it keeps no slot. */
  memberCrashed(drone: Drone): void {
    if (drone.formationId !== undefined) this.byId.get(drone.formationId)?.remove(drone);
  }

  /** One control period of every formation's current job. */
  update(host: FormationHost): void {
    // Indexed: no iterator allocated every control period.
    const formations = this.formations;
    for (let i = 0; i < formations.length; i++) {
      const f = formations[i];
      if (f !== undefined) this.run(f, host);
    }
  }

  private run(f: Formation, host: FormationHost): void {
    for (;;) {
      if (f.active === undefined) {
        const next = f.queue.shift();
        if (next === undefined) return;
        f.active = next;
      }
      const job: FormationJob = f.active;
      let reply: string | undefined;
      if (!job.started) {
        // A job starts only when no member is busy with a command of its own.
        if (!f.members.every((m) => host.isIdle(m))) return;
        job.started = true;
        reply = job.task.start(f, host);
      } else {
        reply = job.task.update(f, host);
      }
      if (reply === undefined) return;
      f.active = undefined;
      if (job.ticket !== undefined) host.finish(job.ticket, f.id, reply);
    }
  }
}
