/**
 * Headless Debian Chromium for the browser tests (WebGL2 on SwiftShader): one browser for the whole
 * run (globalSetup.ts starts it), a fresh context (its own cookies, storage and cache) per test file,
 * screenshots under test-output/e2e/, and small page helpers.
 *
 * Functions passed to `page.evaluate` run in the page: they must not use anything from this module
 * (they are serialised), hence the local `Window & { quadsim?: Simulator }` casts inside them.
 */
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Frame, type Locator, type Page } from 'playwright-core';
import { afterAll, beforeAll, inject } from 'vitest';
import type { Simulator } from '../../src/app/api.ts';
import type { ViewInspection } from '../../src/view/types.ts';
import { CHROMIUM, CHROMIUM_ARGS } from './chromium.ts';
import { ROOT } from './dist.ts';

export { CHROMIUM, CHROMIUM_ARGS } from './chromium.ts';

export type QuadsimWindow = Window & { quadsim?: Simulator };

export const SHOTS = join(ROOT, 'test-output/e2e');

export interface Browser {
  readonly context: BrowserContext;
  /** A new page; its console errors and uncaught exceptions are collected in `problems`. */
  newPage(): Promise<Page>;
  /** Console errors and page errors seen so far (for failure messages). */
  readonly problems: string[];
  close(): Promise<void>;
}

/** The browser's context: a new one in the run's shared browser, or a browser of its own. */
async function openContext(): Promise<{ context: BrowserContext; close: () => Promise<void> }> {
  const viewport = { width: 1280, height: 800 };
  const shared = inject('chromiumWsEndpoint') as string | undefined;
  if (shared !== undefined) {
    const browser = await chromium.connect(shared);
    const context = await browser.newContext({ viewport });
    return {
      context,
      close: async () => {
        await context.close();
        await browser.close(); // disconnects; the run's browser stays up for the next file
      },
    };
  }
  const profile = mkdtempSync(join(tmpdir(), 'quadsim-e2e-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport,
  });
  return {
    context,
    close: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * A fresh browser context for a test file: in the run's shared Chromium (launching Chromium for each
 * file cost seconds of the two cores, and the GPU process keeps its compiled shaders between files),
 * or in a Chromium of its own when the run has none.
 */
export async function launch(): Promise<Browser> {
  const { context, close } = await openContext();
  const problems: string[] = [];
  const watch = (page: Page): void => {
    page.on('console', (message) => {
      // Failed requests are reported with their URL below.
      if (message.type() === 'error' && !message.text().startsWith('Failed to load resource')) {
        problems.push(`console: ${message.text()}`);
      }
    });
    page.on('response', (response) => {
      if (response.status() >= 400) problems.push(`HTTP ${String(response.status())}: ${response.url()}`);
    });
    page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  };
  context.on('page', watch);
  return {
    context,
    problems,
    newPage: () => context.newPage(),
    close,
  };
}

/** Saves a full-page screenshot as test-output/e2e/<name>.png. */
export async function shot(page: Page, name: string): Promise<void> {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: join(SHOTS, `${name}.png`) });
}

/** The simulator's 3D canvas. */
export function viewCanvas(page: Page | Frame): Locator {
  return page.locator('canvas.quadsim-canvas').first();
}

/** Waits until `window.quadsim` has a scene and has drawn frames. */
export async function waitForSimulator(page: Page | Frame, timeoutMs = 60_000): Promise<void> {
  await page.waitForFunction(
    () => {
      const sim = (window as QuadsimWindow).quadsim;
      return sim !== undefined && sim.getState().scene !== undefined && sim.view.frameCount > 0;
    },
    undefined,
    { timeout: timeoutMs, polling: 100 },
  );
}

export async function frameCount(page: Page | Frame): Promise<number> {
  return page.evaluate(() => (window as QuadsimWindow).quadsim?.view.frameCount ?? -1);
}

