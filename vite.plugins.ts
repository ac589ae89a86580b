/**
 * What the browser builds share (vite.config.ts, vite.lib.config.ts): the core's tree-shaking rule,
 * and the page's server plugin, cross-origin isolation for `npm run dev` and `npm start`.
 */
import type { Connect, Plugin } from 'vite';

/** The core has no side effects at import (it is pure by design): its unused modules are dropped. */
export const CORE_IS_PURE = (id: string): false | undefined =>
  id.includes('/src/core/') ? false : undefined;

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
 * threads (src/worker/pageThreads.ts). The demo host stays a plain page — an isolated one embedding the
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
