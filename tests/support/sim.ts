/** Simulations for the flight tests: built from the example scenes, stepped, commanded and measured. */
import { Simulation, type Reply } from '../../src/core/sim/simulation.ts';
import type { Drone } from '../../src/core/sim/drone.ts';
import type { SceneFile } from '../../src/core/scene/schema.ts';
import { buildScene, firstDroneOf, sceneFile } from './scenes.ts';

/** Every number of every drone's state and battery, as text that differs when any bit does. */
export function stateFingerprint(sim: Simulation): string {
  return sim.internalDrones
    .map((d) =>
      [...d.state, d.battery.energyJ].map((v) => (Object.is(v, -0) ? '-0' : v.toString())).join(','),
    )
    .join('\n');
}

/** Degrees per radian and radians per degree, for readable expectations. */
export const DEG = 180 / Math.PI;
export const RAD = Math.PI / 180;

/** A simulation of `scenes/<name>.json`, edited first by `edit`. */
export function simOf(name: string, edit?: (file: SceneFile) => void, seed?: number): Simulation {
  const file = sceneFile(name);
  edit?.(file);
  return new Simulation(buildScene(file), seed === undefined ? {} : { seed });
}

export interface HoverOptions {
  /** Start height, m (the drone starts hovering there). */
  readonly z: number;
  /** Air density, kg/m³; default the paper's ρ0 = 1.293 (so σ = 1). */
  readonly densityKgPerM3?: number;
  readonly yawDeg?: number;
  /** Steady wind. */
  readonly wind?: { readonly speedMps: number; readonly fromDeg: number };
  readonly overrides?: NonNullable<SceneFile['initial']['drones'][number]['overrides']>;
}

/** default.json with one drone hovering at (0, 0, z) in still air of a pinned density. */
export function hoverSim(o: HoverOptions): Simulation {
  return simOf('default', (f) => {
    f.environment = { densityKgPerM3: o.densityKgPerM3 ?? 1.293 };
    if (o.wind !== undefined) f.environment.wind = { speedMps: o.wind.speedMps, fromDeg: o.wind.fromDeg };
    const d = firstDroneOf(f);
    d.position = { x: 0, y: 0, z: o.z };
    d.yawDeg = o.yawDeg ?? 0;
    if (o.overrides !== undefined) d.overrides = o.overrides;
  });
}

/** The only drone of a simulation. */
export function onlyDrone(sim: Simulation): Drone {
  const d = sim.internalDrones[0];
  if (d === undefined || sim.internalDrones.length !== 1) throw new Error('expected exactly one drone');
  return d;
}

/** Steps `seconds` of simulated time, calling `each` after every step; returns the replies that came. */
export function runFor(sim: Simulation, seconds: number, each?: () => void): Reply[] {
  const replies: Reply[] = [];
  const steps = Math.round(seconds / sim.physicsStepS);
  for (let i = 0; i < steps; i++) {
    sim.step();
    each?.();
    replies.push(...sim.takeReplies());
  }
  return replies;
}

/** Steps until `ticket` is answered (at most `maxS`); returns its reply, or throws. */
export function runUntilAnswered(sim: Simulation, ticket: number, maxS: number, each?: () => void): Reply {
  const deadline = sim.timeS + maxS;
  let found = sim.takeReplies().find((r) => r.ticket === ticket);
  while (found === undefined && sim.timeS < deadline) {
    sim.step();
    each?.();
    found = sim.takeReplies().find((r) => r.ticket === ticket);
  }
  if (found === undefined) throw new Error(`ticket ${ticket} not answered within ${maxS} s`);
  return found;
}

/** Submits a line and runs until it is answered; returns the reply text. */
export function command(sim: Simulation, line: string, maxS = 60, each?: () => void): string {
  return runUntilAnswered(sim, sim.submit(line), maxS, each).reply;
}

/** Wraps degrees to (−180, 180]. */
export function wrapDeg(deg: number): number {
  const w = deg - 360 * Math.floor((deg + 180) / 360);
  return w === -180 ? 180 : w;
}

/** 10 %–90 % rise time of a recorded step response from `from` to `to`, s (undefined if never reached). */
export function riseTimeS(times: readonly number[], values: readonly number[], from: number, to: number) {
  let t10: number | undefined;
  let t90: number | undefined;
  values.forEach((v, i) => {
    const f = (v - from) / (to - from);
    if (t10 === undefined && f >= 0.1) t10 = times[i];
    if (t90 === undefined && f >= 0.9) t90 = times[i];
  });
  return t10 === undefined || t90 === undefined ? undefined : t90 - t10;
}
