/**
 * The Tello server for the real-client tests, run inside the namespace (scripts/tello-netns.sh exec):
 * `startServer` from src/node/serve.ts — the code behind `quadsim serve` — plus a read-only line protocol
 * on stdio so the test can see where the simulated drones are while a client flies them.
 *
 *   tsx serve-probe.ts <scene.json> <drone>=<ip> …
 *   stdout: `ready <JSON endpoints>` once every endpoint is bound
 *   stdin `positions` → stdout one JSON line {"t": s, "drones": {id: {x, y, z, yawDeg, phase}}}
 * Ends (closing every socket) on SIGINT, SIGTERM or when stdin closes.
 */
import { readFileSync } from 'node:fs';
import { createInterface } from 'node:readline';
import { startServer } from '../../src/node/serve.ts';

const [scenePath, ...pairs] = process.argv.slice(2);
if (scenePath === undefined) {
  process.stderr.write('usage: serve-probe.ts <scene.json> <drone>=<ip> …\n');
  process.exit(2);
}
const addresses = Object.fromEntries(pairs.map((p) => p.split('=') as [string, string]));
const server = await startServer({ scene: readFileSync(scenePath, 'utf8'), addresses });
process.stdout.write(`ready ${JSON.stringify(server.endpoints)}\n`);

let closing = false;
const stop = async (): Promise<void> => {
  if (closing) return;
  closing = true;
  await server.close();
  process.exit(0);
};
process.on('SIGINT', () => void stop());
process.on('SIGTERM', () => void stop());

const lines = createInterface({ input: process.stdin });
lines.on('close', () => void stop());
lines.on('line', (line) => {
  if (line.trim() !== 'positions') return;
  const sim = server.simulation;
  const drones = Object.fromEntries(
    sim.drones.map((d) => [
      d.id,
      { x: d.x, y: d.y, z: d.z, yawDeg: (d.attitude().yaw * 180) / Math.PI, phase: d.phase },
    ]),
  );
  process.stdout.write(`${JSON.stringify({ t: sim.timeS, drones })}\n`);
});
