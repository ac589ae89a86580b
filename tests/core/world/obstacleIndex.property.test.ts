import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  SUPPORT_TOLERANCE_M,
  distanceToSolidM,
  footprintContains,
  obstacleTopM,
} from '../../../src/core/world/geometry.ts';
import { ObstacleIndex } from '../../../src/core/world/obstacleIndex.ts';
import type { Obstacle } from '../../../src/core/world/types.ts';
import { box, cylinder } from './fixtures.ts';

// ---- brute force, straight from the definitions -------------------------------------------------

function bruteSurfaceBelow(
  obstacles: readonly Obstacle[],
  x: number,
  y: number,
  z: number,
  ground: number,
): number {
  let best = ground;
  for (const o of obstacles) {
    const top = obstacleTopM(o);
    if (top <= z + SUPPORT_TOLERANCE_M && footprintContains(o, x, y, 0)) best = Math.max(best, top);
  }
  return best;
}

function bruteFirstContact(
  obstacles: readonly Obstacle[],
  x: number,
  y: number,
  z: number,
  r: number,
): number {
  for (let i = 0; i < obstacles.length; i++) {
    const o = obstacles[i];
    if (o === undefined) continue;
    const resting = z >= obstacleTopM(o) - SUPPORT_TOLERANCE_M && footprintContains(o, x, y, 0);
    if (!resting && distanceToSolidM(o, x, y, z) < r) return i;
  }
  return -1;
}

// ---- generators ---------------------------------------------------------------------------------

const YAWS = [0, Math.PI / 6, Math.PI / 4, Math.PI / 2, Math.PI, -Math.PI / 3, 2 * Math.PI];
const yaw = fc.oneof(fc.constantFrom(...YAWS), fc.double({ min: -7, max: 7, noNaN: true }));
const size = fc.oneof(fc.constantFrom(0.5, 1, 2, 4), fc.double({ min: 0.05, max: 12, noNaN: true }));
const baseZ = fc.oneof(fc.constant(0), fc.constantFrom(1, 2, 4), fc.double({ min: 0, max: 10, noNaN: true }));

/** An obstacle within `span` m of the origin (or of `offset`, to test big and negative coordinates). */
const obstacle = (span: number, offset: number): fc.Arbitrary<Obstacle> => {
  const c = fc.double({ min: -span, max: span, noNaN: true }).map((v) => v + offset);
  return fc.oneof(
    fc.tuple(c, c, baseZ, size, size, size, yaw).map(([x, y, z, a, b, h, t]) => box(x, y, z, a, b, h, t)),
    fc.tuple(c, c, baseZ, size, size).map(([x, y, z, r, h]) => cylinder(x, y, z, r / 2, h)),
  );
};

interface World {
  obstacles: Obstacle[];
  maxRadius: number;
  cellSizeM: number | undefined;
  tableSize: number | undefined;
}

const world: fc.Arbitrary<World> = fc
  .tuple(fc.constantFrom(15, 60), fc.constantFrom(0, 0, -3e4, 1e5))
  .chain(([span, offset]) =>
    fc.record({
      obstacles: fc.array(obstacle(span, offset), { minLength: 0, maxLength: 40 }),
      maxRadius: fc.constantFrom(0, 0.1, 0.25, 0.5, 2),
      cellSizeM: fc.option(fc.constantFrom(0.3, 1, 2.5, 8, 40), { nil: undefined }),
      tableSize: fc.option(fc.constantFrom(1, 4, 64, 5000), { nil: undefined }),
    }),
  );

type Query = [number, number, number, number];

/**
 * Query points: anywhere, or at an obstacle's feature (centre, edge, corner, top) ± a small offset, so
 * edges, corners and the top tolerance are hit often. Values are [x, y, z, radius-fraction].
 */
