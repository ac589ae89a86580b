/**
 * A real local Ray: scripts/ray-local.sh starts a head node (2 CPUs) inside a loopback-only network
 * namespace (no route off this machine: Ray's cloud-metadata probes and usage statistics cannot leave;
 * RAY_USAGE_STATS_ENABLED=0 too), with a temporary --temp-dir and RAY_AUTH_MODE=disabled for head and
 * driver, in a PID namespace of its own, so its `ray stop` at the end stops that head only: a Ray
 * process of somebody else's on the machine (a stand-in named `raylet` here) lives on.
 * scripts/sweep-ray.py runs the plan's shards as Ray tasks with the built CLI and merges them.
 * Its prerequisites are installed through the repo's scripts (setup-python.sh --ray, tsc); a missing
 * one fails the test, it never skips.
 */
import { spawn, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LIB_BIN, acquire } from '../../support/lock.ts';
import { ROOT, SMALL_PLAN } from './helpers.ts';

let dir = '';

function run(command: string, args: readonly string[]): string {
  const done = spawnSync(command, args, {
    cwd: ROOT,
    encoding: 'utf8',
    env: { ...process.env, RAY_NUM_CPUS: '2' },
  });
  if (done.status !== 0)
    throw new Error(`${command} ${args.join(' ')}: exit ${String(done.status)}\n${done.stderr}`);
  return done.stdout;
}

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'quadsim-ray-'));
  run('bash', ['scripts/setup-python.sh', '--ray']);
  // Ray tasks run the built CLI: `npm test` builds it first; build it only when missing, holding the
  // lock for the build alone (the Ray runs take minutes, longer than other files wait for the lock;
  // their rebuilds write the same bytes).
  const release = await acquire(LIB_BIN, 120_000);
  try {
    if (!existsSync(resolve(ROOT, 'lib/bin/quadsim.js')))
      run(resolve(ROOT, 'node_modules/.bin/vite'), ['build', '--config', 'vite.cli.config.ts']);
  } finally {
    release();
  }
}, 300_000);
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('sweeps on Ray', () => {
  it('scripts/sweep-ray.py on a local two-CPU head node gives the local sweep’s bytes', () => {
    const local = join(dir, 'local.csv');
    const ray = join(dir, 'ray.csv');
    run('node', ['lib/bin/quadsim.js', 'sweep', SMALL_PLAN, '--jobs', '1', '--quiet', '--out', local]);
    // Another Ray's raylet, as `ray stop` finds them: by process name.
    const decoy = join(dir, 'raylet');
    copyFileSync(existsSync('/bin/sleep') ? '/bin/sleep' : '/usr/bin/sleep', decoy);
    const other = spawn(decoy, ['600'], { stdio: 'ignore' });
    try {
      run('bash', [
        'scripts/ray-local.sh',
        'bash',
        '-c',
        '"$RAY_PYTHON" scripts/sweep-ray.py "$0" --out "$1" --shards 4',
        SMALL_PLAN,
        ray,
      ]);
      // Still running: not gone, not a zombie waiting to be reaped (spawnSync held Node's event loop).
      const state = existsSync(`/proc/${String(other.pid)}/stat`)
        ? (readFileSync(`/proc/${String(other.pid)}/stat`, 'utf8').split(') ')[1]?.[0] ?? '')
        : 'gone';
      expect(state).toMatch(/^[RS]$/);
    } finally {
      other.kill();
    }
    expect(readFileSync(ray, 'utf8')).toBe(readFileSync(local, 'utf8'));
    expect(readFileSync(local, 'utf8').split('\n')).toHaveLength(12 + 2); // header, 12 runs, final newline
  }, 300_000);
});
