/**
 * Obstacles of the initial scene (paper §4.4: "the quadrotor object and obstacle objects will be placed
 * in the scene"): boxes and vertical cylinders standing on their base, world ENU (x east, y north,
 * z up), m. The schema of `initial.obstacles` and its resolution into `Obstacle` (world/types.ts).
 */
import { z } from 'zod/mini';
import type { Obstacle } from '../world/types.ts';
import { described, describeValue, list, optionalAngleDeg, quantity, text, worldPoint } from './fields.ts';

/** Most obstacles a scene may hold. */
export const MAX_OBSTACLES = 1000;

const DEG_TO_RAD = Math.PI / 180;

/** A CSS hex colour, `#rgb` or `#rrggbb` (either case). */
const COLOUR_PATTERN = /^#(?:[0-9a-fA-F]{3}|[0-9a-fA-F]{6})$/;

const nameSchema = text(1, 64, 'Name shown in the view and in error messages, 1–64 characters.');

const colourSchema = described(
  z.string({ error: (i) => `expected a CSS hex colour string, got ${describeValue(i.input)}` }).check(
    z.regex(COLOUR_PATTERN, {
      error: (i) => `expected a CSS hex colour "#rgb" or "#rrggbb", got ${describeValue(i.input)}`,
    }),
  ),
  'Colour for the view, CSS hex "#rgb" or "#rrggbb"; default: the view chooses.',
);

const basePosition = worldPoint(
  'World ENU z (up) of the base above the ground plane',
  'Centre of the BASE (bottom face), world ENU (x east, y north, z up), m.',
);

const extent = (axis: string) =>
  quantity({ unit: 'm', min: 0, minExclusive: true, max: 100000, description: `Full extent along ${axis}` });

const boxSchema = described(
  z.strictObject({
    kind: described(z.literal('box'), 'A box standing on its base.'),
    name: z.optional(nameSchema),
    colour: z.optional(colourSchema),
    position: basePosition,
    size: described(
      z.strictObject({
        x: extent("the box's own x (east before yaw)"),
        y: extent("the box's own y (north before yaw)"),
        z: quantity({ unit: 'm', min: 0, minExclusive: true, max: 10000, description: 'Height' }),
      }),
      'Full extents of the box before yaw, m, each > 0.',
    ),
    yawDeg: optionalAngleDeg(
      'Rotation about the vertical through the base centre, counter-clockwise from east',
    ),
  }),
  'A box obstacle (paper §4.4): base centre, size, yaw.',
);

const cylinderSchema = described(
  z.strictObject({
    kind: described(z.literal('cylinder'), 'A vertical cylinder standing on its base.'),
    name: z.optional(nameSchema),
    colour: z.optional(colourSchema),
    position: basePosition,
    radiusM: quantity({ unit: 'm', min: 0, minExclusive: true, max: 10000, description: 'Radius' }),
    heightM: quantity({ unit: 'm', min: 0, minExclusive: true, max: 10000, description: 'Height' }),
  }),
  'A vertical cylinder obstacle (paper §4.4): base centre, radius, height.',
);

const kindOf = (input: unknown): unknown =>
  typeof input === 'object' && input !== null && !Array.isArray(input)
    ? (input as Record<string, unknown>)['kind']
    : undefined;

const obstacleSchema = described(
  z.discriminatedUnion('kind', [boxSchema, cylinderSchema], {
    error: (i) =>
      i.code === 'invalid_union'
        ? `expected kind "box" or "cylinder", got ${describeValue(kindOf(i.input))}`
        : `expected an obstacle object, got ${describeValue(i.input)}`,
  }),
  'One obstacle, by "kind": "box" or "cylinder". Solid: a drone may rest on its top only.',
);

/** `initial.obstacles`: at most 1000 boxes and cylinders (paper §4.4). */
export const obstaclesSchema = list(
  obstacleSchema,
  0,
  MAX_OBSTACLES,
  'obstacles',
  `Obstacles (paper §4.4), 0–${MAX_OBSTACLES} boxes and cylinders; default none. A drone must not start inside or touching one.`,
);

/** One `initial.obstacles` entry as validated (before resolution into an Obstacle). */
export type ObstacleEntry = z.output<typeof obstacleSchema>;

/** A validated obstacle entry as the runtime `Obstacle` (yaw in rad; world ENU, m). */
export function resolveObstacle(o: ObstacleEntry): Obstacle {
  const baseCentreM = [o.position.x, o.position.y, o.position.z] as const;
  if (o.kind === 'box') {
    return {
      kind: 'box',
      name: o.name,
      colour: o.colour,
      baseCentreM,
      sizeM: [o.size.x, o.size.y, o.size.z],
      yawRad: (o.yawDeg ?? 0) * DEG_TO_RAD,
    };
  }
  return {
    kind: 'cylinder',
    name: o.name,
    colour: o.colour,
    baseCentreM,
    radiusM: o.radiusM,
    heightM: o.heightM,
  };
}
