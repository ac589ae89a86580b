/**
 * The module worker entry: wires the worker global scope to a SimulationLoop. Real-time ticks use
 * `setTimeout`; a zero delay (as fast as possible) goes through a MessageChannel, which browsers do
 * not clamp to 4 ms as they do nested timeouts. Uncaught errors reach the page's `error` handler.
 * A `controllers` message (user controller modules) is handled here, where modules can be imported;
 * the messages after it wait until the modules have loaded. In a cross-origin-isolated page the worker
 * also starts its shard workers (pageThreads.ts, a chunk only such a page loads: the simulation on
 * several threads); scenes run on this worker meanwhile, except one big enough to be sharded, which
 * waits for them. It says once in the console how many threads it runs on, and why one.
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
import { simulationOnThisThread } from '../host/shards/onThisThread.ts';
import { HeldMessages } from './heldMessages.ts';
import { threadsPlan } from './threadsPlan.ts';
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

const asked = threadsOfWorkerName(scope.name);
if (typeof asked === 'object') console.warn(`quadsim: ${asked.problem}; threads chosen by the worker`);
const plan = threadsPlan({
  isolated: scope.crossOriginIsolated === true,
  cores: scope.navigator.hardwareConcurrency,
  asked: typeof asked === 'number' ? asked : undefined,
});

/** The stepping on the shard workers once they have started (undefined: this worker). */
let sharded: SimulationStepping | undefined;
/** Fewest drones a scene needs to wait for the shard workers while they start (Infinity: none wait). */
let waitFromDrones = Infinity;

const loop = new SimulationLoop(host, {
  stepping: { build: (scene, options) => (sharded?.build ?? simulationOnThisThread)(scene, options) },
});

const messages = new HeldMessages<ToSimulation>(handle, (message) =>
  waitFromDrones !== Infinity && message.type === 'load' && droneCountOf(message.sceneText) >= waitFromDrones
    ? 'threads'
    : undefined,
);
// A returned snapshot buffer is the loop's at once, held messages or not: the running scene keeps
// snapshotting meanwhile, and would allocate a buffer for each.
scope.onmessage = (event) => {
  if (event.data.type === 'recycle') loop.handle(event.data);
  else messages.push(event.data);
};

if ('why' in plan) console.info(`quadsim: one simulation worker (${plan.why})`);
else {
  if (plan.capped !== undefined) console.info(`quadsim: ${plan.capped}`);
  waitFromDrones = plan.minDrones;
  const log = (line: string): void => console.info(line);
  void import('./pageThreads.ts')
    .then(({ startPageThreads }) => startPageThreads(plan, log))
    .catch((error: unknown) => {
      log(`quadsim: one simulation worker (the threads' code did not load: ${String(error)})`);
      return undefined;
    })
    .then((stepping) => {
      sharded = stepping;
      waitFromDrones = Infinity;
      messages.unhold('threads');
    });
}

/** Handles one page message on the loop. */
function handle(message: ToSimulation): void {
  if (message.type !== 'controllers') return loop.handle(message);
  messages.hold('controllers');
  void loadControllerModules(message.urls)
    .catch((error: unknown) => ({
      kinds: [],
      problems: [`controller modules: ${error instanceof Error ? error.message : String(error)}`],
      registry: undefined,
    }))
    .then(({ kinds, problems, registry }) => {
      if (registry !== undefined) loop.setControllers(registry);
      host.post({ type: 'controllers', kinds, problems });
      messages.unhold('controllers');
    });
}

/** The number of drones a scene's text lists (0 when it is not a scene: the loop then says why). */
function droneCountOf(sceneText: string): number {
  try {
    const scene: unknown = JSON.parse(sceneText);
    const initial: unknown =
      typeof scene === 'object' && scene !== null ? Reflect.get(scene, 'initial') : undefined;
    const drones: unknown =
      typeof initial === 'object' && initial !== null ? Reflect.get(initial, 'drones') : undefined;
    return Array.isArray(drones) ? drones.length : 0;
  } catch {
    return 0;
  }
}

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
