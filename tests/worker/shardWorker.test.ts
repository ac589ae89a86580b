/**
 * The page's shard worker entry (src/worker/shardWorker.ts), loaded into a stand-in worker scope: it
 * says `ready` once loaded and answers `ping` with `pong`; anything that is not a well-formed `attach`
 * is logged and ignored, and when it carries a control block the simulation's thread is told at once
 * (its failure count rises) instead of waiting for a worker that will never run.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { CONTROL_BYTES, FAILED } from '../../src/host/shards/protocol.ts';
import type { FromShard } from '../../src/worker/shardWorker.ts';

interface StandInScope {
  onmessage: ((event: { data: unknown }) => void) | null;
  postMessage: (message: FromShard) => void;
}

const scope = globalThis as unknown as StandInScope;
let posted: FromShard[] = [];
let errors: string[] = [];

beforeEach(async () => {
  posted = [];
  errors = [];
  scope.postMessage = (message) => posted.push(message);
  vi.spyOn(console, 'error').mockImplementation((line: unknown) => void errors.push(String(line)));
  vi.resetModules();
  await import('../../src/worker/shardWorker.ts');
});

afterEach(() => {
  vi.restoreAllMocks();
  scope.onmessage = null;
  Reflect.deleteProperty(globalThis, 'postMessage');
});

const send = (data: unknown): void => scope.onmessage?.({ data });

describe('the shard worker entry', () => {
  it('says ready once loaded, and pong to each ping', () => {
    expect(posted).toEqual([{ type: 'ready' }]);
    send({ type: 'ping' });
    send({ type: 'ping' });
    expect(posted).toEqual([{ type: 'ready' }, { type: 'pong' }, { type: 'pong' }]);
    expect(errors).toEqual([]);
  });

  it('ignores what is not an attach, saying so, and answers nothing', () => {
    for (const data of [null, 'attach', 42, { type: 'run' }, {}]) send(data);
    expect(posted).toEqual([{ type: 'ready' }]);
    expect(errors).toHaveLength(5);
    for (const line of errors) expect(line).toMatch(/^quadsim shard worker: ignored a message \(.+\)$/);
  });

  it('an attach of bad data is refused; its control block, when it has one, counts the failure', () => {
    const control = new SharedArrayBuffer(CONTROL_BYTES);
    send({ type: 'attach', data: { control } });
    expect(Atomics.load(new Int32Array(control), FAILED)).toBe(1);
    // A control block too small to be one, or not shared, is left alone.
    const small = new SharedArrayBuffer(CONTROL_BYTES - 4);
    send({ type: 'attach', data: { control: small } });
    expect(new Int32Array(small).every((v) => v === 0)).toBe(true);
    send({ type: 'attach', data: { control: new ArrayBuffer(CONTROL_BYTES) } });
    expect(errors).toHaveLength(3);
    expect(posted).toEqual([{ type: 'ready' }]);
  });
});
