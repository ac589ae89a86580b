import { fileURLToPath } from 'node:url';
import { configDefaults, defineConfig } from 'vitest/config';

/**
 * The tests that run in this process alone: pure code (the core, the page's logic, the view's maths,
 * the host loop, the docs and the examples) without servers, sockets or child processes. They share
 * one worker's module cache instead of each file loading the core again (`isolate: false`: about half
 * of their CPU time was imports).
 */
const PURE = [
  'tests/core/**/*.test.ts',
  'tests/app/**/*.test.ts',
  'tests/view/**/*.test.ts',
  'tests/host/**/*.test.ts',
  'tests/docs/**/*.test.ts',
  'examples/*/*.test.ts',
];

export default defineConfig({
  resolve: {
    // The examples import the package by name; in the repo they run against the sources.
    alias: [
      {
        find: /^quadsim\/core$/,
        replacement: fileURLToPath(new URL('src/package/core.ts', import.meta.url)),
      },
    ],
  },
  test: {
    // Browser tests run on their own (`npm run test:e2e`, vitest.e2e.config.ts), after the build.
    exclude: [...configDefaults.exclude, 'tests/e2e/**'],
    testTimeout: 60_000,
    // Three files at once on two cores: the real-client, Tello-bridge and Ray tests mostly wait on
    // simulated time that runs at 1×, so the CPU-bound files run beside them. No two files share a
    // port or a namespace (every server binds port 0; tests/tello-clients is the one namespace user).
    maxWorkers: 3,
    projects: [
      { extends: true, test: { name: 'pure', include: PURE, isolate: false } },
      {
        extends: true,
        test: {
          name: 'node',
          include: [
            'tests/node/**/*.test.ts',
            'tests/tello-clients/**/*.test.ts',
            // Isolated: the shard pool's tests block on Atomics.wait.
            'tests/worker/**/*.test.ts',
          ],
        },
      },
    ],
  },
});
