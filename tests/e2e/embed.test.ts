/**
 * The embedding demo (issue 4, "Embedding"): embed.html drives one simulator through the library API
 * (`createSimulator`) and another, the standalone page in an iframe, over `postMessage`. A host whose
 * origin is not on the iframe's allow-list is refused.
 *
 * Two origins from one server: `http://127.0.0.1:<port>` and `http://localhost:<port>`.
 */
import type { Frame, Page } from 'playwright-core';
import type { Simulator } from '../../src/app/api.ts';
import { afterAll, afterEach, beforeAll, describe, expect, inject, it } from 'vitest';
import { altitude, launch, pollUntil, shot, simTime, waitForSimulator, type Browser } from './browser.ts';

let browser: Browser | undefined;
const base = new URL(inject('baseUrl'));
const otherOrigin = `http://localhost:${base.port}`;

beforeAll(async () => {
  browser = await launch();
});

afterAll(async () => {
  if (browser !== undefined && browser.problems.length > 0) console.log(browser.problems.join('\n'));
  await browser?.close();
});

/** The pages a test opened: closed after it, also when it fails (their simulators would go on
 * rendering on the CPU beside the next test's). */
const opened: Page[] = [];
afterEach(async () => {
  for (const page of opened.splice(0)) await page.close();
});

const directAltitude = (p: Page): Promise<number> =>
  p.evaluate(() => window.quadsimDirect?.getState().drones[0]?.position[2] ?? Number.NaN);

/** The simulator page inside the demo's iframe, once it has a scene and frames. */
async function simulatorFrame(page: Page): Promise<Frame> {
  const handle = await page.waitForSelector('#frame-host');
  const frame = await pollUntil(
    async () => (await handle.contentFrame()) ?? undefined,
    (f) => f !== undefined && f.url().includes('index.html'),
    30_000,
  );
  if (frame === undefined) throw new Error('no iframe');
  await waitForSimulator(frame);
  return frame;
}

const logText = (p: Page): Promise<string> => p.locator('#log').innerText();

describe('embed.html', () => {
  it('drives the direct simulator through createSimulator (#direct-takeoff)', async () => {
    const page = await browserPage();
    await open(page, new URL('embed.html', base).href);
    await page.waitForFunction(
      () => {
        const sim = window.quadsimDirect;
        return sim !== undefined && sim.getState().scene !== undefined && sim.view.frameCount > 0;
      },
      undefined,
      { timeout: 60_000, polling: 100 },
    );
    expect(await directAltitude(page)).toBeLessThan(0.1);
    await page.click('#direct-takeoff');
    const z = await pollUntil(
      () => directAltitude(page),
      (v) => v > 0.6,
      30_000,
    );
    expect(z).toBeGreaterThan(0.6);
    expect(
      await pollUntil(
        () => logText(page),
        (t) => t.includes('takeoff → ok'),
        30_000,
      ),
    ).toContain('takeoff → ok');
    const frames = await page.evaluate(() => window.quadsimDirect?.view.frameCount ?? 0);
    expect(
      await pollUntil(
        () => page.evaluate(() => window.quadsimDirect?.view.frameCount ?? 0),
        (f) => f > frames,
        15_000,
      ),
    ).toBeGreaterThan(frames);
    await shot(page, 'embed-direct-takeoff');
  });

  it('drives the iframe over postMessage (#frame-takeoff), same origin and cross-origin when allowed', async () => {
    // Same origin (the default), then the iframe on the other origin with this host allowed.
    for (const [name, url] of [
      ['same-origin', new URL('embed.html', base).href],
      [
        'cross-origin-allowed',
        `${otherOrigin}/embed.html?frame=${encodeURIComponent(new URL('index.html', base).href)}`,
      ],
    ] as const) {
      const page = await browserPage();
      await open(page, url);
      const frame = await simulatorFrame(page);
      expect(await altitude(frame)).toBeLessThan(0.1);
      await page.click('#frame-takeoff');
      const z = await pollUntil(
        () => altitude(frame),
        (v) => v > 0.6,
        40_000,
      );
      expect(z, name).toBeGreaterThan(0.6);
      expect(
        await pollUntil(
          () => logText(page),
          (t) => t.includes('takeoff → ok'),
          30_000,
        ),
      ).toContain('takeoff → ok');
      // The framed page's console shows the host's command, marked iframe, with its reply.
      const entry = page
        .frameLocator('#frame-host')
        .locator('.qs-log [data-command="takeoff"][data-source="iframe"] .reply');
      expect(
        await pollUntil(
          async () => ((await entry.textContent()) ?? '').trim(),
          (t) => t === 'ok',
          10_000,
        ),
      ).toBe('ok');
      await shot(page, `embed-frame-takeoff-${name}`);
      await page.close();
    }
  });

  it('refuses a host whose origin is not on the allow-list: nothing changes', async () => {
    // The host page on localhost embeds the simulator from 127.0.0.1 and hands it no allow-list.
    const page = await browserPage();
    const warnings: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'warning') warnings.push(m.text());
    });
    const frameUrl = new URL('index.html', base).href;
    await open(page, `${otherOrigin}/embed.html?frame=${encodeURIComponent(frameUrl)}&frameAllow=none`);
    const frame = await simulatorFrame(page);
    const t0 = await simTime(frame);
    await page.click('#frame-takeoff');
    // Let the simulator run a few simulated seconds: a takeoff would be well under way by then.
    await pollUntil(
      () => simTime(frame),
      (t) => t > t0 + 4,
      30_000,
    );
    expect(await altitude(frame)).toBeLessThan(0.05);
    const phase = await frame.evaluate(() => window.quadsim?.getState().drones[0]?.phase);
    expect(phase).toBe('grounded');
    expect(warnings.some((w) => w.includes('refused') && w.includes(otherOrigin))).toBe(true);
    expect(await logText(page)).not.toContain('takeoff → ok');
    await shot(page, 'embed-foreign-origin-refused');
  });
});

