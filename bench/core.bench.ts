/**
 * `npm run bench`: simulated drone-steps per second (physics + control + queues) on one thread for
 * 1, 10, 100 and 1000 hovering-and-moving drones at a 1 ms physics step, and the real-time factor.
 * Then the ratio to the floor (bench/floor.ts: a bare RK4 step, no project code) for 1, 100, 1000 and
 * 5000 drones, measured back to back (`--floor-only`: just that table), and a summary of the ratios
 * and real-time factors to paste into the README. Then the cost of each effect beyond the paper
 * (bench/effectsCost.ts; `--effects-only`: just that table).
 * A benchmark, not a test: its figures go in docs/benchmarks.md. `npm run bench -- --package` runs
 * the same through the built package (`lib/package/core.js`, after `npm run build:lib`).
 */
import { cpus, loadavg } from 'node:os';
import type * as Core from '../src/core/index.ts';
import { printEffectCosts } from './effectsCost.ts';
import { sceneWith, type Features } from './benchScene.ts';
import { Floor } from './floor.ts';

const fromPackage = process.argv.includes('--package');
// A path in a variable: the type checker must not need lib/ (built later than it runs).
const entry = fromPackage ? '../lib/package/core.js' : '../src/core/index.ts';
const { parseScene, Simulation } = (await import(entry)) as typeof Core;

interface Row {
  controller: string;
  drones: number;
  obstacles: number;
  steps: number;
  seconds: number;
}

const dt = 0.001;

type Sim = InstanceType<typeof Simulation>;

/** A simulation of `count` drones, every one flying a move, warmed up (JIT). */
function build(
  count: number,
  obstacleCount = 0,
  controller = 'paper-table4',
  features: Features = 'all',
): Sim {
  // A scene holds at most 1000 drones: past that, the parsed scene's drones are repeated on a wider grid.
  const parsed = parseScene(sceneWith(Math.min(count, 1000), obstacleCount, controller, features));
  if (!parsed.ok) throw new Error(parsed.error.map((p) => `${p.path}: ${p.message}`).join('\n'));
  const scene = parsed.value;
  const side = Math.ceil(Math.sqrt(count));
  const template = scene.drones[0];
  if (template === undefined) throw new Error('no drone');
  const drones =
    count <= 1000
      ? scene.drones
      : Array.from({ length: count }, (_, i) => ({
          ...template,
          id: `d${String(i)}`,
          positionWorldM: [(i % side) * 2, Math.floor(i / side) * 2, 5] as const,
        }));
  const sim = new Simulation({ ...scene, drones });
  // Every drone flies a move so the controller and the queue do real work.
  sim.submit('all: forward 300');
  sim.advance(0.5); // warm-up (JIT)
  return sim;
}

/** Every drone must still be flying, or the figure would count cheap resting drones. */
function checkFlying(sim: Sim): void {
  sim.takeReplies();
  const crashed = sim.drones.filter((d) => d.phase !== 'flying').length;
  if (crashed > 0) throw new Error(`${String(crashed)} drones stopped flying during the benchmark`);
}

/** Seconds `steps` calls of `step` take. */
function timed(step: () => void, steps: number): number {
  const start = process.hrtime.bigint();
  for (let i = 0; i < steps; i++) step();
  return Number(process.hrtime.bigint() - start) / 1e9;
}

function measure(
  count: number,
  minSeconds: number,
  obstacleCount = 0,
  controller = 'paper-table4',
  features: Features = 'all',
): Row {
  const sim = build(count, obstacleCount, controller, features);
  let steps = 0;
  let elapsed = 0;
  while (elapsed < minSeconds) {
    elapsed += timed(() => sim.step(), 200);
    steps += 200;
  }
  checkFlying(sim);
  return { controller, drones: count, obstacles: obstacleCount, steps, seconds: elapsed };
}

/**
 * The floor, the core with everything on and the core with the floor's set, stepped in turns of
 * about 50 ms each until each has run `minSeconds`: a busy machine slows all three alike, so the
 * ratios hold better than rates measured one after the other. Returns drone-steps/s of each.
 */
