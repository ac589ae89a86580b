/**
 * The browser build. `vite build` emits, in `dist/`:
 * - `index.html`, the standalone simulator page (`src/app/main.ts`);
 * - `embed.html`, the demo host page that embeds it (`src/app/embedDemo.ts`);
 * - `quadsim.js`, the ES-module library entry (`src/app/index.ts`, exporting `createSimulator`);
 * - `assets/` with the shared chunks and the module Web Worker;
 * - `scenes/*.json`, the example scenes (served so `?scene=scenes/<file>.json` and `fetch` work).
 * `base: './'` makes every URL relative, so `dist/` can be served from any path of a host site.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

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

/**
 * The HTML pages link their CSS; a host importing `quadsim.js` has no such link. This makes the library
 * entry load the stylesheets of the chunks it imports itself (a `<link>` each, once), so
 * `createSimulator(element, { ui: true })` is styled in any page.
 */
function libraryCss(): Plugin {
  return {
    name: 'quadsim-library-css',
    apply: 'build',
    generateBundle(_options, bundle) {
      const entry = Object.values(bundle).find(
        (c) => c.type === 'chunk' && c.isEntry && c.name === 'quadsim',
      );
      if (entry === undefined || entry.type !== 'chunk') return;
      const css = new Set<string>();
      const seen = new Set<string>();
      const visit = (fileName: string): void => {
        const chunk = bundle[fileName];
        if (seen.has(fileName) || chunk === undefined || chunk.type !== 'chunk') return;
        seen.add(fileName);
        for (const file of chunk.viteMetadata?.importedCss ?? []) css.add(file);
        for (const imported of chunk.imports) visit(imported);
      };
      visit(entry.fileName);
      if (css.size === 0) return;
      const hrefs = JSON.stringify([...css].map((file) => `./${file}`));
      entry.code =
        `for(const h of ${hrefs}){const u=new URL(h,import.meta.url).href;` +
        `if(![...document.querySelectorAll('link[rel=stylesheet]')].some((l)=>l.href===u)){const l=document.createElement('link');` +
        `l.rel='stylesheet';l.href=u;document.head.appendChild(l)}}\n${entry.code}`;
    },
  };
}

export default defineConfig({
  root,
  base: './',
  // Nothing is copied verbatim; the scenes come from the plugin above.
  publicDir: false,
  plugins: [scenes(), libraryCss()],
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 5173 },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js is most of the ~700 kB main chunk (~190 kB gzip): one app, one big chunk is fine.
    chunkSizeWarningLimit: 1200,
    rolldownOptions: {
      input: {
        index: resolve(root, 'index.html'),
        embed: resolve(root, 'embed.html'),
        quadsim: resolve(root, 'src/app/index.ts'),
      },
      // Vite's app build drops entry exports (`preserveEntrySignatures: false`); the library entry
      // must keep `createSimulator` and the rest of its exports.
      preserveEntrySignatures: 'exports-only',
      output: {
        entryFileNames: (chunk) => (chunk.name === 'quadsim' ? 'quadsim.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
});
