/**
 * The options of `quadsim sweep <plan.json> …`, read with nothing but Node's own modules, so that the
 * CLI reads them, and starts the worker threads a sweep needs (startWorkersFor), before it loads the
 * core and reads the plan: the workers load theirs meanwhile (threads.ts).
 */
import { parseArgs } from 'node:util';
import { defaultJobs, MAX_JOBS, WorkerThreads } from './threads.ts';
import { mark } from './timeline.ts';

export const SWEEP_USAGE = [
  'usage: quadsim sweep <plan.json> [--jobs N] [--shard K/N] [--out results.csv] [--report report.html] [--runs-dir DIR] [--only I] [--quiet]',
  '       quadsim sweep merge <shard.csv…> --out results.csv [--plan plan.json] [--report report.html]',
  '       quadsim sweep report <results.csv> --plan plan.json --report report.html',
].join('\n');

export interface SweepArgs {
  readonly planPath: string;
  readonly jobs: number;
  readonly only: number | undefined;
  readonly shard: { readonly k: number; readonly n: number };
  readonly out: string | undefined;
  readonly report: string | undefined;
  readonly runsDir: string | undefined;
  readonly quiet: boolean;
}

/** A whole number from min to max written only with digits. */
function wholeNumber(
  name: string,
  text: string | undefined,
  range: { readonly min: number; readonly max: number },
  problems: string[],
): number | undefined {
  if (text === undefined) return undefined;
  const value = Number(text);
  if (!/^\d+$/.test(text) || value < range.min || value > range.max || !Number.isSafeInteger(value)) {
    const bound = range.max === Number.MAX_SAFE_INTEGER ? `≥ ${range.min}` : `${range.min}–${range.max}`;
    problems.push(`--${name}: expected a whole number ${bound}, got '${text}'`);
    return undefined;
  }
  return value;
}

/**
 * The arguments after `sweep`: `usage` when they are not a sweep's at all (to print with the usage),
 * else the options read and the problems found in them (reported with the plan's).
 */
export function readSweepArgs(
  argv: readonly string[],
): { usage: string[] } | { args: SweepArgs; problems: string[] } {
  let parsed;
  try {
    parsed = parseArgs({
      args: [...argv],
      allowPositionals: true,
      options: {
        jobs: { type: 'string' },
        shard: { type: 'string' },
        out: { type: 'string' },
        report: { type: 'string' },
        'runs-dir': { type: 'string' },
        only: { type: 'string' },
        quiet: { type: 'boolean' },
      },
    });
  } catch (e) {
    return { usage: [e instanceof Error ? e.message : String(e), SWEEP_USAGE] };
  }
  const { values, positionals } = parsed;
  if (positionals.length !== 1) return { usage: [SWEEP_USAGE] };
  const problems: string[] = [];
  const jobs = wholeNumber('jobs', values.jobs, { min: 1, max: MAX_JOBS }, problems) ?? defaultJobs();
  const only = wholeNumber('only', values.only, { min: 0, max: Number.MAX_SAFE_INTEGER }, problems);
  let shard = { k: 0, n: 1 };
  if (values.shard !== undefined) {
    const m = /^(\d+)\/(\d+)$/.exec(values.shard);
    const k = Number(m?.[1]);
    const n = Number(m?.[2]);
    if (m === null || !(n >= 1) || !(k < n))
      problems.push(`--shard: expected K/N with 0 ≤ K < N (0-based), got '${values.shard}'`);
    else shard = { k, n };
  }
  if (only !== undefined && values.shard !== undefined) problems.push('--only and --shard: give one of them');
  const args: SweepArgs = {
    planPath: positionals[0] ?? '',
    jobs,
    only,
    shard,
    out: values.out,
    report: values.report,
    runsDir: values['runs-dir'],
    quiet: values.quiet === true,
  };
  return { args, problems };
}

/** The worker threads of a sweep with these options (jobs − 1; none for --only or refused options). */
export function workersFor(read: ReturnType<typeof readSweepArgs>): number {
  if ('usage' in read || read.problems.length > 0 || read.args.only !== undefined) return 0;
  return read.args.jobs - 1;
}

/**
 * `quadsim sweep <argv>`'s worker threads, started now; undefined when it needs none (one job,
 * --only, another verb, refused options: the sweep then reports them).
 */
export function startWorkersFor(argv: readonly string[]): WorkerThreads | undefined {
  if (argv[0] === 'merge' || argv[0] === 'report') return undefined;
  mark('sweep: options read');
  const workers = workersFor(readSweepArgs(argv));
  return workers > 0 ? new WorkerThreads(workers) : undefined;
}