function interleaved(count: number, minSeconds: number): { floor: number; all: Row; bare: Row } {
  const floor = new Floor(count);
  for (let i = 0; i < 500; i++) floor.step(dt); // warm-up (JIT)
  const all = build(count, 100, 'paper-table4', 'all');
  const bare = build(count, 0, 'paper-table4', 'floor');
  const slice = Math.max(10, Math.round(50_000 / count));
  const floorSlice = 4 * slice;
  let floorS = 0;
  let allS = 0;
  let bareS = 0;
  let floorSteps = 0;
  let coreSteps = 0;
  while (allS < minSeconds || bareS < minSeconds || floorS < minSeconds) {
    floorS += timed(() => floor.step(dt), floorSlice);
    floorSteps += floorSlice;
    allS += timed(() => all.step(), slice);
    bareS += timed(() => bare.step(), slice);
    coreSteps += slice;
  }
  if (!Number.isFinite(floor.state[2] ?? Number.NaN)) throw new Error('the floor diverged');
  checkFlying(all);
  checkFlying(bare);
  const row = (seconds: number, obstacles: number): Row => ({
    controller: 'paper-table4',
    drones: count,
    obstacles,
    steps: coreSteps,
    seconds,
  });
  return { floor: (count * floorSteps) / floorS, all: row(allS, 100), bare: row(bareS, 0) };
}

const rate = (r: Row): number => (r.drones * r.steps) / r.seconds;
const fmt = (x: number): string => Math.round(x).toLocaleString('en-US');
console.log(
  `core from ${fromPackage ? 'the built package (lib/package/core.js)' : 'the sources (src/core)'}\n`,
);

const effectsOnly = process.argv.includes('--effects-only');
if (!process.argv.includes('--floor-only') && !effectsOnly) {
  const rows = [
    ...[1, 10, 100, 1000].map((n) => measure(n, n >= 1000 ? 6 : 3)),
    measure(1000, 6, 100),
    // The controller's own cost: 100 drones with each built-in kind.
    ...['cascade-tuned', 'geometric-se3'].map((kind) => measure(100, 3, 0, kind)),
  ];
  console.log(
    '| controller | drones | obstacles | drone-steps/s | simulated s per wall s (real-time factor) |',
  );
  console.log('|---|---:|---:|---:|---:|');
  for (const r of rows) {
    const realTime = (r.steps * dt) / r.seconds;
    console.log(
      `| ${r.controller} | ${String(r.drones)} | ${String(r.obstacles)} | ${fmt(rate(r))} | ${realTime.toFixed(2)} |`,
    );
  }
  console.log('');
}

if (effectsOnly) {
  printEffectCosts({ parseScene, Simulation });
  process.exit(0);
}
// The floor (bench/floor.ts) and the core measured back to back, in this process: "all" is every
// feature on (control, wind with turbulence, side thrust, 100 obstacles, battery); "floor's set" is
// calm air, side thrust off, no motor lag, no obstacles (control stays: the core always flies one).
console.log(
  "| drones | floor drone-steps/s | core, all on | ratio | core, floor's set | ratio | real-time factor (all on) |",
);
console.log('|---:|---:|---:|---:|---:|---:|---:|');
const summary: string[] = [];
const loadBefore = loadavg()[0] ?? 0;
for (const n of [1, 100, 1000, 5000]) {
  const { floor, all, bare } = interleaved(n, n >= 1000 ? 5 : 3);
  const realTime = (all.steps * dt) / all.seconds;
  const allRatio = (rate(all) / floor).toFixed(2);
  const bareRatio = (rate(bare) / floor).toFixed(2);
  console.log(
    `| ${String(n)} | ${fmt(floor)} | ${fmt(rate(all))} | ${allRatio} | ${fmt(rate(bare))} | ${bareRatio} | ${realTime.toFixed(2)} |`,
  );
  summary.push(`| ${String(n)} | ${allRatio} | ${bareRatio} | ${realTime.toFixed(2)} × |`);
}
// A compact table for the README: ratios are measured in one process, so they hold under load better
// than the absolute rates; the load average says how busy the machine was.
const load = `${loadBefore.toFixed(1)}–${(loadavg()[0] ?? 0).toFixed(1)}`;
console.log(`\nSummary (${String(cpus().length)} cores, load average ${load}, 1 ms step, one thread):\n`);
console.log("| drones | core/floor, all on | core/floor, floor's set | real time, all on |");
console.log('|---:|---:|---:|---:|');
for (const line of summary) console.log(line);

// Each effect beyond the paper on its own and all four, against the paper's model (docs/physics.md, "Cost").
console.log('');
printEffectCosts({ parseScene, Simulation });
