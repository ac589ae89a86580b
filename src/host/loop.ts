/**
 * The simulation loop the hosts run (the Web Worker, the Node server), free of DOM and worker
 * globals so Node tests drive it with a fake clock: it owns one core Simulation, answers every `ToSimulation` message, advances simulated time by the
 * wall clock × the rate with the scene's fixed physics step ("Fix your timestep": an accumulator, the
 * catch-up capped so a stalled tab does not spiral), and posts snapshots (at most ~60 per second, in
 * recycled buffers), replies and events. Any exception becomes a `fatal` message and stops the loop.
 */
import type { Simulation } from '../core/index.ts';
import { parseSceneText, type ControllerRegistry, type Reply, type Scene } from '../core/index.ts';
import type { SimulationStepping } from './headlessApi.ts';
import { packSnapshot, sceneInfo } from './pack.ts';
import type { FromSimulation, ToSimulation } from './protocol.ts';
import { simulationOnThisThread } from './shards/onThisThread.ts';
import { snapshotLength } from './snapshot.ts';

/** What the loop needs from its host (the worker global scope, the Node server, or a test's fakes). */
export interface LoopHost {
  /** Wall clock, ms (monotonic). */
  now(): number;
  /** Calls `fn` once after about `delayMs` ms (0: as soon as pending messages have been handled). */
  schedule(fn: () => void, delayMs: number): void;
  /** Posts a message to the page, transferring the buffers in `transfer`. */
  post(message: FromSimulation, transfer?: Transferable[]): void;
}

export interface LoopOptions {
  /** Builds the simulation of a parsed scene (tests inject failing ones); default `new Simulation(scene)`. */
  readonly createSimulation?: (scene: Scene) => Simulation;
  /**
   * How each simulation is built, stepped and released (a host's threads: src/host/shards/); default
   * one `Simulation` on this thread. Not with `createSimulation`, which wins.
   */
  readonly stepping?: SimulationStepping;
}

/** A built simulation and its release (`SimulationStepping.build`). */
type Built = ReturnType<SimulationStepping['build']>;

/** One `Simulation` on this thread. */
const simulationStepping: SimulationStepping = { build: simulationOnThisThread };

/** Ticks at real-time rates, ms (one display frame). */
export const TICK_INTERVAL_MS = 1000 / 60;
/** Least wall time between two snapshots, ms: at most ~64 snapshots a second. */
export const SNAPSHOT_MIN_GAP_MS = 1000 / 60 - 1;
/** Most wall time one tick catches up, ms; a longer stall (a background tab) is dropped, not replayed. */
export const MAX_CATCH_UP_MS = 100;
/** Most wall time one real-time tick spends stepping, ms; the rest of the debt is dropped (the run slows down). */
export const STEP_BUDGET_MS = 10;
/** Wall time of one slice of as-fast-as-possible stepping, ms (messages are handled between slices). */
export const FAST_SLICE_MS = 8;
/** The clock is read every this many physics steps while stepping. */
const CLOCK_EVERY_STEPS = 8;
/** Bound on the steps of one slice, whatever the clock says (a clock that never advances). */
const MAX_STEPS_PER_SLICE = 200_000;
/** Most free snapshot buffers kept. */
const POOL_LIMIT = 6;

interface Request {
  readonly requestId: number;
  readonly text: string;
}

export class SimulationLoop {
  private sim: Simulation | undefined;
  /** The running simulation's build: released when another replaces it or the loop fails. */
  private built: Built | undefined;
  private rate = 1;
  /** Simulated time owed to the wall clock, s. */
  private debtS = 0;
  private lastWallMs: number;
  private lastTickMs: number;
  private lastSnapshotMs = Number.NEGATIVE_INFINITY;
  /** Something changed that the page has not seen in a snapshot yet. */
  private dirty = false;
  private readonly pool: ArrayBuffer[] = [];
  private readonly requests = new Map<number, Request>();
  private tickToken = 0;
  private stopped = false;
  private allocated = 0;
  private droppedS = 0;
  private readonly stepping: SimulationStepping;
  /** User controller kinds the host registered (`setControllers`), for the scenes loaded after. */
  private controllers: ControllerRegistry | undefined;

  constructor(
    private readonly host: LoopHost,
    options: LoopOptions = {},
  ) {
    const create = options.createSimulation;
    this.stepping =
      create === undefined
        ? (options.stepping ?? simulationStepping)
        : {
            build: (scene) => {
              const sim = create(scene);
              return { sim, step: () => sim.step(), dispose: () => undefined };
            },
          };
    this.lastWallMs = host.now();
    this.lastTickMs = this.lastWallMs;
  }

  /** The running simulation (undefined before the first good scene). */
  get simulation(): Simulation | undefined {
    return this.sim;
  }

  /** Snapshot buffers allocated so far (steady state with recycling: a handful, then none). */
  get allocations(): number {
    return this.allocated;
  }

