/**
 * The embedding API: `createSimulator(element, options)` returns a `Simulator`. The same operations go
 * over the iframe protocol (iframe.ts) and are exposed by the standalone page as `window.quadsim`.
 */
import type { SimEvent } from '../core/sim/simulation.ts';
import type { SceneProblem } from '../core/scene/scene.ts';
import type { FlightPhase } from '../core/sim/drone.ts';
import type { WeatherKind } from '../core/commands/command.ts';
import type { SceneInfo } from '../worker/protocol.ts';
import type { View } from '../view/types.ts';

export interface SimulatorOptions {
  /** A scene (JSON text or object) to load first; default scenes/default.json. */
  readonly scene?: string | object;
  /** Show the full page UI (console, HUD, plots, controls) around the 3D view; default true. */
  readonly ui?: boolean;
  /** Initial real-time factor; default 1. */
  readonly speed?: number;
  /**
   * Remote mode: attach to the simulation of a Node server (`quadsim serve`) at this WebSocket URL
   * (`ws://host:port/ws`; `http(s):` and page-relative URLs are converted) instead of starting a
   * worker. The page shows the server's scene; `scene` and `speed`, when given, are sent to the
   * server after attaching (they change it for every browser watching).
   */
  readonly server?: string;
}

export interface DroneState {
  readonly id: string;
  /** World ENU, m. */
  readonly position: readonly [number, number, number];
  /** World ENU, m/s. */
  readonly velocity: readonly [number, number, number];
  /** ZYX Euler angles (REP-103), degrees. */
  readonly attitudeDeg: { readonly roll: number; readonly pitch: number; readonly yaw: number };
  readonly rotorRpm: readonly [number, number, number, number];
  /** The raw attitude: unit quaternion (w, x, y, z), body FLU → world ENU. */
  readonly quaternion: readonly [number, number, number, number];
  /** Body rates p, q, r, rad/s. */
  readonly bodyRatesRadPerS: readonly [number, number, number];
  /** Rotor speeds, rad/s. */
  readonly rotorRadPerS: readonly [number, number, number, number];
  readonly phase: FlightPhase;
  readonly batteryPercent: number;
  /** Height above the surface below, m. */
  readonly heightAboveSurfaceM: number;
}

export interface SimulatorState {
  readonly timeS: number;
  readonly speed: number;
  readonly scene: SceneInfo | undefined;
  readonly drones: readonly DroneState[];
  readonly environment: {
    readonly temperatureC: number;
    readonly pressureKPa: number;
    readonly humidityPercent: number;
    readonly densityKgPerM3: number;
    readonly altitudeM: number;
    readonly windSpeedMps: number;
    readonly windFromDeg: number;
    readonly weather: WeatherKind;
    readonly weatherIntensity: number;
  };
}

export type LoadResult =
  | { readonly ok: true; readonly scene: SceneInfo }
  | { readonly ok: false; readonly problems: readonly SceneProblem[] };

export interface SimulatorEvents {
  /** A new snapshot arrived. */
  state: SimulatorState;
  /** A command answered. */
  reply: { readonly command: string; readonly id: string; readonly reply: string; readonly timeS: number };
  /** Core events (takeoff, touchdown, crash, battery-empty). */
  event: SimEvent;
  /** A scene loaded. */
  loaded: SceneInfo;
  /** A scene was refused (whoever asked: loadScene, the page, the iframe protocol); the running one goes on. */
  loadFailed: { readonly problems: readonly SceneProblem[] };
  /** The worker died or threw; `restart()` recovers. */
  error: { readonly message: string };
}

export type Unsubscribe = () => void;

export interface Simulator {
  loadScene(scene: string | object): Promise<LoadResult>;
  /** One line of the command language; resolves with the reply text (`ok`, a value, `error …`). */
  command(text: string): Promise<string>;
  getState(): SimulatorState;
  on<K extends keyof SimulatorEvents>(event: K, handler: (payload: SimulatorEvents[K]) => void): Unsubscribe;
  /** 0 pauses; 0.25–8 × real time; Infinity runs as fast as possible. */
  setSpeed(factor: number): void;
  /** While paused, advance one control period. */
  step(): void;
  /** Reload the current scene from its start. */
  reset(): Promise<LoadResult>;
  /** Restart a dead worker with the last good scene. */
  restart(): Promise<LoadResult>;
  dispose(): void;
  /** The 3D view (for automation and tests: `project`, `particleCount`, `frameCount`, camera mode). */
  readonly view: View;
}
