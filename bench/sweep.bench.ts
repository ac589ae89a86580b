/**
 * `npm run bench:sweep`: throughput of sweeps/gust-robustness.json (the plan: 200 runs of 12
 * simulated seconds of the paper's gust experiment) on the built package (the bundled CLI, the bin
 * lib/bin/quadsim.js, vite.cli.config.ts), for --jobs 1, --jobs 2 and
 * through Ray (scripts/sweep-ray.py on a local two-CPU head node, scripts/ray-local.sh; the head's
 * start-up is not timed: a cluster is already there when one submits to it).
 *
 * For each of them, apart, because this plan's flights are short (~8 ms each) and fixed costs weigh:
 * - end to end: the wall time of the whole command (`quadsim sweep` or the Ray driver), start-up
 *   included, and the runs per second it makes;
 * - start-up: until the first result (the pool: node start, modules, plan, workers; Ray: importing
 *   ray, checking the plan, connecting, until the first shard is back);
 * - steady state (the local pool): runs per second from the 10 % run to the last one; Ray: runs per
 *   second over its tasks (submitted to the last one back).
 * The local pool's figures beyond the wall time come from the CLI's own timeline
 * (QUADSIM_SWEEP_TIMELINE, src/node/sweep/timeline.ts; bench/sweepTimeline.ts sums it up), in a second
 * invocation beside each timed one (the marks cost a few ms): when each step happened, each thread's
 * CPU, and from the CPU times the command's time on free cores, the figure that holds under load.
 * Each figure is the best of REPEATS runs (the timeline: the median one); the outputs are checked
 * byte-identical. The last line (`bench:sweep summary: …`) is the one to quote. A benchmark, not a
 * test: other load moves it.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { readTimeline, summarizeTimeline, type TimelineSummary } from './sweepTimeline.ts';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));
const PLAN = 'sweeps/gust-robustness.json';
const REPEATS = Number(process.env.BENCH_REPEATS ?? 3);
const CORES = cpus().length;
const dir = mkdtempSync(join(tmpdir(), 'quadsim-bench-sweep-'));

function run(
  command: string,
  args: readonly string[],
  env: Readonly<Record<string, string>> = {},
): { stdout: string; seconds: number } {
  const t0 = performance.now();
  const done = spawnSync(command, args, { cwd: ROOT, encoding: 'utf8', env: { ...process.env, ...env } });
  if (done.status !== 0)
    throw new Error(`${command} ${args.join(' ')}: exit ${String(done.status)}\n${done.stderr}`);
  return { stdout: done.stdout, seconds: (performance.now() - t0) / 1000 };
}

interface Figures {
  label: string;
  runs: number;
  /** End to end, s. */
  wallS: number;
  /** Until the first result, s. */
  firstS: number;
  /** Steady-state runs per second. */
  steadyRps: number;
  out: string;
}

const bestOf = (label: string, once: (k: number) => Omit<Figures, 'label'>): Figures => {
  const all = Array.from({ length: REPEATS }, (_, k) => once(k));
  const pick = (f: (x: Omit<Figures, 'label'>) => number, max = false) =>
    all.map(f).reduce((a, b) => (max ? Math.max(a, b) : Math.min(a, b)));
  const first = all[0] ?? once(0);
  return {
    label,
    runs: first.runs,
    wallS: pick((x) => x.wallS),
    firstS: pick((x) => x.firstS),
    steadyRps: pick((x) => x.steadyRps, true),
    out: first.out,
  };
};

/** `quadsim sweep` as the package's bin runs it (`npm run quadsim`: node's flags of package.json). */
const sweepArgs = (jobs: number, out: string): string[] => [
  '--max-semi-space-size=4',
  'lib/bin/quadsim.js',
  'sweep',
  PLAN,
  '--jobs',
  String(jobs),
  '--quiet',
  '--out',
  out,
];

function local(jobs: number): Figures & { timeline: TimelineSummary } {
  const timelines: TimelineSummary[] = [];
  const figures = bestOf(`--jobs ${jobs}`, (k) => {
    const out = join(dir, `jobs${jobs}-${k}.csv`);
    const cli = run('node', sweepArgs(jobs, out));
    const file = join(dir, `jobs${jobs}-${k}-timeline.jsonl`);
    const marked = join(dir, `jobs${jobs}-${k}-timeline.csv`);
    run('node', sweepArgs(jobs, marked), { QUADSIM_SWEEP_TIMELINE: file });
    if (readFileSync(marked, 'utf8') !== readFileSync(out, 'utf8'))
      throw new Error(`--jobs ${jobs}: the timed run's results differ from the CLI's`);
    const timeline = summarizeTimeline(readTimeline(file), jobs, CORES);
    timelines.push(timeline);
    return {
      runs: timeline.threads.reduce((a, t) => a + t.runs, 0),
      wallS: cli.seconds,
      firstS: timeline.firstResultS,
      steadyRps: timeline.steadyRps,
      out,
    };
  });
  const sorted = [...timelines].sort((a, b) => a.freeCoresS - b.freeCoresS);
  const timeline = sorted[Math.floor(sorted.length / 2)];
  if (timeline === undefined) throw new Error('no timeline');
  return { ...figures, timeline };
}

interface RayTimings {
  import_s: number;
  check_s: number;
  init_s: number;
  first_shard_s: number;
  tasks_s: number;
  shard_cli_s: number;
  merge_s: number;
}

