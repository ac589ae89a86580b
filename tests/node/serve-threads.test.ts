/**
 * `quadsim serve --threads N` (startServer's `threads`): the served simulation's physics on worker
 * threads (shards/shardedSimulation.ts), to the same bits as one thread. The server steps by the wall
 * clock, so the test gives both the same commands before the first tick, lets the threaded server run,
 * then steps a one-thread simulation of the scene by as many steps and compares every drone's state.
 * Ephemeral UDP ports only, no Tello client.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { parseSceneText, Simulation } from '../../src/core/index.ts';
import { startServer, type RunningServer } from '../../src/node/serve.ts';
import { serveMain } from '../../src/node/serveMain.ts';
import { onGrid, withDrones } from '../support/scenes.ts';
import { stateFingerprint } from '../support/sim.ts';

let server: RunningServer | undefined;

afterEach(async () => {
  await server?.close();
  server = undefined;
});

/** turbulence.json with 6 drones on a 3 m grid. */
function gridSceneText(): string {
  return JSON.stringify(withDrones('turbulence', 6, onGrid(3, 3, 0)));
}

const COMMANDS = ['all: takeoff', 'd4: up 50'];

describe('quadsim serve --threads', () => {
  it('serves the simulation on 2 threads, to the same bits as one thread', async () => {
    const text = gridSceneText();
    const started = await startServer({ scene: text, port: 0, statePort: 0, threads: 2 });
    server = started;
    expect(started.threads).toBe(2);
    // Before the first tick (the loop's first timer): both simulations get them at step 0.
    for (const line of COMMANDS) void started.submit(line);
    await new Promise<void>((resolve) => {
      const stop = started.onTick((tick) => {
        if (tick.timeS < 0.6) return;
        stop();
        resolve();
      });
    });
    await started.close();
    const served = started.simulation;
    const parsed = parseSceneText(text);
    if (!parsed.ok) throw new Error('scene');
    const alone = new Simulation(parsed.value);
    for (const line of COMMANDS) alone.submit(line);
    const steps = Math.round(served.timeS / served.physicsStepS);
    for (let i = 0; i < steps; i++) alone.step();
    expect(alone.timeS).toBe(served.timeS);
    expect(Math.max(...served.drones.map((d) => d.z))).toBeGreaterThan(0.05);
    expect(stateFingerprint(served)).toBe(stateFingerprint(alone));
  });

  it('refuses a thread count out of range, on the command line and in startServer', async () => {
    await expect(startServer({ scene: gridSceneText(), port: 0, statePort: 0, threads: 0 })).rejects.toThrow(
      /threads: threads must be a whole number 1–64, got 0/,
    );
    const errors: string[] = [];
    const write = process.stderr.write.bind(process.stderr);
    process.stderr.write = ((chunk: string | Uint8Array) => {
      errors.push(String(chunk));
      return true;
    }) as typeof process.stderr.write;
    try {
      expect(await serveMain(['scenes/default.json', '--threads', '65'])).toBe(2);
      expect(await serveMain(['scenes/default.json', '--threads', 'two'])).toBe(2);
    } finally {
      process.stderr.write = write;
    }
    expect(errors.join('')).toMatch(/--threads/);
  });
});
