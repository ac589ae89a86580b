/**
 * One run of a plan, from its index to its results.csv row: the run's scene (the base scene with
 * the parameters set at their JSON paths) and script (with ${variables} replaced), flown (flight.ts)
 * and measured (metrics.ts). A run that crashes, times out or whose scene a parameter made invalid
 * is a recorded result with its status, never an exception.
 */
import { fly } from './flight.ts';
import { computeMetrics } from './metrics.ts';
import { setAtPath } from './paths.ts';
import type { Plan } from './plan.ts';
import { mark } from './timeline.ts';

export type RunStatus = 'ok' | 'crashed' | 'timeout' | 'invalid';

export interface RunSpec {
  readonly index: number;
  readonly values: readonly unknown[];
  readonly seed: number;
}

export interface RunResult extends RunSpec {
  readonly status: RunStatus;
  /** Why a run is not `ok` (the crash, the first scene problem), '' otherwise. */
  readonly detail: string;
  /** In plan.metrics order; undefined = does not apply. */
  readonly metrics: readonly (number | undefined)[];
}

/** How a value is written into a script. */
export function scriptValue(value: unknown): string {
  return typeof value === 'string' ? value : JSON.stringify(value);
}

/** The run's scene object and script text. */
export function buildRun(plan: Plan, values: readonly unknown[]): { scene: unknown; scriptText: string } {
  const scene = structuredClone(plan.baseScene);
  let scriptText = plan.scriptText;
  plan.parameters.forEach((p, d) => {
    for (const t of p.targets) {
      // Reachability was checked when the plan loaded; a value that breaks the scene is the parser's call.
      if (t.kind === 'path') setAtPath(scene, t.path, values[d]);
      else scriptText = scriptText.split(`\${${t.name}}`).join(scriptValue(values[d]));
    }
  });
  return { scene, scriptText };
}

/** The first wind change's time in a scene object, s (the gust of the gust metrics). */
export function gustAtS(scene: unknown): number | undefined {
  const at = (scene as { environment?: { wind?: { changes?: { atS?: unknown }[] } } } | null)?.environment
    ?.wind?.changes?.[0]?.atS;
  return typeof at === 'number' ? at : undefined;
}

export function executeRun(plan: Plan, spec: RunSpec): RunResult {
  const result = measureRun(plan, spec);
  mark('run', spec.index);
  return result;
}

function measureRun(plan: Plan, spec: RunSpec): RunResult {
  const { scene, scriptText } = buildRun(plan, spec.values);
  const none = plan.metrics.map(() => undefined);
  const flight = fly({
    scene,
    scriptText,
    seed: spec.seed,
    durationS: plan.durationS,
    maxDurationS: plan.maxDurationS,
  });
  if (!flight.ok) return { ...spec, status: 'invalid', detail: flight.error[0] ?? 'invalid', metrics: none };
  const record = flight.value;
  const metrics = computeMetrics(record, plan.droneIndex, gustAtS(scene), plan.metrics);
  const crash = record.events.find((e) => e.kind === 'crash');
  if (crash !== undefined)
    return {
      ...spec,
      status: 'crashed',
      detail: `${crash.droneId} crashed at ${crash.timeS.toFixed(3)} s`,
      metrics,
    };
  if (record.timedOut)
    return {
      ...spec,
      status: 'timeout',
      detail: `script not done after ${record.endS.toFixed(3)} s`,
      metrics,
    };
  return { ...spec, status: 'ok', detail: '', metrics };
}
