/**
 * Flying by hand and reading the flight (issue 12): the console is focused at load with a welcome line
 * whose examples run when clicked; help opens as a searchable panel at its top; the keyboard flies the
 * selected drone (W forward along its heading, release holds), the Take off / Land buttons work; and
 * small hosts get the compact layout: embed.html's 360 px iframe and a 390×844 phone keep the view and
 * the console on screen.
 */
import type { BrowserContext, Page } from 'playwright-core';
import { beforeAll, describe, expect, inject, it } from 'vitest';
import {
  altitude,
  consoleReply,
  pollUntil,
  shot,
  simTime,
  useSimulatorPage,
  viewCanvas,
  waitForSimulator,
  type QuadsimWindow,
} from './browser.ts';

const openPage = useSimulatorPage();
let page: Page;
beforeAll(async () => {
  page = openPage();
  await page.setViewportSize({ width: 1400, height: 900 });
});

const position = (p: Page): Promise<[number, number, number]> =>
  p.evaluate(() => {
    const d = (window as QuadsimWindow).quadsim?.getState().drones[0];
    return d === undefined
      ? [Number.NaN, Number.NaN, Number.NaN]
      : [d.position[0], d.position[1], d.position[2]];
  });
/** The first drone's command target: `sticks` while rc flies it, then the point a hold keeps. */
const holdTarget = (p: Page): Promise<{ mode: string; positionM: [number, number, number] } | undefined> =>
  p.evaluate(() => {
    const t = (window as QuadsimWindow).quadsim?.getState().drones[0]?.target;
    return t === undefined
      ? undefined
      : { mode: t.mode, positionM: [t.positionM[0], t.positionM[1], t.positionM[2]] };
  });
const wait = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));

