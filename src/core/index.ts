/**
 * The core's one front door: everything a host (the Web Worker, the view, the page, the Node CLI and
 * servers) or a library user takes from the pure core comes through here. Modules behind it are
 * internal and may move; lint rejects a host import that reaches past this file.
 *
 * Units are SI throughout (m, s, kg, rad, N, rad/s); the world frame is ENU (x east, y north, z up),
 * the body frame FLU (x forward, y left, z up). Tello units (cm, degrees, cm/s) exist only in the
 * command text and its replies.
 */

// Errors as values.
export type { Result } from './result.ts';

// The simulation: drones, obstacles and formations of a scene stepped together (paper Figure 5).
export {
  Simulation,
  type Reply,
  type SimEvent,
  type SimEventKind,
  type SimulationOptions,
} from './sim/simulation.ts';
export type { FlightPhase } from './sim/drone.ts';
export { FLIGHT_PHASES } from './sim/droneSteps.ts';
export type { DroneView } from './sim/droneView.ts';
export { ScriptRunner } from './sim/scriptRunner.ts';
export { FleetShard, fleetStorageBytes } from './sim/fleetShard.ts';
export {
  formatTelemetryRow,
  readTelemetry,
  TELEMETRY_COLUMNS,
  TELEMETRY_HEADER,
  telemetryColumnIndex,
  telemetryRow,
  type TelemetryColumn,
  type TelemetrySource,
} from './sim/telemetry.ts';
export type { EnvironmentView, WindReading } from './environment/environment.ts';

// Scenes (paper §4.4): the schema, the loader and the resolved scene.
export {
  formatSceneProblems,
  jsonPath,
  parseScene,
  parseSceneText,
  SCENE_DEFAULTS,
  sceneJsonSchema,
  sceneJsonSchemaText,
  sceneSchema,
  type ParsedSceneFile,
  type Scene,
  type SceneDrone,
  type SceneFile,
  type SceneMetadata,
  type SceneProblem,
  type SimulationSettings,
} from './scene/index.ts';

// The command language (paper Table 3, Tello SDK 2.0 and extensions).
export {
  isEnvironmentCommand,
  isFormationCommand,
  type Command,
  type DroneCommand,
  type EnvironmentCommand,
  type FormationCommand,
  type ParsedCommand,
  type ReadQuery,
  type Target,
  type WeatherKind,
} from './commands/command.ts';
export { parseCommandLine } from './commands/parse.ts';
/** The strict number reader of the command language (the CLI reads its options with it too). */
export { readArg, type NumberSpec } from './commands/parseTokens.ts';
export type { Range } from './commands/limits.ts';
export { COMMAND_HELP, type CommandHelp } from './commands/help.ts';
export {
  checkScriptTargets,
  parseScript,
  parseScriptLines,
  type ScriptLine,
  type ScriptParse,
  type ScriptProblem,
} from './commands/script.ts';

export type { CommandSetpoint } from './tasks/setpoint.ts';

// Controllers: the contract, the built-in kinds, user kinds (docs/control.md).
export type {
  Controller,
  ControllerContext,
  ControllerFactory,
  ControllerInput,
  ControllerOutput,
  ControllerSetpoint,
  ControllerState,
} from './control/controller.ts';
export { createControllerOutput } from './control/controller.ts';
export {
  checkGains,
  resolveGains,
  userControllerRegistry,
  type ControllerKind,
  type ControllerRegistry,
  type GainSpec,
  type UserController,
} from './control/kinds.ts';
export { BUILT_IN_CONTROLLERS, DEFAULT_CONTROLLER_KIND, TUNED_CASCADE_GAINS } from './control/builtins.ts';
export { TABLE_4_GAINS, type CascadeGains } from './control/gains.ts';
export type { PidGains } from './control/pid.ts';

// Airframes (paper Table 2 and a Tello-like one) and the rigid-body state layout.
export {
  AIRFRAMES,
  APC_450_AIRFRAME,
  DEFAULT_AIRFRAME_NAME,
  GRAVITY_MPS2,
  REFERENCE_DENSITY_KG_PER_M3,
  TELLO_AIRFRAME,
  type Airframe,
  type FrameLayout,
  type MoveProfile,
} from './vehicle/airframe.ts';
export {
  PX,
  PY,
  PZ,
  QW,
  QX,
  QY,
  QZ,
  ROTOR0,
  STATE_SIZE,
  VX,
  VY,
  VZ,
  WX,
  WY,
  WZ,
  type StateView,
} from './vehicle/state.ts';

// World geometry the view draws.
export type { Obstacle } from './world/types.ts';

// Mission pads (Tello EDU): the pads of a scene, their frames and what a drone's cameras see.
export {
  MISSION_PAD_IDS,
  type MissionPad,
  type PadDetectionSettings,
  type PadDirection,
  type PadRef,
} from './pads/types.ts';
export {
  FORWARD_HALF_FOV_TAN,
  PAD_DETECTION,
  padToWorld,
  padsSeen,
  seenDownward,
  seenForward,
  worldToPad,
  type PadViewer,
} from './pads/geometry.ts';
export { padStateFields, type PadStateFields } from './pads/reading.ts';

// Angles and attitude.
export { DEG_PER_RAD, RAD_PER_DEG, wrapPi } from './math/angles.ts';
export { eulerFromQuaternion, type EulerZyx } from './math/quaternion.ts';