/** Waits until the view has drawn `frames` more frames (cameras ease to their poses). */
export async function waitFrames(page: Page | Frame, frames: number, timeoutMs = 60_000): Promise<void> {
  const f0 = await frameCount(page);
  await pollUntil(
    () => frameCount(page),
    (f) => f >= f0 + frames,
    timeoutMs,
  );
}

/** What the view shows (`view.inspect()`: drone sizes, labels, compass, wind indicator, …). */
export async function inspectView(page: Page | Frame): Promise<ViewInspection | undefined> {
  return page.evaluate(() => (window as QuadsimWindow).quadsim?.view.inspect());
}

/** The view's camera mode (`auto`, `orbit`, `follow`, `map`, `onboard`). */
export async function cameraKind(page: Page | Frame): Promise<string | undefined> {
  return page.evaluate(() => (window as QuadsimWindow).quadsim?.view.cameraMode.kind);
}

/** Sends a command through the embedding API (`window.quadsim.command`); its reply. */
export async function command(page: Page | Frame, text: string): Promise<string | undefined> {
  return page.evaluate((c) => (window as QuadsimWindow).quadsim?.command(c), text);
}

/**
 * Loads a scene through the embedding API: a page-relative URL (`scenes/….json`, fetched by the
 * page) or a scene object; whether it was accepted.
 */
export async function loadScene(page: Page | Frame, scene: string | object): Promise<boolean | undefined> {
  return page.evaluate(async (s) => {
    const text = typeof s === 'string' ? await (await fetch(s)).text() : JSON.stringify(s);
    return (await (window as QuadsimWindow).quadsim?.loadScene(text))?.ok;
  }, scene);
}

/** Simulated time, s. */
export async function simTime(page: Page | Frame): Promise<number> {
  return page.evaluate(() => (window as QuadsimWindow).quadsim?.getState().timeS ?? -1);
}

/** The first drone's altitude (world z), m. */
export async function altitude(page: Page | Frame, drone = 0): Promise<number> {
  return page.evaluate(
    (i) => (window as QuadsimWindow).quadsim?.getState().drones[i]?.position[2] ?? Number.NaN,
    drone,
  );
}

/** Polls `read` until `accept` holds or the time runs out; returns the last value. */
export async function pollUntil<T>(
  read: () => Promise<T>,
  accept: (value: T) => boolean,
  timeoutMs: number,
  intervalMs = 100,
): Promise<T> {
  const deadline = Date.now() + timeoutMs;
  let value = await read();
  while (!accept(value) && Date.now() < deadline) {
    await new Promise((r) => setTimeout(r, intervalMs));
    value = await read();
  }
  return value;
}

export interface PixelStats {
  readonly width: number;
  readonly height: number;
  /** Standard deviation of the luminance, 0–255. */
  readonly lumaStdDev: number;
  /** Distinct colours (quantised to 4 bits per channel). */
  readonly colours: number;
}

/**
 * Pixel statistics of what is on screen inside `target` (or the page region `clip`, CSS px) (a
 * screenshot, so the WebGL drawing buffer need not be preserved), decoded by the browser itself.
 */
export async function pixelStats(
  page: Page,
  target: Locator,
  clip?: { x: number; y: number; width: number; height: number },
): Promise<PixelStats> {
  const png = clip === undefined ? await target.screenshot() : await page.screenshot({ clip });
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const g = canvas.getContext('2d');
    if (g === null) throw new Error('no 2d context');
    g.drawImage(image, 0, 0);
    const data = g.getImageData(0, 0, canvas.width, canvas.height).data;
    let sum = 0;
    let sumSq = 0;
    const colours = new Set<number>();
    const n = data.length / 4;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i] ?? 0;
      const gr = data[i + 1] ?? 0;
      const b = data[i + 2] ?? 0;
      const y = 0.2126 * r + 0.7152 * gr + 0.0722 * b;
      sum += y;
      sumSq += y * y;
      colours.add(((r >> 4) << 8) | ((gr >> 4) << 4) | (b >> 4));
    }
    const mean = sum / n;
    return {
      width: canvas.width,
      height: canvas.height,
      lumaStdDev: Math.sqrt(Math.max(0, sumSq / n - mean * mean)),
      colours: colours.size,
    };
  }, png.toString('base64'));
}

