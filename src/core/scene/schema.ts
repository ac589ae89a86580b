/**
 * The scene file schema, defined once in code (paper §4.4): the configuration file's four parts —
 * metadata, environment, initial scene, weather — plus an optional simulation block. Strict objects
 * (unknown keys are errors); every field is described with its unit for the exported JSON Schema.
 * Units are SI except where the name says otherwise (`…Deg`, `…CmPerS`); positions are world ENU
 * (x east, y north, z up), m. Defaults are applied by `load.ts` and documented here (`SCENE_DEFAULTS`).
 */
import { z } from 'zod/mini';
import { AIRFRAMES, DEFAULT_AIRFRAME_NAME } from '../vehicle/airframe.ts';
import { checkDroneList, checkWindChanges, isRecord, isWholeMultiple } from './checks.ts';
import { controllerSchema } from './controller.ts';
import {
  described,
  describeValue,
  list,
  oneOf,
  optionalAngleDeg,
  quantity,
  text,
  worldPoint,
} from './fields.ts';
import { checkFormations } from './formationChecks.ts';
import { formationsSchema } from './formations.ts';
import { idSchema } from './ids.ts';
import { checkDronesClearOfObstacles } from './obstacleChecks.ts';
import { checkMissionPads, missionPadsSchema } from './missionPads.ts';
import { obstaclesSchema } from './obstacles.ts';
import {
  airframeNameSchema,
  airframeOverridesSchema,
  checkLift,
  checkMergedAirframe,
  mergeAirframe,
} from './overrides.ts';

export { RESERVED_DRONE_IDS } from './ids.ts';

/** Defaults the loader applies to omitted fields. */
export const SCENE_DEFAULTS = {
  /** Physics step, s (docs/frames-and-units.md, "Time": 1 ms). */
  physicsStepS: 0.001,
  /** Control period, s (paper: 20 ms). */
  controlPeriodS: 0.02,
  /** Seed of the scene's random generator (turbulence). */
  seed: 1,
  /** Dryden turbulence length scale, m. */
  turbulenceLengthScaleM: 200,
  /** Gravity, m/s² (paper Table 2). */
  gravityMps2: 9.8,
  /** Weather intensity when omitted: 0 for clear, 0.5 for rain, snow, fog. */
  clearIntensity: 0,
  weatherIntensity: 0.5,
} as const;

const metadataSchema = described(
  z.strictObject({
    name: text(1, 100, 'Scene name shown in the page, 1–100 characters.'),
    description: z.optional(text(0, 10000, 'Free text about the scene.')),
    author: z.optional(text(0, 200, 'Who wrote the scene.')),
    version: z.optional(
      quantity({ unit: '', min: 1, integer: true, description: 'Version of this scene file' }),
    ),
  }),
  'Metadata of the scene file itself (paper §4.4).',
);

const simulationSchema = described(
  z
    .strictObject({
      physicsStepS: z.optional(
        quantity({
          unit: 's',
          min: 1e-4,
          max: 0.01,
          default: SCENE_DEFAULTS.physicsStepS,
          description: 'Fixed physics step',
        }),
      ),
      controlPeriodS: z.optional(
        quantity({
          unit: 's',
          min: 0.005,
          max: 0.1,
          default: SCENE_DEFAULTS.controlPeriodS,
          description: 'Fixed control period, an integer multiple of physicsStepS (paper: 20 ms)',
        }),
      ),
      seed: z.optional(
        quantity({
          unit: '',
          min: 0,
          integer: true,
          default: SCENE_DEFAULTS.seed,
          description: 'Seed of the random generator (turbulence); same scene + seed + commands → same run',
        }),
      ),
    })
    .check(
      z.superRefine((sim, ctx) => {
        const step = sim.physicsStepS ?? SCENE_DEFAULTS.physicsStepS;
        const period = sim.controlPeriodS ?? SCENE_DEFAULTS.controlPeriodS;
        if (!isWholeMultiple(period, step)) {
          ctx.addIssue({
            code: 'custom',
            path: ['controlPeriodS'],
            input: period,
            message: `expected an integer multiple of physicsStepS = ${step} s, got ${describeValue(period)}`,
          });
        }
      }),
    ),
  'Time stepping of the simulation; every field optional.',
);

const windSpeed = (description: string) => quantity({ unit: 'm/s', min: 0, max: 60, description });
const windFrom = (description: string) => quantity({ unit: '°', min: 0, max: 360, description });

