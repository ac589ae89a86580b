/**
 * A lock across the suite's worker processes (vitest runs several test files at once): the tests
 * that rebuild or run the bundled CLI in lib/bin/ (`npm run quadsim` rebuilds it first, prequadsim)
 * take `LIB_BIN` so no build rewrites a chunk another test's CLI is loading. One lock per checkout
 * (the name carries the repository's path), released when its holder ends, also when it is killed.
 * Hold it for seconds, not minutes: the Ray test (tests/node/sweep/ray.test.ts) holds it only for its
 * build, since its runs outlast what the other files wait (a rebuild writes the same bytes).
 */
import { createHash } from 'node:crypto';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { REPO_DIR } from './paths.ts';
import { sleep } from './wait.ts';

/** The lock of lib/bin/: building it and running what it holds. */
export const LIB_BIN = 'lib-bin';

function lockDir(name: string): string {
  const repo = createHash('sha256').update(REPO_DIR).digest('hex').slice(0, 12);
  return join(tmpdir(), `quadsim-test-${repo}-${name}.lock`);
}

function holderAlive(dir: string): boolean {
  let pid: number;
  try {
    pid = Number(readFileSync(join(dir, 'pid'), 'utf8'));
  } catch {
    return true; // being created: its holder writes the pid right after mkdir
  }
  if (!Number.isInteger(pid) || pid <= 0) return false;
  try {
    process.kill(pid, 0);
    return true;
  } catch (e) {
    return (e as NodeJS.ErrnoException).code === 'EPERM';
  }
}

/** The pid written by the lock's holder, or '?' while it is being created. */
function holderPid(dir: string): string {
  try {
    return readFileSync(join(dir, 'pid'), 'utf8');
  } catch {
    return '?';
  }
}

/**
 * Waits until this process holds the lock `name` (an atomic mkdir; a holder that has died is
 * replaced); the returned function releases it. Gives up after `timeoutMs` with an error naming the
 * holder: pass less than the hook's or test's timeout around the call (and leave room for what the
 * caller does holding it), so a long holder fails with this message, not a bare vitest timeout.
 */
export async function acquire(name: string, timeoutMs = 240_000): Promise<() => void> {
  const dir = lockDir(name);
  const deadline = Date.now() + timeoutMs;
  let staleChecks = 0;
  for (;;) {
    try {
      mkdirSync(dir);
      writeFileSync(join(dir, 'pid'), String(process.pid));
      return () => rmSync(dir, { recursive: true, force: true });
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'EEXIST') throw e;
    }
    // Twice dead in a row (not a holder between its mkdir and its pid file): take it over.
    staleChecks = holderAlive(dir) ? 0 : staleChecks + 1;
    if (staleChecks >= 2) rmSync(dir, { recursive: true, force: true });
    if (Date.now() > deadline)
      throw new Error(
        `waited ${String(Math.round(timeoutMs / 1000))} s for the test lock ${dir}, held by pid ` +
          `${holderPid(dir)}: another test file builds or runs lib/bin/ for longer than that`,
      );
    await sleep(100);
  }
}

/** Runs `fn` holding the lock `name`, waiting for it at most `timeoutMs` (acquire). */
export async function exclusive<T>(name: string, fn: () => Promise<T> | T, timeoutMs?: number): Promise<T> {
  const release = await acquire(name, timeoutMs);
  try {
    return await fn();
  } finally {
    release();
  }
}
