import { describe, expect, it } from 'vitest';
import { Simulation } from '../../src/core/sim/simulation.ts';
import { MAX_CATCH_UP_MS, SimulationLoop, TICK_INTERVAL_MS } from '../../src/host/loop.ts';
import { H } from '../../src/host/snapshot.ts';
import { FakeHost } from './fakeHost.ts';
import { sceneText } from '../support/scenes.ts';

const scene = sceneText;
const DEFAULT = scene('default');

/** A loop on the default scene, running at real time, with the page handing buffers back as it would. */
function started(text = DEFAULT): { host: FakeHost; loop: SimulationLoop } {
  const host = new FakeHost();
  const loop = new SimulationLoop(host);
  recycleLikeThePage(host, loop);
  loop.handle({ type: 'load', requestId: 1, sceneText: text });
  return { host, loop };
}

/** The page keeps the last two snapshots and hands the older ones back. */
function recycleLikeThePage(host: FakeHost, loop: SimulationLoop): void {
  const held: ArrayBuffer[] = [];
  host.onPost = (m) => {
    if (m.type !== 'snapshot') return;
    held.push(m.buffer);
    if (held.length > 2) {
      const old = held.shift();
      if (old !== undefined) loop.handle({ type: 'recycle', buffer: old });
    }
  };
}

const simTime = (loop: SimulationLoop): number => loop.simulation?.timeS ?? Number.NaN;

describe('SimulationLoop: scenes', () => {
  it('loads a scene, answers loaded with its info and posts a snapshot', () => {
    const { host } = started();
    const loaded = host.of('loaded');
    expect(loaded).toHaveLength(1);
    const first = loaded[0];
    expect(first?.ok).toBe(true);
    if (first?.ok !== true) return;
    expect(first.requestId).toBe(1);
    expect(first.info.drones.map((d) => d.id)).toEqual(['alpha']);
    expect(first.info.controlPeriodS).toBeCloseTo(0.02, 12);
    host.advance(20);
    const snap = host.of('snapshot')[0];
    expect(snap).toBeDefined();
    if (snap !== undefined) expect(new Float64Array(snap.buffer)[H.droneCount]).toBe(1);
  });

  it('answers a bad scene with every problem and keeps the running one', () => {
    const { host, loop } = started();
    host.advance(500);
    const running = loop.simulation;
    const before = simTime(loop);
    const bad = JSON.stringify({
      metadata: { name: 'x' },
      initial: { drones: [{ id: 'ALL', position: { x: 'a' } }] },
    });
    loop.handle({ type: 'load', requestId: 2, sceneText: bad });
    loop.handle({ type: 'load', requestId: 3, sceneText: '{oops' });
    const answers = host.of('loaded').filter((m) => m.requestId !== 1);
    expect(answers.map((m) => m.ok)).toEqual([false, false]);
    const [schemaErrors, jsonError] = answers;
    if (schemaErrors?.ok !== false || jsonError?.ok !== false) return;
    expect(schemaErrors.problems.length).toBeGreaterThan(1);
    expect(schemaErrors.problems.every((p) => p.path.startsWith('$'))).toBe(true);
    expect(jsonError.problems[0]?.message).toMatch(/invalid JSON/);
    host.advance(500);
    expect(loop.simulation).toBe(running);
    expect(simTime(loop)).toBeGreaterThan(before + 0.4);
  });

  it('reset starts the scene again and answers waiting commands', () => {
    const { host, loop } = started();
    loop.handle({ type: 'command', requestId: 7, text: 'takeoff' });
    host.advance(1000);
    loop.handle({ type: 'reset', requestId: 8 });
    expect(simTime(loop)).toBe(0);
    const reply = host.of('reply').find((r) => r.requestId === 7);
    expect(reply?.reply.reply).toBe('error interrupted by reset');
    expect(host.of('loaded').find((m) => m.requestId === 8)?.ok).toBe(true);
  });
});