function queries(w: World): fc.Arbitrary<Query[]> {
  const small = fc.oneof(fc.constant(0), fc.double({ min: -0.3, max: 0.3, noNaN: true }));
  const frac = fc.oneof(fc.constantFrom(0, 0.5, 1, 1.5), fc.double({ min: 0, max: 1.6, noNaN: true }));
  const free = fc.tuple(
    fc.double({ min: -80, max: 80, noNaN: true }),
    fc.double({ min: -80, max: 80, noNaN: true }),
    fc.double({ min: -1, max: 25, noNaN: true }),
    frac,
  );
  if (w.obstacles.length === 0) return fc.array(free, { maxLength: 30 });
  const near = fc
    .tuple(
      fc.nat(w.obstacles.length - 1),
      fc.constantFrom(-1.0, -0.5, 0, 0.5, 1.0),
      fc.constantFrom(-1.0, 0, 1.0),
      fc.constantFrom(-0.2, 0, 0.5, 1, 1.2),
      small,
      small,
      small,
      frac,
    )
    .map(([k, u, v, h, ex, ey, ez, f]): Query => {
      const o = w.obstacles[k] ?? box(0, 0, 0, 1, 1, 1);
      const [cx, cy, z0] = o.baseCentreM;
      const top = obstacleTopM(o);
      const z = z0 + h * (top - z0) + ez * 0.1;
      if (o.kind === 'cylinder') {
        const a = u * Math.PI + v;
        return [cx + o.radiusM * Math.cos(a) * Math.abs(u) + ex, cy + o.radiusM * Math.sin(a) + ey, z, f];
      }
      const lu = (u * o.sizeM[0]) / 2 + ex;
      const lv = (v * o.sizeM[1]) / 2 + ey;
      const c = Math.cos(o.yawRad);
      const s = Math.sin(o.yawRad);
      return [cx + c * lu - s * lv, cy + s * lu + c * lv, z, f];
    });
  return fc.array(fc.oneof(free, near, near), { maxLength: 30 });
}

const RUNS = { numRuns: 400 };

describe('ObstacleIndex agrees exactly with brute force', () => {
  it('surfaceBelowM and firstContact over random worlds and query points', () => {
    fc.assert(
      fc.property(
        world.chain((w) => fc.tuple(fc.constant(w), queries(w), fc.constantFrom(0, -0.5, 1))),
        ([w, qs, ground]) => {
          const opts = {
            ...(w.cellSizeM === undefined ? {} : { cellSizeM: w.cellSizeM }),
            ...(w.tableSize === undefined ? {} : { tableSize: w.tableSize }),
          };
          const idx = new ObstacleIndex(w.obstacles, w.maxRadius, opts);
          for (const [x, y, z, f] of qs) {
            const r = f * w.maxRadius;
            expect(idx.surfaceBelowM(x, y, z, ground)).toBe(bruteSurfaceBelow(w.obstacles, x, y, z, ground));
            expect(idx.distanceBelowM(x, y, z, ground)).toBe(
              z - bruteSurfaceBelow(w.obstacles, x, y, z, ground),
            );
            expect(idx.firstContact(x, y, z, r)).toBe(bruteFirstContact(w.obstacles, x, y, z, r));
          }
        },
      ),
      RUNS,
    );
  });

  it('many query points against one dense world (queries exercise every bucket)', () => {
    fc.assert(
      fc.property(
        fc.array(obstacle(20, 0), { minLength: 50, maxLength: 120 }),
        fc.array(
          fc.tuple(
            fc.double({ min: -30, max: 30, noNaN: true }),
            fc.double({ min: -30, max: 30, noNaN: true }),
            fc.double({ min: -1, max: 25, noNaN: true }),
          ),
          { minLength: 200, maxLength: 400 },
        ),
        (obstacles, qs) => {
          const idx = new ObstacleIndex(obstacles, 0.3);
          for (const [x, y, z] of qs) {
            expect(idx.surfaceBelowM(x, y, z)).toBe(bruteSurfaceBelow(obstacles, x, y, z, 0));
            expect(idx.firstContact(x, y, z, 0.3)).toBe(bruteFirstContact(obstacles, x, y, z, 0.3));
          }
        },
      ),
      { numRuns: 60 },
    );
  });
});