function ray(runs: number): Figures & { timings: RayTimings } {
  let timings: RayTimings | undefined;
  const figures = bestOf('Ray', (k) => {
    const out = join(dir, `ray-${k}.csv`);
    // Timed inside the namespace, around the driver only (nanoseconds from date).
    const { stdout } = run('bash', [
      'scripts/ray-local.sh',
      'bash',
      '-c',
      'set -o pipefail; date +%s%N; "$RAY_PYTHON" scripts/sweep-ray.py "$0" --out "$1" 2>&1 >/dev/null | grep "^sweep-ray: timings"; date +%s%N',
      PLAN,
      out,
    ]);
    const [start, line, end] = stdout.trim().split('\n');
    const t = JSON.parse((line ?? '').replace('sweep-ray: timings ', '')) as RayTimings;
    if (timings === undefined || t.tasks_s < timings.tasks_s) timings = t;
    return {
      runs,
      wallS: (Number(end) - Number(start)) / 1e9,
      firstS: t.import_s + t.check_s + t.init_s + t.first_shard_s,
      steadyRps: runs / t.tasks_s,
      out,
    };
  });
  if (timings === undefined) throw new Error('Ray: no timings');
  return { ...figures, timings };
}

const line = (f: Figures): string =>
  `${f.label.padEnd(8)} end to end ${f.wallS.toFixed(2)} s (${(f.runs / f.wallS).toFixed(1)} runs/s), ` +
  `first result at ${f.firstS.toFixed(2)} s, steady state ${f.steadyRps.toFixed(1)} runs/s`;

run(resolve(ROOT, 'node_modules/.bin/vite'), ['build', '--config', 'vite.cli.config.ts']);
run('bash', ['scripts/setup-python.sh', '--ray']);
try {
  const load = loadavg().map((x) => x.toFixed(2));
  const one = local(1);
  console.log(line(one));
  const two = local(2);
  console.log(line(two));
  for (const l of [...one.timeline.lines, ...two.timeline.lines]) console.log(l);
  if (readFileSync(two.out, 'utf8') !== readFileSync(one.out, 'utf8'))
    throw new Error('--jobs 2: results differ from --jobs 1');
  // Ray's head node may not start on a loaded machine (its GCS times out): the pool's figures stand.
  let onRay: ReturnType<typeof ray> | undefined;
  try {
    onRay = ray(one.runs);
  } catch (e) {
    console.log(
      `Ray: failed, ${(e instanceof Error ? e.message : String(e)).split('\n').slice(-3).join(' ')}`,
    );
  }
  if (onRay !== undefined) {
    console.log(`${line(onRay)} (Ray tasks)`);
    const t = onRay.timings;
    console.log(
      `Ray driver: import ${t.import_s.toFixed(2)} s, plan check ${t.check_s.toFixed(2)} s, connect ${t.init_s.toFixed(2)} s, ` +
        `tasks ${t.tasks_s.toFixed(2)} s (the longest shard's CLI ${t.shard_cli_s.toFixed(2)} s of it), merge ${t.merge_s.toFixed(2)} s`,
    );
    if (readFileSync(onRay.out, 'utf8') !== readFileSync(one.out, 'utf8'))
      throw new Error('Ray: results differ from --jobs 1');
  }
  const endToEnd = one.wallS / two.wallS;
  const steady = two.steadyRps / one.steadyRps;
  const free1 = one.timeline.freeCoresS;
  const free2 = two.timeline.freeCoresS;
  // What --jobs 2 may spend beyond its warm runs for 1.8 × on free cores: S + (F + X − S) / 2 + E ≤ T1 / 1.8.
  const t2 = two.timeline;
  const allowedS =
    (2 * ((free1 * 1000) / 1.8 - t2.serialMs - t2.exitMs) + t2.serialMs - t2.processCpuMs + t2.beyondRunsMs) /
    1000;
  const rayText =
    onRay === undefined
      ? 'Ray failed'
      : `Ray tasks ${onRay.steadyRps.toFixed(1)} runs/s = ${(onRay.steadyRps / (two.runs / two.wallS)).toFixed(2)} of --jobs 2 end to end ` +
        `(target ≥ 0.85 ${onRay.steadyRps / (two.runs / two.wallS) >= 0.85 ? 'met' : 'MISSED'}), ` +
        `Ray driver end to end ${onRay.wallS.toFixed(2)} s = ${(two.wallS / onRay.wallS).toFixed(2)} of --jobs 2`;
  console.log(
    `bench:sweep summary: ${PLAN} (${String(one.runs)} runs), load average ${load.join(' ')} at start, best of ${String(REPEATS)}: ` +
      `--jobs 1 ${one.wallS.toFixed(2)} s, --jobs 2 ${two.wallS.toFixed(2)} s end to end (${endToEnd.toFixed(2)} ×, target ≥ 1.8 × ${endToEnd >= 1.8 ? 'met' : 'MISSED'}); ` +
      `steady state ${one.steadyRps.toFixed(1)} → ${two.steadyRps.toFixed(1)} runs/s (${steady.toFixed(2)} ×); ` +
      `first result at ${one.firstS.toFixed(2)} / ${two.firstS.toFixed(2)} s; ` +
      `on ${String(CORES)} free cores from the CPU times ${free1.toFixed(2)} / ${free2.toFixed(2)} s (${(free1 / free2).toFixed(2)} ×; ` +
      `CPU beyond the warm runs ${(one.timeline.beyondRunsMs / 1000).toFixed(2)} / ${(t2.beyondRunsMs / 1000).toFixed(2)} s, 1.8 × needs ≤ ${allowedS.toFixed(2)} s at --jobs 2); ` +
      rayText,
  );
} finally {
  rmSync(dir, { recursive: true, force: true });
}