const windChangeSchema = described(
  z.strictObject({
    atS: quantity({ unit: 's', min: 0, description: 'Simulated time at which the steady wind changes' }),
    speedMps: windSpeed('New steady wind speed'),
    fromDeg: windFrom('New compass direction the wind blows FROM: 0 north, 90 east, 180 south, 270 west'),
  }),
  'A sudden change of the steady wind (paper Figures 11, 17–20).',
);

const turbulenceSchema = described(
  z
    .strictObject({
      intensityMps: quantity({
        unit: 'm/s',
        min: 0,
        max: 20,
        description: 'Standard deviation of each gust component',
      }),
      lengthScaleM: z.optional(
        quantity({
          unit: 'm',
          min: 1,
          max: 2000,
          default: SCENE_DEFAULTS.turbulenceLengthScaleM,
          description: 'Turbulence length scale L of the first-order model (Dryden: from the height)',
        }),
      ),
      model: z.optional(
        oneOf(
          ['first-order', 'dryden'],
          'Turbulence model: "first-order" (default; one isotropic gust for all drones) or "dryden" (MIL-F-8785C spectra per drone, intensityMps = σ_w, lengths from the height; docs/physics.md).',
        ),
      ),
    })
    .check(
      z.superRefine((t, ctx) => {
        if (t.model === 'dryden' && t.lengthScaleM !== undefined) {
          ctx.addIssue({
            code: 'custom',
            path: ['lengthScaleM'],
            input: t.lengthScaleM,
            message:
              "the Dryden model's length scales follow from the height: remove lengthScaleM, or use model 'first-order'",
          });
        }
      }),
    ),
  'Seeded turbulence on top of the steady wind (seed: simulation.seed).',
);

const windSchema = described(
  z.strictObject({
    speedMps: windSpeed('Steady wind speed'),
    fromDeg: windFrom(
      'Compass direction the wind blows FROM: 0 north, 90 east, 180 south, 270 west ("west wind" = 270)',
    ),
    changes: z.optional(
      described(
        z
          .array(windChangeSchema, {
            error: (i) => `expected an array of wind changes, got ${describeValue(i.input)}`,
          })
          .check(
            z.superRefine(
              (changes, ctx) => {
                for (const p of checkWindChanges(changes))
                  ctx.addIssue({ code: 'custom', path: [...p.path], message: p.message });
              },
              { when: () => true },
            ),
          ),
        'Timeline of sudden changes, sorted by atS (strictly increasing).',
      ),
    ),
    turbulence: z.optional(turbulenceSchema),
  }),
  'Wind (paper §3.4): a steady wind, a timeline of changes, optional turbulence. Default: calm.',
);

const environmentSchema = described(
  z.strictObject({
    temperatureC: z.optional(quantity({ unit: '°C', min: -60, max: 60, description: 'Air temperature' })),
    pressureKPa: z.optional(quantity({ unit: 'kPa', min: 30, max: 110, description: 'Static air pressure' })),
    humidityPercent: z.optional(quantity({ unit: '%', min: 0, max: 100, description: 'Relative humidity' })),
    altitudeM: z.optional(
      quantity({ unit: 'm', min: -500, max: 10000, description: 'Altitude of the ground above sea level' }),
    ),
    densityKgPerM3: z.optional(quantity({ unit: 'kg/m³', min: 0.3, max: 1.6, description: 'Air density ρ' })),
    wind: z.optional(windSchema),
  }),
  'Environment (paper §3.4, §4.7): any of temperature, pressure, humidity, altitude, density may be omitted and is then estimated (paper Figure 9).',
);

const flag = (description: string) =>
  z.optional(
    described(
      z.boolean({ error: (i) => `expected true or false, got ${describeValue(i.input)}` }),
      `${description} Default false.`,
    ),
  );

const gravitySchema = z.optional(
  quantity({
    unit: 'm/s²',
    min: 0.1,
    max: 30,
    default: SCENE_DEFAULTS.gravityMps2,
    description: 'Gravitational acceleration (paper Table 2: 9.8)',
  }),
);

const physicsSchema = described(
  z.strictObject({
    gravityMps2: gravitySchema,
    groundEffect: flag(
      'Ground effect on every rotor: thrust × 1/(1 − (R/4z)²) near the surface below it (Cheeseman & Bennett).',
    ),
    downwash: flag(
      'Downwash: the wake of each drone (momentum theory, round turbulent jet) blows on the drones below it.',
    ),
    atmosphereWithHeight: flag(
      "Air that thins with height: each drone's density, temperature and pressure follow the ISA from the ground values.",
    ),
  }),
  'Physics beyond the paper (docs/physics.md, "Beyond the paper"); every field optional, everything off by default (the paper\'s model).',
);

