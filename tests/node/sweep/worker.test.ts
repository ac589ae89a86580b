/**
 * src/node/sweep/worker.ts: a batch flushes its timeline marks also when one of its runs throws
 * (the runs and the timeline are stand-ins here: only the worker's own order is under test).
 */
import { describe, expect, it, vi } from 'vitest';
import { executeRun, type RunResult } from '../../../src/node/sweep/runs.ts';
import type { WorkerBatch } from '../../../src/node/sweep/threads.ts';
import { flushTimeline, mark } from '../../../src/node/sweep/timeline.ts';
import runBatch from '../../../src/node/sweep/worker.ts';

vi.mock('../../../src/node/sweep/timeline.ts', () => ({ mark: vi.fn(), flushTimeline: vi.fn() }));
vi.mock('../../../src/node/sweep/runs.ts', () => ({ executeRun: vi.fn() }));

const batch = { plan: {}, specs: [{ index: 0 }, { index: 1 }] } as unknown as WorkerBatch;

describe('the sweep worker', () => {
  it('answers a batch with its results, then flushes the marks', () => {
    vi.mocked(executeRun).mockImplementation((_, spec) => ({ spec }) as unknown as RunResult);
    vi.mocked(flushTimeline).mockClear();
    expect(runBatch(batch)).toHaveLength(2);
    expect(flushTimeline).toHaveBeenCalledTimes(1);
    expect(mark).toHaveBeenCalledWith('worker: batch received');
  });

  it('flushes the marks when a run throws', () => {
    vi.mocked(executeRun).mockImplementation((_, spec) => {
      if ((spec as unknown as { index: number }).index === 1) throw new Error('run 1 failed');
      return {} as RunResult;
    });
    vi.mocked(flushTimeline).mockClear();
    expect(() => runBatch(batch)).toThrow('run 1 failed');
    expect(flushTimeline).toHaveBeenCalledTimes(1);
  });
});
