/**
 * CAPT (Turpin, Michael & Kumar, IJRR 2014): with the least-sum-of-squares assignment and synchronised
 * straight-line motion, starts and goals each ≥ 2√2·R apart ⇒ members never closer than 2R.
 */
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { assignSlots } from '../../../src/core/formation/assignment.ts';
import { lerpPoint, slotWorld } from '../../../src/core/formation/pose.ts';
import { minSlotSeparationM, slotOffsets } from '../../../src/core/formation/shapes.ts';
import type { SlotOffset } from '../../../src/core/formation/shapes.ts';
import type { FormationShape } from '../../../src/core/formation/types.ts';
import {
  APC_450_AIRFRAME,
  collisionRadiusM,
  minFormationSpacingM,
} from '../../../src/core/vehicle/airframe.ts';

type P = [number, number, number];
const STEPS = 200;
const EPS = 1e-9;

/** Least pairwise distance over s = k/STEPS, k = 0…STEPS, of synchronised straight-line motion. */
function sampledMinDistance(
  starts: readonly P[],
  goals: readonly P[],
  assignment: readonly number[],
): number {
  const n = starts.length;
  const pos = Array.from({ length: n }, () => new Float64Array(3));
  let best = Infinity;
  for (let k = 0; k <= STEPS; k++) {
    const s = k / STEPS;
    for (let i = 0; i < n; i++) {
      lerpPoint(starts[i] ?? [0, 0, 0], goals[assignment[i] ?? -1] ?? [NaN, NaN, NaN], s, pos[i] ?? []);
    }
    for (let i = 0; i < n; i++) {
      for (let j = i + 1; j < n; j++) {
        const a = pos[i] ?? [];
        const b = pos[j] ?? [];
        best = Math.min(
          best,
          Math.hypot((a[0] ?? 0) - (b[0] ?? 0), (a[1] ?? 0) - (b[1] ?? 0), (a[2] ?? 0) - (b[2] ?? 0)),
        );
      }
    }
  }
  return best;
}

/** Exact least pairwise distance over s ∈ [0, 1]: the relative position is linear in s. */
function exactMinDistance(starts: readonly P[], goals: readonly P[], assignment: readonly number[]): number {
  let best = Infinity;
  for (let i = 0; i < starts.length; i++) {
    for (let j = i + 1; j < starts.length; j++) {
      const a0 = starts[i] ?? [0, 0, 0];
      const b0 = starts[j] ?? [0, 0, 0];
      const ag = goals[assignment[i] ?? -1] ?? [NaN, NaN, NaN];
      const bg = goals[assignment[j] ?? -1] ?? [NaN, NaN, NaN];
      const d0 = [a0[0] - b0[0], a0[1] - b0[1], a0[2] - b0[2]] as const;
      const e = [ag[0] - bg[0] - d0[0], ag[1] - bg[1] - d0[1], ag[2] - bg[2] - d0[2]] as const;
      const ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
      const s = ee === 0 ? 0 : Math.min(1, Math.max(0, -(d0[0] * e[0] + d0[1] * e[1] + d0[2] * e[2]) / ee));
      best = Math.min(best, Math.hypot(d0[0] + s * e[0], d0[1] + s * e[1], d0[2] + s * e[2]));
    }
  }
  return best;
}

/** Greedy thinning: keep each point that is ≥ minSep from every point kept before it. */
function thin(points: readonly P[], minSep: number): P[] {
  const kept: P[] = [];
  for (const p of points) {
    if (kept.every((q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) >= minSep)) kept.push(p);
  }
  return kept;
}

const unit = fc.double({ min: -1, max: 1, noNaN: true });
const rawPoints = (planar: boolean): fc.Arbitrary<P[]> =>
  fc.array(fc.tuple(unit, unit, planar ? fc.constant(0) : unit), { minLength: 2, maxLength: 40 });

/** A random point set pairwise ≥ minSep apart: thinned scatter, or a shape at exactly minSep. */
const separatedSet = (minSep: number, planar: boolean): fc.Arbitrary<P[]> =>
  fc.oneof(
    fc.tuple(rawPoints(planar), fc.double({ min: 1.5, max: 5, noNaN: true })).map(([raw, k]) =>
      thin(
        raw.map((p) => [p[0] * k * minSep, p[1] * k * minSep, p[2] * k * minSep]),
        minSep,
      ),
    ),
    fc
      .record({
        shape: fc.constantFrom<FormationShape>('line', 'column', 'v', 'grid', 'circle'),
        n: fc.integer({ min: 2, max: 12 }),
        x: fc.double({ min: -3, max: 3, noNaN: true }),
        y: fc.double({ min: -3, max: 3, noNaN: true }),
        heading: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      })
      .map(({ shape, n, x, y, heading }) => {
        const r = slotOffsets(shape, n, minSep);
        const offsets: SlotOffset[] = r.ok ? r.value : [];
        return offsets.map((o) => slotWorld([x, y, 0], heading, o, [0, 0, 0] as P));
      }),
  );