  /** Simulated time dropped because stepping could not keep up or the host stalled, s. */
  get droppedSeconds(): number {
    return this.droppedS;
  }

  /** True after a fatal error: the loop ignores every message. */
  get halted(): boolean {
    return this.stopped;
  }

  /** Handles one message from the page. */
  /** Registers user controller kinds for the scenes loaded from now on (the worker entry imports them). */
  setControllers(registry: ControllerRegistry): void {
    this.controllers = registry;
  }

  handle(message: ToSimulation): void {
    if (this.stopped) return;
    try {
      switch (message.type) {
        case 'load':
          return this.load(message.requestId, message.sceneText);
        case 'command':
          return this.command(message.requestId, message.text);
        case 'rate':
          return this.setRate(message.factor);
        case 'step':
          return this.stepOnce();
        case 'reset':
          return this.reset(message.requestId);
        case 'controllers':
          // Modules are imported by the Web Worker entry before the loop sees this; elsewhere, refuse.
          this.host.post({
            type: 'controllers',
            kinds: [],
            problems: ['controller modules need the Web Worker host'],
          });
          return;
        case 'recycle':
          if (message.buffer.byteLength > 0 && this.pool.length < POOL_LIMIT) this.pool.push(message.buffer);
          return;
      }
    } catch (e) {
      this.fail(e);
    }
  }

  private load(requestId: number, sceneText: string): void {
    const parsed = parseSceneText(
      sceneText,
      this.controllers === undefined ? {} : { controllers: this.controllers },
    );
    if (!parsed.ok) {
      this.host.post({ type: 'loaded', requestId, ok: false, problems: parsed.error });
      return;
    }
    this.start(requestId, parsed.value, 'scene load');
  }

  private reset(requestId: number): void {
    if (this.sim === undefined) {
      const problems = [{ path: '$', message: 'no scene loaded' }];
      this.host.post({ type: 'loaded', requestId, ok: false, problems });
      return;
    }
    this.start(requestId, this.sim.scene, 'reset');
  }

  /** Builds `scene`'s simulation and swaps it in; one that cannot start leaves the old one running. */
  private start(requestId: number, scene: Scene, why: string): void {
    let built: Built;
    try {
      built = this.stepping.build(
        scene,
        this.controllers === undefined ? {} : { controllers: this.controllers },
      );
    } catch (e) {
      const message = `the simulation could not start: ${e instanceof Error ? e.message : String(e)}`;
      this.host.post({ type: 'loaded', requestId, ok: false, problems: [{ path: '$', message }] });
      return;
    }
    this.replace(requestId, built, why);
  }

  /** Swaps in a new simulation; commands still waiting on the old one are answered with an error. */
  private replace(requestId: number, built: Built, why: string): void {
    const next = built.sim;
    const old = this.sim;
    if (old !== undefined) {
      this.flush();
      for (const [ticket, request] of this.requests) {
        const reply = {
          ticket,
          timeS: old.timeS,
          id: '',
          command: request.text,
          reply: `error interrupted by ${why}`,
        };
        this.host.post({ type: 'reply', requestId: request.requestId, reply });
      }
      this.requests.clear();
    }
    this.built?.dispose();
    this.built = built;
    this.sim = next;
    this.debtS = 0;
    this.lastWallMs = this.host.now();
    this.host.post({ type: 'loaded', requestId, ok: true, info: sceneInfo(next) });
    this.flush();
    this.dirty = true;
    this.lastSnapshotMs = Number.NEGATIVE_INFINITY;
    this.scheduleTick(0);
  }

  private command(requestId: number, text: string): void {
    const sim = this.sim;
    if (sim === undefined) {
      const reply: Reply = {
        ticket: 0,
        timeS: 0,
        id: '',
        command: text.trim(),
        reply: 'error no scene loaded',
      };
      this.host.post({ type: 'reply', requestId, reply });
      return;
    }
    this.requests.set(sim.submit(text), { requestId, text: text.trim() });
    this.flush();
    this.touch();
  }

  /** 0 pauses; 0.25–8 (other finite values are clamped into it); Infinity as fast as possible. */
  private setRate(factor: number): void {
    let rate: number;
    if (factor === Number.POSITIVE_INFINITY) rate = factor;
    else if (!Number.isFinite(factor) || factor <= 0) rate = 0;
    else rate = Math.min(8, Math.max(0.25, factor));
    this.rate = rate;
    this.lastWallMs = this.host.now();
    if (rate === 0) this.debtS = 0;
    this.dirty = true;
    this.scheduleTick(0);
  }

  /** While paused: advance to the next control-period boundary (one control period from a boundary). */
  private stepOnce(): void {
    const sim = this.sim;
    if (sim === undefined || this.rate !== 0) return;
    const perControl = Math.max(1, Math.round(sim.controlPeriodS / sim.physicsStepS));
    const index = Math.round(sim.timeS / sim.physicsStepS);
    const steps = perControl - (index % perControl);
    for (let i = 0; i < steps; i++) sim.step();
    this.flush();
    this.touch();
  }

