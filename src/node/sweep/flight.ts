/**
 * One run of a sweep: a scene object and a script flown exactly as `quadsim run` flies them (the same
 * stepping: the script polled before every physics step, the run ending after `durationS`, or when
 * the script is done and every drone idle plus SETTLE_S), so that `quadsim run` on the scene file
 * written with `--runs-dir` replays it. Records a sample per control period for the metrics.
 */
import {
  checkScriptTargets,
  parseScene,
  parseScriptLines,
  ScriptRunner,
  Simulation,
  type SimEventKind,
} from '../../core/index.ts';
import { Probe } from './probe.ts';

/** Simulated seconds a run goes on after the script is done and every drone idle (as `quadsim run`). */
export const SETTLE_S = 2;

/**
 * Values per drone per sample: x y z vx vy vz (world ENU, m, m/s), setpoint x y z (m), speed limit
 * (m/s), tracking (1 when flying to or holding the position setpoint, else 0; probe.ts).
 */
export const SAMPLE_STRIDE = 11;

export interface FlightInput {
  readonly scene: unknown;
  readonly scriptText: string;
  /** Turbulence seed (the CLI's --seed). */
  readonly seed: number;
  /** Fixed simulated duration, s; undefined = until the script is done and every drone idle, plus SETTLE_S. */
  readonly durationS: number | undefined;
  /** Without durationS: a run whose script is not done by then ends as a timeout, s. */
  readonly maxDurationS: number;
}

export interface FlightRecord {
  readonly droneIds: readonly string[];
  /** Sample instants, s: one per control period. */
  readonly timesS: Float64Array;
  /** [sample][drone][SAMPLE_STRIDE]. */
  readonly samples: Float64Array;
  readonly batteryStartPercent: readonly number[];
  readonly batteryEndPercent: readonly number[];
  readonly replies: readonly { readonly timeS: number; readonly id: string; readonly reply: string }[];
  readonly events: readonly {
    readonly timeS: number;
    readonly kind: SimEventKind;
    readonly droneId: string;
  }[];
  /** When the script was done, s; undefined if never. */
  readonly scriptDoneS: number | undefined;
  readonly endS: number;
  /** True when the run stopped at maxDurationS with the script not done. */
  readonly timedOut: boolean;
}

type Reply = FlightRecord['replies'][number];
type FlightEvent = FlightRecord['events'][number];

/**
 * Moves the simulation's new replies and events into the record's lists. A module function, not a
 * closure made per run: optimised code of `fly` calls one function, where a new closure each run was
 * a new call target, which threw `fly`'s optimised code away on the second run (V8's --trace-deopt:
 * "wrong call target") and compiled it again in every thread.
 */
function flush(sim: Simulation, replies: Reply[], events: FlightEvent[]): void {
  for (const r of sim.takeReplies()) replies.push({ timeS: r.timeS, id: r.id, reply: r.reply });
  for (const e of sim.takeEvents()) events.push({ timeS: e.timeS, kind: e.kind, droneId: e.droneId });
}

/** A run's stepping limits, in physics steps (see FlightInput). */
interface StepLimits {
  readonly stepsPerSample: number;
  readonly totalSteps: number | undefined;
  readonly maxSteps: number;
  readonly settleSteps: number;
}

/** The record's buffers that the stepping fills. */
interface Recording {
  readonly timesS: Float64Array;
  readonly samples: Float64Array;
  readonly replies: Reply[];
  readonly events: FlightEvent[];
}

/**
 * The stepping loop of a run, apart from its set-up and its record (fly). V8 optimises this hot
 * function with the type feedback of its own first run: inside `fly`, whose set-up ran once before
 * feedback was collected, the optimised code was thrown away on the second run ("insufficient type
 * feedback") and the whole flight compiled again, in every thread (--trace-deopt).
 */