describe('SimulationLoop: commands', () => {
  it('matches replies to request ids, a motion answering when it ends', () => {
    const { host, loop } = started();
    loop.handle({ type: 'command', requestId: 10, text: 'takeoff' });
    loop.handle({ type: 'command', requestId: 11, text: 'battery?' });
    loop.handle({ type: 'command', requestId: 12, text: 'fly away' });
    loop.handle({ type: 'command', requestId: 13, text: 'weather rain 0.5' });
    // A refused line and an environment command answer at once; the read queues behind the takeoff.
    const now = host.of('reply');
    expect(now.map((r) => r.requestId)).toEqual([12, 13]);
    expect(now[0]?.reply.reply).toMatch(/^error /);
    expect(now[1]?.reply.reply).toBe('ok');
    host.advance(10_000);
    expect(host.of('reply').map((r) => r.requestId)).toEqual([12, 13, 10, 11]);
    expect(host.of('reply')[3]?.reply.reply).toMatch(/^\d+$/);
    const takeoff = host.of('reply').find((r) => r.requestId === 10);
    expect(takeoff?.reply.reply).toBe('ok');
    expect(takeoff?.reply.command).toBe('takeoff');
    expect(takeoff?.reply.timeS).toBeGreaterThan(1);
    expect(host.of('events').flatMap((m) => m.events.map((e) => e.kind))).toContain('takeoff');
  });

  it('answers a command before any scene with an error', () => {
    const host = new FakeHost();
    const loop = new SimulationLoop(host);
    loop.handle({ type: 'command', requestId: 5, text: 'takeoff' });
    expect(host.of('reply')[0]).toMatchObject({ requestId: 5, reply: { reply: 'error no scene loaded' } });
  });
});

describe('SimulationLoop: rate', () => {
  it('advances simulated time by wall time × rate', () => {
    for (const rate of [0.25, 1, 2, 8]) {
      const { host, loop } = started();
      loop.handle({ type: 'rate', factor: rate });
      const t0 = simTime(loop);
      host.advance(2000);
      // Simulated time trails the wall clock by at most one tick.
      const slack = (TICK_INTERVAL_MS / 1000) * rate + 0.002;
      expect(simTime(loop) - t0).toBeGreaterThan(2 * rate - slack);
      expect(simTime(loop) - t0).toBeLessThanOrEqual(2 * rate + 0.001);
    }
  });

  it('pauses, steps one control period while paused, and resumes', () => {
    const { host, loop } = started();
    host.advance(333);
    loop.handle({ type: 'rate', factor: 0 });
    host.advance(20);
    const paused = simTime(loop);
    host.advance(1000);
    expect(simTime(loop)).toBe(paused);
    loop.handle({ type: 'step' });
    const stepped = simTime(loop);
    expect(stepped).toBeGreaterThan(paused);
    expect(stepped - paused).toBeLessThanOrEqual(0.02 + 1e-9);
    // On a control-period boundary now: the next step is exactly one period.
    loop.handle({ type: 'step' });
    expect(simTime(loop) - stepped).toBeCloseTo(0.02, 9);
    host.advance(100);
    const last = host.of('snapshot').at(-1);
    expect(last && new Float64Array(last.buffer)[H.timeS]).toBeCloseTo(simTime(loop), 9);
    expect(last && new Float64Array(last.buffer)[H.rate]).toBe(0);
    loop.handle({ type: 'rate', factor: 1 });
    const resumed = simTime(loop);
    host.advance(1000);
    expect(simTime(loop) - resumed).toBeCloseTo(1, 1);
  });

  it('caps the catch-up after a stall', () => {
    const { host, loop } = started();
    host.advance(100);
    const before = simTime(loop);
    host.t += 5000; // the tab stalled for 5 s: no timer ran
    host.advance(0);
    expect(simTime(loop) - before).toBeLessThanOrEqual(MAX_CATCH_UP_MS / 1000 + 0.002);
    expect(loop.droppedSeconds).toBeGreaterThan(4.8);
  });

  it('runs as fast as possible much faster than real time and still handles messages', () => {
    const { host, loop } = started();
    host.perRead = 0.05; // each clock reading costs 50 µs of wall time
    loop.handle({ type: 'rate', factor: Number.POSITIVE_INFINITY });
    loop.handle({ type: 'command', requestId: 20, text: 'takeoff' });
    host.advance(100);
    const mid = simTime(loop);
    loop.handle({ type: 'command', requestId: 21, text: 'height?' });
    expect(host.of('reply').find((r) => r.requestId === 21)).toBeDefined();
    host.advance(100);
    const wallS = host.t / 1000;
    expect(simTime(loop)).toBeGreaterThan(20 * wallS);
    expect(simTime(loop)).toBeGreaterThan(mid);
    expect(host.of('reply').find((r) => r.requestId === 20)?.reply.reply).toBe('ok');
    const snapshots = host.of('snapshot').length;
    expect(snapshots).toBeLessThanOrEqual(Math.ceil(wallS * 64) + 1);
  });
});

