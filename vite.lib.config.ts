/**
 * The package's browser bundle (`quadsim`, the root export): `lib/browser/quadsim.js`, an ES module
 * with `createSimulator`, `connectToSimulator` and the iframe protocol. The simulation worker and the
 * stylesheets travel inside the JavaScript (`src/app/workerSpawn.inline.ts`, `src/app/ui/styles.ts`),
 * so the bundle works with any bundler or none, with no asset to copy. three, uplot and gl-matrix stay
 * imports, resolved from the package's dependencies, so a page that also uses three loads it once.
 */
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { CORE_IS_PURE } from './vite.plugins.ts';

const root = dirname(fileURLToPath(import.meta.url));

/**
 * Resolves the worker starters (a worker file beside the script) to the inline ones (a Blob URL): the
 * page's (the simulation worker) and the simulation worker's (its shard workers, src/worker/pageThreads.ts).
 */
function inlineWorker(): Plugin {
  return {
    name: 'quadsim-inline-worker',
    enforce: 'pre',
    resolveId(source, importer) {
      if (source === './workerSpawn.ts' && importer?.endsWith('/src/app/simulator.ts')) {
        return resolve(root, 'src/app/workerSpawn.inline.ts');
      }
      if (source === './shardSpawn.ts' && importer?.endsWith('/src/worker/pageThreads.ts')) {
        return resolve(root, 'src/worker/shardSpawn.inline.ts');
      }
      return undefined;
    },
  };
}

export default defineConfig({
  root,
  base: './',
  publicDir: false,
  plugins: [inlineWorker()],
  // The simulation worker is bundled with these plugins: its shard workers are inlined in it.
  worker: {
    format: 'es',
    plugins: () => [inlineWorker()],
    // The core is pure (nothing done at import): the shard worker keeps only the model and integrator.
    // One file too: a Blob URL worker has no address beside it to load its lazy chunks from.
    rolldownOptions: {
      treeshake: { moduleSideEffects: CORE_IS_PURE },
      output: { codeSplitting: false },
    },
  },
  build: {
    outDir: 'lib/browser',
    emptyOutDir: true,
    target: 'es2022',
    lib: { entry: resolve(root, 'src/app/index.ts'), formats: ['es'], fileName: () => 'quadsim.js' },
    rolldownOptions: {
      external: [/^three($|\/)/, /^uplot$/, /^gl-matrix($|\/)/],
      // One file: the example scenes the picker offers are small.
      output: { codeSplitting: false },
    },
  },
});