  /** Marks a change for the page; while paused no ticks run, so one is scheduled for the snapshot. */
  private touch(): void {
    this.dirty = true;
    if (this.rate === 0) {
      const wait = this.lastSnapshotMs + SNAPSHOT_MIN_GAP_MS - this.host.now();
      this.scheduleTick(Math.max(0, wait));
    }
  }

  /** Schedules the next tick, cancelling any earlier one (a stale timer finds a newer token and returns). */
  private scheduleTick(delayMs: number): void {
    const token = ++this.tickToken;
    this.host.schedule(() => {
      if (token === this.tickToken) this.tick();
    }, delayMs);
  }

  private tick(): void {
    if (this.stopped) return;
    try {
      const now = this.host.now();
      this.lastTickMs = now;
      const sim = this.sim;
      if (sim !== undefined && this.rate === Number.POSITIVE_INFINITY) this.runSlice(sim, now);
      else if (sim !== undefined && this.rate > 0) this.runRealTime(sim, now);
      this.flush();
      this.maybeSnapshot();
      this.planNext();
    } catch (e) {
      this.fail(e);
    }
  }

  /** Real time × rate: pays the debt the wall clock ran up since the last tick, within a budget. */
  private runRealTime(sim: Simulation, now: number): void {
    const elapsedMs = Math.max(0, now - this.lastWallMs);
    this.lastWallMs = now;
    if (elapsedMs > MAX_CATCH_UP_MS) this.droppedS += ((elapsedMs - MAX_CATCH_UP_MS) / 1000) * this.rate;
    this.debtS += (Math.min(elapsedMs, MAX_CATCH_UP_MS) / 1000) * this.rate;
    const dt = sim.physicsStepS;
    const steps = Math.floor(this.debtS / dt + 1e-9);
    let done = 0;
    while (done < steps) {
      sim.step();
      done++;
      if (done % CLOCK_EVERY_STEPS === 0 && this.host.now() - now > STEP_BUDGET_MS) break;
    }
    this.debtS -= done * dt;
    if (done < steps) {
      this.droppedS += this.debtS;
      this.debtS = 0;
    }
  }

  /** As fast as possible: steps for one slice of wall time, then yields to pending messages. */
  private runSlice(sim: Simulation, now: number): void {
    for (let done = 1; done <= MAX_STEPS_PER_SLICE; done++) {
      sim.step();
      if (done % CLOCK_EVERY_STEPS === 0 && this.host.now() - now >= FAST_SLICE_MS) break;
    }
    this.lastWallMs = this.host.now();
  }

  private planNext(): void {
    if (this.stopped) return;
    const now = this.host.now();
    if (this.sim !== undefined && this.rate === Number.POSITIVE_INFINITY) this.scheduleTick(0);
    else if (this.sim !== undefined && this.rate > 0)
      this.scheduleTick(Math.max(0, this.lastTickMs + TICK_INTERVAL_MS - now));
    else if (this.dirty) this.scheduleTick(Math.max(0, this.lastSnapshotMs + SNAPSHOT_MIN_GAP_MS - now));
  }

  /** Posts replies and events the simulation has produced. */
  private flush(): void {
    const sim = this.sim;
    if (sim === undefined) return;
    for (const reply of sim.takeReplies()) {
      const request = this.requests.get(reply.ticket);
      if (request === undefined) continue;
      this.requests.delete(reply.ticket);
      this.host.post({ type: 'reply', requestId: request.requestId, reply });
    }
    const events = sim.takeEvents();
    if (events.length > 0) this.host.post({ type: 'events', events });
  }

  private maybeSnapshot(): void {
    const sim = this.sim;
    if (sim === undefined || (this.rate === 0 && !this.dirty)) return;
    const now = this.host.now();
    if (now - this.lastSnapshotMs < SNAPSHOT_MIN_GAP_MS) return;
    const buffer = this.takeBuffer(snapshotLength(sim.drones.length) * Float64Array.BYTES_PER_ELEMENT);
    packSnapshot(sim, this.rate, new Float64Array(buffer));
    this.lastSnapshotMs = now;
    this.dirty = false;
    this.host.post({ type: 'snapshot', buffer }, [buffer]);
  }

  /** A free buffer of exactly `bytes` (others left over from an earlier scene are dropped), or a new one. */
  private takeBuffer(bytes: number): ArrayBuffer {
    for (let b = this.pool.pop(); b !== undefined; b = this.pool.pop()) {
      if (b.byteLength === bytes) return b;
    }
    this.allocated++;
    return new ArrayBuffer(bytes);
  }

  private fail(e: unknown): void {
    this.stopped = true;
    this.tickToken++;
    this.built?.dispose();
    const message = e instanceof Error ? `${e.name}: ${e.message}` : String(e);
    try {
      this.host.post({ type: 'fatal', message });
    } catch {
      // Nothing left to tell the page with; the page's worker error handler still fires.
    }
  }
}