describe('the library build (dist/quadsim.js)', () => {
  it('a host page imports createSimulator from quadsim.js and flies a drone with it', async () => {
    const page = await browserPage();
    // A host page of our own on the simulator's origin (the worker must be same-origin); the module
    // and everything it loads come from the server.
    const hostUrl = new URL('__library-host.html', base).href;
    await page.route(hostUrl, (route) =>
      route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><meta charset="utf-8"><title>library host</title>
<div id="sim" style="width:640px;height:400px"></div>
<script type="module">
  import * as lib from './quadsim.js';
  window.libraryExports = Object.keys(lib).sort();
  window.librarySim = lib.createSimulator(document.getElementById('sim'), { ui: false });
</script>`,
      }),
    );
    await open(page, hostUrl);
    await page.waitForFunction(
      () => {
        const sim = (window as Window & { librarySim?: Simulator }).librarySim;
        return sim !== undefined && sim.getState().scene !== undefined && sim.view.frameCount > 0;
      },
      undefined,
      { timeout: 60_000, polling: 100 },
    );
    const exports = await page.evaluate(
      () => (window as Window & { libraryExports?: string[] }).libraryExports,
    );
    expect(exports).toEqual(expect.arrayContaining(['createSimulator', 'connectToSimulator']));
    const reply = await page.evaluate(() =>
      (window as Window & { librarySim?: Simulator }).librarySim?.command('takeoff'),
    );
    expect(reply).toBe('ok');
    const z = await page.evaluate(
      () =>
        (window as Window & { librarySim?: Simulator }).librarySim?.getState().drones[0]?.position[2] ?? 0,
    );
    expect(z).toBeGreaterThan(0.6);
    // The library installs the UI's stylesheet itself (the host page links none): one <style>, in use.
    const styled = await page.evaluate(() => {
      const style = document.getElementById('quadsim-styles');
      const root = document.querySelector('.quadsim');
      return {
        styles: document.querySelectorAll('style#quadsim-styles').length,
        rules: style instanceof HTMLStyleElement ? (style.sheet?.cssRules.length ?? 0) : 0,
        display: root === null ? '' : getComputedStyle(root).display,
      };
    });
    expect(styled.styles).toBe(1);
    expect(styled.rules).toBeGreaterThan(50);
    expect(styled.display).not.toBe('inline');
    await shot(page, 'library-host-takeoff');
  });
});

async function browserPage(): Promise<Page> {
  if (browser === undefined) throw new Error('no browser');
  const page = await browser.newPage();
  opened.push(page);
  return page;
}

/**
 * Opens `url` without waiting for its load event (the simulators' workers and the iframe's page,
 * which take long on a loaded machine): each test then waits for the simulator it drives.
 */
const open = (page: Page, url: string): Promise<unknown> => page.goto(url, { waitUntil: 'domcontentloaded' });
