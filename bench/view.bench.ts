/**
 * `npm run bench:view`: the browser view benchmark. Builds dist/ if it is stale, serves it with
 * `vite preview`, opens `index.html?bench=1` in headless Chromium (SwiftShader WebGL2: the CPU
 * renders, so frame times are far above a laptop GPU's), waits for the in-page benchmark
 * (src/app/bench.ts) and prints its table, the first-frame time and the bundle sizes (gzip).
 *
 * Flags: `--quick` (shorter windows), `--size` (bundle sizes only: no browser), `--headed` is not
 * supported (CI has no display).
 *
 * "First load" is what `index.html` needs before its first frame: its scripts, everything they import
 * statically, and the simulation worker (no frame without it); lazy chunks (`import()`: plots, help,
 * onboard camera, benchmark) are left out.
 * Env: QUADSIM_CHROMIUM overrides /usr/bin/chromium.
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import type { BenchResult } from '../src/app/bench.ts';
import { CHROMIUM, CHROMIUM_ARGS } from '../tests/e2e/browser.ts';
import { DIST, ensureBuild, serveDist } from '../tests/e2e/dist.ts';

const quick = process.argv.includes('--quick');
const sizeOnly = process.argv.includes('--size');

function jsFiles(dir: string): string[] {
  const out: string[] = [];
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) out.push(...jsFiles(path));
    else if (entry.name.endsWith('.js')) out.push(path);
  }
  return out.sort();
}

const gzipSize = (path: string): number => gzipSync(readFileSync(path), { level: 9 }).length;

/** `file` and every JS file it reaches by static imports, `new URL('…js', import.meta.url)` (the worker) included. */
function closure(file: string, seen = new Set<string>()): Set<string> {
  if (seen.has(file)) return seen;
  seen.add(file);
  const text = readFileSync(file, 'utf8');
  const dir = join(file, '..');
  const refs = [
    ...text.matchAll(/(?:import|export)\s*(?:[^'"`;]*?from\s*)?["'`](\.{1,2}\/[^"'`]+\.js)["'`]/g),
    ...text.matchAll(/new URL\(\s*["'`]([^"'`]+\.js)["'`]\s*,\s*import\.meta\.url/g),
  ];
  for (const match of refs) {
    const ref = match[1];
    if (ref === undefined) continue;
    closure(join(dir, ref), seen);
  }
  return seen;
}

/** The scripts `index.html` loads: module script and modulepreloads. */
function pageEntries(html: string): string[] {
  return [...html.matchAll(/(?:src|href)="\.?\/?([^"]+\.js)"/g)].flatMap((m) =>
    m[1] === undefined ? [] : [join(DIST, m[1])],
  );
}

const kb = (bytes: number): string => `${(bytes / 1024).toFixed(1)} KiB`;

function printBundle(): void {
  console.log('\n## Bundle (dist/, gzip -9)\n');
  console.log('| file | raw | gzip |');
  console.log('| :--- | --: | ---: |');
  let totalRaw = 0;
  let totalGz = 0;
  for (const file of jsFiles(DIST)) {
    const raw = readFileSync(file).length;
    const gz = gzipSize(file);
    totalRaw += raw;
    totalGz += gz;
    console.log(`| ${relative(DIST, file)} | ${kb(raw)} | ${kb(gz)} |`);
  }
  console.log(`| **all JS** | ${kb(totalRaw)} | **${kb(totalGz)}** |`);
  const sum = (files: Iterable<string>): number => [...files].reduce((a, f) => a + gzipSize(f), 0);
  const lib = closure(join(DIST, 'quadsim.js'));
  const page0 = new Set<string>();
  for (const entry of pageEntries(readFileSync(join(DIST, 'index.html'), 'utf8'))) closure(entry, page0);
  console.log(
    `\nquadsim.js with everything it loads (chunks + worker): ${kb(sum(lib))} gzip (${String(lib.size)} files)`,
  );
  console.log(
    `first load (index.html's scripts, their static imports and the worker): ${kb(sum(page0))} = ${(sum(page0) / 1000).toFixed(1)} kB gzip (${String(page0.size)} files)`,
  );
  // A cross-origin-isolated page's simulation worker also imports the threads' chunk at its start
  // (src/worker/simWorker.ts), which starts the shard workers; its first scene does not wait for them.
  const threads = new Set<string>();
  for (const file of page0) {
    for (const m of readFileSync(file, 'utf8').matchAll(
      /import\(\s*["'`](\.{1,2}\/pageThreads-[^"'`]+\.js)["'`]\s*\)/g,
    )) {
      if (m[1] !== undefined) closure(join(file, '..', m[1]), threads);
    }
  }
  const threadsOnly = [...threads].filter((f) => !page0.has(f));
  console.log(
    `a cross-origin-isolated page also fetches the threads' chunk and the shard worker, not waited for by the first frame: ${kb(sum(threadsOnly))} = ${(sum(threadsOnly) / 1000).toFixed(1)} kB gzip (${String(threadsOnly.length)} files; ${((sum(page0) + sum(threadsOnly)) / 1000).toFixed(1)} kB with the first load)`,
  );
  console.log(
    'targets: 100 drones with rain at 60 fps on a laptop GPU; first frame ≤ 2 s; first load ≤ 250 kB gzip; render() with the PiP open ≤ 2× closed',
  );
}

async function main(): Promise<void> {
  ensureBuild((line) => console.error(line));
  if (sizeOnly) {
    printBundle();
    return;
  }
  const served = await serveDist();
  const profile = mkdtempSync(join(tmpdir(), 'quadsim-bench-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1280, height: 800 },
  });
  try {
    const page = await context.newPage();
    page.on('pageerror', (e) => console.error(`pageerror: ${e.message}`));
    const url = `${served.url}index.html?bench=${quick ? 'quick' : '1'}`;
    console.error(`opening ${url}`);
    await page.goto(url);
    // Navigation start → first frame as seen from outside (rAF polling: within a frame).
    const outsideFirstFrameMs = await (
      await page.waitForFunction(
        () => {
          const sim = (window as Window & { quadsim?: { view: { frameCount: number } } }).quadsim;
          return sim !== undefined && sim.view.frameCount > 0 ? performance.now() : false;
        },
        undefined,
        { polling: 'raf', timeout: 60_000 },
      )
    ).jsonValue();
    const handle = await page.waitForFunction(
      () => {
        const w = window as Window & { __benchResult?: unknown; __benchError?: string };
        if (w.__benchError !== undefined) return { error: w.__benchError };
        return w.__benchResult === undefined ? false : { result: w.__benchResult };
      },
      undefined,
      { polling: 500, timeout: 600_000 },
    );
    const outcome = (await handle.jsonValue()) as { error?: string; result?: BenchResult };
    if (outcome.error !== undefined || outcome.result === undefined)
      throw new Error(outcome.error ?? 'no result');
    const result = outcome.result;

    console.log('## View benchmark\n');
    console.log(result.markdown);
    console.log(
      `\nfirst frame seen from outside the page: ${Number(outsideFirstFrameMs).toFixed(0)} ms after navigation start`,
    );
    console.log(`user agent: ${result.userAgent}`);

    printBundle();
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
    await served.close();
  }
}

main().catch((e: unknown) => {
  console.error(e);
  process.exitCode = 1;
});