describe('SimulationLoop: snapshots', () => {
  it('posts at most ~60 snapshots a second and reuses recycled buffers', () => {
    const { host, loop } = started(scene('three-drones'));
    host.advance(5000);
    const count = host.of('snapshot').length;
    expect(count).toBeGreaterThan(5 * 50);
    expect(count).toBeLessThanOrEqual(5 * 64 + 1);
    expect(loop.allocations).toBeLessThanOrEqual(3);
  });

  it('allocates a new buffer when none is free', () => {
    const host = new FakeHost();
    const loop = new SimulationLoop(host);
    loop.handle({ type: 'load', requestId: 1, sceneText: DEFAULT });
    host.advance(1000);
    expect(loop.allocations).toBe(host.of('snapshot').length);
  });
});

describe('SimulationLoop: failures', () => {
  it('turns an exception into a fatal message and stops', () => {
    class Failing extends Simulation {
      override step(): void {
        if (this.timeS > 0.5) throw new Error('boom');
        super.step();
      }
    }
    const host = new FakeHost();
    const loop = new SimulationLoop(host, { createSimulation: (s) => new Failing(s) });
    loop.handle({ type: 'load', requestId: 1, sceneText: DEFAULT });
    host.advance(2000);
    expect(host.of('fatal')).toEqual([{ type: 'fatal', message: 'Error: boom' }]);
    expect(loop.halted).toBe(true);
    const count = host.posted.length;
    loop.handle({ type: 'command', requestId: 2, text: 'takeoff' });
    host.advance(1000);
    expect(host.posted.length).toBe(count);
  });
});

describe('SimulationLoop: a host stepping (threads)', () => {
  it('builds each simulation with it, releases the one replaced, and keeps the old one when a build fails', () => {
    const built: string[] = [];
    const released: string[] = [];
    let failNext = false;
    const host = new FakeHost();
    const loop = new SimulationLoop(host, {
      stepping: {
        build: (scene, options) => {
          if (failNext) throw new Error('no shard worker');
          const sim = new Simulation(scene, options);
          const name = `sim${String(built.length + 1)}`;
          built.push(name);
          return { sim, step: () => sim.step(), dispose: () => void released.push(name) };
        },
      },
    });
    loop.handle({ type: 'load', requestId: 1, sceneText: DEFAULT });
    host.advance(200);
    loop.handle({ type: 'reset', requestId: 2 });
    expect(built).toEqual(['sim1', 'sim2']);
    expect(released).toEqual(['sim1']);
    const running = loop.simulation;
    failNext = true;
    loop.handle({ type: 'load', requestId: 3, sceneText: DEFAULT });
    expect(host.of('loaded').at(-1)).toEqual({
      type: 'loaded',
      requestId: 3,
      ok: false,
      problems: [{ path: '$', message: 'the simulation could not start: no shard worker' }],
    });
    expect(loop.simulation).toBe(running);
    expect(released).toEqual(['sim1']);
    host.advance(200);
    expect(simTime(loop)).toBeGreaterThan(0.1);
    expect(loop.halted).toBe(false);
  });
});
