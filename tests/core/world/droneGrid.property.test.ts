import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DroneGrid } from '../../../src/core/world/droneGrid.ts';

/** Brute force: every (i, j), i < j, both active and finite, dx² + dy² + dz² < (rᵢ + rⱼ)², rᵢ + rⱼ > 0. */
function brutePairs(
  pos: Float64Array,
  stride: number,
  n: number,
  radii: Float64Array,
  skip: Uint8Array,
): number[] {
  const out: number[] = [];
  const finite = (i: number): boolean => [0, 1, 2].every((k) => Number.isFinite(pos[i * stride + k] ?? NaN));
  for (let i = 0; i < n; i++) {
    if (skip[i] === 1 || !finite(i)) continue;
    for (let j = i + 1; j < n; j++) {
      if (skip[j] === 1 || !finite(j)) continue;
      const ex = (pos[j * stride] ?? 0) - (pos[i * stride] ?? 0);
      const ey = (pos[j * stride + 1] ?? 0) - (pos[i * stride + 1] ?? 0);
      const ez = (pos[j * stride + 2] ?? 0) - (pos[i * stride + 2] ?? 0);
      const rs = (radii[i] ?? 0) + (radii[j] ?? 0);
      if (rs > 0 && ex * ex + ey * ey + ez * ez < rs * rs) out.push(i, j);
    }
  }
  return out;
}

interface Cloud {
  cell: number;
  stride: number;
  xyz: [number, number, number][];
  radii: number[];
  skip: boolean[];
}

/** Coordinates: one cell, a crowded room, cell boundaries (± tiny, negative too), or far apart. */
const coordinate = (cell: number): fc.Arbitrary<number> =>
  fc.oneof(
    fc.double({ min: 0, max: cell * 0.5, noNaN: true }),
    fc.double({ min: -10, max: 10, noNaN: true }),
    fc
      .tuple(fc.integer({ min: -5, max: 5 }), fc.constantFrom(0, 1e-9, -1e-9, 0.01, -0.01))
      .map(([k, e]) => k * cell + e),
    fc.double({ min: -1e6, max: 1e6, noNaN: true }),
  );

const cloud: fc.Arbitrary<Cloud> = fc
  .tuple(fc.constantFrom(0.5, 1, 2, 3.7), fc.constantFrom(3, 4, 13), fc.integer({ min: 0, max: 250 }))
  .chain(([cell, stride, n]) =>
    fc.record({
      cell: fc.constant(cell),
      stride: fc.constant(stride),
      xyz: fc.array(fc.tuple(coordinate(cell), coordinate(cell), coordinate(cell)), {
        minLength: n,
        maxLength: n,
      }),
      radii: fc.array(
        fc.oneof(
          fc.double({ min: 0, max: cell / 2, noNaN: true }),
          fc.constantFrom(0, cell / 2, -0.1),
          // Radii beyond cell / 2 make the grid widen its neighbourhood.
          fc.double({ min: 0, max: cell * 2, noNaN: true }),
        ),
        { minLength: n, maxLength: n },
      ),
      skip: fc.array(fc.boolean(), { minLength: n, maxLength: n }),
    }),
  );

function pack(c: Cloud): { pos: Float64Array; radii: Float64Array; skip: Uint8Array; n: number } {
  const n = c.xyz.length;
  const pos = new Float64Array(n * c.stride).fill(-7);
  c.xyz.forEach(([x, y, z], i) => pos.set([x, y, z], i * c.stride));
  return { pos, radii: Float64Array.from(c.radii), skip: Uint8Array.from(c.skip, (b) => (b ? 1 : 0)), n };
}

