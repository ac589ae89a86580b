/**
 * `quadsim serve <scene.json> …` on the command line: starts the server (serve.ts), prints one line
 * per endpoint and, with `--http`, the page's URL carrying the per-run access token; runs until
 * SIGINT or SIGTERM, then closes everything and prints `stopped`.
 *
 * SIGUSR2 (`kill -USR2 <pid>`, printed at start) puts every crashed or emptied drone back where it
 * started; the others fly on. A signal, not a key: a server that read its terminal would be stopped
 * by the kernel (SIGTTIN) as soon as it ran in the background (`quadsim serve … &`).
 */
import { isIP } from 'node:net';
import { parseVerbArgs, portSpec, readOption, reportProblems, SEED_SPEC } from './args.ts';
import { readTextFile } from './files.ts';
import { parseHostName, parseOrigin, type AccessOptions } from './remote/access.ts';
import { startServer, TELLO_DEFAULTS, type ResetReport, type RunningServer } from './serve.ts';
import { MAX_THREADS } from './shards/shardedSimulation.ts';
import { parseAddressOptions } from './tello/addresses.ts';
import { DEFAULT_DIST_DIR } from './video/renderer.ts';
import type { VideoOptions } from './video/streams.ts';

const SERVE_USAGE = `usage: quadsim serve <scene.json> [--address <drone>=<ip> …] [--port 8889] [--state-port 8890]
       [--idle-land 15] [--seed <n>] [--threads <n>] [--http <port> [--http-address 127.0.0.1] [--allow-origin <origin> …]
       [--allow-host <name> …] [--no-token]] [--video [--chromium /usr/bin/chromium]]
  --threads <n>            threads the physics runs on, 1–${String(MAX_THREADS)} (default 1): the drones' steps
                           split over worker threads, the same bits as one thread (docs/benchmarks.md)
  --http <port>            serve the page and its WebSocket (0: a free port); the printed URL carries
                           the access token that commands need (watching and reads do not)
  --http-address <ip>      the address the page is served on (default 127.0.0.1)
  --allow-origin <origin>  another origin that may open the WebSocket and frame the page
  --allow-host <name>      another name the Host header may give (.example.org: and its subdomains)
  --no-token               let every allowed connection command (no access token)
  --video                  streamon sends the drone's onboard camera as H.264 to the client's UDP 11111
                           (renders in headless Chromium; needs npm run build and playwright-core)
  --chromium <path>        the Chromium --video launches (default $QUADSIM_CHROMIUM or /usr/bin/chromium)
SIGUSR2 (kill -USR2 <pid>) puts crashed or emptied drones back where they started.
docs/security.md says what each check guards against.`;

/** Where and how the page is served. */
export interface HttpViewOptions {
  readonly port: number;
  readonly address: string;
  readonly access: AccessOptions;
  /** Prints a line on stderr (refusals, dropped clients). */
  readonly log: (line: string) => void;
}

/** Attaches the page and its WebSocket to a running server; returns its URLs and how to close it. */
export type HttpAttachment = (
  server: RunningServer,
  options: HttpViewOptions,
) => Promise<{ readonly url: string; readonly watchUrl: string; close(): Promise<void> }>;

/** `--idle-land`: seconds without a command before a flying drone lands by itself. */
const IDLE_LAND_SPEC = { option: 'idle-land', range: { min: 1, max: 3600 }, unit: ' s', integer: false };

/** `--video`: the built page beside the remote view's, the Chromium given or Debian's. */
function videoOptions(chromium: string | undefined): VideoOptions {
  return {
    distDir: DEFAULT_DIST_DIR,
    chromiumPath: chromium ?? process.env['QUADSIM_CHROMIUM'] ?? '/usr/bin/chromium',
    log: (line) => void process.stderr.write(`${line}\n`),
  };
}

/** One line for the terminal about a reset. */
function describeReset(report: ResetReport): string {
  const done = report.reset.length > 0 ? `${report.reset.join(', ')} back at the start` : '';
  return `reset: ${[done, ...report.problems].filter((p) => p !== '').join('; ')}`;
}

/** Resets on SIGUSR2; returns the function that stops listening. */
function listenForResets(server: RunningServer): () => void {
  if (process.platform === 'win32') return () => undefined;
  const onSignal = (): void => {
    process.stdout.write(`${describeReset(server.resetDrones())}\n`);
  };
  process.on('SIGUSR2', onSignal);
  process.stdout.write(
    `reset: kill -USR2 ${String(process.pid)} puts crashed or emptied drones back where they started\n`,
  );
  return () => void process.off('SIGUSR2', onSignal);
}

/** The `--allow-origin`, `--allow-host` and `--http-address` values, checked. */
function accessFrom(
  values: {
    readonly origins: readonly string[];
    readonly hosts: readonly string[];
    readonly noToken: boolean;
  },
  problems: string[],
): AccessOptions {
  const allowOrigins: string[] = [];
  for (const text of values.origins) {
    const parsed = parseOrigin(text);
    if ('problem' in parsed) problems.push(parsed.problem);
    else allowOrigins.push(parsed.origin);
  }
  const allowHosts: string[] = [];
  for (const text of values.hosts) {
    const parsed = parseHostName(text);
    if ('problem' in parsed) problems.push(parsed.problem);
    else allowHosts.push(parsed.host);
  }
  return { allowOrigins, allowHosts, requireToken: !values.noToken };
}

