/**
 * The module worker entry: wires the worker global scope to a SimulationLoop. Real-time ticks use
 * `setTimeout`; a zero delay (as fast as possible) goes through a MessageChannel, which browsers do
 * not clamp to 4 ms as they do nested timeouts. Uncaught errors reach the page's `error` handler.
 * A `controllers` message (user controller modules) is handled here, where modules can be imported;
 * the messages after it wait until the modules have loaded. In a cross-origin-isolated page the worker
 * first starts its shard workers (shardPool.ts: the simulation on several threads), the page's
 * messages waiting meanwhile; it says once in the console how many threads it runs on, and why one.
 */
import {
  BUILT_IN_CONTROLLERS,
  userControllerRegistry,
  type ControllerRegistry,
  type UserController,
} from '../core/index.ts';
import type { SimulationStepping } from '../host/headlessApi.ts';
import { SimulationLoop, type LoopHost } from '../host/loop.ts';
import type { FromSimulation, ToSimulation } from '../host/protocol.ts';
import { pooledStepping, SHARD_START_TIMEOUT_MS, ShardPool, threadsPlan } from './shardPool.ts';
import { createShardWorker } from './shardSpawn.ts';
import { threadsOfWorkerName } from './workerName.ts';

/**
 * The part of `DedicatedWorkerGlobalScope` used here. Declared narrowly because the root tsconfig
 * has the DOM lib, which conflicts with the webworker lib in one program.
 */
interface WorkerScope {
  readonly name: string;
  readonly crossOriginIsolated?: boolean;
  readonly navigator: { readonly hardwareConcurrency?: number };
  onmessage: ((event: MessageEvent<ToSimulation>) => void) | null;
  postMessage(message: FromSimulation, transfer: Transferable[]): void;
}

const scope = globalThis as unknown as WorkerScope;

/** Callbacks waiting for the next MessageChannel turn, oldest first. */
const immediate: (() => void)[] = [];
const channel = new MessageChannel();
channel.port1.onmessage = () => {
  const fn = immediate.shift();
  if (fn !== undefined) fn();
};

const host: LoopHost = {
  now: () => performance.now(),
  schedule: (fn, delayMs) => {
    if (delayMs <= 0) {
      immediate.push(fn);
      channel.port2.postMessage(0);
    } else setTimeout(fn, delayMs);
  },
  post: (message, transfer) => scope.postMessage(message, transfer ?? []),
};

/** The loop, once the threads are settled (undefined before). */
let loop: SimulationLoop | undefined;

/** Messages that arrived while the threads were starting or controller modules loading, in order. */
let waiting: ToSimulation[] | undefined = [];

scope.onmessage = (event) => {
  if (waiting !== undefined) waiting.push(event.data);
  else handle(event.data);
};

/** Handles one page message on the loop (which exists: `waiting` is undefined). */
function handle(message: ToSimulation): void {
  if (loop === undefined) return;
  const running = loop;
  if (message.type !== 'controllers') return running.handle(message);
  waiting = [];
  void loadControllerModules(message.urls).then(({ kinds, problems, registry }) => {
    if (registry !== undefined) running.setControllers(registry);
    host.post({ type: 'controllers', kinds, problems });
    release();
  });
}

/** Handles the messages that waited, until one makes the rest wait again. */
function release(): void {
  const queued = waiting ?? [];
  waiting = undefined;
  while (queued.length > 0 && waiting === undefined) {
    const next = queued.shift();
    if (next !== undefined) handle(next);
  }
  if (waiting !== undefined) (waiting as ToSimulation[]).unshift(...queued);
}

/** The stepping on shard workers when the page allows them, else undefined (one worker); said once. */
async function startThreads(): Promise<SimulationStepping | undefined> {
  const asked = threadsOfWorkerName(scope.name);
  if (typeof asked === 'object') console.warn(`quadsim: ${asked.problem}; threads chosen by the worker`);
  const plan = threadsPlan({
    isolated: scope.crossOriginIsolated === true,
    cores: scope.navigator.hardwareConcurrency,
    asked: typeof asked === 'number' ? asked : undefined,
  });
  if ('why' in plan) {
    console.info(`quadsim: one simulation worker (${plan.why})`);
    return undefined;
  }
  if (plan.capped !== undefined) console.info(`quadsim: ${plan.capped}`);
  try {
    const pool = await ShardPool.start(plan.threads - 1, createShardWorker, SHARD_START_TIMEOUT_MS);
    console.info(
      `quadsim: simulation on up to ${String(plan.threads)} threads (${String(plan.threads - 1)} shard workers) for scenes of ${String(plan.minDrones)} drones or more`,
    );
    return pooledStepping(pool, plan, (line) => console.info(line));
  } catch (error) {
    console.info(
      `quadsim: one simulation worker (${error instanceof Error ? error.message : String(error)})`,
    );
    return undefined;
  }
}

void startThreads().then((stepping) => {
  loop = new SimulationLoop(host, stepping === undefined ? {} : { stepping });
  release();
});

/**
 * Imports each controller module (same origin as the page only) and collects its kinds: the module's
 * `default` or `controllers` export, an object of kind name → factory (or `{ create, gains }`).
 */
async function loadControllerModules(
  urls: readonly string[],
): Promise<{ kinds: string[]; problems: string[]; registry: ControllerRegistry | undefined }> {
  const problems: string[] = [];
  const entries: Record<string, UserController> = {};
  for (const url of urls) {
    let parsed: URL;
    try {
      parsed = new URL(url);
    } catch {
      problems.push(`controller module '${url}': not an absolute URL`);
      continue;
    }
    if (parsed.origin !== globalThis.location.origin) {
      problems.push(
        `controller module '${url}': only modules of this page's origin (${globalThis.location.origin}) load`,
      );
      continue;
    }
    try {
      const module = (await import(/* @vite-ignore */ parsed.href)) as Record<string, unknown>;
      const table = module['controllers'] ?? module['default'];
      if (typeof table !== 'object' || table === null) {
        problems.push(
          `controller module '${url}': exports no controllers (default or \`controllers\`: kind → factory)`,
        );
        continue;
      }
      Object.assign(entries, table);
    } catch (e) {
      problems.push(`controller module '${url}': ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  const built = userControllerRegistry(entries, new Set(BUILT_IN_CONTROLLERS.keys()));
  if (!built.ok) return { kinds: [], problems: [...problems, ...built.error], registry: undefined };
  return { kinds: [...built.value.keys()], problems, registry: built.value };
}
