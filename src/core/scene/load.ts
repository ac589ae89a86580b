/**
 * Scene loading (paper §4.4: "the configuration file … is transferred into the model in the form of
 * JSON"): validate against `sceneSchema`, report EVERY problem with its JSON path, and resolve the
 * defaults into the typed `Scene` the simulation consumes. Never throws.
 */
import type { z } from 'zod/mini';
import english from 'zod/v4/locales/en.js';
import type { AtmosphereInput, TurbulenceSpec, WindSpec } from '../environment/types.ts';
import { err, ok, type Result } from '../result.ts';
import { AIRFRAMES, DEFAULT_AIRFRAME_NAME } from '../vehicle/airframe.ts';
import { BUILT_IN_CONTROLLERS } from '../control/builtins.ts';
import type { ControllerRegistry } from '../control/kinds.ts';
import { checkControllers, DEFAULT_SCENE_CONTROLLER } from './controller.ts';
import { describeValue } from './fields.ts';
import { resolveFormation } from './formations.ts';
import { resolveObstacle } from './obstacles.ts';
import { resolveMissionPad } from './missionPads.ts';
import { mergeAirframe } from './overrides.ts';
import type { Scene, SceneDrone, SceneMetadata, SceneProblem } from './scene.ts';
import { SCENE_DEFAULTS, sceneSchema, type ParsedSceneFile } from './schema.ts';

export type { Scene, SceneProblem } from './scene.ts';

const IDENTIFIER = /^[A-Za-z_$][A-Za-z0-9_$]*$/;

/** A zod path as a JSON path: `$`, `$.initial.drones[2].id`, `$["odd key"]`. */
export function jsonPath(path: readonly PropertyKey[]): string {
  let out = '$';
  for (const key of path) {
    if (typeof key === 'number') out += `[${key}]`;
    else if (typeof key === 'string' && IDENTIFIER.test(key)) out += `.${key}`;
    else out += `[${JSON.stringify(String(key))}]`;
  }
  return out;
}

const article = (noun: string): string => (/^[aeiou]/.test(noun) ? `an ${noun}` : `a ${noun}`);

/**
 * zod's English messages, for issues neither a field nor `contextualError` words. `zod/mini` sets no
 * locale of its own (classic zod sets this one globally on import): asked for here, the messages are
 * the same in every host, whatever else it imports.
 */
const englishMessage = english().localeError;

/** Fallback messages for issues whose field declares none (objects, plain strings, …). */
const contextualError = (issue: z.core.$ZodRawIssue): string | undefined => {
  if (issue.code === 'invalid_type') {
    const got = issue.input === undefined ? 'nothing (required key missing)' : describeValue(issue.input);
    return `expected ${article(String(issue.expected))}, got ${got}`;
  }
  if (issue.code === 'invalid_value') {
    return `expected one of ${issue.values.map((v) => JSON.stringify(v)).join(', ')}, got ${describeValue(issue.input)}`;
  }
  const message = englishMessage(issue);
  return typeof message === 'string' ? message : message?.message;
};

/** zod issues → scene problems; an unknown-keys issue becomes one problem per key, at the key. */
function toProblems(issues: readonly z.core.$ZodIssue[]): SceneProblem[] {
  const problems: SceneProblem[] = [];
  for (const issue of issues) {
    if (issue.code === 'unrecognized_keys') {
      for (const key of issue.keys) {
        problems.push({ path: jsonPath([...issue.path, key]), message: `unknown key '${key}'` });
      }
    } else {
      problems.push({ path: jsonPath(issue.path), message: issue.message });
    }
  }
  return problems;
}

const DEG_TO_RAD = Math.PI / 180;

function resolveMetadata(m: ParsedSceneFile['metadata']): SceneMetadata {
  return {
    name: m.name,
    ...(m.description === undefined ? {} : { description: m.description }),
    ...(m.author === undefined ? {} : { author: m.author }),
    ...(m.version === undefined ? {} : { version: m.version }),
  };
}

function resolveAtmosphere(e: ParsedSceneFile['environment']): AtmosphereInput {
  return {
    ...(e.temperatureC === undefined ? {} : { temperatureC: e.temperatureC }),
    ...(e.pressureKPa === undefined ? {} : { pressureKPa: e.pressureKPa }),
    ...(e.humidityPercent === undefined ? {} : { humidityPercent: e.humidityPercent }),
    ...(e.altitudeM === undefined ? {} : { altitudeM: e.altitudeM }),
    ...(e.densityKgPerM3 === undefined ? {} : { densityKgPerM3: e.densityKgPerM3 }),
  };
}

function resolveWind(w: ParsedSceneFile['environment']['wind']): WindSpec {
  if (w === undefined) return { speedMps: 0, fromDeg: 0, changes: [], turbulence: undefined };
  const turbulence: TurbulenceSpec | undefined =
    w.turbulence === undefined
      ? undefined
      : {
          intensityMps: w.turbulence.intensityMps,
          lengthScaleM: w.turbulence.lengthScaleM ?? SCENE_DEFAULTS.turbulenceLengthScaleM,
          ...(w.turbulence.model === undefined ? {} : { model: w.turbulence.model }),
        };
  const changes = (w.changes ?? []).map((c) => ({ atS: c.atS, speedMps: c.speedMps, fromDeg: c.fromDeg }));
  return { speedMps: w.speedMps, fromDeg: w.fromDeg, changes, turbulence };
}

