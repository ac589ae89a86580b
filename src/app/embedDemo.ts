/**
 * The demo host page (embed.html): a "larger platform" page that embeds the simulator twice and drives
 * both from its own buttons: (a) directly, `createSimulator(div, { ui: false })`; (b) the standalone
 * page in an iframe over the postMessage protocol (`connectToSimulator`). Every reply goes to the log.
 *
 * URL parameters (for tests): `?frame=<url>` the simulator page to embed (default `index.html` next to
 * this page; another origin shows the cross-origin case), `?frameAllow=<origins>` the allow-list handed
 * to it (default this page's origin; `none` hands none, so a cross-origin frame refuses this host).
 */
import type { Simulator } from './api.ts';
import { connectToSimulator, type SimulatorConnection } from './iframe.ts';
import { createSimulator } from './simulator.ts';

declare global {
  interface Window {
    /** The directly embedded simulator (for tests and the developer tools). */
    quadsimDirect?: Simulator;
    /** The connection to the iframe's simulator. */
    quadsimFrame?: SimulatorConnection;
  }
}

/** The operations both embeddings offer the buttons. */
interface Target {
  command(text: string): Promise<string>;
  setSpeed(factor: number): unknown;
}

const COMMANDS: readonly (readonly [string, string])[] = [
  ['takeoff', 'takeoff'],
  ['up', 'up 100'],
  ['land', 'land'],
  ['rain', 'weather rain 0.7'],
  ['snow', 'weather snow 0.7'],
  ['clear', 'weather clear'],
];

function element<T extends HTMLElement>(id: string, type: new () => T): T {
  const found = document.getElementById(id);
  if (!(found instanceof type)) throw new Error(`embed.html lacks #${id}`);
  return found;
}

const log = element('log', HTMLElement);

/** Appends one line to the log (red for errors) and keeps the newest in view. */
function logLine(source: string, text: string, isError = false): void {
  const line = document.createElement('div');
  line.dataset['source'] = source;
  line.textContent = `[${source}] ${text}`;
  if (isError) line.className = 'error';
  log.appendChild(line);
  log.scrollTop = log.scrollHeight;
}

/** Wires the buttons `#<prefix>-<name>` to `target`. */
function wireButtons(prefix: string, target: Target): void {
  for (const [name, text] of COMMANDS) {
    element(`${prefix}-${name}`, HTMLButtonElement).addEventListener('click', () => {
      logLine(prefix, `> ${text}`);
      target.command(text).then(
        (reply) => logLine(prefix, `${text} → ${reply}`, reply.startsWith('error')),
        (e: unknown) =>
          logLine(prefix, `${text} failed: ${e instanceof Error ? e.message : String(e)}`, true),
      );
    });
  }
  const pause = element(`${prefix}-pause`, HTMLButtonElement);
  let paused = false;
  pause.addEventListener('click', () => {
    paused = !paused;
    pause.textContent = paused ? 'Play' : 'Pause';
    logLine(prefix, paused ? 'paused' : 'playing');
    Promise.resolve(target.setSpeed(paused ? 0 : 1)).catch((e: unknown) =>
      logLine(prefix, `speed failed: ${e instanceof Error ? e.message : String(e)}`, true),
    );
  });
}

// (a) Direct embedding: the library API, no page UI.
const direct = createSimulator(element('direct-host', HTMLElement), { ui: false });
window.quadsimDirect = direct;
direct.on('loaded', (info) => logLine('direct', `loaded scene '${info.name}'`));
direct.on('event', (e) => logLine('direct', `event ${e.kind} ${e.droneId}: ${e.detail}`));
direct.on('error', (e) => logLine('direct', `simulator error: ${e.message}`, true));
wireButtons('direct', direct);

// (b) The standalone page in an iframe, over postMessage with an origin allow-list.
const params = new URL(window.location.href).searchParams;
const frameUrl = new URL(params.get('frame') ?? 'index.html', window.location.href);
const allow = params.get('frameAllow') ?? window.location.origin;
if (allow !== 'none') frameUrl.searchParams.set('allow', allow);
const frame = element('frame-host', HTMLIFrameElement);
frame.src = frameUrl.href;
const connection = connectToSimulator(frame, frameUrl.origin);
window.quadsimFrame = connection;
connection.on('loaded', (info) => logLine('frame', `loaded scene '${info.name}'`));
connection.on('event', (e) => logLine('frame', `event ${e.kind} ${e.droneId}: ${e.detail}`));
connection.on('error', (e) => logLine('frame', `simulator error: ${e.message}`, true));
wireButtons('frame', connection);
logLine('host', `embedding ${frameUrl.href}`);
