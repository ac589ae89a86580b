/**
 * The scenes of `npm run bench` (bench/core.bench.ts) and its in-process A/B (bench/coreAb.bench.ts):
 * a grid of drones at 5 m, 2 m apart, each flying a move, optionally among obstacles.
 */

/** 100 pillars and boxes spread over the drones' area, none touching a drone's start. */
function obstaclesAmong(count: number, side: number): unknown[] {
  return Array.from({ length: count }, (_, i) => {
    // Between the drone rows (drones sit on even metres, obstacles at odd ones), 0.3 m wide.
    const x = ((i * 7) % side) * 2 + 1;
    const y = ((i * 13) % side) * 2 + 1;
    return i % 2 === 0
      ? { kind: 'cylinder', position: { x, y, z: 0 }, radiusM: 0.15, heightM: 3 }
      : { kind: 'box', position: { x, y, z: 0 }, size: { x: 0.3, y: 0.3, z: 2 }, yawDeg: 30 };
  });
}

/** Which features the core runs with: everything, or only what the floor computes (plus control). */
export type Features = 'all' | 'floor';

export function sceneWith(
  count: number,
  obstacleCount = 0,
  controllerKind = 'paper-table4',
  features: Features = 'all',
): unknown {
  const side = Math.ceil(Math.sqrt(count));
  const drones = Array.from({ length: count }, (_, i) => ({
    id: `d${String(i)}`,
    position: { x: (i % side) * 2, y: Math.floor(i / side) * 2, z: 5 },
    // A big battery: one drone runs hours of simulated time per wall-clock second.
    overrides:
      features === 'all'
        ? { batteryWh: 10000 }
        : { batteryWh: 10000, sideThrustScale: 0, motorTimeConstantS: 0 },
    controller: { kind: controllerKind },
  }));
  return {
    metadata: { name: `bench-${String(count)}` },
    environment: {
      temperatureC: 25,
      pressureKPa: 101.325,
      wind:
        features === 'all'
          ? { speedMps: 4, fromDeg: 270, turbulence: { intensityMps: 0.5 } }
          : { speedMps: 0, fromDeg: 0 },
    },
    initial: obstacleCount > 0 ? { drones, obstacles: obstaclesAmong(obstacleCount, side) } : { drones },
    weather: { kind: 'clear' },
  };
}
