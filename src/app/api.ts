/**
 * The embedding API: `createSimulator(element, options)` returns a `Simulator`. The same operations go
 * over the iframe protocol (iframe.ts) and are exposed by the standalone page as `window.quadsim`.
 */
import type { SceneProblem, SimEvent } from '../core/index.ts';
import type { CommandSource, SceneInfo } from '../host/protocol.ts';
import type { View } from '../view/types.ts';
import type { DroneState, SimulatorState } from '../host/state.ts';

export type { CommandSource, DroneState, SimulatorState };

export interface SimulatorOptions {
  /** A scene (JSON text or object) to load first; default scenes/default.json. */
  readonly scene?: string | object;
  /** Show the full page UI (console, HUD, plots, controls) around the 3D view; default true. */
  readonly ui?: boolean;
  /**
   * The UI's layout: `auto` (default) is compact when the simulator's element is smaller than
   * 760 × 600 px (an embedding iframe, a phone), keeping the view and the console visible;
   * `compact` and `full` force one. The standalone page takes it from `?ui=`.
   */
  readonly layout?: 'auto' | 'full' | 'compact';
  /** Auto-framing range around each drone, m (default 1.6; the paper's 10 m frames as the paper does). */
  readonly viewRangeM?: number;
  /** Initial real-time factor; default 1. */
  readonly speed?: number;
  /**
   * Remote mode: attach to the simulation of a Node server (`quadsim serve`) at this WebSocket URL
   * (`ws://host:port/ws`; `http(s):` and page-relative URLs are converted) instead of starting a
   * worker. The page shows the server's scene; `scene` and `speed`, when given, are sent to the
   * server after attaching (they change it for every browser watching).
   */
  readonly server?: string;
  /**
   * Controller modules (ES modules of this page's origin; relative URLs resolve against the page) to
   * load into the simulation's worker before the first scene: each default-exports (or exports as
   * `controllers`) an object of kind name → controller factory, which scenes may then name in
   * `initial.drones[].controller.kind` (docs/control.md). The `controllers` event reports the kinds
   * registered and any module that failed. Not in remote mode (the server's simulation runs its own).
   */
  readonly controllerModules?: readonly string[];
  /**
   * Threads the simulation may run on, 1 … 16: the worker and its shard workers (README,
   * "Embedding": only in a cross-origin-isolated page; elsewhere one worker, whatever this says). Given,
   * every scene of at least this many drones is sharded; left out, the worker takes the browser's cores
   * (at most 8) for scenes of 200 drones or more. Not in remote mode.
   */
  readonly threads?: number;
}

export type LoadResult =
  | { readonly ok: true; readonly scene: SceneInfo }
  | { readonly ok: false; readonly problems: readonly SceneProblem[] };

/** Options of {@link Simulator.command}. */
export interface CommandOptions {
  /** Who sends it (shown in the console); default `api`. */
  readonly source?: CommandSource;
}

export interface SimulatorEvents {
  /**
   * A command this simulator received, whoever sent it: once when it is sent (`reply` undefined),
   * once when it is answered (`reply` set). `seq` pairs the two. Commands of other browsers on the
   * same server (`source` `remote`) are announced by the server at a bounded rate: `missed` counts
   * the commands it left out since its last announcement (any browser's, this one's too).
   */
  command: {
    readonly seq: number;
    readonly text: string;
    readonly source: CommandSource;
    readonly reply: string | undefined;
    readonly missed?: number;
  };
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
  /** The controller modules of `controllerModules` loaded: the kinds they registered, and what failed. */
  controllers: { readonly kinds: readonly string[]; readonly problems: readonly string[] };
  /** The worker died or threw; `restart()` recovers. */
  error: { readonly message: string };
}

export type Unsubscribe = () => void;

export interface Simulator {
  loadScene(scene: string | object): Promise<LoadResult>;
  /**
   * One line of the command language; resolves with the reply text (`ok`, a value, `error …`).
   * Every command is also announced as a `command` event, marked with `options.source`.
   */
  command(text: string, options?: CommandOptions): Promise<string>;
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
