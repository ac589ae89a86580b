/**
 * `npm test`'s static checks at once (`tsx tests/parallel.ts test:types test:lint test:format`): each
 * is one process that keeps one core busy, and the machines have two. Each script's output is printed
 * whole when it ends (never interleaved); the exit code is 1 when any of them failed.
 */
import { spawn } from 'node:child_process';

const scripts = process.argv.slice(2);
if (scripts.length === 0) {
  console.error('usage: tsx tests/parallel.ts <npm script>…');
  process.exit(2);
}

function run(script: string): Promise<boolean> {
  return new Promise((resolve) => {
    const t0 = performance.now();
    const child = spawn('npm', ['run', '--silent', script], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let done = false;
    const finish = (ok: boolean, why: string): void => {
      if (done) return; // a failed spawn may be followed by 'close'
      done = true;
      const s = ((performance.now() - t0) / 1000).toFixed(1);
      process.stdout.write(`> ${script}: ${ok ? 'ok' : `failed (${why})`} in ${s} s\n${out}`);
      resolve(ok);
    };
    child.stdout.on('data', (d: Buffer) => (out += d.toString()));
    child.stderr.on('data', (d: Buffer) => (out += d.toString()));
    // Without a handler, a failed spawn (npm not found, too many processes) would throw here and end
    // the runner with the other scripts' output unprinted.
    child.on('error', (e) => finish(false, e.message));
    child.on('close', (code, signal) => finish(code === 0, signal ?? `exit ${String(code)}`));
  });
}

const results = await Promise.all(scripts.map(run));
process.exit(results.every(Boolean) ? 0 : 1);
