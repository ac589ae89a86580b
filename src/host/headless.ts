/**
 * The headless simulator (`quadsim/core`): one core `Simulation` behind the same shape as the browser
 * `Simulator` — `command(text) → Promise<reply>`, `getState()`, `on(…)`, `loadScene`, `reset` — for
 * tests and scripts in Node (or any JavaScript host), with no worker, no view and no wall clock.
 *
 * Time model. Simulated time advances only while something waits on it, and never by the wall
 * clock. With `autoAdvance` (the default) a pending command is such a waiter: the simulator steps the
 * physics (fixed `physicsStepS`, controllers every `controlPeriodS`) until at least one waiter is
 * satisfied, resolves it, and then yields one macrotask turn to the host before it steps on, so the
 * code awaiting that reply runs — and may send its next commands — before the next control period
 * after the reply (the next command is handled at the very tick it would be in a CLI script). Commands sent in the same turn (`Promise.all([...])`) start at the same instant and fly
 * together. `advance(s)` and `runUntilIdle()` are waiters too (and the only ones when `autoAdvance`
 * is false). Because stepping depends only on the calls made and the simulated instants they were
 * made at, the same calls give the same states bit for bit, however fast or loaded the host is. (Code
 * that awaits something outside the simulator — a timer, a file — while other commands are pending
 * lets those commands fly on meanwhile; turn `autoAdvance` off to crank time by hand in that case.)
 */
import type { Simulation } from '../core/index.ts';
import {
  BUILT_IN_CONTROLLERS,
  parseScene,
  parseSceneText,
  telemetryRow,
  userControllerRegistry,
  type ControllerRegistry,
  type Reply,
  type Scene,
} from '../core/index.ts';
import { packSnapshot, sceneInfo } from './pack.ts';
import type { SceneInfo } from './protocol.ts';
import { simulationOnThisThread } from './shards/onThisThread.ts';
import { snapshotLength } from './snapshot.ts';
import { decodeState, type SimulatorState } from './state.ts';
import {
  HeadlessTimeoutError,
  SceneError,
  type HeadlessEvents,
  type HeadlessLoadResult,
  type HeadlessOptions,
  type HeadlessSimulator,
  type SimulationStepping,
} from './headlessApi.ts';

export * from './headlessApi.ts';

const ON_THIS_THREAD: SimulationStepping = { build: simulationOnThisThread };

