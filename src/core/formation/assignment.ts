/**
 * Goal assignment for formation changes: which member flies to which slot.
 *
 * {@link assignSlots} minimises the sum of squared start–goal distances exactly (the Hungarian
 * algorithm, Kuhn 1955 / Munkres 1957, in the O(n²·m) shortest-augmenting-path form with dual
 * potentials). That is the assignment of CAPT — Turpin, Michael & Kumar, "CAPT: Concurrent assignment
 * and planning of trajectories for multiple robots", International Journal of Robotics Research 33(1),
 * 2014: if every member moves on the straight line from its start to its assigned goal, all starting
 * and arriving together with the same progress s(t) ∈ [0, 1] (position = start + s·(goal − start)), and
 * the starts are pairwise ≥ 2√2·R apart and the goals pairwise ≥ 2√2·R apart, then no two members ever
 * come closer than 2R (spheres of radius R never touch). `minFormationSpacingM(airframe)` is that
 * bound for R = `collisionRadiusM(airframe)`.
 *
 * Pure and deterministic: no randomness; the same input gives the same output. Ties between equally
 * good augmenting steps go to the lowest goal index, so among exactly tied optima the result depends
 * only on the input order.
 */

/** A position with three finite coordinates (a tuple, `number[]` or `Float64Array`), m. */
type Point = ArrayLike<number>;
const ORIGIN: Point = [0, 0, 0];

const squaredDistance = (a: Point, b: Point): number => {
  const dx = (a[0] ?? 0) - (b[0] ?? 0);
  const dy = (a[1] ?? 0) - (b[1] ?? 0);
  const dz = (a[2] ?? 0) - (b[2] ?? 0);
  return dx * dx + dy * dy + dz * dz;
};

/**
 * The assignment of starts to goals with the least sum of squared distances.
 *
 * @param starts member positions, any common frame, m (three finite coordinates each).
 * @param goals goal positions in the same frame, m (finite); at least as many as `starts` (surplus
 *   goals stay empty).
 * @returns `a` with `a[i]` = the goal index of member i; the `a[i]` are distinct.
 * @throws RangeError if there are fewer goals than starts or a coordinate is not finite (a caller bug:
 *   validate user input before calling).
 */
export function assignSlots(starts: readonly Point[], goals: readonly Point[]): number[] {
  const n = starts.length;
  const m = goals.length;
  if (n > m) throw new RangeError(`assignSlots: ${String(n)} starts but only ${String(m)} goals`);
  for (const list of [starts, goals]) {
    for (const p of list) {
      if (p.length !== 3 || !Number.isFinite(p[0]) || !Number.isFinite(p[1]) || !Number.isFinite(p[2])) {
        throw new RangeError('assignSlots: every point needs three finite coordinates');
      }
    }
  }
  if (n === 0) return [];

  // 1-based arrays; row 0 / column 0 is the virtual start of each augmenting search.
  const u = new Float64Array(n + 1); // row (start) potentials
  const v = new Float64Array(m + 1); // column (goal) potentials
  const rowOfCol = new Int32Array(m + 1); // p[j]: row matched to column j, 0 = free
  const way = new Int32Array(m + 1); // previous column on the alternating path
  const minSlack = new Float64Array(m + 1);
  const used = new Uint8Array(m + 1);

  for (let row = 1; row <= n; row++) {
    rowOfCol[0] = row;
    let j0 = 0;
    minSlack.fill(Infinity);
    used.fill(0);
    do {
      used[j0] = 1;
      const i0 = rowOfCol[j0] ?? 0;
      const start = starts[i0 - 1] ?? ORIGIN;
      const ui0 = u[i0] ?? 0;
      let delta = Infinity;
      let j1 = 0;
      for (let j = 1; j <= m; j++) {
        if (used[j] === 1) continue;
        const cur = squaredDistance(start, goals[j - 1] ?? ORIGIN) - ui0 - (v[j] ?? 0);
        if (cur < (minSlack[j] ?? Infinity)) {
          minSlack[j] = cur;
          way[j] = j0;
        }
        const slack = minSlack[j] ?? Infinity;
        if (slack < delta) {
          delta = slack;
          j1 = j;
        }
      }
      for (let j = 0; j <= m; j++) {
        if (used[j] === 1) {
          const r = rowOfCol[j] ?? 0;
          u[r] = (u[r] ?? 0) + delta;
          v[j] = (v[j] ?? 0) - delta;
        } else {
          minSlack[j] = (minSlack[j] ?? 0) - delta;
        }
      }
      j0 = j1;
    } while ((rowOfCol[j0] ?? 0) !== 0);
    // Flip the alternating path back to the virtual column.
    do {
      const j1 = way[j0] ?? 0;
      rowOfCol[j0] = rowOfCol[j1] ?? 0;
      j0 = j1;
    } while (j0 !== 0);
  }

  const assignment = new Array<number>(n).fill(-1);
  for (let j = 1; j <= m; j++) {
    const r = rowOfCol[j] ?? 0;
    if (r > 0) assignment[r - 1] = j - 1;
  }
  return assignment;
}

/** Sum of squared start–goal distances of an assignment, m² (the quantity {@link assignSlots} minimises). */
export function assignmentCost(
  starts: readonly Point[],
  goals: readonly Point[],
  assignment: readonly number[],
): number {
  let total = 0;
  for (let i = 0; i < starts.length; i++) {
    const s = starts[i];
    const g = goals[assignment[i] ?? -1];
    if (s === undefined || g === undefined) return NaN;
    total += squaredDistance(s, g);
  }
  return total;
}