/** Types a line into the console and presses Enter. */
/**
 * The mean colour (r, g, b, 0–255) of each cell of a `cols` × `rows` grid over a screenshot of
 * `target` (or of the page's `clip`), row by row: a coarse picture to compare two frames by.
 */
export async function colourGrid(
  page: Page,
  target: Locator,
  clip?: { x: number; y: number; width: number; height: number },
  cols = 16,
  rows = 12,
): Promise<number[][]> {
  const png = clip === undefined ? await target.screenshot() : await page.screenshot({ clip });
  return page.evaluate(
    async ({ base64, cols, rows }) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = cols;
      canvas.height = rows;
      const g = canvas.getContext('2d');
      if (g === null) throw new Error('no 2d context');
      g.imageSmoothingQuality = 'high';
      g.drawImage(image, 0, 0, cols, rows);
      const data = g.getImageData(0, 0, cols, rows).data;
      const out: number[][] = [];
      for (let i = 0; i < data.length; i += 4) out.push([data[i] ?? 0, data[i + 1] ?? 0, data[i + 2] ?? 0]);
      return out;
    },
    { base64: png.toString('base64'), cols, rows },
  );
}

/** The fraction of cells of two colour grids whose colours differ by more than `threshold` in a channel. */
export function gridChange(a: readonly number[][], b: readonly number[][], threshold = 24): number {
  let changed = 0;
  a.forEach((ca, i) => {
    const cb = b[i] ?? [];
    if (ca.some((v, k) => Math.abs(v - (cb[k] ?? 0)) > threshold)) changed++;
  });
  return a.length === 0 ? 0 : changed / a.length;
}

export async function typeCommand(page: Page, text: string): Promise<void> {
  const input = page.locator('.qs-console input');
  await input.fill(text);
  await input.press('Enter');
}

/** The reply text shown in the console for the last entry of `command`, once answered (not `…`). */
export async function consoleReply(page: Page, command: string, timeoutMs = 60_000): Promise<string> {
  const reply = page.locator(`.qs-log [data-command="${command}"]`).last().locator('.reply');
  await reply.waitFor({ timeout: timeoutMs });
  const read = async (): Promise<string> => ((await reply.textContent()) ?? '').trim();
  return pollUntil(read, (text) => text !== '' && !text.endsWith('…'), timeoutMs);
}

/** Options of {@link useSimulatorPage}. */
export interface SimulatorPageOptions {
  /**
   * JavaScript run in the page before its scripts (Playwright's init script), e.g. to stand in for a
   * device. Source text, not a function: the test runner's transform may add helpers a function's
   * text would then call in the page, where they do not exist.
   */
  readonly init?: string;
  /** The viewport, CSS px (default 1280 × 800). */
  readonly viewport?: { readonly width: number; readonly height: number };
}

/**
 * Opens the simulator page in a fresh Chromium for the test file that calls it (its own beforeAll and
 * afterAll: browser problems are printed, the browser closed); the returned function gives the page.
 */
export function useSimulatorPage(options: SimulatorPageOptions = {}): () => Page {
  let browser: Browser | undefined;
  let page: Page | undefined;
  beforeAll(async () => {
    browser = await launch();
    page = await browser.newPage();
    if (options.viewport !== undefined) await page.setViewportSize(options.viewport);
    if (options.init !== undefined) await page.addInitScript({ content: options.init });
    await page.goto(inject('baseUrl'));
    await waitForSimulator(page);
  });
  afterAll(async () => {
    if (browser !== undefined && browser.problems.length > 0) console.log(browser.problems.join('\n'));
    await browser?.close();
  });
  return () => {
    if (page === undefined) throw new Error('the simulator page is not open yet');
    return page;
  };
}
