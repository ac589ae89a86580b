/**
 * A shard worker of the page's simulation worker (a nested module Web Worker, started by the shard
 * pool in a cross-origin-isolated page: pageThreads.ts, shardPool.ts): says `ready` once loaded, then
 * runs `runShard` (src/host/shards/shardLoop.ts) for every `attach` message, one simulation at a time,
 * until that simulation ends it. Anything else is logged and ignored.
 */
import { CONTROL_BYTES, reportFailure, type ShardWorkerData } from '../host/shards/protocol.ts';
import { runShard, shardDataProblem } from '../host/shards/shardLoop.ts';

/** The messages between the simulation worker and a shard worker. */
export type ToShard =
  | { readonly type: 'attach'; readonly data: ShardWorkerData }
  /** Answered with `pong`: the pool's check that its messages reach this worker (shardPool.ts). */
  | { readonly type: 'ping' };
export type FromShard = { readonly type: 'ready' } | { readonly type: 'pong' };

/** The part of `DedicatedWorkerGlobalScope` used here (the root tsconfig has the DOM lib). */
interface ShardScope {
  onmessage: ((event: MessageEvent<unknown>) => void) | null;
  postMessage(message: FromShard): void;
}

const scope = globalThis as unknown as ShardScope;

scope.onmessage = (event) => {
  const message = event.data as { type?: unknown; data?: unknown } | null;
  if (message?.type === 'ping') return scope.postMessage({ type: 'pong' });
  const data: unknown = typeof message === 'object' && message !== null ? message.data : undefined;
  const problem = message?.type === 'attach' ? shardDataProblem(data) : 'not an attach message';
  if (problem !== undefined) {
    console.error(`quadsim shard worker: ignored a message (${problem})`);
    // A control block it could still report to: the simulation's thread hears of it at once.
    const control: unknown =
      typeof data === 'object' && data !== null ? (data as { control?: unknown }).control : undefined;
    if (control instanceof SharedArrayBuffer && control.byteLength >= CONTROL_BYTES)
      reportFailure(new Int32Array(control, 0, CONTROL_BYTES / Int32Array.BYTES_PER_ELEMENT));
    return;
  }
  runShard(data as ShardWorkerData, (line) => console.error(line));
};
scope.postMessage({ type: 'ready' });
