/**
 * Auto-framing with many drones (issue 4; paper §4.6): with the five-drone V formation flying, every
 * drone's projected position lies inside the canvas.
 */
import type { Page } from 'playwright-core';
import { beforeAll, expect, it } from 'vitest';
import { frameCount, pollUntil, shot, useSimulatorPage, viewCanvas, type QuadsimWindow } from './browser.ts';

const openPage = useSimulatorPage();
let page: Page;
beforeAll(() => {
  page = openPage();
});

interface Projection {
  readonly id: string;
  readonly z: number;
  readonly px: { readonly x: number; readonly y: number } | undefined;
}

/** Each drone's projected position and the canvas size in CSS px. */
const project = (p: Page): Promise<{ width: number; height: number; drones: Projection[] }> =>
  p.evaluate(() => {
    const sim = (window as QuadsimWindow).quadsim;
    const canvas = document.querySelector('canvas.quadsim-canvas');
    if (sim === undefined || !(canvas instanceof HTMLCanvasElement))
      return { width: 0, height: 0, drones: [] };
    return {
      width: canvas.clientWidth,
      height: canvas.clientHeight,
      drones: sim.getState().drones.map((d) => ({
        id: d.id,
        z: d.position[2],
        px: sim.view.project(d.position[0], d.position[1], d.position[2]),
      })),
    };
  });

const inside = (r: { width: number; height: number; drones: Projection[] }): boolean =>
  r.drones.length > 0 &&
  r.drones.every(
    (d) => d.px !== undefined && d.px.x >= 0 && d.px.x <= r.width && d.px.y >= 0 && d.px.y <= r.height,
  );

it('scenes/formation.json: after `f1: takeoff` every drone projects inside the canvas', async () => {
  const text = await page.evaluate(async () => (await fetch('scenes/formation.json')).text());
  const loaded = await page.evaluate(async (t) => {
    const result = await (window as QuadsimWindow).quadsim?.loadScene(t);
    return result?.ok === true ? result.scene.drones.map((d) => d.id) : result;
  }, text);
  expect(loaded).toEqual(['alpha', 'bravo', 'charlie', 'delta', 'echo']);

  const reply = await page.evaluate(() => (window as QuadsimWindow).quadsim?.command('f1: takeoff'));
  expect(reply).toBe('ok');
  const flying = await pollUntil(
    () => project(page),
    (r) => r.drones.length === 5 && r.drones.every((d) => d.z > 0.5),
    15_000,
  );
  expect(flying.drones.map((d) => d.id)).toEqual(['alpha', 'bravo', 'charlie', 'delta', 'echo']);

  // The camera moves to its framing smoothly: give it time to settle, then every drone must be inside.
  const f0 = await frameCount(page);
  await pollUntil(
    () => frameCount(page),
    (f) => f >= f0 + 30,
    30_000,
  );
  const framed = await pollUntil(() => project(page), inside, 30_000);
  await shot(page, 'formation-framed');
  expect(framed.width).toBeGreaterThan(100);
  for (const d of framed.drones) {
    expect(d.px, d.id).toBeDefined();
    expect(d.px?.x ?? -1, `${d.id} x`).toBeGreaterThanOrEqual(0);
    expect(d.px?.x ?? -1, `${d.id} x`).toBeLessThanOrEqual(framed.width);
    expect(d.px?.y ?? -1, `${d.id} y`).toBeGreaterThanOrEqual(0);
    expect(d.px?.y ?? -1, `${d.id} y`).toBeLessThanOrEqual(framed.height);
  }
  expect(await viewCanvas(page).isVisible()).toBe(true);
});
