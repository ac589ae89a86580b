/**
 * Formations of the initial scene (paper §1 and §4.4: multi-aircraft formation flight): the schema of
 * `initial.formations` and its resolution into `FormationSpec` (formation/types.ts). A formation is a
 * virtual rigid body — a reference point (world ENU, m) with a heading (rad, counter-clockwise from
 * east) — and one slot per member in its own frame (x forward along the heading, y left, z up, m).
 * Members keep the start positions their drone entries give: the simulation assembles them into their
 * slots when the formation first moves. The cross-checks are in formationChecks.ts.
 */
import { z } from 'zod/mini';
import type { FormationShape, FormationSpec } from '../formation/types.ts';
import { minFormationSpacingM } from '../vehicle/airframe.ts';
import { described, list, oneOf, optionalAngleDeg, quantity, worldPoint } from './fields.ts';
import { idSchema } from './ids.ts';
import type { SceneDrone } from './scene.ts';

/** Most formations a scene may hold. */
export const MAX_FORMATIONS = 100;
/** Largest formation spacing, m (the `formation` command has the same limit). */
export const MAX_FORMATION_SPACING_M = 100;

const DEG_TO_RAD = Math.PI / 180;

/** The shapes a scene may give, in FORMATION_SHAPES order (a test keeps them equal). */
export const SCENE_FORMATION_SHAPES = [
  'line',
  'column',
  'v',
  'grid',
  'circle',
  'offsets',
] as const satisfies readonly FormationShape[];

const offsetAxis = (description: string) =>
  quantity({ unit: 'm', min: -10000, max: 10000, description: `Formation frame ${description}` });

const offsetSchema = described(
  z.strictObject({
    x: offsetAxis('x (forward, along the heading)'),
    y: offsetAxis('y (left)'),
    z: offsetAxis('z (up)'),
  }),
  'One slot relative to the reference point, formation frame (x forward, y left, z up), m.',
);

const formationSchema = described(
  z.strictObject({
    id: idSchema(
      'formation id',
      'Formation id, the command prefix of the whole formation: drone-id syntax, distinct from every drone id and formation id.',
    ),
    members: list(
      idSchema('drone id', 'Id of a drone of initial.drones; each drone in at most one formation.'),
      1,
      1000,
      'member drone ids',
      'Member drone ids in slot order, ≥ 1, unique.',
    ),
    shape: oneOf(
      SCENE_FORMATION_SHAPES,
      'Shape: line (abreast, across the heading), column (one behind the other), v, grid, circle, or offsets (explicit slots).',
    ),
    spacingM: z.optional(
      quantity({
        unit: 'm',
        min: 0,
        minExclusive: true,
        max: MAX_FORMATION_SPACING_M,
        description:
          'Distance between neighbouring slots, at least minFormationSpacingM of the members; required unless shape is offsets (there default: the least distance between two offsets)',
      }),
    ),
    offsets: z.optional(
      list(
        offsetSchema,
        1,
        1000,
        'offsets',
        'Explicit slots, one per member in member order; required if and only if shape is "offsets".',
      ),
    ),
    reference: z.optional(
      worldPoint(
        'World ENU z (up) of the reference point above the ground',
        "Reference point of the formation, world ENU (x east, y north, z up), m; default the centroid of the members' start positions.",
      ),
    ),
    headingDeg: optionalAngleDeg(
      "Heading of the formation's x axis, counter-clockwise from east (0 = east, 90 = north)",
    ),
  }),
  'One formation (paper §4.4): members, shape and spacing (or offsets), reference, heading.',
);

/** `initial.formations`: at most 100 formations. */
export const formationsSchema = list(
  formationSchema,
  0,
  MAX_FORMATIONS,
  'formations',
  `Formations (multi-aircraft formation flight), 0–${MAX_FORMATIONS}; default none.`,
);

/** One `initial.formations` entry as validated (before resolution into a FormationSpec). */
export type FormationEntry = z.output<typeof formationSchema>;

type Vec3 = readonly [number, number, number];

/** The least distance between two of the points, m; undefined for fewer than two. */
function leastPairDistanceM(points: readonly Vec3[]): number | undefined {
  let least: number | undefined;
  points.forEach((a, j) => {
    for (const b of points.slice(0, j)) {
      const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      if (least === undefined || d < least) least = d;
    }
  });
  return least;
}

/**
 * A validated formation entry (cross-checks passed, so every member is a drone) as a `FormationSpec`:
 * reference default the centroid of the members' start positions, heading default 0, yaw in rad.
 * `offsets` without `spacingM`: spacing = the least distance between two offsets (for a single member,
 * that member's `minFormationSpacingM`), so a later reshape (`formation <id> v`) has a spacing to keep.
 */
export function resolveFormation(
  f: FormationEntry,
  dronesById: ReadonlyMap<string, SceneDrone>,
): FormationSpec {
  const members = f.members.map((id) => dronesById.get(id));
  const starts = members.flatMap((d) => (d === undefined ? [] : [d.positionWorldM]));
  const n = Math.max(starts.length, 1);
  const sum = (axis: 0 | 1 | 2): number => starts.reduce((acc, p) => acc + p[axis], 0) / n;
  const referenceM: Vec3 =
    f.reference === undefined ? [sum(0), sum(1), sum(2)] : [f.reference.x, f.reference.y, f.reference.z];
  const offsetsM = f.offsets?.map((o): Vec3 => [o.x, o.y, o.z]);
  const first = members[0];
  const spacingM =
    f.spacingM ??
    (offsetsM === undefined ? undefined : leastPairDistanceM(offsetsM)) ??
    (first === undefined ? 0 : minFormationSpacingM(first.airframe));
  return {
    id: f.id,
    members: [...f.members],
    shape: f.shape,
    spacingM,
    offsetsM: f.shape === 'offsets' ? offsetsM : undefined,
    referenceM,
    headingRad: (f.headingDeg ?? 0) * DEG_TO_RAD,
  };
}
