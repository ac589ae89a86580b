/**
 * The compact snapshot the simulation host (worker or Node server) posts every frame: one Float64Array (its buffer transferred, not
 * copied), a header then one fixed-size record per drone. World ENU, SI units, as the core.
 * The layout is the contract between the simulation hosts, the view and the page.
 */
import { FLIGHT_PHASES, type WeatherKind } from '../core/index.ts';

/** Header slots. */
export const H = {
  timeS: 0,
  /** Real-time factor the host is running at (0 = paused, Infinity = as fast as possible). */
  rate: 1,
  densityKgPerM3: 2,
  temperatureC: 3,
  pressureKPa: 4,
  humidityPercent: 5,
  altitudeM: 6,
  /** Mean wind, m/s, and the compass direction it blows from, degrees. */
  windSpeedMps: 7,
  windFromDeg: 8,
  /** Index into WEATHER_KINDS. */
  weatherKind: 9,
  weatherIntensity: 10,
  /** Current air velocity at the origin (mean + turbulence), world ENU, m/s. */
  windX: 11,
  windY: 12,
  windZ: 13,
  droneCount: 14,
  /** Physics steps done so far. */
  steps: 15,
} as const;
export const HEADER_SIZE = 16;

/** Per-drone record slots. */
export const D = {
  x: 0,
  y: 1,
  z: 2,
  qw: 3,
  qx: 4,
  qy: 5,
  qz: 6,
  vx: 7,
  vy: 8,
  vz: 9,
  /** Body rates, rad/s. */
  p: 10,
  q: 11,
  r: 12,
  /** Rotor speeds, rad/s. */
  w1: 13,
  w2: 14,
  w3: 15,
  w4: 16,
  /** Index into FLIGHT_PHASES. */
  phase: 17,
  batteryPercent: 18,
  /** Height above the surface below (ground or an obstacle top), m. */
  distanceBelowM: 19,
  /**
   * The command setpoint's target position, world ENU, m: where a move flies or a hold holds
   * (position mode), or where centred `rc` axes hold (sticks mode).
   */
  targetX: 20,
  targetY: 21,
  targetZ: 22,
  /** 1 while the drone flies by `rc` sticks, 0 in position mode. */
  sticks: 23,
} as const;
export const DRONE_STRIDE = 24;

export const WEATHER_KINDS: readonly WeatherKind[] = ['clear', 'rain', 'snow', 'fog'];
/** The flight phases in the order of their codes (the core's: the snapshot carries the fleet's code). */
export { FLIGHT_PHASES };

/** Length in float64s of a snapshot for `droneCount` drones. */
export function snapshotLength(droneCount: number): number {
  return HEADER_SIZE + DRONE_STRIDE * droneCount;
}

/** Offset of drone `index`'s record. */
export function droneOffset(index: number): number {
  return HEADER_SIZE + DRONE_STRIDE * index;
}