describe('DroneGrid agrees exactly with brute force', () => {
  it('random clouds, radii and skips; pairs in brute-force order', () => {
    fc.assert(
      fc.property(cloud, fc.integer({ min: 0, max: 50 }), (c, extra) => {
        const { pos, radii, skip, n } = pack(c);
        const grid = new DroneGrid(n + extra, c.cell);
        const expected = brutePairs(pos, c.stride, n, radii, skip);
        const out = new Int32Array(expected.length + 2).fill(-9);
        const found = grid.findContacts(pos, c.stride, n, radii, skip, out);
        expect(found * 2).toBe(expected.length);
        expect(Array.from(out.subarray(0, 2 * found))).toEqual(expected);
        // Reuse: a second call on the same grid gives the same answer.
        expect(grid.findContacts(pos, c.stride, n, radii, skip, out)).toBe(found);
      }),
      { numRuns: 400 },
    );
  });

  it('a small output buffer keeps the brute-force prefix', () => {
    fc.assert(
      fc.property(cloud, fc.integer({ min: 0, max: 12 }), (c, cap) => {
        const { pos, radii, skip, n } = pack(c);
        const expected = brutePairs(pos, c.stride, n, radii, skip);
        const out = new Int32Array(2 * cap + (cap % 2));
        const found = new DroneGrid(n, c.cell).findContacts(pos, c.stride, n, radii, skip, out);
        expect(found).toBe(Math.min(cap, expected.length / 2));
        expect(Array.from(out.subarray(0, 2 * found))).toEqual(expected.slice(0, 2 * found));
      }),
      { numRuns: 200 },
    );
  });

  it('few drones in a small (64-bucket) table: neighbour cells sharing a bucket never double a pair', () => {
    const near = fc.double({ min: -1.5, max: 1.5, noNaN: true });
    fc.assert(
      fc.property(
        fc.array(fc.tuple(near, near, near, fc.double({ min: 0, max: 0.5, noNaN: true })), {
          minLength: 2,
          maxLength: 8,
        }),
        (drones) => {
          const n = drones.length;
          const pos = Float64Array.from(drones.flatMap(([x, y, z]) => [x, y, z]));
          const radii = Float64Array.from(drones.map((d) => d[3]));
          const skip = new Uint8Array(n);
          const expected = brutePairs(pos, 3, n, radii, skip);
          const out = new Int32Array(n * n);
          const found = new DroneGrid(n, 1).findContacts(pos, 3, n, radii, skip, out);
          expect(Array.from(out.subarray(0, 2 * found))).toEqual(expected);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('cells of twice the contact distance, as the simulation uses: pairs across every face, one side probed', () => {
    // Equal radii r, cells of 4r: a drone probes only the neighbour cells on the side it is near, so
    // pairs straddling faces, edges and corners, just inside and just outside contact, must all hold.
    const r = 0.35;
    const cell = 4 * r;
    const offset = fc.oneof(
      fc.double({ min: -2 * r, max: 2 * r, noNaN: true }),
      fc.constantFrom(-2 * r + 1e-12, 2 * r - 1e-12, 1e-12, -1e-12, 0),
    );
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.integer({ min: -3, max: 3 }),
            fc.integer({ min: -3, max: 3 }),
            fc.integer({ min: -3, max: 3 }),
            offset,
            offset,
            offset,
          ),
          { minLength: 2, maxLength: 60 },
        ),
        (drones) => {
          const n = drones.length;
          // Each drone near a cell corner (k·cell) plus an offset within the contact distance.
          const pos = Float64Array.from(
            drones.flatMap(([i, j, k, a, b, c]) => [i * cell + a, j * cell + b, k * cell + c]),
          );
          const radii = new Float64Array(n).fill(r);
          const skip = new Uint8Array(n);
          const expected = brutePairs(pos, 3, n, radii, skip);
          const out = new Int32Array(n * n);
          const found = new DroneGrid(n, cell).findContacts(pos, 3, n, radii, skip, out);
          expect(Array.from(out.subarray(0, 2 * found))).toEqual(expected);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('hundreds of drones in one cell, and non-finite positions', () => {
    const n = 300;
    const pos = new Float64Array(n * 3);
    for (let i = 0; i < n; i++) pos.set([(i % 7) * 0.01, (i % 5) * 0.01, (i % 3) * 0.01], i * 3);
    pos[3 * 10] = NaN;
    pos[3 * 11 + 2] = Infinity;
    const radii = new Float64Array(n).fill(0.1);
    const skip = new Uint8Array(n);
    skip[0] = 1;
    const expected = brutePairs(pos, 3, n, radii, skip);
    const out = new Int32Array(n * n);
    const found = new DroneGrid(n, 1).findContacts(pos, 3, n, radii, skip, out);
    expect(found).toBe(((n - 3) * (n - 4)) / 2);
    expect(Array.from(out.subarray(0, 2 * found))).toEqual(expected);
  });

  it('rejects a bad capacity, a bad cell size and a count beyond capacity', () => {
    expect(() => new DroneGrid(-1, 1)).toThrow(RangeError);
    expect(() => new DroneGrid(10, 0)).toThrow(RangeError);
    const g = new DroneGrid(2, 1);
    const z = new Float64Array(9);
    expect(() => g.findContacts(z, 3, 3, new Float64Array(3), new Uint8Array(3), new Int32Array(6))).toThrow(
      RangeError,
    );
  });
});
