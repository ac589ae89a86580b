/**
 * Per-drone airframe overrides in a scene (paper §4.4 initial scene; Table 2 is the default airframe):
 * any `Airframe` field except `name`, same names and units, each with a physical range — except the
 * two speeds of the `speed` command, given in cm/s as the command takes them (`speedRangeCmPerS`,
 * `defaultSpeedCmPerS`) and converted to the airframe's m/s here — plus the checks that need the
 * merged airframe (it can lift itself at the scene's gravity; the speed range holds the default speed).
 */
import { z } from 'zod/mini';
import { cmPerSFromMps, mpsFromCmPerS, tidyTelloNumber } from '../commands/telloUnits.ts';
import { AIRFRAMES, DEFAULT_AIRFRAME_NAME, type Airframe } from '../vehicle/airframe.ts';
import { isRecord } from './checks.ts';
import { described, numberTuple3, oneOf, quantity } from './fields.ts';

const positive = (unit: string, max: number, description: string) =>
  quantity({ unit, min: 0, minExclusive: true, max, description });

const speedCmPerS = quantity({ unit: 'cm/s', min: 10, max: 1000, description: 'Speed' });

/** Airframe fields a scene gives in other units, and the names it gives them by. */
type SpeedFields = 'speedRangeMps' | 'defaultSpeedMps';
type OverrideKey = Exclude<keyof Airframe, 'name' | SpeedFields> | 'speedRangeCmPerS' | 'defaultSpeedCmPerS';

/** Zod fields of the overrides; `satisfies` keeps them in step with every `Airframe` field but `name`. */
const overrideFields = {
  massKg: quantity({ unit: 'kg', min: 0.01, max: 100, description: 'Total mass' }),
  inertiaKgM2: numberTuple3(
    positive('kg·m²', 10, 'Principal moment of inertia'),
    'Principal moments of inertia about the CoG, body FLU (x forward, y left, z up), [Jx, Jy, Jz] in kg·m², each > 0.',
  ),
  armLengthM: quantity({ unit: 'm', min: 0.02, max: 2, description: 'Motor-to-centre distance R' }),
  thrustCoefficient: positive('N/(rad/s)²', 0.01, 'Thrust coefficient K_T at ρ0 = 1.293 kg/m³ (paper eq. 4)'),
  torqueCoefficient: positive('N·m/(rad/s)²', 0.001, 'Counter-torque coefficient K_Q at ρ0 (paper eq. 5)'),
  rotorInertiaKgM2: quantity({
    unit: 'kg·m²',
    min: 0,
    max: 0.1,
    description: 'Motor + propeller inertia J_M about the spin axis (paper eq. 6); 0 = no gyroscopic moment',
  }),
  dragCoefficient: quantity({
    unit: 'N/(m/s)',
    min: 0,
    max: 10,
    description: 'Linear air-drag coefficient C_drag at ρ0 (paper eq. 10); 0 switches drag off',
  }),
  maxRotorSpeedRadPerS: positive('rad/s', 10000, 'Maximum rotor speed n_max'),
  maxHorizontalSpeedMps: positive('m/s', 50, 'Maximum horizontal speed v_h,max'),
  maxVerticalSpeedMps: positive('m/s', 20, 'Vertical speed limit of the controller'),
  cogOffsetM: numberTuple3(
    quantity({ unit: 'm', min: -0.1, max: 0.1, description: 'CoG offset component' }),
    'Offset of the centre of gravity from the geometric centre, body FLU, [x, y, z] in m, each within ±0.1 m (paper eq. 9 d).',
  ),
  motorTimeConstantS: quantity({
    unit: 's',
    min: 0,
    max: 0.5,
    description: 'First-order motor time constant; 0 = rotor speeds follow commands at once',
  }),
  propellerRadiusM: positive('m', 1, 'Propeller radius'),
  rotorHeightM: quantity({
    unit: 'm',
    min: 0,
    max: 1,
    description: 'Height of the rotor discs above the surface the drone rests on (ground effect)',
  }),
  sideThrustScale: quantity({
    unit: '',
    min: 0,
    max: 5,
    description: 'Scale of the paper Table 1 rotor side thrust (1 = APC 10×4.7SF; 0 switches it off)',
  }),
  frame: oneOf(['x', 'plus'], 'Frame layout: "x" (default) or "plus" (+ frame, paper §2).'),
  moveProfile: oneOf(
    ['step', 'trajectory'],
    'How moves fly: "step" (the paper: the setpoint jumps to the target) or "trajectory" (a Tello: the setpoint travels to it at the commanded speed).',
  ),
  takeoffHeightM: positive('m', 20, 'Height above the surface that `takeoff` climbs to'),
  speedRangeCmPerS: described(
    z.tuple([speedCmPerS, speedCmPerS], {
      error: () => 'expected [min, max] speeds in cm/s, each in [10, 1000]',
    }),
    'Allowed range of the `speed` command, [min, max] in cm/s, 10 ≤ min < max ≤ 1000.',
  ),
  defaultSpeedCmPerS: quantity({
    unit: 'cm/s',
    min: 10,
    max: 1000,
    description: 'Speed of moves before any `speed` command (within speedRangeCmPerS)',
  }),
  crashSpeedMps: positive('m/s', 50, 'Touching a surface faster than this is a crash'),
  batteryWh: quantity({ unit: 'Wh', min: 0, max: 10000, description: 'Battery energy' }),
  driveEfficiency: positive('', 1, 'Drive efficiency, electrical → shaft power'),
  avionicsPowerW: quantity({ unit: 'W', min: 0, max: 1000, description: 'Power drawn by avionics' }),
} satisfies Record<OverrideKey, z.ZodMiniType>;

