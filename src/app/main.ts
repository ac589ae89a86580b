/**
 * The standalone simulator page (index.html): the full UI on `#app`, exposed as `window.quadsim`.
 * URL parameters: `?scene=<url>` loads a scene file (its problems are listed, the default keeps
 * running), `?speed=<factor>` (0 paused, 0.25–8, `max` as fast as possible), `?server=ws://host:port/ws`
 * (remote mode: the page shows and drives the simulation of a Node server; `&token=<t>`, the access
 * token the server printed, goes with it on the WebSocket URL so the page may command, not only
 * watch), and, when the page is embedded, `?allow=<origin>,<origin>` the hosts that may drive it over
 * the iframe protocol (a page served by `quadsim serve` only ever sees the origins that server
 * allows: it redirects the others away); `?controller=<url>` (repeatable) loads controller modules of
 * the page's origin into the worker.
 */
import type { Simulator } from './api.ts';
import { allowedOriginsFromUrl, installIframeProtocol } from './iframe.ts';
import { createSimulator } from './simulator.ts';
import { parseLayoutMode } from './ui/layout.ts';

declare global {
  interface Window {
    /** The page's simulator (the embedding API), for automation and the developer tools. */
    quadsim?: Simulator;
  }
}

/** `?speed=` as a real-time factor; undefined when absent or not a number. */
function speedFromUrl(params: URLSearchParams): number | undefined {
  const text = params.get('speed');
  if (text === null || text.trim() === '') return undefined;
  if (/^(max|inf|infinity|fast)$/i.test(text.trim())) return Number.POSITIVE_INFINITY;
  const value = Number(text);
  return Number.isNaN(value) ? undefined : value;
}

/** Lists scene problems in the UI's list (`.qs-scene-errors` inside `root`), or in a banner when it has none. */
function showSceneProblems(root: HTMLElement, lines: readonly string[]): void {
  let list = root.querySelector<HTMLElement>('.qs-scene-errors');
  if (list === null) {
    list = document.createElement('ul');
    list.className = 'qs-scene-errors';
    list.setAttribute('role', 'alert');
    list.style.cssText =
      'position:fixed;left:8px;bottom:8px;margin:0;padding:8px 8px 8px 24px;max-width:60ch;background:#fee;color:#900;font:12px monospace;z-index:10';
    root.appendChild(list);
  }
  list.replaceChildren(
    ...lines.map((line) => {
      const item = document.createElement('li');
      item.textContent = line;
      return item;
    }),
  );
  list.hidden = false;
}

async function loadSceneFromUrl(sim: Simulator, url: string): Promise<void> {
  const where = new URL(url, window.location.href);
  let text: string;
  try {
    const response = await fetch(where);
    if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`.trim());
    text = await response.text();
  } catch (e) {
    showSceneProblems(app, [
      `$: could not fetch ${where.href}: ${e instanceof Error ? e.message : String(e)}`,
    ]);
    return;
  }
  // A refused scene's problems reach the UI's list through the simulator's `loadFailed` event.
  await sim.loadScene(text);
}

/** The `?server=` URL with the page's `?token=` on it (the server reads it from the upgrade request). */
function serverWithToken(server: string, token: string | null): string {
  if (token === null || token === '') return server;
  const url = new URL(server, window.location.href);
  url.searchParams.set('token', token);
  return url.href;
}

const params = new URL(window.location.href).searchParams;
const speed = speedFromUrl(params);
const app = document.getElementById('app') ?? document.body;
const server = params.get('server');
// `?ui=compact|full|auto`; anything else keeps the automatic layout.
const layout = parseLayoutMode(params.get('ui'));
// `?controller=<url>` (repeatable): controller modules of this page's origin (the worker refuses others).
const controllerModules = params.getAll('controller').filter((u) => u.trim() !== '');
// `?threads=N`: threads the simulation may use when the page is cross-origin isolated (api.ts).
const threadsText = params.get('threads');
const threads = threadsText === null || threadsText.trim() === '' ? undefined : Number(threadsText);
const sim = createSimulator(app, {
  ui: true,
  ...(threads === undefined ? {} : { threads }),
  ...(controllerModules.length === 0 ? {} : { controllerModules }),
  ...(layout === undefined ? {} : { layout }),
  ...(speed === undefined ? {} : { speed }),
  ...(server === null || server === '' ? {} : { server: serverWithToken(server, params.get('token')) }),
});
window.quadsim = sim;
// A controller module that did not load is reported (its kinds are then unknown to scenes).
sim.on('controllers', ({ problems }) => {
  for (const problem of problems) console.warn(`quadsim: ${problem}`);
});
if (window.parent !== window) installIframeProtocol(sim, allowedOriginsFromUrl(window.location.href), window);
const sceneUrl = params.get('scene');
if (sceneUrl !== null && sceneUrl !== '') void loadSceneFromUrl(sim, sceneUrl);
// The view benchmark (npm run bench:view) runs in the page itself.
if (params.has('bench')) void import('./bench.ts');
