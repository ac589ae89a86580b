/**
 * One simulation on this thread alone, in the shape of a sharded one (shards.ts): what one thread,
 * or a host without workers, runs. A module of its own so a host that may never shard (the page's
 * simulation worker until its threads' chunk loads) does not carry the sharding code.
 */
import { Simulation, type Scene, type SimulationOptions } from '../../core/index.ts';

/** How the chunks of the steps so far were shared (`ShardedSimulation.shares`). */
export interface ChunkShares {
  /** Chunks of every step so far. */
  readonly chunks: number;
  /** Of them, taken by the workers (the rest by the simulation's thread). */
  readonly byWorkers: number;
}

/** A simulation and the one call that steps it on every thread; `dispose` ends the workers. */
export interface ShardedSimulation {
  /** The simulation; its own `step()` and `advance()` are the sharded ones. */
  readonly sim: Simulation;
  /** Threads in use (1: the simulation alone). */
  readonly threads: number;
  /** One physics step of `sim` (its `step()`, spread over the threads). */
  step(): void;
  /** Whole physics steps covering `seconds` of simulated time (`Simulation.advance`). */
  advance(seconds: number): void;
  /** How the chunks were shared so far (the workers' part says how much of a core they had). */
  shares(): ChunkShares;
  /** Ends the workers; `step` then runs on this thread alone (after a failed step, it throws). Idempotent. */
  dispose(): void;
}

export function stepped(sim: Simulation, threads: number, shares: () => ChunkShares, dispose: () => void) {
  return { sim, threads, step: () => sim.step(), advance: (s: number) => sim.advance(s), shares, dispose };
}

/** `scene`'s simulation on this thread alone (what one thread, or a host without workers, runs). */
export function simulationOnThisThread(scene: Scene, simOptions: SimulationOptions): ShardedSimulation {
  const none = { chunks: 0, byWorkers: 0 };
  return stepped(
    new Simulation(scene, simOptions),
    1,
    () => none,
    () => undefined,
  );
}