function resolveDrone(d: ParsedSceneFile['initial']['drones'][number]): SceneDrone | undefined {
  const base = AIRFRAMES[d.airframe ?? DEFAULT_AIRFRAME_NAME];
  if (base === undefined) return undefined;
  const p = d.position ?? { x: 0, y: 0, z: 0 };
  return {
    id: d.id,
    airframe: mergeAirframe(base, d.overrides),
    positionWorldM: [p.x, p.y, p.z],
    yawRad: (d.yawDeg ?? 0) * DEG_TO_RAD,
    controller:
      d.controller === undefined
        ? DEFAULT_SCENE_CONTROLLER
        : {
            kind: d.controller.kind ?? DEFAULT_SCENE_CONTROLLER.kind,
            gains: { ...(d.controller.gains ?? {}) },
          },
  };
}

/** The validated file with every default applied (paper §4.4's four parts + simulation settings). */
function resolveScene(file: ParsedSceneFile): Result<Scene, SceneProblem[]> {
  const drones: SceneDrone[] = [];
  const problems: SceneProblem[] = [];
  file.initial.drones.forEach((d, i) => {
    const drone = resolveDrone(d);
    if (drone === undefined)
      problems.push({ path: `$.initial.drones[${i}].airframe`, message: 'unknown airframe' });
    else drones.push(drone);
  });
  if (problems.length > 0) return err(problems);
  const dronesById = new Map(drones.map((d) => [d.id, d]));
  const sim = file.simulation ?? {};
  const kind = file.weather.kind;
  return ok({
    metadata: resolveMetadata(file.metadata),
    simulation: {
      physicsStepS: sim.physicsStepS ?? SCENE_DEFAULTS.physicsStepS,
      controlPeriodS: sim.controlPeriodS ?? SCENE_DEFAULTS.controlPeriodS,
      seed: sim.seed ?? SCENE_DEFAULTS.seed,
    },
    physics: {
      gravityMps2: file.physics?.gravityMps2 ?? SCENE_DEFAULTS.gravityMps2,
      groundEffect: file.physics?.groundEffect ?? false,
      downwash: file.physics?.downwash ?? false,
      atmosphereWithHeight: file.physics?.atmosphereWithHeight ?? false,
    },
    atmosphere: resolveAtmosphere(file.environment),
    wind: resolveWind(file.environment.wind),
    weather: {
      kind,
      intensity:
        file.weather.intensity ??
        (kind === 'clear' ? SCENE_DEFAULTS.clearIntensity : SCENE_DEFAULTS.weatherIntensity),
    },
    drones,
    obstacles: (file.initial.obstacles ?? []).map(resolveObstacle),
    formations: (file.initial.formations ?? []).map((f) => resolveFormation(f, dronesById)),
    missionPads: (file.initial.missionPads ?? []).map(resolveMissionPad),
  });
}

/** Options of `parseScene`. */
export interface ParseSceneOptions {
  /**
   * Controller kinds a drone may name besides the built-ins (a host's user controllers); their gains
   * are checked against each kind's table.
   */
  readonly controllers?: ControllerRegistry;
}

/**
 * Validate a scene value (already-parsed JSON) and resolve it (paper §4.4). Returns every problem,
 * each with a JSON path starting at `$`, or the fully-defaulted `Scene`. Never throws.
 */
export function parseScene(json: unknown, options: ParseSceneOptions = {}): Result<Scene, SceneProblem[]> {
  try {
    const registry: ControllerRegistry =
      options.controllers === undefined
        ? BUILT_IN_CONTROLLERS
        : new Map([...BUILT_IN_CONTROLLERS, ...options.controllers]);
    const controllerProblems = checkControllers(json, registry);
    const parsed = sceneSchema.safeParse(json, { error: contextualError });
    if (!parsed.success || controllerProblems.length > 0) {
      const problems = [...(parsed.success ? [] : toProblems(parsed.error.issues)), ...controllerProblems];
      return err(problems.length > 0 ? problems : [{ path: '$', message: 'invalid scene' }]);
    }
    return resolveScene(parsed.data);
  } catch (e) {
    return err([
      { path: '$', message: `could not validate the scene: ${e instanceof Error ? e.message : String(e)}` },
    ]);
  }
}

/** Parse scene JSON text; a syntax error is one problem at `$` with the parser's message. Never throws. */
export function parseSceneText(text: string, options: ParseSceneOptions = {}): Result<Scene, SceneProblem[]> {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    return err([{ path: '$', message: `invalid JSON: ${e instanceof Error ? e.message : String(e)}` }]);
  }
  return parseScene(json, options);
}

/** One line per problem: `<path>: <message>`. */
export function formatSceneProblems(problems: readonly SceneProblem[]): string {
  return problems.map((p) => `${p.path}: ${p.message}`).join('\n');
}