/**
 * `quadsim serve …`: see the module comment. Exit 0, or 2 on bad arguments, a bad scene or an address
 * that cannot be bound (every problem on stderr).
 */
export async function serveMain(argv: readonly string[], attachHttp?: HttpAttachment): Promise<number> {
  const fail = reportProblems;
  const parsed = parseVerbArgs(
    argv,
    {
      address: { type: 'string', multiple: true },
      port: { type: 'string' },
      'state-port': { type: 'string' },
      'idle-land': { type: 'string' },
      seed: { type: 'string' },
      threads: { type: 'string' },
      http: { type: 'string' },
      'http-address': { type: 'string' },
      'allow-origin': { type: 'string', multiple: true },
      'allow-host': { type: 'string', multiple: true },
      'no-token': { type: 'boolean' },
      video: { type: 'boolean' },
      chromium: { type: 'string' },
    },
    SERVE_USAGE,
  );
  if (typeof parsed === 'number') return parsed;
  const { values, positionals } = parsed;
  const [scenePath, ...extra] = positionals;
  if (scenePath === undefined || extra.length > 0) return fail([SERVE_USAGE]);
  const problems: string[] = [];
  const commandPort = readOption(values.port, portSpec('port'), problems) ?? TELLO_DEFAULTS.port;
  const statePort =
    readOption(values['state-port'], portSpec('state-port'), problems) ?? TELLO_DEFAULTS.statePort;
  const httpPort = readOption(values.http, portSpec('http'), problems);
  if (values.http !== undefined && attachHttp === undefined)
    problems.push('--http: the remote view is not part of this build');
  const httpAddress = values['http-address'] ?? '127.0.0.1';
  if (isIP(httpAddress) === 0) problems.push(`--http-address: '${httpAddress}' is not an IP address`);
  const httpOnly = ['http-address', 'allow-origin', 'allow-host', 'no-token'] as const;
  if (values.http === undefined)
    for (const name of httpOnly)
      if (values[name] !== undefined) problems.push(`--${name}: only with --http (the page's server)`);
  const access = accessFrom(
    {
      origins: values['allow-origin'] ?? [],
      hosts: values['allow-host'] ?? [],
      noToken: values['no-token'] === true,
    },
    problems,
  );
  if (values.chromium !== undefined && values.video !== true)
    problems.push('--chromium: only with --video (the Chromium it renders in)');
  const idle = readOption(values['idle-land'], IDLE_LAND_SPEC, problems) ?? TELLO_DEFAULTS.idleLandS;
  const seed = readOption(values.seed, SEED_SPEC, problems);
  const threads = readOption(
    values.threads,
    { option: 'threads', range: { min: 1, max: MAX_THREADS }, unit: '', integer: true },
    problems,
  );
  const addresses = parseAddressOptions(values.address ?? []);
  if (!addresses.ok) problems.push(...addresses.error);
  const scene = readTextFile(scenePath, 'scene');
  if ('problem' in scene) problems.push(scene.problem);
  if (problems.length > 0 || !addresses.ok || 'problem' in scene) return fail(problems);

  let server: RunningServer;
  try {
    server = await startServer({
      scene: scene.text,
      addresses: addresses.value,
      port: commandPort,
      statePort,
      idleLandS: idle,
      ...(seed === undefined ? {} : { seed }),
      ...(threads === undefined ? {} : { threads }),
      ...(values.video === true ? { video: videoOptions(values.chromium) } : {}),
    });
  } catch (e) {
    return fail([e instanceof Error ? e.message : String(e)]);
  }
  let http: Awaited<ReturnType<HttpAttachment>> | undefined;
  if (httpPort !== undefined && attachHttp !== undefined) {
    try {
      const log = (line: string): void => void process.stderr.write(`${line}\n`);
      http = await attachHttp(server, { port: httpPort, address: httpAddress, access, log });
    } catch (e) {
      await server.close();
      return fail([`--http: ${e instanceof Error ? e.message : String(e)}`]);
    }
  }
  for (const e of server.endpoints)
    process.stdout.write(
      `${e.droneId}: udp ${e.address}:${String(e.port)} (state to the client's port ${String(statePort)})\n`,
    );
  if (server.threads > 1) process.stdout.write(`physics: ${String(server.threads)} threads\n`);
  if (server.video !== undefined)
    process.stdout.write(
      `video: streamon sends the onboard camera to the client's UDP 11111 (960x720, ${server.video.encoder})\n`,
    );
  if (http !== undefined) {
    process.stdout.write(`view: ${http.url}\n`);
    if (http.watchUrl !== http.url) process.stdout.write(`watch only (no commands): ${http.watchUrl}\n`);
  }
  const stopListening = listenForResets(server);
  await new Promise<void>((resolve) => {
    process.once('SIGINT', resolve);
    process.once('SIGTERM', resolve);
  });
  stopListening();
  await http?.close();
  await server.close();
  process.stdout.write('stopped\n');
  return 0;
}
