/**
 * `npm run bench:browser-threads`: the page's simulation on one thread against the same on several
 * (src/worker/shardPool.ts: nested shard workers in a cross-origin-isolated page), in headless
 * Chromium. A host page served with COOP/COEP starts two simulation workers — `threads=1` and
 * `threads=N` (default 2; `--threads N`) — with no view (nothing rendered: the workers have the CPU),
 * both on the same scene of 1000 drones (`--drones N`) flying a move in a 4 m/s wind with turbulence
 * at a 1 ms step. They run as fast as they can in turns of `--slice` s (default 3), several rounds;
 * each turn counts the physics steps its snapshots report per wall second, and the CPU time the
 * browser's processes took per wall second (Linux /proc). The load average before and after says
 * how busy the machine was. A benchmark, not a test: its figures go in docs/benchmarks.md, "Threads".
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM, CHROMIUM_ARGS } from '../tests/e2e/browser.ts';
import { DIST, ensureBuild, serveDist } from '../tests/e2e/dist.ts';
import { sceneWith } from './benchScene.ts';

function flag(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  const value = i < 0 ? fallback : Number(process.argv[i + 1]);
  if (!Number.isFinite(value) || value <= 0)
    throw new Error(`--${name}: a positive number, got ${String(value)}`);
  return value;
}

const drones = flag('drones', 1000);
const threads = flag('threads', 2);
const sliceS = flag('slice', 3);
const rounds = flag('rounds', 3);

/** The bench scene (benchScene.ts): `drones` drones on a 2 m grid at 5 m in a 4 m/s west wind with turbulence. */
function sceneText(): string {
  return JSON.stringify(sceneWith(drones));
}

/** CPU seconds (user + system) of every process whose command line names `marker`. */
function cpuSeconds(marker: string): number {
  const tick = 100; // USER_HZ on Linux
  let total = 0;
  for (const pid of readdirSync('/proc').filter((p) => /^\d+$/.test(p))) {
    try {
      if (!readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes(marker)) continue;
      const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      total += (Number(fields[11]) + Number(fields[12])) / tick;
    } catch {
      // The process ended meanwhile.
    }
  }
  return total;
}

/** The page: two simulation workers, no view; `window.turn(which, ms)` runs one and reports. */
const HOST = (
  workerFile: string,
): string => `<!doctype html><meta charset="utf-8"><title>threads bench</title>
<script type="module">
  const STEPS = 15; // host/snapshot.ts H.steps
  const make = (threads) => {
    const w = new Worker('assets/${workerFile}', { type: 'module', name: 'quadsim-simulation threads=' + threads });
    const s = { worker: w, last: undefined, log: [], loaded: false };
    w.onmessage = (e) => {
      const m = e.data;
      if (m.type === 'snapshot') {
        s.last = { steps: new Float64Array(m.buffer)[STEPS], t: performance.now() };
        w.postMessage({ type: 'recycle', buffer: m.buffer }, [m.buffer]);
      } else if (m.type === 'loaded') s.loaded = m.ok;
    };
    return s;
  };
  const sims = { one: make(1), many: make(${String(threads)}) };
  window.load = (text) => {
    for (const s of Object.values(sims)) {
      s.worker.postMessage({ type: 'rate', factor: 0 });
      s.worker.postMessage({ type: 'load', requestId: 1, sceneText: text });
      s.worker.postMessage({ type: 'command', requestId: 2, text: 'all: forward 300' });
    }
  };
  window.ready = () => Object.values(sims).every((s) => s.loaded && s.last !== undefined);
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  window.turn = async (which, ms) => {
    const s = sims[which];
    s.worker.postMessage({ type: 'rate', factor: Infinity });
    await sleep(300); // under way
    const a = s.last;
    await sleep(ms);
    const b = s.last;
    s.worker.postMessage({ type: 'rate', factor: 0 });
    await sleep(200);
    return { steps: b.steps - a.steps, seconds: (b.t - a.t) / 1000 };
  };
</script>`;

async function main(): Promise<void> {
  ensureBuild((line) => console.log(line));
  const workerFile = readdirSync(join(DIST, 'assets')).find((f) => /^simWorker-.*\.js$/.test(f));
  if (workerFile === undefined) throw new Error('no simWorker in dist/assets');
  const served = await serveDist();
  const profile = mkdtempSync(join(tmpdir(), 'quadsim-threads-bench-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
  });
  const load0 = loadavg()[0] ?? 0;
  try {
    const page = await context.newPage();
    page.on('console', (m) => {
      if (m.text().startsWith('quadsim:')) console.log(`  page: ${m.text()}`);
    });
    const url = new URL('__threads-bench.html', served.url).href;
    await page.route(url, (route) =>
      route.fulfill({
        contentType: 'text/html',
        headers: {
          'Cross-Origin-Opener-Policy': 'same-origin',
          'Cross-Origin-Embedder-Policy': 'require-corp',
        },
        body: HOST(workerFile),
      }),
    );
    await page.goto(url);
    const cores = await page.evaluate(() => [crossOriginIsolated, navigator.hardwareConcurrency] as const);
    console.log(`crossOriginIsolated ${String(cores[0])}, hardwareConcurrency ${String(cores[1])}`);
    await page.evaluate((text) => (window as unknown as { load(t: string): void }).load(text), sceneText());
    await page.waitForFunction(() => (window as unknown as { ready(): boolean }).ready(), undefined, {
      timeout: 120_000,
    });
    const turn = async (which: 'one' | 'many'): Promise<{ rate: number; cpu: number }> => {
      const cpu0 = cpuSeconds(profile);
      const t0 = performance.now();
      const r = await page.evaluate(
        ([w, ms]) =>
          (
            window as unknown as { turn(w: string, ms: number): Promise<{ steps: number; seconds: number }> }
          ).turn(w, ms),
        [which, sliceS * 1000] as const,
      );
      const wall = (performance.now() - t0) / 1000;
      return { rate: r.steps / r.seconds, cpu: (cpuSeconds(profile) - cpu0) / wall };
    };
    await turn('one'); // warm-up (JIT) of both
    await turn('many');
    console.log(`${String(drones)} drones, 1 thread vs ${String(threads)}, turns of ${String(sliceS)} s`);
    console.log('round | 1 thread, steps/s | N threads, steps/s | speed-up | CPU per wall s, 1 / N');
    for (let round = 1; round <= rounds; round++) {
      const one = await turn('one');
      const many = await turn('many');
      console.log(
        `${String(round)} | ${one.rate.toFixed(1)} | ${many.rate.toFixed(1)} | ${(many.rate / one.rate).toFixed(2)} | ${one.cpu.toFixed(2)} / ${many.cpu.toFixed(2)}`,
      );
    }
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
    await served.close();
  }
  console.log(`load average ${load0.toFixed(1)} before, ${(loadavg()[0] ?? 0).toFixed(1)} after`);
}

await main();
