/**
 * Browser tests: build dist/ (or reuse a fresh one), serve it with `vite preview` on a free port of
 * 127.0.0.1, and hand the URL to the tests (`inject('baseUrl')`).
 */
import type { TestProject } from 'vitest/node';
import { ensureBuild, serveDist } from './dist.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    /** `http://127.0.0.1:<port>/`, serving dist/. */
    baseUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  ensureBuild((line) => console.log(`[e2e] ${line}`));
  const served = await serveDist();
  console.log(`[e2e] serving dist/ at ${served.url}`);
  project.provide('baseUrl', served.url);
  return () => served.close();
}
