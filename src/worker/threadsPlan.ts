/**
 * How many threads the page's simulation worker runs on (decided at its start, from its page's
 * isolation, cores and `threads` option), and which scenes it shards. Small and loaded with the
 * worker; the shard pool itself (pageThreads.ts) is a chunk loaded only when this plan has threads.
 */
import { MAX_PAGE_THREADS } from './workerName.ts';

/** Threads to run on, and from how many drones (and, when fewer than the page asked, why); or why one worker. */
export type ThreadsPlan =
  | { readonly threads: number; readonly minDrones: number; readonly capped?: string }
  | { readonly why: string };

/**
 * Fewest drones a scene needs to be sharded when the page leaves the threads to the worker: below, the
 * per-step hand-over costs about what the split integration saves (docs/benchmarks.md, "Threads").
 */
export const MIN_SHARDED_DRONES = 200;

/** Most threads chosen without a page option (cores beyond give a step little: docs/benchmarks.md). */
export const MAX_AUTO_THREADS = 8;

/** What the simulation worker needs to know of its page. */
export interface ThreadsContext {
  /** `crossOriginIsolated` of the worker's global scope. */
  readonly isolated: boolean;
  /** `navigator.hardwareConcurrency` (undefined when the browser does not say). */
  readonly cores: number | undefined;
  /** The page's `threads` option (undefined: chosen here). */
  readonly asked: number | undefined;
}

/**
 * How many threads to run on, and from how many drones (and, when fewer than the page asked, why:
 * `capped`, for the console); or why one worker. The page's `threads` is capped by the cores the
 * browser reports: a thread beyond them only spins for a core another has.
 */
export function threadsPlan(context: ThreadsContext): ThreadsPlan {
  if (!context.isolated || typeof SharedArrayBuffer === 'undefined')
    return { why: 'the page is not cross-origin isolated (COOP and COEP headers: docs/browser.md, Threads)' };
  const asked = context.asked;
  if (asked !== undefined) {
    if (asked === 1) return { why: 'the page asked for one thread' };
    const reported = context.cores;
    const cores =
      reported !== undefined && Number.isFinite(reported) && reported >= 1 ? Math.floor(reported) : undefined;
    const threads = Math.min(asked, MAX_PAGE_THREADS, cores ?? MAX_PAGE_THREADS);
    const capped = `the page asked for ${String(asked)} threads, the browser reports ${String(cores)} core${cores === 1 ? '' : 's'}`;
    if (threads < 2) return { why: capped };
    return threads < asked
      ? { threads, minDrones: threads, capped: `${capped}: ${String(threads)} threads` }
      : { threads, minDrones: threads };
  }
  const cores = context.cores ?? 1;
  const threads = Math.min(MAX_AUTO_THREADS, MAX_PAGE_THREADS, Math.floor(cores));
  if (!(threads >= 2)) return { why: `the browser reports ${String(context.cores ?? 'no')} cores` };
  return { threads, minDrones: MIN_SHARDED_DRONES };
}
