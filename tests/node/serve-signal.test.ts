/**
 * `npm run quadsim -- serve` stops cleanly on Ctrl-C even when the server is slow to take the signal
 * (a loaded machine). Ctrl-C in a terminal signals the whole foreground process group; the server must
 * then shut down by itself, with nothing between npm and it that kills it when it does not answer in
 * time (tsx's CLI wrapper sends SIGKILL when its child has not acknowledged a relayed signal within
 * 30 ms: the flaky "stopped" line of the djitellopy test). The server is frozen with SIGSTOP while the
 * group gets SIGINT, so "slow" is certain here, not left to the machine's load.
 */
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LIB_BIN, acquire } from '../support/lock.ts';
import { REPO_DIR } from '../support/paths.ts';

/** Child pids of `pid` (Linux /proc). */
function children(pid: number): number[] {
  try {
    return readFileSync(`/proc/${String(pid)}/task/${String(pid)}/children`, 'utf8')
      .trim()
      .split(/\s+/)
      .filter((s) => s !== '')
      .map(Number);
  } catch {
    return [];
  }
}

const commandLine = (pid: number): string => {
  try {
    return readFileSync(`/proc/${String(pid)}/cmdline`, 'utf8').replaceAll('\0', ' ');
  } catch {
    return '';
  }
};

/** The process below `root` whose command line runs the CLI (the server itself). */
function serverPid(root: number): number | undefined {
  const queue = [root];
  let found: number | undefined;
  while (queue.length > 0) {
    const pid = queue.shift() ?? 0;
    // The deepest process running the CLI is the one that serves (a wrapper may run it too).
    if (
      /\b(src\/node\/cli\.ts|lib\/bin\/quadsim\.js) serve\b/.test(commandLine(pid)) &&
      /\bnode\b/.test(commandLine(pid))
    )
      found = pid;
    queue.push(...children(pid));
  }
  return found;
}

describe.skipIf(process.platform !== 'linux')('npm run quadsim -- serve and Ctrl-C', () => {
  // `npm run quadsim` rebuilds lib/bin/ (prequadsim): not while another test's CLI runs from it.
  let release = (): void => undefined;
  beforeAll(async () => void (release = await acquire(LIB_BIN, 240_000)), 300_000);
  afterAll(() => release());

  it('a server frozen when the process group gets SIGINT still prints "stopped" and ends', async () => {
    const child = spawn(
      'npm',
      ['run', '--silent', 'quadsim', '--', 'serve', 'scenes/default.json', '--port', '0'],
      // Its own process group, as a terminal gives a foreground job.
      { cwd: REPO_DIR, stdio: ['ignore', 'pipe', 'pipe'], detached: true },
    );
    let out = '';
    let err = '';
    child.stdout.on('data', (d: Buffer) => (out += d.toString()));
    child.stderr.on('data', (d: Buffer) => (err += d.toString()));
    const exited = new Promise<string>((resolve) =>
      child.on('exit', (code, signal) => resolve(signal ?? `exit ${String(code)}`)),
    );
    const pid = child.pid ?? 0;
    try {
      const deadline = Date.now() + 50_000;
      while (!out.includes('alpha: udp') && Date.now() < deadline)
        await new Promise((r) => setTimeout(r, 50));
      expect(out, err).toContain('alpha: udp');
      const server = serverPid(pid);
      expect(server, 'the server process under npm').toBeDefined();
      if (server === undefined) throw new Error('no server process');
      process.kill(server, 'SIGSTOP');
      process.kill(-pid, 'SIGINT');
      // Frozen well past any wrapper's patience, then let go.
      await new Promise((r) => setTimeout(r, 300));
      let killed = false;
      try {
        process.kill(server, 'SIGCONT');
      } catch {
        killed = true;
      }
      expect(killed, 'the frozen server was killed by a process between npm and it').toBe(false);
      // npm re-raises the signal it was sent once its script has ended (so "exit 0" or SIGINT).
      expect(['exit 0', 'SIGINT']).toContain(await exited);
      expect(out, err).toContain('stopped\n');
    } finally {
      try {
        process.kill(-pid, 'SIGKILL');
      } catch {
        // Already gone.
      }
    }
  });
});