describe('the page', () => {
  it('the console is focused at load; the welcome line offers three examples that run when clicked', async () => {
    expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe('command');
    const examples = page.locator('.qs-welcome .qs-example');
    expect(await examples.allTextContents()).toEqual(['takeoff', 'up 100', 'cw 90']);
    await examples.first().click();
    expect(await consoleReply(page, 'takeoff')).toBe('ok');
    // A title, and a link to the page's documentation.
    expect(await page.locator('.qs-title').innerText()).toContain('quadsim');
    expect(await page.locator('.qs-title a.qs-docs').getAttribute('href')).toMatch(/docs\/page\.md$/);
  });

  it('help opens a wrapped, searchable panel at its top', async () => {
    const input = page.getByRole('textbox', { name: 'command' });
    await input.fill('help');
    await input.press('Enter');
    const panel = page.getByRole('dialog', { name: 'command help' });
    await panel.waitFor({ state: 'visible' });
    expect(await panel.locator('.qs-help-scroll').evaluate((e) => e.scrollTop)).toBe(0);
    const all = await panel.locator('tbody tr').count();
    expect(all).toBeGreaterThan(20);
    // Every row fits the panel's width (wrapped, not clipped).
    const overflow = await panel.locator('.qs-help-scroll').evaluate((e) => e.scrollWidth - e.clientWidth);
    expect(overflow).toBeLessThanOrEqual(1);
    await panel.getByRole('searchbox').fill('wind');
    const some = await panel.locator('tbody tr').count();
    expect(some).toBeGreaterThan(0);
    expect(some).toBeLessThan(all);
    await shot(page, 'help-panel');
    await page.keyboard.press('Escape');
    expect(await panel.isVisible()).toBe(false);
  });

  it('the plots (a lazy chunk) load after the first frame: four charts at least 160 px tall with a value', async () => {
    const charts = page.locator('.qs-plots canvas');
    await pollUntil(
      () => charts.count(),
      (n) => n >= 4,
      20_000,
    );
    const heights = await charts.evaluateAll((cs) => cs.map((c) => c.getBoundingClientRect().height));
    expect(heights.length).toBe(4);
    for (const h of heights) expect(h).toBeGreaterThanOrEqual(160);
    // The altitude legend shows the latest value (not "–") without hovering.
    const legend = page.locator('.qs-plots .u-legend').first();
    await pollUntil(
      () => legend.innerText(),
      (t) => / m\b/.test(t),
      10_000,
    );
    expect(await legend.innerText()).toMatch(/\d+\.\d{2} m/);
    // uPlot's stylesheet came with the charts' chunk, once, before the page's (whose rules win), and applies.
    const chartStyles = await page.evaluate(() => {
      const uplot = document.querySelectorAll('style#quadsim-uplot-styles');
      const own = document.getElementById('quadsim-styles');
      const over = document.querySelector('.qs-plots .u-over');
      return {
        count: uplot.length,
        before: own !== null && uplot[0] !== undefined && (uplot[0].compareDocumentPosition(own) & 4) !== 0,
        overPosition: over === null ? '' : getComputedStyle(over).position,
      };
    });
    expect(chartStyles).toEqual({ count: 1, before: true, overPosition: 'absolute' });
    // All four fit beside the view on this 1400×900 page, none cut off; rotor speeds in rpm, as the HUD.
    const view = await viewCanvas(page).boundingBox();
    const side = await page.locator('.qs-side').boundingBox();
    if (view === null || side === null) throw new Error('no view or side panel');
    const boxes = await charts.evaluateAll((cs) =>
      cs.map((c) => {
        const r = c.getBoundingClientRect();
        return { left: r.left, top: r.top, bottom: r.bottom };
      }),
    );
    for (const b of boxes) {
      expect(b.left).toBeGreaterThanOrEqual(view.x + view.width);
      expect(b.top).toBeGreaterThanOrEqual(side.y);
      expect(b.bottom).toBeLessThanOrEqual(Math.min(side.y + side.height, 900) + 0.5);
    }
    expect(await page.locator('.qs-plots .u-legend').last().innerText()).toMatch(/\d+ rpm/);
    await page.getByRole('tab', { name: 'HUD' }).click();
    expect(await page.locator('.qs-hud').innerText()).toMatch(/rpm/);
    await page.getByRole('tab', { name: 'Plots' }).click();
    await shot(page, 'plots-beside-view');
  });

  it('keyboard: W flies the drone forward along its heading (east), releasing holds it', async () => {
    expect(
      await pollUntil(
        () => altitude(page),
        (z) => z > 0.6,
        15_000,
      ),
    ).toBeGreaterThan(0.6);
    await page.waitForTimeout(1500); // the take-off settles
    // A click on the view focuses it (and keeps the camera in auto-frame).
    const box = await viewCanvas(page).boundingBox();
    if (box === null) throw new Error('no canvas');
    await page.mouse.click(box.x + 20, box.y + box.height - 120);
    expect(await page.evaluate(() => document.activeElement?.classList.contains('qs-view-wrap'))).toBe(true);
    const start = await position(page);
    await page.keyboard.down('KeyW');
    await wait(1500);
    expect(await holdTarget(page)).toMatchObject({ mode: 'sticks' });
    const released = await position(page);
    await page.keyboard.up('KeyW');
    // Yaw 0 faces east (+x): forward is +x; y barely moves.
    expect(released[0] - start[0]).toBeGreaterThan(0.3);
    expect(Math.abs(released[1] - start[1])).toBeLessThan(0.15);
    // Released: `rc 0 0 0 0` holds where the drone is when the worker takes it (the state's target).
    const hold = await pollUntil(
      () => holdTarget(page),
      (t) => t?.mode === 'position',
      30_000,
    );
    const target = hold?.positionM ?? [Number.NaN, Number.NaN, Number.NaN];
    expect(target[0] - released[0]).toBeGreaterThanOrEqual(-0.01);
    // At the airframe's default speed it brakes well past that point and comes back on Table 4's slow
    // position loop (P 0.28 /s, a time constant of 3.6 s): within 10 cm of it in under a minute of
    // simulated time, run at 4× so the test is short (a loaded machine runs the page slower than real time).
    const offBy = (p: readonly number[]): number =>
      Math.hypot((p[0] ?? NaN) - target[0], (p[1] ?? NaN) - target[1]);
    const releasedAtS = await simTime(page);
    await page.evaluate(() => (window as QuadsimWindow).quadsim?.setSpeed(4));
    const arrived = await pollUntil(
      async () => ({ off: offBy(await position(page)), t: await simTime(page) }),
      (s) => s.off < 0.1 || s.t > releasedAtS + 60,
      120_000,
    );
    // Then 5 s more for the approach to settle.
    await pollUntil(
      () => simTime(page),
      (t) => t > arrived.t + 5,
      30_000,
    );
    const settled = await position(page);
    const settledAtS = await simTime(page);
    await pollUntil(
      () => simTime(page),
      (t) => t > settledAtS + 1.5,
      30_000,
    );
    const later = await position(page);
    await page.evaluate(() => (window as QuadsimWindow).quadsim?.setSpeed(1));
    console.info(
      `keyboard hold: moved ${(released[0] - start[0]).toFixed(3)} m, hold point ${(target[0] - released[0]).toFixed(3)} m past the key-up read, within 10 cm of it after ${(arrived.t - releasedAtS).toFixed(1)} s, off ${offBy(settled).toFixed(3)} → ${offBy(later).toFixed(3)} m`,
    );
    // The hold point is unchanged all along (centred sticks keep their target).
    expect((await holdTarget(page))?.positionM).toEqual(target);
    expect(offBy(settled)).toBeLessThan(0.1);
    // Still there 1.5 s later: held (within 10 cm), not drifting (under 5 cm in 1.5 s).
    expect(offBy(later)).toBeLessThan(0.1);
    expect(Math.hypot(later[0] - settled[0], later[1] - settled[1])).toBeLessThan(0.05);
    expect(later[0] - start[0]).toBeGreaterThan(0.3);
    expect(await page.evaluate(() => (window as QuadsimWindow).quadsim?.view.cameraMode.kind)).toBe('auto');
    await shot(page, 'keyboard-forward');
  });

  it('the Land and Take off buttons fly the selected drone, whose id is shown', async () => {
    expect(await page.getByRole('combobox', { name: 'drone flown' }).inputValue()).toBe('alpha');
    await page.getByRole('button', { name: 'Land' }).click();
    expect(
      await pollUntil(
        () => altitude(page),
        (z) => z < 0.05,
        20_000,
      ),
    ).toBeLessThan(0.05);
    await page.getByRole('button', { name: 'Take off' }).click();
    expect(
      await pollUntil(
        () => altitude(page),
        (z) => z > 0.6,
        20_000,
      ),
    ).toBeGreaterThan(0.6);
    // Stop: hover where it is; the console shows each button's command, marked flight.
    await page.getByRole('button', { name: 'Stop' }).click();
    const stop = page.locator('.qs-log [data-command="stop"][data-source="flight"]').last();
    await stop.waitFor({ timeout: 10_000 });
    expect(await consoleReply(page, 'stop')).toBe('ok');
    for (const c of ['land', 'takeoff'])
      expect(await page.locator(`.qs-log [data-command="${c}"][data-source="flight"]`).count()).toBe(1);
    await shot(page, 'flight-buttons');
  });
});

