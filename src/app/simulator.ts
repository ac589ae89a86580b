/**
 * `createSimulator(element, options)`: the embeddable simulator (paper §4.1: the model runs apart from
 * the view and the controller). It starts the simulation worker (the main thread never steps physics),
 * a canvas with the three.js view drawn every animation frame between the last two snapshots, and,
 * unless `ui: false`, the page UI (console, HUD, plots, controls) around it.
 */
import defaultSceneText from '../../scenes/default.json?raw';
import type { FromSimulation } from '../host/protocol.ts';
import { createView } from '../view/index.ts';
import type { Simulator, SimulatorEvents, SimulatorOptions, Unsubscribe } from './api.ts';
import { mountUi } from './ui/mount.ts';
import { installStyles } from './ui/styles.ts';
import { SimulationClient, type SimulationPort } from './simulationClient.ts';
import { createRemoteClient, resolveServerUrl } from './remoteClient.ts';
import { MAX_PAGE_THREADS, pageThreads } from '../worker/workerName.ts';
import { createSimulationWorker } from './workerSpawn.ts';

/** The default scene (scenes/default.json) as JSON text. */
export const DEFAULT_SCENE_TEXT: string = defaultSceneText;

/** Longest frame time handed to the view, s (a frame after a hidden tab does not jump the animations). */
const MAX_FRAME_DT_S = 0.1;

/** Starts the simulation worker and routes its messages and failures. */
function spawnWorker(
  threads: number | undefined,
  onMessage: (message: FromSimulation) => void,
  onError: (message: string) => void,
): SimulationPort {
  const worker = createSimulationWorker(threads);
  worker.onmessage = (event: MessageEvent<FromSimulation>) => onMessage(event.data);
  worker.onerror = (event: ErrorEvent) => {
    onError(event.message === '' ? 'the simulation worker failed to start or crashed' : event.message);
  };
  worker.onmessageerror = () => onError('a message from the simulation worker could not be read');
  return worker;
}

/** The worker client, or in remote mode (`options.server`) one attached to the server's simulation. */
/** `urls` as absolute URLs against the page (a worker started from a Blob URL has no useful base). */
function absoluteUrls(urls: readonly string[]): string[] {
  const base = typeof document === 'undefined' ? undefined : document.baseURI;
  return urls.map((u) => {
    try {
      return new URL(u, base).href;
    } catch {
      return u; // the worker reports it as not a URL
    }
  });
}

function startClient(options: SimulatorOptions): SimulationClient {
  const { scene, speed, server } = options;
  if (server === undefined) {
    const modules = options.controllerModules ?? [];
    const threads = pageThreads(options.threads);
    if (options.threads !== undefined && threads === undefined)
      console.warn(
        `quadsim: threads must be a whole number 1–${String(MAX_PAGE_THREADS)}, got ${String(options.threads)}; ignored`,
      );
    return new SimulationClient((onMessage, onError) => spawnWorker(threads, onMessage, onError), {
      defaultSceneText: DEFAULT_SCENE_TEXT,
      ...(scene === undefined ? {} : { scene }),
      ...(speed === undefined ? {} : { speed }),
      ...(modules.length === 0 ? {} : { controllerModules: absoluteUrls(modules) }),
    });
  }
  const url = resolveServerUrl(server, typeof location === 'undefined' ? undefined : location.href);
  const client = createRemoteClient(url, { defaultSceneText: DEFAULT_SCENE_TEXT });
  if (scene !== undefined) void client.loadScene(scene);
  if (speed !== undefined) client.setSpeed(speed);
  return client;
}

/**
 * Creates a simulator inside `element` (which should have a size: the view fills it).
 * @param options first scene (default scenes/default.json), `ui` (default true), initial speed (default 1),
 *   `server` (remote mode: a Node server's simulation instead of a worker)
 */
export function createSimulator(element: HTMLElement, options: SimulatorOptions = {}): Simulator {
  const doc = element.ownerDocument;
  // Scoped under .quadsim: the view's own overlays use it too, with or without the page UI.
  installStyles(doc);
  const root = doc.createElement('div');
  root.className = 'quadsim';
  if (options.ui === false) root.style.cssText = 'position:relative;width:100%;height:100%;overflow:hidden';
  element.appendChild(root);
  const canvas = doc.createElement('canvas');
  canvas.className = 'quadsim-canvas';
  canvas.style.cssText = 'display:block;width:100%;height:100%;touch-action:none';
  const view = createView(canvas, options.viewRangeM === undefined ? {} : { rangeM: options.viewRangeM });

  const client = startClient(options);
  client.on('loaded', (info) => view.setScene(info));

  let rafId = 0;
  let disposed = false;
  let resizeObserver: ResizeObserver | undefined;

  const simulator: Simulator = {
    loadScene: (scene) => client.loadScene(scene),
    command: (text, options) => client.command(text, options?.source ?? 'api'),
    getState: () => client.getState(),
    on<K extends keyof SimulatorEvents>(
      event: K,
      handler: (payload: SimulatorEvents[K]) => void,
    ): Unsubscribe {
      return client.on(event, handler);
    },
    setSpeed: (factor) => client.setSpeed(factor),
    step: () => client.step(),
    reset: () => client.reset(),
    restart: () => client.restart(),
    dispose: () => {
      if (disposed) return;
      disposed = true;
      cancelAnimationFrame(rafId);
      resizeObserver?.disconnect();
      client.dispose();
      ui?.dispose();
      view.dispose();
      root.remove();
    },
    view,
  };

  const ui = options.ui === false ? undefined : mountUi(root, simulator, view, options.layout ?? 'auto');
  const host = ui?.viewHost ?? root;
  host.appendChild(canvas);

  const resize = (): void => view.resize(Math.max(1, host.clientWidth), Math.max(1, host.clientHeight));
  resize();
  if (typeof ResizeObserver !== 'undefined') {
    resizeObserver = new ResizeObserver(resize);
    resizeObserver.observe(host);
  }

  let lastFrameMs = performance.now();
  let renderFailed = false;
  const frame = (): void => {
    rafId = requestAnimationFrame(frame);
    const now = performance.now();
    const dtS = Math.min(MAX_FRAME_DT_S, Math.max(0, (now - lastFrameMs) / 1000));
    lastFrameMs = now;
    const previous = client.previous;
    const latest = client.latest;
    if (previous === undefined || latest === undefined || client.scene === undefined) return;
    try {
      view.render(previous, latest, client.alpha(now), dtS);
    } catch (e) {
      // Logged once: a view that throws every frame would flood the console.
      if (!renderFailed) console.error('quadsim: the view failed to render', e);
      renderFailed = true;
    }
  };
  rafId = requestAnimationFrame(frame);
  return simulator;
}
