/**
 * The page's shard workers (src/worker/shardPool.ts) with fake workers: the pool is ready only once
 * every worker has loaded and answered a ping; a worker that cannot be created, fails to load or does
 * not answer in time ends them all and rejects (the simulation worker then runs alone); a shard worker
 * that fails on a simulation leaves that simulation, and every later one, on the simulation worker
 * alone, said once.
 */
import { describe, expect, it } from 'vitest';
import type { Scene } from '../../src/core/index.ts';
import { READY, reportFailure, type ShardWorkerData } from '../../src/host/shards/protocol.ts';
import { pooledStepping, ShardPool } from '../../src/worker/shardPool.ts';
import type { ToShard } from '../../src/worker/shardWorker.ts';
import { buildScene, withDrones } from '../support/scenes.ts';

/** A stand-in for a nested Web Worker: `behave` answers what it is sent. */
class FakeWorker {
  onmessage: ((event: MessageEvent) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  onmessageerror: (() => void) | null = null;
  terminated = false;
  readonly received: ToShard[] = [];

  constructor(private readonly behave: (w: FakeWorker, m: ToShard) => void) {}

  postMessage(message: ToShard): void {
    this.received.push(message);
    this.behave(this, message);
  }

  terminate(): void {
    this.terminated = true;
  }

  say(data: unknown): void {
    setTimeout(() => this.onmessage?.({ data } as MessageEvent), 0);
  }
}

/** Loads (says ready), answers pings; on attach, fails in the control block. */
const failingOnAttach = (w: FakeWorker, m: ToShard): void => {
  if (m.type === 'ping') w.say({ type: 'pong' });
  else reportFailure(new Int32Array((m.data as ShardWorkerData).control));
};

/** Loads, answers pings; on attach, says ready in the control block and then takes no chunk. */
const readyOnAttach = (w: FakeWorker, m: ToShard): void => {
  if (m.type === 'ping') w.say({ type: 'pong' });
  else Atomics.add(new Int32Array((m.data as ShardWorkerData).control), READY, 1);
};

function spawner(workers: FakeWorker[], make: () => FakeWorker): (name: string) => Worker {
  return () => {
    const w = make();
    workers.push(w);
    return w as unknown as Worker;
  };
}

function scene(count: number): Scene {
  return buildScene(withDrones('default', count, (i) => ({ x: i * 2, y: 0, z: 0 })));
}

describe('ShardPool', () => {
  it('is ready when every worker has loaded and answered a ping', async () => {
    const workers: FakeWorker[] = [];
    const pending = ShardPool.start(
      3,
      spawner(workers, () => new FakeWorker(failingOnAttach)),
      5000,
    );
    for (const w of workers) w.say({ type: 'ready' });
    const pool = await pending;
    expect(pool.size).toBe(3);
    for (const w of workers) expect(w.received).toEqual([{ type: 'ping' }]);
    pool.close();
    expect(pool.size).toBe(0);
    expect(workers.every((w) => w.terminated)).toBe(true);
  });

  it('rejects and ends every worker when one fails to load, cannot be created or is too slow', async () => {
    const failed: FakeWorker[] = [];
    const pending = ShardPool.start(
      2,
      spawner(failed, () => new FakeWorker(() => undefined)),
      5000,
    );
    failed[1]?.onerror?.({ message: 'SyntaxError' } as ErrorEvent);
    await expect(pending).rejects.toThrow('shard worker 1 failed to start: SyntaxError');
    expect(failed.every((w) => w.terminated)).toBe(true);

    const thrown = ShardPool.start(
      1,
      () => {
        throw new Error('no Worker here');
      },
      5000,
    );
    await expect(thrown).rejects.toThrow('a shard worker could not be created: Error: no Worker here');

    const silent: FakeWorker[] = [];
    const slow = ShardPool.start(
      1,
      spawner(silent, () => new FakeWorker(() => undefined)),
      30,
    );
    await expect(slow).rejects.toThrow('the shard workers did not load in 0.03 s');
    expect(silent[0]?.terminated).toBe(true);
  });
});

describe('pooledStepping', () => {
  it('runs small scenes alone, and after a shard worker fails, every scene alone, said once', async () => {
    const workers: FakeWorker[] = [];
    const pending = ShardPool.start(
      1,
      spawner(workers, () => new FakeWorker(failingOnAttach)),
      5000,
    );
    workers[0]?.say({ type: 'ready' });
    const pool = await pending;
    const log: string[] = [];
    const stepping = pooledStepping(pool, { threads: 2, minDrones: 4 }, (l) => log.push(l));
    const small = stepping.build(scene(3), {});
    expect(workers[0]?.received.map((m) => m.type)).toEqual(['ping']);
    small.step();
    const failed = stepping.build(scene(4), {});
    expect(workers[0]?.received.map((m) => m.type)).toEqual(['ping', 'attach']);
    expect(log).toEqual([
      'quadsim: the shard workers failed (Error: a shard worker failed to start (its message is logged)); one simulation worker from now on',
    ]);
    expect(pool.size).toBe(0);
    failed.step();
    expect(failed.sim.timeS).toBeGreaterThan(0);
    stepping.build(scene(8), {});
    expect(log).toHaveLength(1);
  });
});

describe('a started pool', () => {
  it('ignores messages that are not a shard worker’s, and still starts', async () => {
    const workers: FakeWorker[] = [];
    const pending = ShardPool.start(
      2,
      spawner(workers, () => new FakeWorker(readyOnAttach)),
      5000,
    );
    for (const hostile of [null, undefined, 42, 'ready', [], {}, { type: 7 }, { type: 'attach' }])
      workers[0]?.say(hostile);
    await new Promise((r) => setTimeout(r, 0));
    // None of them counted as a worker's `ready`: no ping went out.
    for (const w of workers) expect(w.received).toEqual([]);
    for (const w of workers) w.say({ type: 'ready' });
    const pool = await pending;
    expect(pool.size).toBe(2);
    pool.close();
  });

  it('reports a worker that dies after it started: the next step fails, later scenes run alone', async () => {
    const workers: FakeWorker[] = [];
    const poolLog: string[] = [];
    const pending = ShardPool.start(
      1,
      spawner(workers, () => new FakeWorker(readyOnAttach)),
      5000,
      (l) => poolLog.push(l),
    );
    workers[0]?.say({ type: 'ready' });
    const pool = await pending;
    const log: string[] = [];
    const stepping = pooledStepping(pool, { threads: 2, minDrones: 4 }, (l) => log.push(l));
    const sharded = stepping.build(scene(4), {});
    expect(log).toHaveLength(1);
    expect(log[0]).toMatch(/\(4 drones\) on 2 threads$/);
    sharded.step(); // the fake worker takes no chunk: this thread does them all
    workers[0]?.onerror?.({ message: 'out of memory' } as ErrorEvent);
    expect(poolLog).toEqual(['quadsim: shard worker 0 died: out of memory']);
    expect(() => sharded.step()).toThrow(/a shard worker failed/);
    const alone = stepping.build(scene(8), {});
    expect(log.at(-1)).toBe(
      'quadsim: the shard workers failed (Error: the pool cannot take a simulation: shard worker 0 died: out of memory); one simulation worker from now on',
    );
    alone.step();
  });
});
