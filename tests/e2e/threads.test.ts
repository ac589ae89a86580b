/**
 * The page's simulation on several threads (src/worker/shardPool.ts): served with the cross-origin
 * isolation headers (`vite preview`, vite.config.ts), `?threads=2` runs a scene of 12 drones on the
 * simulation worker and one shard worker and says so in the console; the same page without the headers
 * (they are taken off its document here) is not isolated and runs one worker, as before, and says why.
 * After the same commands and the same 40 control periods (a worker that integrated one drone too few
 * was caught here), both pages hold the same drone states to
 * the last bit (each number as JSON, which writes the shortest text that reads back to the same double).
 */
import type { ConsoleMessage, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { onGrid, withDrones } from '../support/scenes.ts';
import { launch, pollUntil, waitForSimulator, type Browser, type QuadsimWindow } from './browser.ts';

const PERIODS = 40;

let browser: Browser | undefined;
const base = new URL(inject('baseUrl'));

beforeAll(async () => {
  browser = await launch();
});

afterAll(async () => {
  if (browser !== undefined && browser.problems.length > 0) console.log(browser.problems.join('\n'));
  await browser?.close();
});

/** turbulence.json with 12 drones on a 3 m grid (the wind differs per drone: the states differ). */
function gridScene(): object {
  return withDrones('turbulence', 12, onGrid(4, 3, 0));
}

interface Flown {
  readonly isolated: boolean;
  readonly log: readonly string[];
  readonly states: string;
  readonly timeS: number;
}

/** Opens the page (its document's isolation headers removed unless `isolated`), flies the scene paused. */
async function fly(isolated: boolean): Promise<Flown> {
  if (browser === undefined) throw new Error('no browser');
  const page: Page = await browser.newPage();
  const log: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.text().startsWith('quadsim:')) log.push(m.text());
  });
  const url = new URL('index.html?threads=2&speed=0', base).href;
  if (!isolated)
    await page.route(url, async (route) => {
      const response = await route.fetch();
      const headers = { ...response.headers() };
      delete headers['cross-origin-opener-policy'];
      delete headers['cross-origin-embedder-policy'];
      await route.fulfill({ response, headers });
    });
  await page.goto(url);
  await waitForSimulator(page);
  const pageIsolated = await page.evaluate(() => crossOriginIsolated);
  const ok = await page.evaluate(async (scene) => {
    const sim = (window as QuadsimWindow).quadsim;
    if (sim === undefined) return false;
    sim.setSpeed(0);
    return (await sim.loadScene(scene)).ok;
  }, gridScene());
  expect(ok).toBe(true);
  await page.evaluate((periods) => {
    const sim = (window as QuadsimWindow).quadsim;
    void sim?.command('all: takeoff');
    void sim?.command('d3: forward 100');
    for (let i = 0; i < periods; i++) sim?.step();
  }, PERIODS);
  const timeS = await pollUntil(
    () => page.evaluate(() => (window as QuadsimWindow).quadsim?.getState().timeS ?? -1),
    (t) => t >= PERIODS * 0.02 - 1e-9,
    60_000,
  );
  const states = await page.evaluate(() =>
    JSON.stringify((window as QuadsimWindow).quadsim?.getState().drones),
  );
  await page.close();
  return { isolated: pageIsolated, log, states, timeS };
}

describe('the page on several threads', () => {
  it('a scene to shard given at load (?scene=) runs sharded: it waits for the shard workers to start', async () => {
    if (browser === undefined) throw new Error('no browser');
    const page: Page = await browser.newPage();
    const log: string[] = [];
    page.on('console', (m: ConsoleMessage) => {
      if (m.text().startsWith('quadsim:')) log.push(m.text());
    });
    // The scene's file comes at once, while the shard workers are still loading: the simulation worker
    // runs the default scene meanwhile and holds this one (src/worker/heldMessages.ts) until they have.
    await page.route('**/grid-at-start.json', (route) =>
      route.fulfill({ contentType: 'application/json', body: JSON.stringify(gridScene()) }),
    );
    await page.goto(new URL('index.html?threads=2&scene=grid-at-start.json', base).href);
    await waitForSimulator(page);
    const drones = await pollUntil(
      () => page.evaluate(() => (window as QuadsimWindow).quadsim?.getState().drones.length ?? 0),
      (n) => n === 12,
      30_000,
    );
    await page.close();
    expect(drones).toBe(12);
    const started = log.indexOf(
      'quadsim: simulation on up to 2 threads (1 shard workers) for scenes of 2 drones or more',
    );
    const sharded = log.findIndex((l) => /\(12 drones\) on 2 threads$/.test(l));
    expect(started).toBeGreaterThanOrEqual(0);
    expect(sharded).toBeGreaterThan(started);
  });

  it('runs on 2 threads when isolated, on one worker when not, to the same bits', async () => {
    const threaded = await fly(true);
    const single = await fly(false);
    expect(threaded.isolated).toBe(true);
    expect(single.isolated).toBe(false);
    expect(threaded.log).toContain(
      'quadsim: simulation on up to 2 threads (1 shard workers) for scenes of 2 drones or more',
    );
    expect(threaded.log.some((l) => /\(12 drones\) on 2 threads$/.test(l))).toBe(true);
    expect(single.log).toEqual([
      'quadsim: one simulation worker (the page is not cross-origin isolated (COOP and COEP headers: docs/browser.md, Threads))',
    ]);
    expect(threaded.timeS).toBeCloseTo(PERIODS * 0.02, 9);
    expect(single.timeS).toBe(threaded.timeS);
    // They flew: every drone left the ground. Drone by drone, so a failure names the ones that differ.
    const drones = JSON.parse(threaded.states) as { position: number[] }[];
    expect(drones).toHaveLength(12);
    for (const d of drones) expect(d.position[2]).toBeGreaterThan(0.05);
    const each = (states: string): string[] =>
      (JSON.parse(states) as unknown[]).map((d) => JSON.stringify(d));
    expect(each(threaded.states)).toEqual(each(single.states));
  });
});
