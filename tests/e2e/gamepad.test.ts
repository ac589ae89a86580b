/**
 * A gamepad flies the drone (issue 12), in a real browser: Playwright cannot plug one in, so the page
 * gets a standard-mapping pad from an init script (`navigator.getGamepads`, its axes set by the
 * test). Mode 2: the left stick up climbs and right turns clockwise; the right stick up flies forward
 * along the heading; centring the sticks sends `rc 0 0 0 0`, which holds the point the drone was at.
 */
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { altitude, pollUntil, shot, simTime, useSimulatorPage, type QuadsimWindow } from './browser.ts';

type PadWindow = QuadsimWindow & { __padAxes?: number[] };

const openPage = useSimulatorPage({
  viewport: { width: 1400, height: 900 },
  // A standard-mapping pad whose axes the test sets through window.__padAxes.
  init: `
    const axes = [0, 0, 0, 0];
    window.__padAxes = axes;
    const pad = () => ({
      id: 'quadsim test pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard',
      axes: [...axes], buttons: [], timestamp: performance.now(), vibrationActuator: null,
    });
    Object.defineProperty(Navigator.prototype, 'getGamepads', { configurable: true, writable: true, value: () => [pad()] });
  `,
});
let page: Page;
beforeAll(() => {
  page = openPage();
});

/** Sets the pad's axes: left x, left y, right x, right y (−1…1; y down, as the Gamepad API). */
const sticks = (axes: [number, number, number, number]): Promise<void> =>
  page.evaluate((a) => {
    const live = (window as PadWindow).__padAxes;
    if (live !== undefined) live.splice(0, 4, ...a);
  }, axes);

const drone = (): Promise<{
  x: number;
  y: number;
  z: number;
  yawDeg: number;
  yawRateRadPerS: number;
  speedMps: number;
  mode: string;
  target: number[];
}> =>
  page.evaluate(() => {
    const d = (window as QuadsimWindow).quadsim?.getState().drones[0];
    if (d === undefined) throw new Error('no drone');
    return {
      x: d.position[0],
      y: d.position[1],
      z: d.position[2],
      yawDeg: d.attitudeDeg.yaw,
      yawRateRadPerS: d.bodyRatesRadPerS[2],
      speedMps: Math.hypot(...d.velocity),
      mode: d.target.mode,
      target: [...d.target.positionM],
    };
  });

/** Waits `seconds` of simulated time. */
async function simulated(seconds: number): Promise<void> {
  const t0 = await simTime(page);
  await pollUntil(
    () => simTime(page),
    (t) => t > t0 + seconds,
    90_000,
  );
}

const sentRc = (command: string) =>
  page.locator(`.qs-log [data-source="flight"][data-command="${command}"]`).first();

/** Holds `axes` for `seconds` of simulated time once the `rc` they make is sent, then centres them. */
async function push(axes: [number, number, number, number], rc: string, seconds: number): Promise<void> {
  await sticks(axes);
  await sentRc(rc).waitFor({ timeout: 10_000 });
  await simulated(seconds);
  await sticks([0, 0, 0, 0]);
  await pollUntil(drone, (d) => d.mode === 'position', 30_000);
}

describe('gamepad (mode 2)', () => {
  it('left stick up climbs, left stick right turns clockwise', async () => {
    expect(await page.evaluate(() => (window as QuadsimWindow).quadsim?.command('takeoff'))).toBe('ok');
    // The console keeps the focus inside this simulator's UI: the pad flies it.
    const z0 = await altitude(page);
    await push([0, -1, 0, 0], 'rc 0 0 100 0', 1);
    expect((await altitude(page)) - z0).toBeGreaterThan(0.3);
    const before = await drone();
    await push([1, 0, 0, 0], 'rc 0 0 0 100', 0.5);
    const after = await drone();
    // Clockwise seen from above: the heading (counter-clockwise from east) decreases.
    expect(after.yawDeg - before.yawDeg).toBeLessThan(-10);
  });

  it('right stick up flies forward along the heading; centred sticks hold the point it was at', async () => {
    // The turn above overshoots its hold heading and comes back (about 10° here): "the heading" is
    // the one the drone rests at, so start from a hover that has stopped turning and moving.
    const start = await pollUntil(
      drone,
      (d) => Math.abs(d.yawRateRadPerS) < 0.01 && d.speedMps < 0.05,
      60_000,
    );
    expect(Math.abs(start.yawRateRadPerS)).toBeLessThan(0.01);
    await push([0, 0, 0, -1], 'rc 0 100 0 0', 1);
    const released = await drone();
    // Flying forward does not turn it.
    expect(Math.abs(released.yawDeg - start.yawDeg)).toBeLessThan(2);
    const heading = (start.yawDeg * Math.PI) / 180;
    const dx = released.x - start.x;
    const dy = released.y - start.y;
    const along = dx * Math.cos(heading) + dy * Math.sin(heading);
    const across = -dx * Math.sin(heading) + dy * Math.cos(heading);
    expect(along).toBeGreaterThan(0.5);
    expect(Math.abs(across)).toBeLessThan(0.2 * along);
    await sentRc('rc 0 0 0 0').waitFor({ timeout: 10_000 });
    // It brakes past the hold point and comes back on Table 4's slow position loop: run at 4×.
    const target = released.target;
    await page.evaluate(() => (window as QuadsimWindow).quadsim?.setSpeed(4));
    await simulated(20);
    const held = await drone();
    await page.evaluate(() => (window as QuadsimWindow).quadsim?.setSpeed(1));
    console.info(
      `gamepad: forward ${along.toFixed(2)} m (across ${across.toFixed(3)} m, heading ${start.yawDeg.toFixed(1)}° → ${released.yawDeg.toFixed(1)}°), ${Math.hypot(held.x - (target[0] ?? 0), held.y - (target[1] ?? 0)).toFixed(3)} m from the hold point 20 s later`,
    );
    expect(held.target).toEqual(target);
    expect(Math.hypot(held.x - (target[0] ?? 0), held.y - (target[1] ?? 0))).toBeLessThan(0.1);
    await shot(page, 'gamepad-hold');
  });
});
