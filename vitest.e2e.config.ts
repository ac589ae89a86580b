import { defineConfig } from 'vitest/config';

/** Browser end-to-end tests (`npm run test:e2e`): the built page in headless Chromium. */
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    globalSetup: ['tests/e2e/globalSetup.ts'],
    // One browser at a time: SwiftShader renders on the CPU, and the machines have few cores.
    fileParallelism: false,
    testTimeout: 120_000,
    hookTimeout: 180_000,
    teardownTimeout: 30_000,
  },
});
