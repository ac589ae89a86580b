/**
 * Browser tests: build dist/ (or reuse a fresh one), serve it with `vite preview` on a free port of
 * 127.0.0.1, start the run's one headless Chromium, and hand both to the tests
 * (`inject('baseUrl')`, `inject('chromiumWsEndpoint')`: each file opens its own context in it).
 */
import { chromium } from 'playwright-core';
import type { TestProject } from 'vitest/node';
import { CHROMIUM, CHROMIUM_ARGS } from './chromium.ts';
import { ensureBuild, serveDist } from './dist.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    /** `http://127.0.0.1:<port>/`, serving dist/. */
    baseUrl: string;
    /** The run's Chromium (`chromium.connect`). */
    chromiumWsEndpoint: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  ensureBuild((line) => console.log(`[e2e] ${line}`));
  const served = await serveDist();
  console.log(`[e2e] serving dist/ at ${served.url}`);
  project.provide('baseUrl', served.url);
  let browser: Awaited<ReturnType<typeof chromium.launchServer>>;
  try {
    browser = await chromium.launchServer({
      executablePath: CHROMIUM,
      headless: true,
      args: CHROMIUM_ARGS,
    });
  } catch (e) {
    await served.close(); // else the preview server keeps the run from ending
    throw e;
  }
  project.provide('chromiumWsEndpoint', browser.wsEndpoint());
  return async () => {
    await browser.close();
    await served.close();
  };
}
