/**
 * `npm run bench`: simulated drone-steps per second (physics + control + queues) on one thread for
 * 1, 10, 100 and 1000 hovering-and-moving drones at a 1 ms physics step, and the real-time factor.
 * A benchmark, not a test: its figures go in the README.
 */
import { parseScene } from '../src/core/scene/load.ts';
import { Simulation } from '../src/core/sim/simulation.ts';

function sceneWith(count: number): unknown {
  const side = Math.ceil(Math.sqrt(count));
  const drones = Array.from({ length: count }, (_, i) => ({
    id: `d${String(i)}`,
    position: { x: (i % side) * 2, y: Math.floor(i / side) * 2, z: 5 },
  }));
  return {
    metadata: { name: `bench-${String(count)}` },
    environment: {
      temperatureC: 25,
      pressureKPa: 101.325,
      wind: { speedMps: 4, fromDeg: 270, turbulence: { intensityMps: 0.5 } },
    },
    initial: { drones },
    weather: { kind: 'clear' },
  };
}

interface Row {
  drones: number;
  steps: number;
  seconds: number;
}

function measure(count: number, minSeconds: number): Row {
  const parsed = parseScene(sceneWith(count));
  if (!parsed.ok) throw new Error(parsed.error.map((p) => `${p.path}: ${p.message}`).join('\n'));
  const sim = new Simulation(parsed.value);
  // Every drone flies a move so the controller and the queue do real work.
  sim.submit('all: forward 300');
  sim.advance(0.5); // warm-up (JIT)
  let steps = 0;
  const start = process.hrtime.bigint();
  let elapsed = 0;
  while (elapsed < minSeconds) {
    for (let i = 0; i < 200; i++) sim.step();
    steps += 200;
    elapsed = Number(process.hrtime.bigint() - start) / 1e9;
  }
  sim.takeReplies();
  return { drones: count, steps, seconds: elapsed };
}

const rows = [1, 10, 100, 1000].map((n) => measure(n, n >= 1000 ? 6 : 3));
const dt = 0.001;
console.log('| drones | drone-steps/s | simulated s per wall s (real-time factor) |');
console.log('|---:|---:|---:|');
for (const r of rows) {
  const droneSteps = (r.drones * r.steps) / r.seconds;
  const realTime = (r.steps * dt) / r.seconds;
  console.log(
    `| ${String(r.drones)} | ${Math.round(droneSteps).toLocaleString('en-US')} | ${realTime.toFixed(2)} |`,
  );
}