describe('small hosts', () => {
  // Their own pages in the same context: the main page, done with, would go on rendering beside them.
  let host: BrowserContext;
  beforeAll(async () => {
    host = page.context();
    await page.close();
  });

  it("embed.html's 360 px iframe shows the view and the console (compact layout)", async () => {
    const embed = await host.newPage();
    await embed.setViewportSize({ width: 1400, height: 900 });
    await embed.goto(new URL('embed.html', inject('baseUrl')).href);
    const frame = embed.frameLocator('#frame-host');
    const handle = await embed.locator('#frame-host').elementHandle();
    const inner = await handle?.contentFrame();
    if (inner === null || inner === undefined) throw new Error('no iframe');
    await waitForSimulator(inner);
    const frameBox = await embed.locator('#frame-host').boundingBox();
    const input = await frame.getByRole('textbox', { name: 'command' }).boundingBox();
    const canvas = await frame.locator('canvas.quadsim-canvas').boundingBox();
    if (frameBox === null || input === null || canvas === null) throw new Error('missing boxes');
    expect(frameBox.height).toBeCloseTo(360, -1);
    expect(input.y + input.height).toBeLessThanOrEqual(frameBox.y + frameBox.height + 1);
    expect(canvas.height).toBeGreaterThan(120);
    expect(
      await inner.evaluate(() =>
        document.querySelector('.quadsim.qs-page')?.classList.contains('qs-compact'),
      ),
    ).toBe(true);
    await shot(embed, 'embed-compact');
    await embed.close();
  });

  it('a 390×844 touch phone shows the view first with the touch joystick, the console on the first screen', async () => {
    const browser = host.browser();
    if (browser === null) throw new Error('no browser');
    const context = await browser.newContext({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const phone = await context.newPage();
    await phone.goto(inject('baseUrl'));
    await waitForSimulator(phone);
    const canvas = await viewCanvas(phone).boundingBox();
    const input = await phone.getByRole('textbox', { name: 'command' }).boundingBox();
    if (canvas === null || input === null) throw new Error('missing boxes');
    expect(canvas.y).toBeLessThan(120);
    expect(canvas.height).toBeGreaterThan(250);
    expect(input.y + input.height).toBeLessThanOrEqual(844);
    // The joystick's two pads lie over the view, inside it.
    const pads = [
      await phone.getByRole('slider', { name: 'throttle and yaw' }).boundingBox(),
      await phone.getByRole('slider', { name: 'pitch and roll' }).boundingBox(),
    ];
    for (const pad of pads) {
      if (pad === null) throw new Error('no joystick pad');
      expect(pad.width).toBeGreaterThan(60);
      expect(pad.x).toBeGreaterThanOrEqual(canvas.x);
      expect(pad.x + pad.width).toBeLessThanOrEqual(canvas.x + canvas.width + 1);
      expect(pad.y + pad.height).toBeLessThanOrEqual(canvas.y + canvas.height + 1);
    }
    // Pushing the left pad up sends a climbing `rc`, marked as the flight controls'; lifting centres it.
    const left = pads[0];
    if (left === null || left === undefined) throw new Error('no left pad');
    await phone.mouse.move(left.x + left.width / 2, left.y + left.height / 2);
    await phone.mouse.down();
    await phone.mouse.move(left.x + left.width / 2, left.y + 2, { steps: 4 });
    const climb = phone.locator('.qs-log [data-source="flight"][data-command^="rc 0 0 100"]');
    await climb.first().waitFor({ timeout: 10_000 });
    await shot(phone, 'phone');
    await phone.mouse.up();
    await phone
      .locator('.qs-log [data-source="flight"][data-command="rc 0 0 0 0"]')
      .first()
      .waitFor({ timeout: 10_000 });
    await context.close();
  });
});