const droneIdSchema = idSchema(
  'drone id',
  'Drone id used as the command prefix: a lowercase letter then [a-z0-9_-], ≤ 32 characters, not "all".',
);

const positionSchema = worldPoint(
  'World ENU z (up) above the ground; > 0 = starts hovering',
  'Initial position, world ENU (x east, y north, z up), m; default the origin. z > 0 starts hovering there.',
);

const droneSchema = described(
  z
    .strictObject({
      id: droneIdSchema,
      airframe: z.optional(airframeNameSchema),
      overrides: z.optional(airframeOverridesSchema),
      position: z.optional(positionSchema),
      yawDeg: optionalAngleDeg(
        'Initial heading, ENU: counter-clockwise from east (0 = facing east, 90 = north)',
      ),
      controller: z.optional(controllerSchema),
    })
    .check(
      z.superRefine((drone, ctx) => {
        if (drone.overrides === undefined) return;
        const base = AIRFRAMES[drone.airframe ?? DEFAULT_AIRFRAME_NAME];
        if (base === undefined) return;
        for (const p of checkMergedAirframe(mergeAirframe(base, drone.overrides), drone.overrides)) {
          ctx.addIssue({ code: 'custom', path: ['overrides', ...p.path], message: p.message });
        }
      }),
    ),
  'One drone of the initial scene: id, airframe (+ overrides), pose, controller.',
);

const dronesSchema = list(droneSchema, 1, 1000, 'drones', 'The drones, 1–1000, ids unique.').check(
  z.superRefine(
    (drones, ctx) => {
      for (const p of checkDroneList(drones))
        ctx.addIssue({ code: 'custom', path: [...p.path], message: p.message });
    },
    { when: () => true },
  ),
);

/** The parts of `initial` (paper §4.4): drones, obstacles, formations. */
const initialShape = {
  drones: dronesSchema,
  obstacles: z.optional(obstaclesSchema),
  formations: z.optional(formationsSchema),
  missionPads: z.optional(missionPadsSchema),
};

const initialSchema = described(
  z.strictObject(initialShape).check(
    z.superRefine(
      (initial, ctx) => {
        const problems = [
          ...checkDronesClearOfObstacles(initial),
          ...checkFormations(initial),
          ...checkMissionPads(initial),
        ];
        for (const p of problems) ctx.addIssue({ code: 'custom', path: [...p.path], message: p.message });
      },
      { when: () => true },
    ),
  ),
  'The initial scene (paper §4.4): the drones placed at start, the obstacles, the formations the drones fly in, and the mission pads.',
);

const weatherSchema = described(
  z.strictObject({
    kind: oneOf(
      ['clear', 'rain', 'snow', 'fog'],
      'Weather kind, shown by the view and used by the environment estimate.',
    ),
    intensity: z.optional(
      quantity({
        unit: '',
        min: 0,
        max: 1,
        description: 'Weather intensity; default 0 for clear, 0.5 otherwise',
      }),
    ),
  }),
  'Basic weather information (paper §4.4).',
);

/** The whole scene file (paper §4.4). Parse with `parseScene` (load.ts), which also applies defaults. */
export const sceneSchema = z
  .strictObject({
    $schema: z.optional(described(z.string(), 'Path or URL of this JSON Schema (for editors); ignored.')),
    metadata: metadataSchema,
    simulation: z.optional(simulationSchema),
    physics: z.optional(physicsSchema),
    environment: environmentSchema,
    initial: initialSchema,
    weather: weatherSchema,
  })
  .check(
    z.superRefine(
      (scene, ctx) => {
        // Every drone must lift itself at the scene's gravity (a bad gravity is its own field's problem).
        const physics: unknown = scene.physics;
        const gravity = gravitySchema.safeParse(isRecord(physics) ? physics['gravityMps2'] : undefined);
        const initial: unknown = scene.initial;
        if (!gravity.success || !isRecord(initial)) return;
        for (const p of checkLift(initial['drones'], gravity.data ?? SCENE_DEFAULTS.gravityMps2)) {
          ctx.addIssue({ code: 'custom', path: ['initial', 'drones', ...p.path], message: p.message });
        }
      },
      { when: () => true },
    ),
    z.meta({
      title: 'quadsim scene',
      description:
        'A quadsim scene (Lu & Xing 2022, §4.4): metadata, environment, initial scene, weather, optional simulation settings. SI units unless a name says otherwise; world frame ENU (x east, y north, z up).',
    }),
  );

/** The scene as written in a file (before defaults). */
export type SceneFile = z.input<typeof sceneSchema>;
/** The scene as validated by zod (before defaults are resolved). */
export type ParsedSceneFile = z.output<typeof sceneSchema>;
