/**
 * `quadsim serve`: a scene run in real time in Node with a Tello SDK 2.0 endpoint per drone
 * (src/node/tello). The core is stepped by the host clock with a fixed-step accumulator; the state
 * lines go out at 10 Hz on a schedule of their own that does not drift. `startServer` is the
 * programmatic entry (tests, the benchmark, the remote view that attaches to the same simulation);
 * serveMain.ts is the command line. `resetDrones` puts crashed or emptied drones back at their start.
 * With `threads` > 1 the physics runs on worker threads as `quadsim run --threads` does
 * (shards/shardedSimulation.ts): the same bits as one thread.
 */
import { createSocket, type Socket } from 'node:dgram';
import {
  formatSceneProblems,
  parseSceneText,
  type Reply,
  type Scene,
  type SimEvent,
  type Simulation,
} from '../core/index.ts';
import { createShardedSimulation, threadsProblem } from './shards/shardedSimulation.ts';
import { resolveAddresses } from './tello/addresses.ts';
import { TelloEndpoint, type BridgeHost } from './tello/endpoint.ts';
import { VideoStreams, type VideoOptions } from './video/streams.ts';

/** The Tello defaults of `startServer` and `quadsim serve`. */
export const TELLO_DEFAULTS = {
  port: 8889,
  statePort: 8890,
  videoPort: 11111,
  idleLandS: 15,
  stateRateHz: 10,
} as const;

/** The settings a server runs with (its options with the defaults filled in). */
export interface ServerSettings {
  readonly port: number;
  readonly statePort: number;
  readonly videoPort: number;
  readonly idleLandS: number;
  readonly stateRateHz: number;
}

/** Options of `startServer`. */
export interface ServerOptions {
  /** The scene: its JSON text or an already parsed scene. */
  readonly scene: string | Scene;
  /** Per drone id, the address its endpoint binds; see `resolveAddresses` for the defaults. */
  readonly addresses?: Readonly<Record<string, string>>;
  /** UDP port of every drone's command socket (Tello: 8889; 0 = an ephemeral port per drone). */
  readonly port?: number;
  /** UDP port the state line is sent to on each client's address (Tello: 8890). */
  readonly statePort?: number;
  /**
   * UDP port the video goes to on the client's address (Tello: 11111): each drone's until its `port`
   * command moves it, and again after a reboot.
   */
  readonly videoPort?: number;
  /** Simulated seconds without a command after which a flying drone lands by itself (Tello: 15). */
  readonly idleLandS?: number;
  /** State lines per second per client (Tello: 10). */
  readonly stateRateHz?: number;
  /** Overrides the scene's seed. */
  readonly seed?: number;
  /** `streamon` sends the onboard camera's video (src/node/video; starts headless Chromium). */
  readonly video?: VideoOptions;
  /** Threads the physics runs on, 1 … 64 (default 1; shards/shardedSimulation.ts). */
  readonly threads?: number;
}

/** Where one drone listens. */
export interface Endpoint {
  readonly droneId: string;
  readonly address: string;
  readonly port: number;
}

/** What one tick of the real-time loop produced (for hosts that watch the simulation). */
export interface TickInfo {
  readonly timeS: number;
  /** Every reply since the last tick, whoever submitted the command. */
  readonly replies: readonly Reply[];
  readonly events: readonly SimEvent[];
}

/**
 * A command the Tello bridge submitted (a client's datagram, or the bridge's own `stop`/`land`),
 * announced once when submitted (`reply` undefined) and once answered; `seq` pairs the two.
 */
export interface BridgeCommand {
  readonly seq: number;
  readonly text: string;
  readonly reply?: string;
}

/** A running server. */
export interface RunningServer {
  readonly endpoints: readonly Endpoint[];
  readonly settings: ServerSettings;
  /** The simulation the server steps (read it freely; submit commands through `submit`). */
  readonly simulation: Simulation;
  /** Threads its physics runs on (fewer than asked when the scene has fewer drones). */
  readonly threads: number;
  /** Submits a command line of the command language; resolves with its reply when it comes. */
  submit(line: string): Promise<Reply>;
  /** Calls `cb` after every tick of the loop; returns a function that unsubscribes. */
  onTick(cb: (tick: TickInfo) => void): () => void;
  /** Calls `cb` for every command the Tello bridge submits and its reply; returns the unsubscribe. */
  onBridgeCommand(cb: (command: BridgeCommand) => void): () => void;
  /** The video, when the server was started with it. */
  readonly video: VideoStreams | undefined;
  /** Simulated time dropped because stepping fell behind the wall clock, s. */
  readonly droppedSeconds: number;
  /**
   * Puts drones back where the scene started them, as if carried back and powered off and on (core
   * resetDrone), and reboots their Tello endpoints: the drones `ids`, or every drone that is crashed
   * or out of battery. A drone that cannot be reset (flying, falling, in a formation) is a problem
   * and stays as it is; the others are reset.
   */
  resetDrones(ids?: readonly string[]): ResetReport;
  /** Stops the loop and closes every socket (pending commands get no answer). */
  close(): Promise<void>;
}