function stepRun(
  sim: Simulation,
  runner: ScriptRunner,
  probe: Probe,
  { stepsPerSample, totalSteps, maxSteps, settleSteps }: StepLimits,
  { timesS, samples, replies, events }: Recording,
): { count: number; scriptDoneS: number | undefined; timedOut: boolean } {
  const n = probe.droneCount;
  const capacity = timesS.length;
  let count = 0;
  let step = 0;
  let settledAt: number | undefined;
  let scriptDoneS: number | undefined;
  let timedOut = false;
  for (;;) {
    runner.poll();
    flush(sim, replies, events);
    if (scriptDoneS === undefined && runner.done) scriptDoneS = sim.timeS;
    if (step % stepsPerSample === 0 && count < capacity) {
      probe.capture();
      timesS[count] = sim.timeS;
      for (let i = 0; i < n; i++) {
        const o = (count * n + i) * SAMPLE_STRIDE;
        probe.kinematics(i, samples, o);
        probe.setpoint(i, samples, o + 6);
      }
      count++;
    }
    if (totalSteps !== undefined) {
      if (step >= totalSteps) break;
    } else {
      if (settledAt === undefined && runner.done && sim.idle) settledAt = step;
      if (settledAt !== undefined && step >= settledAt + settleSteps) break;
      if (step >= maxSteps) {
        timedOut = settledAt === undefined;
        break;
      }
    }
    sim.step();
    step++;
  }
  return { count, scriptDoneS, timedOut };
}

/** Flies one run; the error lists the scene's and the script's problems (nothing was flown). */
export function fly(input: FlightInput): { ok: true; value: FlightRecord } | { ok: false; error: string[] } {
  const scene = parseScene(input.scene);
  const problems: string[] = [];
  if (!scene.ok) problems.push(...scene.error.map((p) => `scene: ${p.path}: ${p.message}`));
  const script = parseScriptLines(input.scriptText);
  const scriptProblems = [...script.problems];
  if (scene.ok) {
    scriptProblems.push(
      ...checkScriptTargets(
        script.lines,
        scene.value.drones.map((d) => d.id),
        scene.value.formations.map((f) => f.id),
      ),
    );
  }
  for (const p of scriptProblems)
    problems.push(p.lineNumber > 0 ? `script:${p.lineNumber}: ${p.message}` : `script: ${p.message}`);
  if (!scene.ok || problems.length > 0) return { ok: false, error: problems };

  const sim = new Simulation(scene.value, { seed: input.seed });
  const runner = new ScriptRunner(sim, script.lines);
  const probe = new Probe(sim);
  const n = probe.droneCount;
  const dt = sim.physicsStepS;
  const stepsPerSample = Math.max(1, Math.round(sim.controlPeriodS / dt));
  const totalSteps = input.durationS === undefined ? undefined : Math.round(input.durationS / dt);
  const maxSteps = Math.round(input.maxDurationS / dt);
  const settleSteps = Math.round(SETTLE_S / dt);
  const capacity = Math.floor((totalSteps ?? maxSteps) / stepsPerSample) + 2;
  const timesS = new Float64Array(capacity);
  const samples = new Float64Array(capacity * n * SAMPLE_STRIDE);
  const replies: Reply[] = [];
  const events: FlightEvent[] = [];
  probe.capture();
  const batteryStartPercent = Array.from({ length: n }, (_, i) => probe.batteryPercent(i));

  const { count, scriptDoneS, timedOut } = stepRun(
    sim,
    runner,
    probe,
    { stepsPerSample, totalSteps, maxSteps, settleSteps },
    { timesS, samples, replies, events },
  );
  flush(sim, replies, events);
  probe.capture();
  return {
    ok: true,
    value: {
      droneIds: scene.value.drones.map((d) => d.id),
      timesS: timesS.subarray(0, count),
      samples: samples.subarray(0, count * n * SAMPLE_STRIDE),
      batteryStartPercent,
      batteryEndPercent: Array.from({ length: n }, (_, i) => probe.batteryPercent(i)),
      replies,
      events,
      scriptDoneS,
      endS: sim.timeS,
      timedOut: timedOut || (totalSteps !== undefined && scriptDoneS === undefined),
    },
  };
}
