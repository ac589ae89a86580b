/**
 * Build plugins shared by the page build (vite.config.ts) and the package's browser bundle
 * (vite.lib.config.ts).
 */
import { readFileSync } from 'node:fs';
import type { Connect, Plugin } from 'vite';

/** The zod modules that make up its JSON Schema generator (zod 4). */
const JSON_SCHEMA_MODULES = ['/zod/v4/core/json-schema-processors.js', '/zod/v4/core/to-json-schema.js'];

const NOT_IN_BROWSER =
  "quadsim's browser build leaves out zod's JSON Schema generator: the scene's schema is " +
  'scenes/scene.schema.json (or sceneJsonSchema() from quadsim/core in Node)';

/** The names a module exports (`export const|function|class NAME`, `export { a as b }`). */
export function exportedNames(source: string): string[] {
  const names = new Set<string>();
  for (const m of source.matchAll(
    /^export\s+(?:const|let|var|function\*?|async\s+function|class)\s+([\w$]+)/gm,
  )) {
    if (m[1] !== undefined) names.add(m[1]);
  }
  for (const m of source.matchAll(/^export\s*\{([^}]*)\}/gm)) {
    for (const part of (m[1] ?? '').split(',')) {
      const name = part
        .trim()
        .split(/\s+as\s+/)
        .pop()
        ?.trim();
      if (name !== undefined && name !== '') names.add(name);
    }
  }
  return [...names].sort();
}

/**
 * The replacement for one generator module: the same exports, each throwing a clear error when
 * called; the `create…Method` factories (called when a schema's `toJSONSchema` or standard-schema
 * `jsonSchema` property is read) return such a function instead, so reading never throws.
 */
export function withoutJsonSchema(source: string): string {
  const lines = [`const fail = () => { throw new Error(${JSON.stringify(NOT_IN_BROWSER)}); };`];
  for (const name of exportedNames(source)) {
    lines.push(
      /^create\w*Method$/.test(name) ? `export const ${name} = () => fail;` : `export const ${name} = fail;`,
    );
  }
  return lines.join('\n');
}

/**
 * Leaves zod's JSON Schema generator out of a browser build. Every classic zod schema (the scene's,
 * parsed in the simulation worker) holds a hook into it, so tree-shaking cannot drop it, yet nothing
 * in the browser builds a JSON Schema: its two modules are replaced by `withoutJsonSchema` (about
 * 6 KB gzip less in the worker). Parsing, defaults and error messages are untouched.
 */
export function zodWithoutJsonSchema(): Plugin {
  return {
    name: 'quadsim-zod-without-json-schema',
    apply: 'build',
    load(id) {
      const file = id.split('?')[0] ?? id;
      if (!JSON_SCHEMA_MODULES.some((m) => file.replaceAll('\\', '/').endsWith(m))) return null;
      return withoutJsonSchema(readFileSync(file, 'utf8'));
    },
  };
}

/** The headers that make a page cross-origin isolated, and let isolated pages of other origins embed these files. */
export const CROSS_ORIGIN_ISOLATION: Readonly<Record<string, string>> = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'cross-origin',
};

/** Pages served without isolation: the embedding demo, a host page as most are (it shows the fallback). */
const NOT_ISOLATED = /^\/embed(?:\.html)?(?:[?#]|$)/;

/**
 * `npm run dev` and `npm start` (vite preview) send `CROSS_ORIGIN_ISOLATION` with every response but
 * embed.html's: the standalone page is then cross-origin isolated and its simulation runs on several
 * threads (src/worker/shardPool.ts). The demo host stays a plain page — an isolated one embedding the
 * simulator from another origin loaded 1.4–3.5× slower in headless Chromium (5.9–16.9 s against
 * 1.8–4.8 s, load average 17) — and its simulators run on one worker each, as in most host pages.
 */
export function crossOriginIsolation(): Plugin {
  const middleware: Connect.NextHandleFunction = (req, res, next) => {
    if (!NOT_ISOLATED.test(req.url ?? ''))
      for (const [k, v] of Object.entries(CROSS_ORIGIN_ISOLATION)) res.setHeader(k, v);
    next();
  };
  return {
    name: 'quadsim-cross-origin-isolation',
    configureServer: (server) => void server.middlewares.use(middleware),
    configurePreviewServer: (server) => void server.middlewares.use(middleware),
  };
}