/** What `resetDrones` did. */
export interface ResetReport {
  readonly reset: readonly string[];
  readonly problems: readonly string[];
}

/** Wall time between two ticks of the loop, ms. */
const TICK_MS = 4;
/** Most wall time one tick catches up, ms; beyond it simulated time is dropped (a stalled host). */
const MAX_CATCH_UP_MS = 250;

function bind(address: string, port: number): Promise<Socket> {
  const socket = createSocket({ type: address.includes(':') ? 'udp6' : 'udp4' });
  return new Promise((resolve, reject) => {
    const onError = (e: Error): void => {
      socket.close();
      reject(new Error(`cannot bind udp ${address}:${String(port)}: ${e.message}`));
    };
    socket.once('error', onError);
    socket.bind(port, address, () => {
      socket.off('error', onError);
      socket.on('error', () => undefined);
      resolve(socket);
    });
  });
}

/** Starts the simulation in real time and binds every drone's endpoint; rejects with every problem. */
export async function startServer(options: ServerOptions): Promise<RunningServer> {
  let scene: Scene;
  if (typeof options.scene === 'string') {
    const parsed = parseSceneText(options.scene);
    if (!parsed.ok) throw new Error(formatSceneProblems(parsed.error));
    scene = parsed.value;
  } else scene = options.scene;
  const threadsRefusal = threadsProblem(options.threads ?? 1);
  if (threadsRefusal !== undefined) throw new Error(`threads: ${threadsRefusal}`);
  const addresses = resolveAddresses(
    scene.drones.map((d) => d.id),
    options.addresses ?? {},
  );
  if (!addresses.ok) throw new Error(addresses.error.join('\n'));
  const sharded = createShardedSimulation(scene, options.seed === undefined ? {} : { seed: options.seed }, {
    threads: options.threads ?? 1,
  });
  const sim = sharded.sim;

  const waiting = new Map<number, (reply: Reply) => void>();
  let tickReplies: Reply[] = [];
  const drain = (): void => {
    for (const reply of sim.takeReplies()) {
      tickReplies.push(reply);
      const cb = waiting.get(reply.ticket);
      if (cb === undefined) continue;
      waiting.delete(reply.ticket);
      cb(reply);
    }
  };
  const track = (ticket: number, onReply: (reply: Reply) => void): void => {
    waiting.set(ticket, onReply);
    drain();
  };
  const submitLine = (line: string, onReply: (reply: Reply) => void): void =>
    track(sim.submit(line), onReply);
  const bridgeWatchers = new Set<(command: BridgeCommand) => void>();
  let nextBridgeSeq = 1;
  const announce = (command: BridgeCommand): void => {
    for (const cb of bridgeWatchers) {
      try {
        cb(command);
      } catch {
        // A watcher's failure is its own; the bridge goes on.
      }
    }
  };
  const host: BridgeHost = {
    simulation: sim,
    submitParsed: (parsed, text, onReply) => {
      const seq = nextBridgeSeq++;
      if (bridgeWatchers.size > 0) announce({ seq, text });
      track(sim.submitParsed(parsed, text), (r) => {
        if (bridgeWatchers.size > 0) announce({ seq, text, reply: r.reply });
        onReply(r.reply);
      });
    },
  };

  const sockets: Socket[] = [];
  const endpoints: TelloEndpoint[] = [];
  const listed: Endpoint[] = [];
  const settings: ServerSettings = {
    port: options.port ?? TELLO_DEFAULTS.port,
    statePort: options.statePort ?? TELLO_DEFAULTS.statePort,
    videoPort: options.videoPort ?? TELLO_DEFAULTS.videoPort,
    idleLandS: options.idleLandS ?? TELLO_DEFAULTS.idleLandS,
    stateRateHz: options.stateRateHz ?? TELLO_DEFAULTS.stateRateHz,
  };
  // The renderer first: when it cannot start, nothing is bound yet.
  let video: VideoStreams | undefined;
  try {
    video = options.video === undefined ? undefined : await VideoStreams.start(sim, options.video);
  } catch (e) {
    sharded.dispose();
    throw e;
  }
  const endpointOptions = {
    statePort: settings.statePort,
    videoPort: settings.videoPort,
    idleLandS: settings.idleLandS,
    ...(video === undefined ? {} : { video }),
  };
  try {
    for (const drone of sim.drones) {
      const address = addresses.value.get(drone.id) ?? '127.0.0.1';
      const socket = await bind(address, settings.port);
      sockets.push(socket);
      endpoints.push(new TelloEndpoint(drone, socket, host, endpointOptions));
      listed.push({ droneId: drone.id, address, port: socket.address().port });
    }
  } catch (e) {
    await Promise.all(sockets.map((s) => new Promise<void>((r) => s.close(() => r()))));
    await video?.close();
    sharded.dispose();
    throw e;
  }

  const listeners = new Set<(tick: TickInfo) => void>();
  const statePeriodMs = 1000 / settings.stateRateHz;
  const startMs = performance.now();
  let stepsDone = 0;
  let droppedSteps = 0;
  let nextStateMs = startMs + statePeriodMs;
  let timer: NodeJS.Timeout | undefined;
  let closed = false;

  const tick = (): void => {
    const now = performance.now();
    const due = Math.floor((now - startMs) / 1000 / sim.physicsStepS) - droppedSteps;
    let steps = due - stepsDone;
    const maxSteps = Math.ceil(MAX_CATCH_UP_MS / 1000 / sim.physicsStepS);
    if (steps > maxSteps) {
      droppedSteps += steps - maxSteps;
      steps = maxSteps;
    }
    const perControl = Math.max(1, Math.round(sim.controlPeriodS / sim.physicsStepS));
    for (let i = 0; i < steps; i++) {
      sim.step();
      stepsDone++;
      // Answers go out as soon as the control period that produced them ends.
      if (stepsDone % perControl === 0) {
        drain();
        for (const e of endpoints) e.tick();
      }
    }
    drain();
    if (now >= nextStateMs) {
      for (const e of endpoints) e.sendState();
      nextStateMs += statePeriodMs;
      if (now - nextStateMs > 1000) nextStateMs = now + statePeriodMs;
    }
    const info: TickInfo = { timeS: sim.timeS, replies: tickReplies, events: sim.takeEvents() };
    tickReplies = [];
    for (const cb of listeners) {
      try {
        cb(info);
      } catch {
        // A watcher's failure is its own; the loop goes on.
      }
    }
    if (!closed) {
      const nextMs = Math.min(nextStateMs, performance.now() + TICK_MS);
      timer = setTimeout(tick, Math.max(0, nextMs - performance.now()));
    }
  };
  timer = setTimeout(tick, TICK_MS);

  return {
    endpoints: listed,
    settings,
    simulation: sim,
    threads: sharded.threads,
    video,
    submit: (line) => new Promise<Reply>((resolve) => submitLine(line, resolve)),
    onTick(cb) {
      listeners.add(cb);
      return () => listeners.delete(cb);
    },
    onBridgeCommand(cb) {
      bridgeWatchers.add(cb);
      return () => bridgeWatchers.delete(cb);
    },
    get droppedSeconds() {
      return droppedSteps * sim.physicsStepS;
    },
    resetDrones(ids) {
      const wanted =
        ids ?? sim.drones.filter((d) => d.phase === 'crashed' || d.batteryPercent <= 0).map((d) => d.id);
      if (wanted.length === 0)
        return { reset: [], problems: ['nothing to reset: no drone is crashed or out of battery'] };
      const reset: string[] = [];
      const problems: string[] = [];
      for (const id of new Set(wanted)) {
        const problem = sim.resetDrone(id);
        if (problem !== undefined) problems.push(problem);
        else {
          reset.push(id);
          // Before the drain: the command the reset interrupted is never answered, as after a reboot.
          endpoints.find((e) => e.drone.id === id)?.reboot();
        }
      }
      drain();
      return { reset, problems };
    },
    async close() {
      if (closed) return;
      closed = true;
      if (timer !== undefined) clearTimeout(timer);
      sharded.dispose();
      await video?.close();
      await Promise.all(sockets.map((s) => new Promise<void>((r) => s.close(() => r()))));
    },
  };
}