function errorText(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

function parseAny(
  scene: string | object,
  controllers: ControllerRegistry | undefined,
): ReturnType<typeof parseScene> {
  const options = controllers === undefined ? {} : { controllers };
  return typeof scene === 'string' ? parseSceneText(scene, options) : parseScene(scene, options);
}

/** The registry of `options.controllers`; a bad entry is a programming error: a TypeError naming all. */
function registryOf(options: HeadlessOptions): ControllerRegistry | undefined {
  if (options.controllers === undefined) return undefined;
  const built = userControllerRegistry(options.controllers, new Set(BUILT_IN_CONTROLLERS.keys()));
  if (!built.ok) throw new TypeError(`createHeadlessSimulator: ${built.error.join('; ')}`);
  return built.value;
}

/**
 * Builds a headless simulator on `scene` (JSON text or an object in the scene format).
 * @throws SceneError when the scene is invalid (every problem, by JSON path)
 * @throws TypeError when `options.controllers` names a kind badly or reuses a built-in's name
 */
export function createHeadlessSimulator(
  scene: string | object,
  options: HeadlessOptions = {},
  stepping: SimulationStepping = ON_THIS_THREAD,
): HeadlessSimulator {
  const registry = registryOf(options);
  const parsed = parseAny(scene, registry);
  if (!parsed.ok) throw new SceneError(parsed.error);
  return new Headless(parsed.value, options, registry, stepping);
}

/** Something waiting on simulated time: a command's reply, a time, or idleness. */
interface Waiter {
  readonly what: string;
  /** Simulated time the wait began, s (for `maxWaitS`). */
  sinceS: number;
  /** Drives time even without `autoAdvance` (advance, runUntilIdle). */
  readonly drives: boolean;
  /** Called after every step with that step's replies; true when satisfied (it resolved itself). */
  readonly check: (sim: Simulation) => boolean;
  /** The scene was replaced (`why`); true when the waiter is done with (it resolved itself). */
  readonly interrupt: (why: string, nowS: number) => boolean;
  readonly fail: (error: Error) => void;
}

/** Schedules `fn` after the pending microtasks and I/O of the host: one macrotask turn. */
function nextTurn(fn: () => void): void {
  if (typeof setImmediate === 'function') setImmediate(fn);
  else setTimeout(fn, 0);
}

type Handlers = { [K in keyof HeadlessEvents]: Set<(payload: HeadlessEvents[K]) => void> };

class Headless implements HeadlessSimulator {
  private sim: Simulation;
  private stepper: { step(): void; dispose(): void };
  private info: SceneInfo;
  private readonly seed: number | undefined;
  private readonly autoAdvance: boolean;
  private readonly maxWaitS: number;
  private readonly waiters = new Set<Waiter>();
  /** Reply of each answered ticket not yet claimed by its waiter. */
  private readonly answers = new Map<number, Reply>();
  private scheduled = false;
  private disposed = false;
  private snapshot: Float64Array;
  private readonly handlers: Handlers = {
    reply: new Set(),
    event: new Set(),
    state: new Set(),
    loaded: new Set(),
  };

  constructor(
    scene: Scene,
    options: HeadlessOptions,
    private readonly controllers: ControllerRegistry | undefined,
    private readonly stepping: SimulationStepping,
  ) {
    this.seed = options.seed;
    this.autoAdvance = options.autoAdvance ?? true;
    this.maxWaitS = options.maxWaitS ?? 3600;
    const built = this.build(scene);
    this.sim = built.sim;
    this.stepper = built;
    this.info = sceneInfo(this.sim);
    this.snapshot = new Float64Array(snapshotLength(this.sim.drones.length));
  }

  get timeS(): number {
    return this.sim.timeS;
  }

  get scene(): SceneInfo {
    return this.info;
  }

  command(text: string): Promise<string> {
    if (this.disposed) return Promise.reject(new Error('the simulator is disposed'));
    const ticket = this.sim.submit(text);
    return new Promise<string>((resolve, reject) => {
      this.add({
        what: `command '${text.trim()}'`,
        sinceS: this.sim.timeS,
        drives: false,
        check: () => {
          const reply = this.answers.get(ticket);
          if (reply === undefined) return false;
          this.answers.delete(ticket);
          resolve(reply.reply);
          return true;
        },
        interrupt: (why) => {
          resolve(`error interrupted by ${why}`);
          return true;
        },
        fail: reject,
      });
      // Refused and instant commands are answered at once, without a step.
      this.drain();
    });
  }

  telemetryRows(): string[] {
    const sim = this.sim;
    return sim.drones.map((d) => telemetryRow(sim.timeS, d));
  }

  getState(): SimulatorState {
    packSnapshot(this.sim, this.autoAdvance ? Number.POSITIVE_INFINITY : 0, this.snapshot);
    return decodeState(this.snapshot, this.info);
  }

  on<K extends keyof HeadlessEvents>(event: K, handler: (payload: HeadlessEvents[K]) => void): () => void {
    const set = this.handlers[event] as Set<(payload: HeadlessEvents[K]) => void>;
    set.add(handler);
    return () => set.delete(handler);
  }

  advance(seconds: number): Promise<void> {
    if (!Number.isFinite(seconds) || seconds < 0) {
      return Promise.reject(
        new RangeError(`advance: seconds must be a finite number ≥ 0, got ${String(seconds)}`),
      );
    }
    const untilStep = this.stepIndex + Math.round(seconds / this.sim.physicsStepS);
    // A new scene ends the wait: the time it waited for belongs to the old one.
    return this.wait(`advance(${String(seconds)})`, () => this.stepIndex >= untilStep, true);
  }

  runUntilIdle(): Promise<number> {
    const idle = (sim: Simulation): boolean => sim.idle && !this.hasPendingCommands();
    return this.wait('runUntilIdle()', idle, false).then(() => this.timeS);
  }

  loadScene(scene: string | object): Promise<HeadlessLoadResult> {
    const parsed = parseAny(scene, this.controllers);
    if (!parsed.ok) return Promise.resolve({ ok: false, problems: parsed.error });
    return Promise.resolve(this.replace(parsed.value, 'scene load'));
  }

  reset(): Promise<HeadlessLoadResult> {
    return Promise.resolve(this.replace(this.sim.scene, 'reset'));
  }

  dispose(): void {
    this.end(new Error('the simulator is disposed'));
  }

  /** Takes no more calls: releases the stepping and fails every pending command and waiter with `why`. */
  private end(why: Error): void {
    if (this.disposed) return;
    this.disposed = true;
    this.stepper.dispose();
    this.failAll(why);
  }

  private build(scene: Scene): { readonly sim: Simulation; step(): void; dispose(): void } {
    return this.stepping.build(scene, {
      ...(this.seed === undefined ? {} : { seed: this.seed }),
      ...(this.controllers === undefined ? {} : { controllers: this.controllers }),
    });
  }

  private get stepIndex(): number {
    return Math.round(this.sim.timeS / this.sim.physicsStepS);
  }

  private hasPendingCommands(): boolean {
    for (const w of this.waiters) if (!w.drives) return true;
    return false;
  }

  private replace(scene: Scene, why: string): HeadlessLoadResult {
    if (this.disposed) return { ok: false, problems: [{ path: '$', message: 'the simulator is disposed' }] };
    this.drain();
    // The new simulation first: one that cannot be built (a host's threads) leaves the old one running.
    let built: ReturnType<Headless['build']>;
    try {
      built = this.build(scene);
    } catch (error) {
      return {
        ok: false,
        problems: [{ path: '$', message: `the simulation could not start: ${errorText(error)}` }],
      };
    }
    this.stepper.dispose();
    this.sim = built.sim;
    this.stepper = built;
    this.answers.clear();
    this.info = sceneInfo(this.sim);
    this.snapshot = new Float64Array(snapshotLength(this.sim.drones.length));
    // Commands that waited on the old simulation are answered as the worker answers them.
    for (const w of [...this.waiters]) if (w.interrupt(why, this.sim.timeS)) this.waiters.delete(w);
    for (const h of this.handlers.loaded) h(this.info);
    this.scheduleIfWaiting();
    return { ok: true, scene: this.info };
  }

  /** A waiter that drives time until `done`; a new scene ends it when `endsOnReload`, else restarts its clock. */
  private wait(what: string, done: (sim: Simulation) => boolean, endsOnReload: boolean): Promise<void> {
    if (this.disposed) return Promise.reject(new Error('the simulator is disposed'));
    return new Promise<void>((resolve, reject) => {
      const waiter: Waiter = {
        what,
        sinceS: this.sim.timeS,
        drives: true,
        check: (sim) => {
          if (!done(sim)) return false;
          resolve();
          return true;
        },
        interrupt: (_why, nowS) => {
          if (endsOnReload) resolve();
          else waiter.sinceS = nowS;
          return endsOnReload;
        },
        fail: reject,
      };
      this.add(waiter);
    });
  }

  private add(waiter: Waiter): void {
    this.waiters.add(waiter);
    this.schedule();
  }

  private schedule(): void {
    if (this.scheduled || this.disposed) return;
    this.scheduled = true;
    nextTurn(() => {
      this.scheduled = false;
      this.run();
    });
  }

  /** Whether some waiter may move time now. */
  private get driven(): boolean {
    for (const w of this.waiters) if (w.drives || this.autoAdvance) return true;
    return false;
  }

  /** Steps until a waiter is satisfied, then yields a turn (see the module comment). */
  private run(): void {
    if (this.disposed) return;
    if (this.drain()) return this.scheduleIfWaiting();
    while (this.driven) {
      // `this.stepper`, not a copy: a reply handler may have loaded another scene.
      try {
        this.stepper.step();
      } catch (error) {
        // A host's stepping failed (a worker thread): the simulator ends, every waiter is told why.
        return this.end(new Error(`the simulation failed: ${errorText(error)}`));
      }
      this.emitState();
      if (this.drain()) break;
      const overdue = this.overdue();
      if (overdue !== undefined) {
        this.waiters.delete(overdue);
        overdue.fail(new HeadlessTimeoutError(overdue.what, this.maxWaitS));
        break;
      }
    }
    this.scheduleIfWaiting();
  }

  private scheduleIfWaiting(): void {
    if (this.driven) this.schedule();
  }

  private overdue(): Waiter | undefined {
    for (const w of this.waiters) if (this.sim.timeS - w.sinceS > this.maxWaitS) return w;
    return undefined;
  }

  /** Delivers replies and events and resolves satisfied waiters; true if any was. */
  private drain(): boolean {
    const sim = this.sim;
    const replies = sim.takeReplies();
    for (const reply of replies) {
      this.answers.set(reply.ticket, reply);
      const payload = { command: reply.command, id: reply.id, reply: reply.reply, timeS: reply.timeS };
      for (const h of this.handlers.reply) h(payload);
    }
    if (this.handlers.event.size > 0)
      for (const e of sim.takeEvents()) for (const h of this.handlers.event) h(e);
    else sim.takeEvents();
    let any = false;
    // Deleting the visited entry while iterating a Set is safe; nothing is allocated per step.
    for (const w of this.waiters) {
      if (w.check(sim)) {
        this.waiters.delete(w);
        any = true;
      }
    }
    return any;
  }

  /** Emits `state` at each control-period boundary while someone listens. */
  private emitState(): void {
    if (this.handlers.state.size === 0 || this.stepIndex % this.stepsPerControl !== 0) return;
    const state = this.getState();
    for (const h of this.handlers.state) h(state);
  }

  private get stepsPerControl(): number {
    return Math.max(1, Math.round(this.sim.controlPeriodS / this.sim.physicsStepS));
  }

  private failAll(error: Error): void {
    const all = [...this.waiters];
    this.waiters.clear();
    for (const w of all) w.fail(error);
  }
}