const captCase = fc
  .record({ radius: fc.double({ min: 0.1, max: 0.5, noNaN: true }), planar: fc.boolean() })
  .chain(({ radius, planar }) => {
    const minSep = 2 * Math.SQRT2 * radius;
    return fc.record({
      radius: fc.constant(radius),
      starts: separatedSet(minSep, planar),
      goals: separatedSet(minSep, planar),
    });
  })
  .map(({ radius, starts, goals }) => {
    const n = Math.min(starts.length, goals.length);
    // Square problems and, when goals outnumber starts, rectangular ones (surplus goals stay empty).
    return { radius, starts: starts.slice(0, n), goals: goals.length > n ? goals : goals.slice(0, n) };
  });

describe('CAPT: optimal assignment + synchronised straight lines keep members ≥ 2R apart', () => {
  it('random separated start and goal sets, R ∈ [0.1, 0.5] (fast-check)', () => {
    fc.assert(
      fc.property(captCase, ({ radius, starts, goals }) => {
        const minSep = 2 * Math.SQRT2 * radius;
        expect(minSlotSeparationM(starts)).toBeGreaterThanOrEqual(minSep - EPS);
        expect(minSlotSeparationM(goals)).toBeGreaterThanOrEqual(minSep - EPS);
        const a = assignSlots(starts, goals);
        expect(sampledMinDistance(starts, goals, a)).toBeGreaterThanOrEqual(2 * radius - EPS);
        expect(exactMinDistance(starts, goals, a)).toBeGreaterThanOrEqual(2 * radius - EPS);
      }),
      { numRuns: 300 },
    );
  });

  it('the check has teeth: a crossing (non-optimal) assignment collides', () => {
    const starts: P[] = [
      [0, 0, 0],
      [3, 0, 0],
    ];
    const goals: P[] = [
      [3, 0, 0],
      [0, 0, 0],
    ];
    expect(sampledMinDistance(starts, goals, [0, 1])).toBe(0); // they meet at s = ½
    expect(exactMinDistance(starts, goals, [0, 1])).toBe(0);
    expect(assignSlots(starts, goals)).toEqual([1, 0]); // nobody moves
    expect(exactMinDistance(starts, goals, [1, 0])).toBe(3);
  });
});

describe('V → line reshape of 7 members at 1.5 m (Table 2 airframe)', () => {
  const radius = collisionRadiusM(APC_450_AIRFRAME);
  const slotsAt = (shape: FormationShape, ref: P, heading: number): P[] => {
    const r = slotOffsets(shape, 7, 1.5);
    if (!r.ok) throw new Error(r.error);
    return r.value.map((o) => slotWorld(ref, heading, o, [0, 0, 0] as P));
  };

  it('uses the collision radius 0.225 + 0.127 = 0.352 m; 1.5 m is above the CAPT bound', () => {
    expect(radius).toBeCloseTo(0.352, 12);
    expect(minFormationSpacingM(APC_450_AIRFRAME)).toBeCloseTo(2 * Math.SQRT2 * 0.352, 12);
    expect(minFormationSpacingM(APC_450_AIRFRAME)).toBeLessThan(1.5);
  });

  for (const [label, ref, heading, toRef, toHeading] of [
    ['in place', [0, 0, 2], 0, [0, 0, 2], 0],
    ['in place, heading 0.7 rad', [4, -3, 2], 0.7, [4, -3, 2], 0.7],
    ['while moving 5 m ahead and turning 90°', [0, 0, 2], 0, [5, 0, 2], Math.PI / 2],
  ] as const) {
    it(`keeps every pair ≥ 2·0.352 m apart (${label})`, () => {
      const starts = slotsAt('v', [...ref], heading);
      const goals = slotsAt('line', [...toRef], toHeading);
      const a = assignSlots(starts, goals);
      expect(new Set(a).size).toBe(7);
      expect(sampledMinDistance(starts, goals, a)).toBeGreaterThanOrEqual(2 * 0.352);
      expect(exactMinDistance(starts, goals, a)).toBeGreaterThanOrEqual(2 * 0.352);
    });
  }
});
