/**
 * `tsx src/node/remote/main.ts <scene.json> [--http <port>] [--host <addr>] [--dist <dir>]`: runs the
 * scene in Node in real time and serves the built page and its WebSocket on one port (default 8080;
 * 0 picks a free one). Prints one JSON line `{"http":…,"ws":…,"page":…}` once listening; Ctrl-C (or
 * SIGTERM) closes every socket and exits 0. Exit 2 on bad arguments or a bad scene (problems on
 * stderr). The `quadsim serve` command embeds the same parts (index.ts).
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { startRemoteServer } from './httpServer.ts';
import { NodeLoop } from './nodeLoop.ts';

const USAGE =
  'usage: tsx src/node/remote/main.ts <scene.json> [--http <port>] [--host <addr>] [--dist <dir>]';
const DEFAULT_DIST = resolve(dirname(fileURLToPath(import.meta.url)), '../../../dist');

function fail(lines: readonly string[]): never {
  for (const line of lines) process.stderr.write(`${line}\n`);
  process.exit(2);
}

async function main(argv: readonly string[]): Promise<void> {
  let parsed: ReturnType<typeof parseOptions>;
  try {
    parsed = parseOptions(argv);
  } catch (e) {
    fail([e instanceof Error ? e.message : String(e), USAGE]);
  }
  const { values, positionals } = parsed;
  const scenePath = positionals[0];
  if (scenePath === undefined || positionals.length > 1) fail([USAGE]);
  const port = Number(values.http ?? '8080');
  if (!Number.isInteger(port) || port < 0 || port > 65535)
    fail([`--http: expected a port 0–65535, got '${values.http ?? ''}'`]);
  let sceneText: string;
  try {
    sceneText = readFileSync(scenePath, 'utf8');
  } catch (e) {
    fail([`scene: cannot read ${scenePath}: ${e instanceof Error ? e.message : String(e)}`]);
  }

  const loop = new NodeLoop();
  const loaded = await loop.load(sceneText);
  if (!loaded.ok) {
    loop.stop();
    fail(loaded.problems.map((p) => `${p.path}: ${p.message}`));
  }
  // The scene is checked first: its problems are worth more than a missing build.
  const distDir = resolve(values.dist ?? DEFAULT_DIST);
  if (!existsSync(join(distDir, 'index.html'))) {
    loop.stop();
    fail([`${distDir}/index.html is missing: run npm run build first`]);
  }
  const server = await startRemoteServer({ port, host: values.host ?? '127.0.0.1', distDir, loop });
  process.stdout.write(`${JSON.stringify({ http: server.url, ws: server.wsUrl, page: server.pageUrl })}\n`);
  const shutdown = (): void => {
    loop.stop();
    void server.close().then(() => process.exit(0));
  };
  process.once('SIGINT', shutdown);
  process.once('SIGTERM', shutdown);
}

function parseOptions(argv: readonly string[]) {
  return parseArgs({
    args: [...argv],
    allowPositionals: true,
    options: { http: { type: 'string' }, host: { type: 'string' }, dist: { type: 'string' } },
  });
}

void main(process.argv.slice(2));