/** The `overrides` object of a scene drone (strict: unknown keys are errors). */
export const airframeOverridesSchema = described(
  z.partial(z.strictObject(overrideFields)),
  "Per-drone changes to the named airframe: any Airframe field except name, same names and units (the speed command's speeds in cm/s).",
);

/** A drone's `overrides` as validated (speeds of the `speed` command in cm/s, the rest as Airframe). */
export type AirframeOverrides = z.output<typeof airframeOverridesSchema>;

const airframeNames = Object.keys(AIRFRAMES);

/** Names a scene may give in `airframe` (the keys of AIRFRAMES). */
export const airframeNameSchema = oneOf(
  [DEFAULT_AIRFRAME_NAME, ...airframeNames.filter((n) => n !== DEFAULT_AIRFRAME_NAME)],
  {
    description: `Airframe preset (a key of AIRFRAMES); default "${DEFAULT_AIRFRAME_NAME}" (paper Table 2).`,
    default: DEFAULT_AIRFRAME_NAME,
  },
);

/** Base airframe merged with the given overrides (fields set to `undefined` are ignored); name kept. */
export function mergeAirframe(base: Airframe, overrides: AirframeOverrides | undefined): Airframe {
  if (overrides === undefined) return base;
  const { speedRangeCmPerS, defaultSpeedCmPerS, ...same } = overrides;
  const given = Object.fromEntries(Object.entries(same).filter(([, v]) => v !== undefined));
  const merged: Airframe = { ...base, ...(given as Partial<Airframe>), name: base.name };
  return {
    ...merged,
    speedRangeMps:
      speedRangeCmPerS === undefined
        ? merged.speedRangeMps
        : [mpsFromCmPerS(speedRangeCmPerS[0]), mpsFromCmPerS(speedRangeCmPerS[1])],
    defaultSpeedMps:
      defaultSpeedCmPerS === undefined ? merged.defaultSpeedMps : mpsFromCmPerS(defaultSpeedCmPerS),
  };
}

/** A problem of a merged airframe, with its path relative to the drone's `overrides` object. */
export interface AirframeProblem {
  readonly path: readonly (string | number)[];
  readonly message: string;
}

const round = (x: number): string => (Math.round(x * 100) / 100).toString();

/**
 * Why an airframe cannot lift its weight at `gravityMps2`, m/s² (the scene's `physics.gravityMps2`), or
 * undefined when it can: all four rotors at n_max at ρ0 = 1.293 kg/m³ must lift m·g.
 */
export function liftProblem(airframe: Airframe, gravityMps2: number): string | undefined {
  // K_T is quoted at ρ0 = 1.293 kg/m³, so (ρ/ρ0) = 1 here.
  const maxThrustN = 4 * airframe.thrustCoefficient * airframe.maxRotorSpeedRadPerS ** 2;
  const weightN = airframe.massKg * gravityMps2;
  if (maxThrustN > weightN) return undefined;
  return (
    `cannot lift its weight: max thrust ${round(maxThrustN)} N < weight ${round(weightN)} N ` +
    `(${String(airframe.massKg)} kg at gravity ${String(gravityMps2)} m/s², physics.gravityMps2)`
  );
}

/**
 * The drones of a (possibly invalid) `initial.drones` that cannot lift their weight at `gravityMps2`
 * (`liftProblem`), each at its `overrides`, else at its `airframe` name, else at the drone; paths relative
 * to the list. Entries whose airframe or overrides are themselves invalid are left to their own checks.
 */
export function checkLift(drones: unknown, gravityMps2: number): AirframeProblem[] {
  if (!Array.isArray(drones)) return [];
  const problems: AirframeProblem[] = [];
  drones.forEach((entry: unknown, index) => {
    if (!isRecord(entry)) return;
    const name = entry['airframe'] ?? DEFAULT_AIRFRAME_NAME;
    const base = typeof name === 'string' && Object.hasOwn(AIRFRAMES, name) ? AIRFRAMES[name] : undefined;
    if (base === undefined) return;
    const given = entry['overrides'];
    const overrides = given === undefined ? undefined : airframeOverridesSchema.safeParse(given);
    if (overrides?.success === false) return;
    const message = liftProblem(mergeAirframe(base, overrides?.data), gravityMps2);
    if (message === undefined) return;
    const at = given !== undefined ? 'overrides' : entry['airframe'] !== undefined ? 'airframe' : undefined;
    problems.push({ path: at === undefined ? [index] : [index, at], message });
  });
  return problems;
}

/** Checks of the speeds that need the whole merged airframe: the default speed must lie in the speed range. */
export function checkMergedAirframe(airframe: Airframe, overrides: AirframeOverrides): AirframeProblem[] {
  const problems: AirframeProblem[] = [];
  const [loMps, hiMps] = airframe.speedRangeMps;
  // Messages in the scene's own unit, cm/s.
  const [lo, hi, given] = [loMps, hiMps, airframe.defaultSpeedMps].map((v) =>
    tidyTelloNumber(cmPerSFromMps(v)),
  );
  if (!(loMps < hiMps)) {
    problems.push({
      path: ['speedRangeCmPerS'],
      message: `expected [min, max] with min < max (cm/s), got [${lo}, ${hi}]`,
    });
  } else if (airframe.defaultSpeedMps < loMps || airframe.defaultSpeedMps > hiMps) {
    problems.push({
      path: [overrides.defaultSpeedCmPerS === undefined ? 'speedRangeCmPerS' : 'defaultSpeedCmPerS'],
      message: `expected defaultSpeedCmPerS within speedRangeCmPerS [${lo}, ${hi}] (cm/s), got ${given}`,
    });
  }
  return problems;
}
