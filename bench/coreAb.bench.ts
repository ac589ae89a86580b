/**
 * In-process A/B of two cores by CPU time, for a loaded machine: `npx tsx bench/coreAb.bench.ts
 * --base <dir> [--drones 1,100,1000] [--rounds 4]` imports `<dir>/src/core` (another checkout, e.g.
 * `git worktree add /tmp/base <commit>` with a node_modules symlink) next to this tree's core, builds
 * the scenes of `npm run bench` in both (all on; the floor's feature set) and the floor
 * (bench/floor.ts), and steps them in alternating slices (the order reversed every other slice),
 * timing each by `process.cpuUsage()`. Prints per round: ns of CPU per drone-step of the floor and of
 * each core's whole step, base/new, core/floor, and (from 100 drones) the integrate phase alone
 * (`stepIntegrate`). For an A/A run (the spread of two copies of the same code) give a second checkout
 * of this commit: the same directory would load the same modules once.
 */
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import * as Current from '../src/core/index.ts';
import { sceneWith, type Features } from './benchScene.ts';
import { Floor } from './floor.ts';

type Core = typeof Current;
type Sim = InstanceType<Core['Simulation']>;

const arg = (name: string, fallback: string): string => {
  const at = process.argv.indexOf(name);
  return at >= 0 ? (process.argv[at + 1] ?? fallback) : fallback;
};
const baseDir = arg('--base', '');
if (baseDir === '') throw new Error('give --base <dir> (a checkout whose src/core to compare with)');
const baseUrl = pathToFileURL(resolve(baseDir, 'src/core/index.ts')).href;
const Base = (await import(baseUrl)) as Core;
const counts = arg('--drones', '1,100,1000').split(',').map(Number);
const rounds = Number(arg('--rounds', '4'));
const dt = 0.001;

function build(core: Core, count: number, features: Features): Sim {
  const parsed = core.parseScene(sceneWith(count, features === 'all' ? 100 : 0, 'paper-table4', features));
  if (!parsed.ok) throw new Error(parsed.error.map((p) => `${p.path}: ${p.message}`).join('\n'));
  const sim = new core.Simulation(parsed.value);
  sim.submit('all: forward 300');
  sim.advance(0.5); // warm-up (JIT)
  return sim;
}

const cpu = (): number => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1e6;
};

const KEYS = ['base-all', 'new-all', 'base-floor', 'new-floor'] as const;
for (const n of counts) {
  const floor = new Floor(n);
  for (let i = 0; i < 500; i++) floor.step(dt);
  const sims = new Map<string, Sim>([
    ['base-all', build(Base, n, 'all')],
    ['new-all', build(Current, n, 'all')],
    ['base-floor', build(Base, n, 'floor')],
    ['new-floor', build(Current, n, 'floor')],
  ]);
  const slice = Math.max(10, Math.round(40_000 / n));
  const timeIntegrate = n >= 100; // below, a slice's integrate phases are too short to time one by one
  for (let r = 0; r < rounds; r++) {
    const whole = new Map<string, number>();
    const integrate = new Map<string, number>();
    let floorS = 0;
    for (let rep = 0; rep < 6; rep++) {
      const t0 = cpu();
      for (let i = 0; i < slice; i++) floor.step(dt);
      floorS += cpu() - t0;
      for (const key of rep % 2 === 0 ? KEYS : [...KEYS].reverse()) {
        const sim = sims.get(key);
        if (sim === undefined) continue;
        let inner = 0;
        const start = cpu();
        for (let i = 0; i < slice; i++) {
          sim.stepBegin();
          const at = timeIntegrate ? cpu() : 0;
          sim.stepIntegrate(0, n);
          if (timeIntegrate) inner += cpu() - at;
          sim.stepEnd();
        }
        whole.set(key, (whole.get(key) ?? 0) + cpu() - start);
        integrate.set(key, (integrate.get(key) ?? 0) + inner);
      }
    }
    const ns = (s: number): string => ((s * 1e9) / (6 * slice * n)).toFixed(0);
    const w = (key: string): number => whole.get(key) ?? Number.NaN;
    const part = (f: Features): string =>
      `${f === 'all' ? 'all on' : "floor's set"} ${ns(w(`base-${f}`))} → ${ns(w(`new-${f}`))} ns ` +
      `(base/new ${(w(`base-${f}`) / w(`new-${f}`)).toFixed(2)}, core/floor ${(floorS / w(`base-${f}`)).toFixed(2)} → ${(floorS / w(`new-${f}`)).toFixed(2)})` +
      (timeIntegrate
        ? `, integrate ${ns(integrate.get(`base-${f}`) ?? 0)} → ${ns(integrate.get(`new-${f}`) ?? 0)} ns`
        : '');
    console.log(
      `${String(n)} drones, round ${String(r + 1)}: floor ${ns(floorS)} ns | ${part('all')} | ${part('floor')}`,
    );
  }
}
