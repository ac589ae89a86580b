/**
 * `quadsim sweep …`: the verbs of docs/sweeps.md.
 *   sweep <plan.json> [--jobs N] [--shard K/N] [--out results.csv] [--report report.html]
 *         [--runs-dir DIR] [--only I] [--quiet]
 *   sweep merge <shard.csv…> --out results.csv [--plan plan.json] [--report report.html]
 *   sweep report <results.csv> --plan plan.json --report report.html
 * Exit 0 on success, 2 on bad arguments or a bad plan (every problem on stderr, nothing written),
 * 1 when a file cannot be written. Runs that crash or time out are results, not failures.
 */
import { createWriteStream, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { parseScene } from '../../core/index.ts';
import { readSweepArgs, SWEEP_USAGE, workersFor, type SweepArgs } from './args.ts';
import { header, mergeResults, row } from './csv.ts';
import { formatPlanProblems, parsePlanText, type Plan, type ReadText } from './plan.ts';
import { runAll } from './pool.ts';
import { createProgress } from './progress.ts';
import { writeRunFiles } from './replay.ts';
import { buildReport } from './report.ts';
import { buildRun, type RunSpec } from './runs.ts';
import { Sampler, shardRange } from './sampling.ts';
import { WorkerThreads } from './threads.ts';
import { mark, markThreads } from './timeline.ts';

mark('sweep: modules loaded');

const fail = (problems: readonly string[], code = 2): number => {
  process.stderr.write(`${problems.join('\n')}\n`);
  return code;
};

const readText: ReadText = (path) => {
  try {
    return { text: readFileSync(path, 'utf8') };
  } catch (e) {
    return { error: `cannot read ${path}: ${e instanceof Error ? e.message : String(e)}` };
  }
};

function loadPlan(path: string, problems: string[]): Plan | undefined {
  const text = readText(path);
  if ('error' in text) {
    problems.push(`plan: ${text.error}`);
    return undefined;
  }
  const plan = parsePlanText(text.text, path, readText);
  if (!plan.ok) problems.push(...formatPlanProblems(plan.error));
  return plan.ok ? plan.value : undefined;
}

/** Whether `path` is something other than a regular file (/dev/null, a pipe): written in place, never replaced. */
function isSpecial(path: string): boolean {
  try {
    return !statSync(path).isFile();
  } catch {
    return false;
  }
}

/** Writes `text` to `path` through a temporary file, so a failed write leaves no half file. */
function writeWhole(path: string, text: string): string | undefined {
  const tmp = isSpecial(path) ? path : `${path}.partial-${process.pid}`;
  try {
    writeFileSync(tmp, text);
    if (tmp === path) return undefined;
    renameSync(tmp, path);
    return undefined;
  } catch (e) {
    if (tmp !== path) rmSync(tmp, { force: true });
    return `cannot write ${path}: ${e instanceof Error ? e.message : String(e)}`;
  }
}

/** `started`: the worker threads the caller started for these arguments (startWorkersFor, args.ts), which it destroys. */
async function sweep(argv: readonly string[], started: WorkerThreads | undefined): Promise<number> {
  const read = readSweepArgs(argv);
  if ('usage' in read) return fail(read.usage);
  const workers = workersFor(read);
  // The worker threads start before the plan is read: they load the core meanwhile.
  const threads = started ?? (workers > 0 ? new WorkerThreads(workers) : undefined);
  try {
    return await flyPlan(read.args, read.problems, threads);
  } finally {
    if (started === undefined) await threads?.destroy();
  }
}

/** The sweep of the plan at `planPath`, once its options are read (`problems`: theirs, reported with the plan's). */
async function flyPlan(
  { planPath, jobs, only, shard, out, report, runsDir, quiet }: SweepArgs,
  problems: string[],
  threads: WorkerThreads | undefined,
): Promise<number> {
  const plan = loadPlan(planPath, problems);
  if (plan === undefined || problems.length > 0) return fail(problems);
  mark('plan read');

  const sampler = new Sampler(plan);
  if (only !== undefined && only >= sampler.runs)
    return fail([`--only: the plan has ${sampler.runs} runs (0–${sampler.runs - 1}), got ${only}`]);
  // Preflight: run 0's scene, with its parameters set, must be a scene; else nothing is run.
  const first = parseScene(buildRun(plan, sampler.values(0)).scene);
  if (!first.ok)
    return fail([
      "plan: run 0's scene (its parameters set) is not a valid scene:",
      ...first.error.map((p) => `  ${p.path}: ${p.message}`),
    ]);
  mark("run 0's scene checked");

  const range =
    only !== undefined ? { start: only, end: only + 1 } : shardRange(sampler.runs, shard.k, shard.n);
  const total = range.end - range.start;
  function* specs(): Iterator<RunSpec> {
    for (let i = range.start; i < range.end; i++) {
      const spec = { index: i, values: sampler.values(i), seed: sampler.turbulenceSeed(i) };
      if (runsDir !== undefined) writeRunFiles(plan as Plan, i, spec.values, runsDir);
      yield spec;
    }
  }

  const outPath = out;
  const tmp = outPath === undefined || isSpecial(outPath) ? outPath : `${outPath}.partial-${process.pid}`;
  const stream = tmp === undefined ? process.stdout : createWriteStream(tmp);
  const kept: string[] = [];
  const keep = report !== undefined;
  const emit = (line: string): void => {
    stream.write(`${line}\n`);
    if (keep) kept.push(line);
  };
  emit(header(plan));
  const progress = quiet
    ? undefined
    : createProgress(`sweep ${plan.name}:`, total, {
        isTTY: process.stderr.isTTY,
        write: (t) => process.stderr.write(t),
      });
  let done = 0;
  try {
    await runAll(
      plan,
      specs,
      total,
      jobs,
      (result) => {
        emit(row(result));
        progress?.tick(++done);
      },
      threads,
    );
    mark('all results');
  } finally {
    progress?.finish();
    if (stream !== process.stdout) await new Promise<void>((resolve) => stream.end(resolve));
  }
  if (outPath !== undefined && tmp !== undefined && tmp !== outPath) {
    try {
      renameSync(tmp, outPath);
    } catch (e) {
      rmSync(tmp, { force: true });
      return fail([`cannot write ${outPath}: ${e instanceof Error ? e.message : String(e)}`], 1);
    }
  }
  mark('results written');
  if (report !== undefined) {
    const problem = writeWhole(report, buildReport(plan, `${kept.join('\n')}\n`));
    if (problem !== undefined) return fail([problem], 1);
    mark('report written');
  }
  markThreads();
  return 0;
}

async function merge(argv: readonly string[], reportOnly: boolean): Promise<number> {
  let parsed;
  try {
    parsed = parseArgs({
      args: [...argv],
      allowPositionals: true,
      options: { out: { type: 'string' }, plan: { type: 'string' }, report: { type: 'string' } },
    });
  } catch (e) {
    return fail([e instanceof Error ? e.message : String(e), SWEEP_USAGE]);
  }
  const { values, positionals } = parsed;
  const problems: string[] = [];
  if (positionals.length === 0) problems.push(SWEEP_USAGE);
  if (reportOnly && (values.plan === undefined || values.report === undefined || positionals.length !== 1))
    problems.push(SWEEP_USAGE);
  if (!reportOnly && values.out === undefined) problems.push('sweep merge: --out results.csv is required');
  if (values.report !== undefined && values.plan === undefined)
    problems.push('--report needs --plan plan.json');
  const plan = values.plan === undefined ? undefined : loadPlan(values.plan, problems);
  const files: { name: string; text: string }[] = [];
  for (const name of positionals) {
    const got = readText(name);
    if ('error' in got) problems.push(got.error);
    else files.push({ name, text: got.text });
  }
  if (problems.length > 0) return fail(problems);
  const merged = mergeResults(files, plan === undefined ? undefined : new Sampler(plan).runs);
  if (!merged.ok) return fail(merged.error);
  if (plan !== undefined && merged.value.slice(0, merged.value.indexOf('\n')) !== header(plan))
    return fail([`the results' columns are not those of ${values.plan ?? ''}`]);
  if (values.out !== undefined) {
    const problem = writeWhole(values.out, merged.value);
    if (problem !== undefined) return fail([problem], 1);
  }
  if (values.report !== undefined && plan !== undefined) {
    const problem = writeWhole(values.report, buildReport(plan, merged.value));
    if (problem !== undefined) return fail([problem], 1);
  }
  return 0;
}

/** `quadsim sweep …` with the arguments after `sweep`. */
export async function sweepMain(
  argv: readonly string[],
  started: WorkerThreads | undefined = undefined,
): Promise<number> {
  if (argv[0] === 'merge') return merge(argv.slice(1), false);
  if (argv[0] === 'report') return merge(argv.slice(1), true);
  if (argv[0] === undefined || argv[0] === '--help' || argv[0] === '-h') {
    process.stdout.write(`${SWEEP_USAGE}\n`);
    return argv[0] === undefined ? 2 : 0;
  }
  return sweep(argv, started);
}
