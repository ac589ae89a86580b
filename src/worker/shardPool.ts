/**
 * The page's simulation on several threads: in a cross-origin-isolated page (`crossOriginIsolated`,
 * so `SharedArrayBuffer` and `Atomics.wait` in workers), the simulation worker starts shard workers
 * (nested Web Workers, shardWorker.ts) once, and every simulation of enough drones is sharded over
 * them (src/host/shards/shards.ts, the protocol Node's `--threads` uses): the same bits as one thread.
 * Anything short of that — no isolation, one core, a worker that does not start — is one worker, as
 * without this module, and is said once in the console.
 *
 * A worker has to be running, and reached by its parent's messages, before the simulation worker may
 * block waiting for it: Chromium starts a nested worker, and connects its parent's messages to it,
 * through the parent's event loop (a simulation built in the same task as the last worker's `ready`
 * waited 60 s for workers that never got its `attach`). Hence the pool: started once, when the
 * simulation worker starts (pageThreads.ts), and ready when every worker has answered a `ping` sent
 * after its `ready` — a scene big enough to be sharded that arrives before then waits for it, the
 * others run meanwhile (simWorker.ts); each simulation then hands its buffers to the waiting workers
 * in an `attach` message and blocks only until they say ready in the control block.
 */
import type { SimulationStepping } from '../host/headlessApi.ts';
import { reportFailure } from '../host/shards/protocol.ts';
import {
  createShardedSimulationWith,
  simulationOnThisThread,
  type ShardedSimulation,
  type StartShardWorkers,
} from '../host/shards/shards.ts';
import type { FromShard, ToShard } from './shardWorker.ts';

/** Longest wait for the shard workers to load, ms; then the page runs on one worker. */
export const SHARD_START_TIMEOUT_MS = 15_000;

/** Longest wait for loaded shard workers to take a simulation, ms (they answer in milliseconds). */
const ATTACH_TIMEOUT_MS = 5000;

/** The shard workers, started and loaded, waiting for a simulation to attach to. */
export class ShardPool {
  private closed = false;
  /** The control block of the simulation attached last (its workers' failures are counted there). */
  private control: SharedArrayBuffer | undefined;
  /** Workers that simulation uses (the first ones). */
  private attached = 0;
  /** Why a worker of the pool died after it had started: no simulation attaches after that. */
  private died: string | undefined;

  private constructor(
    private readonly workers: readonly Worker[],
    private readonly log: (line: string) => void,
  ) {
    // A worker that dies later (a crash, out of memory) is reported in the control block it serves,
    // so the simulation's next step fails instead of waiting for it.
    workers.forEach((w, i) => {
      w.onerror = (event: ErrorEvent) => {
        const why = `shard worker ${String(i)} died${event.message ? `: ${event.message}` : ''}`;
        this.log(`quadsim: ${why}`);
        this.died ??= why;
        if (this.control !== undefined && i < this.attached) reportFailure(new Int32Array(this.control));
      };
    });
  }

  /**
   * Starts `count` workers with `spawn` and waits until each has loaded; rejects (and ends every one)
   * when one fails to start or to load within `timeoutMs`. A worker that dies later is said with `log`.
   */
  static start(
    count: number,
    spawn: (name: string) => Worker,
    timeoutMs: number,
    log: (line: string) => void = (line) => console.error(line),
  ): Promise<ShardPool> {
    const workers: Worker[] = [];
    return new Promise<ShardPool>((resolve, reject) => {
      let loaded = 0;
      let answered = 0;
      let settled = false;
      const settle = (problem: string | undefined): void => {
        if (settled) return;
        settled = true;
        clearTimeout(timer);
        for (const w of workers) w.onmessage = w.onerror = w.onmessageerror = null;
        if (problem === undefined) resolve(new ShardPool(workers, log));
        else {
          for (const w of workers) w.terminate();
          reject(new Error(problem));
        }
      };
      const timer = setTimeout(
        () => settle(`the shard workers did not load in ${String(timeoutMs / 1000)} s`),
        timeoutMs,
      );
      try {
        for (let i = 0; i < count; i++) {
          const worker = spawn(`quadsim-shard-${String(i)}`);
          worker.onmessage = (event: MessageEvent<unknown>) => {
            // Whatever arrives is checked: a message not of FromShard's shape is no answer.
            const type = messageType(event.data);
            if (type === 'pong' && ++answered === count) settle(undefined);
            if (type !== 'ready' || ++loaded < count) return;
            const ping: ToShard = { type: 'ping' };
            for (const w of workers) w.postMessage(ping);
          };
          worker.onerror = (event: ErrorEvent) =>
            settle(`shard worker ${String(i)} failed to start${event.message ? `: ${event.message}` : ''}`);
          worker.onmessageerror = () =>
            settle(`shard worker ${String(i)} sent a message that cannot be read`);
          workers.push(worker);
        }
      } catch (error) {
        settle(`a shard worker could not be created: ${String(error)}`);
      }
    });
  }

  /** Workers in the pool (0 once closed). */
  get size(): number {
    return this.closed ? 0 : this.workers.length;
  }

  /** Hands one simulation's shards to the first `data.length` workers (shards.ts `StartShardWorkers`). */
  readonly attach: StartShardWorkers = (data) => {
    if (this.died !== undefined) throw new Error(`the pool cannot take a simulation: ${this.died}`);
    if (this.closed || data.length > this.workers.length)
      throw new Error(`the pool has ${String(this.size)} shard workers, ${String(data.length)} asked`);
    this.control = data[0]?.control;
    this.attached = data.length;
    data.forEach((d, i) => {
      const message: ToShard = { type: 'attach', data: d };
      this.workers[i]?.postMessage(message);
    });
    // After the control block's exit the workers return to their event loops, ready for the next one.
    return { release: () => undefined };
  };

  /** Ends every worker. */
  close(): void {
    this.closed = true;
    for (const w of this.workers) w.terminate();
  }
}

/** The `type` of a shard worker's message when it is one of `FromShard`'s, else undefined. */
function messageType(data: unknown): FromShard['type'] | undefined {
  if (typeof data !== 'object' || data === null) return undefined;
  const type = (data as { type?: unknown }).type;
  return type === 'ready' || type === 'pong' ? type : undefined;
}

/**
 * The loop's stepping on the pool: scenes of at least `minDrones` drones on `threads` threads, the
 * others (and every one after the pool failed, which `log` says once) on this worker alone. One
 * simulation holds the pool at a time: building the next releases the last first.
 */
export function pooledStepping(
  pool: ShardPool,
  plan: { readonly threads: number; readonly minDrones: number },
  log: (line: string) => void,
): SimulationStepping {
  let current: ShardedSimulation | undefined;
  return {
    build: (scene, options) => {
      current?.dispose();
      current = undefined;
      const threads = Math.min(plan.threads, pool.size + 1);
      if (threads < 2 || scene.drones.length < plan.minDrones) return simulationOnThisThread(scene, options);
      try {
        current = createShardedSimulationWith(
          scene,
          options,
          { threads, startTimeoutMs: ATTACH_TIMEOUT_MS },
          pool.attach,
        );
      } catch (error) {
        pool.close();
        log(`quadsim: the shard workers failed (${String(error)}); one simulation worker from now on`);
        return simulationOnThisThread(scene, options);
      }
      log(
        `quadsim: '${scene.metadata.name}' (${String(scene.drones.length)} drones) on ${String(current.threads)} threads`,
      );
      return current;
    },
  };
}
