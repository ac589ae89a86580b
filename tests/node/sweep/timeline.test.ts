/**
 * The sweep's timeline (QUADSIM_SWEEP_TIMELINE, src/node/sweep/timeline.ts) and its summary for
 * `npm run bench:sweep` (bench/sweepTimeline.ts): the built CLI with the variable writes a mark per
 * run in the thread that ran it and every thread's CPU, and the same results as without it; the
 * free-core model is S + P / cores + E.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readTimeline, summarizeTimeline } from '../../../bench/sweepTimeline.ts';
import { LIB_BIN, acquire } from '../../support/lock.ts';
import type { TimelineLine } from '../../../src/node/sweep/timeline.ts';
import { ROOT, SMALL_PLAN } from './helpers.ts';

let dir = '';
let release = (): void => undefined;

function run(command: string, args: readonly string[], env: Record<string, string> = {}): void {
  const done = spawnSync(command, args, { cwd: ROOT, encoding: 'utf8', env: { ...process.env, ...env } });
  if (done.status !== 0)
    throw new Error(`${command} ${args.join(' ')}: exit ${String(done.status)}\n${done.stderr}`);
}

// `npm test` builds lib/bin/ first: build it only when missing. The lock is held for the file (a few
// seconds of small sweeps), so no other test's `npm run quadsim` rewrites a chunk these CLIs load.
beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'quadsim-timeline-'));
  release = await acquire(LIB_BIN, 120_000);
  try {
    if (!existsSync(resolve(ROOT, 'lib/bin/quadsim.js')))
      run(resolve(ROOT, 'node_modules/.bin/vite'), ['build', '--config', 'vite.cli.config.ts']);
  } catch (e) {
    release();
    release = (): void => undefined;
    throw e;
  }
}, 300_000);
afterAll(() => {
  rmSync(dir, { recursive: true, force: true });
  release();
});

const sweep = (out: string): string[] => [
  'lib/bin/quadsim.js',
  'sweep',
  SMALL_PLAN,
  '--jobs',
  '2',
  '--quiet',
  '--out',
  out,
];

describe('the sweep timeline', () => {
  it('marks every run once, in the thread that ran it, with the same results as without', () => {
    const plain = join(dir, 'plain.csv');
    const marked = join(dir, 'marked.csv');
    const file = join(dir, 'timeline.jsonl');
    run('node', sweep(plain));
    run('node', sweep(marked), { QUADSIM_SWEEP_TIMELINE: file });
    expect(readFileSync(marked, 'utf8')).toBe(readFileSync(plain, 'utf8'));

    const lines = readTimeline(file);
    const runs = lines.filter((l) => l.kind === 'mark' && l.label === 'run');
    expect(runs.map((l) => (l.kind === 'mark' ? l.run : -1)).sort((a = 0, b = 0) => a - b)).toEqual(
      Array.from({ length: 12 }, (_, i) => i),
    );
    const labels = new Set(lines.map((l) => (l.kind === 'mark' ? l.label : l.kind)));
    for (const label of [
      'pool: started',
      'plan read',
      'worker: modules loaded',
      'results written',
      'exit',
      'threads',
    ])
      expect(labels).toContain(label);
    const summary = summarizeTimeline(lines, 2);
    expect(summary.threads.map((t) => t.thread)).toEqual([0, 1]);
    expect(summary.threads.reduce((a, t) => a + t.runs, 0)).toBe(12);
    expect(summary.processCpuMs).toBeGreaterThan(0);
    expect(Number.isFinite(summary.freeCoresS)).toBe(true);
  }, 120_000);

  it('on free cores: the CLI thread alone until the pool starts, then all CPU shared, then the exit', () => {
    const t0 = 1_000_000;
    const mark = (
      thread: number,
      label: string,
      atMs: number,
      cpuMs: number,
      run?: number,
    ): TimelineLine => ({
      kind: 'mark',
      thread,
      tid: 100 + thread,
      label,
      atMs: t0 + atMs,
      cpuMs,
      ...(run === undefined ? {} : { run }),
    });
    const lines: TimelineLine[] = [
      mark(0, 'pool: started', 100, 100),
      mark(0, "run 0's scene checked", 150, 150),
      mark(1, 'worker: modules loaded', 200, 90),
      mark(1, 'worker: batch received', 200, 90),
      ...[0, 1, 2, 3].map((i) => mark(0, 'run', 200 + 10 * i, 160 + 10 * i, i)),
      ...[4, 5, 6, 7].map((i) => mark(1, 'run', 210 + 10 * i, 100 + 10 * i, i)),
      mark(0, 'results written', 300, 200),
      {
        kind: 'threads',
        processStartMs: t0,
        node: {},
        threads: [
          { tid: 100, cpuMs: 200 },
          { tid: 101, cpuMs: 170 },
          { tid: 7, cpuMs: 130 },
        ],
        processCpuMs: 500,
      },
      mark(0, 'exit', 310, 210),
    ];
    const s = summarizeTimeline(lines, 2, 2);
    expect(s.serialMs).toBe(100);
    expect(s.parallelMs).toBe(400);
    expect(s.exitMs).toBe(10);
    expect(s.freeCoresS).toBeCloseTo((100 + 400 / 2 + 10) / 1000, 9);
    expect(s.helpersCpuMs).toBeCloseTo(500 - 200 - 170, 9);
    expect(s.threads.map((t) => t.runs)).toEqual([4, 4]);
    expect(s.threads[0]?.warmRunMs).toBeCloseTo(10, 9);
  });
});
