/**
 * What drones can touch: the ground plane, the scene's obstacles, each other. Surfaces hold drones up
 * (resting on a top, landing, `tof?`); touching an obstacle other than by resting on its top, or
 * another drone, is a crash. Broad phases keep it cheap with many drones: a static grid over the
 * obstacles (queried every physics step) and a hash grid over the drones (every few steps, see
 * `DRONE_CONTACT_EVERY_STEPS`).
 */
import { collisionRadiusM } from '../vehicle/airframe.ts';
import type { Fleet } from '../vehicle/fleet.ts';
import { PX, PZ, ROTOR0, STATE_SIZE } from '../vehicle/state.ts';
import { DroneGrid } from '../world/droneGrid.ts';
import { obstacleTopM } from '../world/geometry.ts';
import { ObstacleIndex } from '../world/obstacleIndex.ts';
import type { Obstacle } from '../world/types.ts';
import type { Drone, Surfaces } from './drone.ts';

/**
 * Drone–drone contacts are checked every this many physics steps (4 ms at 1 ms): closing at 20 m/s two
 * drones move 8 cm in that time, well inside the 0.7 m their spheres span, so no contact is missed,
 * and the grid's rebuild costs a quarter of what it would every step.
 */
export const DRONE_CONTACT_EVERY_STEPS = 4;

/** Height of the ground plane, m. */
export const GROUND_Z_M = 0;

/** The contacts of one simulation's drones with the ground, the obstacles and each other (world ENU, m). */
export class Contacts implements Surfaces {
  readonly obstacles: readonly Obstacle[];
  private readonly index: ObstacleIndex;
  private readonly grid: DroneGrid;
  private readonly radii: Float64Array;
  private readonly skip: Uint8Array;
  /** Contact pairs of the last `dronePairs` call, flattened (i, j, i, j, …). */
  readonly pairs: Int32Array;
  /** The ground or the highest obstacle top, m. */
  readonly highestSurfaceM: number;
  /** Above this height, m, a drone of radius `radii[i]` touches no obstacle: `highestSurfaceM` + r + margin. */
  private readonly clearOfObstaclesM: Float64Array;

  /**
   * @param obstacles the scene's obstacles
   * @param drones every drone, in fleet order
   * @param fleet their physics buffers: the drone contacts read the positions there, and the heights
   *   the per-drone step compares against are written into it (`writeLimits`)
   */
  constructor(
    obstacles: readonly Obstacle[],
    drones: readonly Drone[],
    private readonly fleet: Fleet,
  ) {
    this.obstacles = obstacles;
    const maxRadius = Math.max(0.01, ...drones.map((d) => collisionRadiusM(d.airframe)));
    this.index = new ObstacleIndex(obstacles, maxRadius);
    const n = Math.max(1, drones.length);
    // Cells of twice the contact distance: a drone then probes the neighbour cells on one side per
    // axis only, the side it is near (world/droneGrid.ts), 4–5 cells instead of 14.
    this.grid = new DroneGrid(n, 4 * maxRadius);
    this.radii = new Float64Array(n);
    this.skip = new Uint8Array(n);
    this.pairs = new Int32Array(2 * n);
    drones.forEach((d, i) => (this.radii[i] = collisionRadiusM(d.airframe)));
    this.highestSurfaceM = Math.max(GROUND_Z_M, ...obstacles.map(obstacleTopM));
    // A sphere whose centre is higher than r above every top is at least r from every obstacle (the
    // 1 mm margin covers the rounding of the exact test's distance).
    this.clearOfObstaclesM = Float64Array.from(this.radii, (r) => this.highestSurfaceM + r + 1e-3);
    this.writeLimits(fleet);
  }

  /**
   * Writes the heights the per-drone step compares against into the fleet (sim/droneSteps.ts): the
   * highest surface, and per drone the height above which it touches no obstacle (−∞ without any).
   */
  private writeLimits(fleet: Fleet): void {
    fleet.highestSurfaceM[0] = this.highestSurfaceM;
    const none = this.obstacles.length === 0;
    for (let i = 0; i < fleet.count; i++)
      fleet.clearOfObstaclesM[i] = none ? Number.NEGATIVE_INFINITY : (this.clearOfObstaclesM[i] ?? 0);
  }

  /** Height of the highest support under a point at or just below it, m (ground or an obstacle top). */
  surfaceBelow(x: number, y: number, z: number): number {
    return this.obstacles.length === 0 ? GROUND_Z_M : this.index.surfaceBelowM(x, y, z, GROUND_Z_M);
  }

  /** `surfaceBelow` of the position `p[o … o + 2]` (a state's: PX = 0), m. */
  surfaceUnder(p: Float64Array, o: number): number {
    return this.obstacles.length === 0 ? GROUND_Z_M : this.index.surfaceBelowAt(p, o, GROUND_Z_M);
  }

  /** The obstacle a drone touches other than by resting on its top, or undefined. */
  obstacleTouched(drone: Drone, radiusIndex: number): Obstacle | undefined {
    if (this.obstacles.length === 0) return undefined;
    if ((drone.state[PZ] ?? 0) > (this.clearOfObstaclesM[radiusIndex] ?? 0)) return undefined;
    const hit = this.index.firstContactAt(drone.state, PX, this.radii, radiusIndex);
    return hit < 0 ? undefined : this.obstacles[hit];
  }

  /**
   * Finds the pairs of drones in contact, as indices into the drone list, into `pairs`; returns how
   * many. Drones at rest with their motors off touch nothing (they were placed apart).
   */
  dronePairs(): number {
    const fleet = this.fleet;
    const n = fleet.count;
    const state = fleet.state;
    const command = fleet.rotorCommandRadPerS;
    const onSurface = fleet.onSurface;
    const skip = this.skip;
    for (let i = 0; i < n; i++) {
      const resting =
        onSurface[i] === 1 && (state[i * STATE_SIZE + ROTOR0] ?? 0) === 0 && command[4 * i] === 0;
      skip[i] = resting ? 1 : 0;
    }
    // The positions in place: a state starts with them (PX = 0), one state every STATE_SIZE numbers.
    return this.grid.findContacts(state, STATE_SIZE, n, this.radii, skip, this.pairs);
  }
}
