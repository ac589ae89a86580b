/**
 * The browser build. `vite build` emits, in `dist/`:
 * - `index.html`, the standalone simulator page (`src/app/main.ts`);
 * - `embed.html`, the demo host page that embeds it (`src/app/embedDemo.ts`);
 * - `video.html`, the renderer `quadsim serve --video` opens in its own headless Chromium
 *   (`src/app/videoPage.ts`);
 * - `quadsim.js`, the ES-module library entry (`src/app/index.ts`, exporting `createSimulator`);
 * - `assets/` with the shared chunks and the module Web Worker;
 * - `scenes/*.json`, the example scenes (served so `?scene=scenes/<file>.json` and `fetch` work).
 * `base: './'` makes every URL relative, so `dist/` can be served from any path of a host site.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { CORE_IS_PURE, crossOriginIsolation } from './vite.plugins.ts';

const root = dirname(fileURLToPath(import.meta.url));

const scenesDir = join(root, 'scenes');

/** Copies scenes/*.json into the build as `scenes/<name>.json` (the dev server serves them from the root). */
function scenes(): Plugin {
  return {
    name: 'quadsim-scenes',
    apply: 'build',
    generateBundle() {
      for (const file of readdirSync(scenesDir).sort()) {
        if (!file.endsWith('.json')) continue;
        this.emitFile({
          type: 'asset',
          fileName: `scenes/${file}`,
          source: readFileSync(join(scenesDir, file)),
        });
      }
    },
  };
}

export default defineConfig({
  root,
  base: './',
  // Nothing is copied verbatim; the scenes come from the plugin above.
  publicDir: false,
  plugins: [scenes(), crossOriginIsolation()],
  worker: {
    format: 'es',
    // As for the page (below): the shard worker needs only the vehicle model and the integrator.
    rolldownOptions: { treeshake: { moduleSideEffects: CORE_IS_PURE } },
  },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 5173 },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // Every browser the page supports (ES2022 modules) preloads modules natively: no polyfill script.
    modulePreload: { polyfill: false },
    // three.js is most of the ~700 kB main chunk (~190 kB gzip): one app, one big chunk is fine.
    chunkSizeWarningLimit: 1200,
    rolldownOptions: {
      input: {
        index: resolve(root, 'index.html'),
        embed: resolve(root, 'embed.html'),
        video: resolve(root, 'video.html'),
        quadsim: resolve(root, 'src/app/index.ts'),
      },
      // Vite's app build drops entry exports (`preserveEntrySignatures: false`); the library entry
      // must keep `createSimulator` and the rest of its exports.
      preserveEntrySignatures: 'exports-only',
      // The core is pure by design (no DOM, no globals, nothing done at import): a module of it whose
      // exports nobody uses is dropped, so the page does not carry the scene schema (zod) the worker uses.
      treeshake: { moduleSideEffects: CORE_IS_PURE },
      output: {
        entryFileNames: (chunk) => (chunk.name === 'quadsim' ? 'quadsim.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
});
