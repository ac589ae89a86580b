/**
 * Broad phase for drone–drone contacts: a uniform 3-D grid hashed into a fixed table, with one linked
 * list per bucket (`head` per bucket, `next` per drone, preallocated `Int32Array`s). Each call rebuilds
 * it in O(n) and tests each drone against the drones of its 27 neighbouring cells. No allocation per
 * call. Pairs come out in the order a brute-force double loop would give them (i ascending, then j
 * ascending), so results are deterministic and truncation keeps the same prefix.
 */

const HASH_X = 73856093;
const HASH_Y = 19349663;
const HASH_Z = 83492791;
const MAX_BUCKETS = 1 << 20;
/** Cell coordinates below this magnitude add ±1 exactly (and their keys i·count + j stay exact). */
const HALF_PASS_MAX_CELL = 2 ** 50;

/** Contact pairs among many drones (world ENU, m). Reusable: one instance per simulation. */
export class DroneGrid {
  /** Largest number of drones per call. */
  readonly capacity: number;
  /** Grid cell edge, m. Keep it ≥ 2 × the largest radius; larger radii are still handled (more cells). */
  readonly cellSizeM: number;
  readonly #mask: number;
  /** First drone of each bucket, −1 when empty. */
  readonly #head: Int32Array;
  /** Next drone in the same bucket, −1 at the end. */
  readonly #next: Int32Array;
  /** Integer cell coordinates per drone (stride 3), as doubles so huge coordinates compare exactly. */
  readonly #cell: Float64Array;
  /** Partners j > i of the current drone i, before sorting. */
  readonly #scratch: Int32Array;
  /** Pairs found by the half-neighbourhood pass, as i·count + j (i < j), before sorting. */
  readonly #keys: Float64Array;
  /** The largest radius of the current call's drones, m. */
  #maxR = 0;

  /**
   * @param capacity the largest `count` that `findContacts` will be given (≥ 0).
   * @param cellSizeM grid cell edge, m (> 0), ideally ≥ 2 × the largest drone radius.
   */
  constructor(capacity: number, cellSizeM: number) {
    if (!(capacity >= 0) || !Number.isInteger(capacity)) throw new RangeError('DroneGrid: bad capacity');
    if (!(cellSizeM > 0) || !Number.isFinite(cellSizeM)) throw new RangeError('DroneGrid: bad cell size');
    this.capacity = capacity;
    this.cellSizeM = cellSizeM;
    // ~8 buckets per drone keeps chains short (most neighbour probes hit an empty bucket).
    let size = 64;
    while (size < 8 * capacity && size < MAX_BUCKETS) size *= 2;
    this.#mask = size - 1;
    this.#head = new Int32Array(size);
    this.#next = new Int32Array(Math.max(1, capacity));
    this.#cell = new Float64Array(Math.max(1, capacity) * 3);
    this.#scratch = new Int32Array(Math.max(1, capacity));
    this.#keys = new Float64Array(Math.max(64, 4 * capacity));
  }

  #hash(cx: number, cy: number, cz: number): number {
    return (Math.imul(cx, HASH_X) ^ Math.imul(cy, HASH_Y) ^ Math.imul(cz, HASH_Z)) & this.#mask;
  }

  /**
   * Writes into `outPairs` the pairs (i, j), i < j, of non-skipped drones whose centres are closer than
   * the sum of their radii (`dx² + dy² + dz² < (rᵢ + rⱼ)²` with `rᵢ + rⱼ > 0`), as `outPairs[2k] = i,
   * outPairs[2k + 1] = j`, ordered by i then j. Returns the number of pairs written, at most
   * `floor(outPairs.length / 2)` (the first ones in that order). Drones with a non-finite coordinate
   * touch nothing.
   * @param positions drone centres, world ENU m: drone i at `positions[i·stride + 0..2]` = x, y, z.
   * @param stride numbers per drone in `positions` (≥ 3).
   * @param count number of drones (≤ capacity).
   * @param radii contact radius per drone, m.
   * @param skip 1 = ignore this drone (e.g. resting or crashed); missing entries count as 0.
   */
  findContacts(
    positions: Float64Array,
    stride: number,
    count: number,
    radii: Float64Array,
    skip: Uint8Array,
    outPairs: Int32Array,
  ): number {
    if (count > this.capacity) throw new RangeError('DroneGrid: count exceeds capacity');
    const cs = this.cellSizeM;
    const head = this.#head;
    const next = this.#next;
    const cell = this.#cell;
    head.fill(-1);
    let maxR = 0;
    let maxCell = 0;
    for (let i = count - 1; i >= 0; i--) {
      next[i] = -1;
      if ((skip[i] ?? 0) === 1) continue;
      const p = i * stride;
      const x = positions[p] ?? NaN;
      const y = positions[p + 1] ?? NaN;
      const z = positions[p + 2] ?? NaN;
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
      const r = radii[i] ?? 0;
      if (r > maxR) maxR = r;
      const cx = Math.floor(x / cs);
      const cy = Math.floor(y / cs);
      const cz = Math.floor(z / cs);
      cell[i * 3] = cx;
      cell[i * 3 + 1] = cy;
      cell[i * 3 + 2] = cz;
      const big = Math.max(Math.abs(cx), Math.abs(cy), Math.abs(cz));
      if (big > maxCell) maxCell = big;
      // Inserting from the end keeps each list in ascending drone order.
      const b = this.#hash(cx, cy, cz);
      next[i] = head[b] ?? -1;
      head[b] = i;
    }
    // Contacts need distance < rᵢ + rⱼ ≤ 2·maxR: cells within `reach` on each axis cover that.
    // Past a few thousand cells per drone a plain scan of the later drones is cheaper (and bounded).
    this.#maxR = maxR;
    const reach = Math.max(1, Math.ceil((2 * maxR) / cs));
    const scan = !((2 * reach + 1) ** 3 <= Math.max(27, count));
    const capPairs = Math.floor(outPairs.length / 2);
    // Neighbours one cell away at coordinates where cell arithmetic is exact: the half-neighbourhood
    // pass visits 14 cells per drone instead of 27 (each pair found once, then put in order).
    if (reach === 1 && !scan && maxCell < HALF_PASS_MAX_CELL) {
      const found = this.#halfPass(count, positions, stride, radii, skip);
      if (found >= 0) return this.#writeSorted(found, count, outPairs, capPairs);
    }
    let written = 0;
    for (let i = 0; i < count && written < capPairs; i++) {
      if ((skip[i] ?? 0) === 1) continue;
      const p = i * stride;
      const xi = positions[p] ?? NaN;
      const yi = positions[p + 1] ?? NaN;
      const zi = positions[p + 2] ?? NaN;
      if (!Number.isFinite(xi) || !Number.isFinite(yi) || !Number.isFinite(zi)) continue;
      const ri = radii[i] ?? 0;
      const found = scan
        ? this.#scanPartners(i, count, xi, yi, zi, ri, positions, stride, radii, skip)
        : this.#partners(i, reach, positions, stride, radii);
      if (found === 0) continue;
      sortAscending(this.#scratch, found);
      for (let k = 0; k < found && written < capPairs; k++) {
        outPairs[2 * written] = i;
        outPairs[2 * written + 1] = this.#scratch[k] ?? 0;
        written++;
      }
    }
    return written;
  }

  /**
   * Collects into `#scratch` the drones j > i in contact with drone i; returns how many. Drone i's
   * position and radius are read here, not passed: numbers passed to a call that is not inlined are
   * boxed, once per drone.
   */
  #partners(i: number, reach: number, positions: Float64Array, stride: number, radii: Float64Array): number {
    const xi = positions[i * stride] ?? NaN;
    const yi = positions[i * stride + 1] ?? NaN;
    const zi = positions[i * stride + 2] ?? NaN;
    const ri = radii[i] ?? 0;
    const cell = this.#cell;
    const head = this.#head;
    const next = this.#next;
    const scratch = this.#scratch;
    const mask = this.#mask;
    const cx = cell[i * 3] ?? 0;
    const cy = cell[i * 3 + 1] ?? 0;
    const cz = cell[i * 3 + 2] ?? 0;
    let found = 0;
    // Skipping an offset whose cell equals the previous one (lost integer steps at huge coordinates)
    // keeps every neighbour cell visited once, so no pair is found twice. The hash is built per axis.
    for (let dx = -reach; dx <= reach; dx++) {
      const nx = cx + dx;
      if (dx > -reach && nx === cx + dx - 1) continue;
      const hx = Math.imul(nx, HASH_X);
      for (let dy = -reach; dy <= reach; dy++) {
        const ny = cy + dy;
        if (dy > -reach && ny === cy + dy - 1) continue;
        const hxy = hx ^ Math.imul(ny, HASH_Y);
        for (let dz = -reach; dz <= reach; dz++) {
          const nz = cz + dz;
          if (dz > -reach && nz === cz + dz - 1) continue;
          let j = head[(hxy ^ Math.imul(nz, HASH_Z)) & mask] ?? -1;
          for (; j !== -1; j = next[j] ?? -1) {
            if (j <= i) continue;
            // A bucket may mix cells (hash collisions): take j only from the cell being visited.
            if (cell[j * 3] !== nx || cell[j * 3 + 1] !== ny || cell[j * 3 + 2] !== nz) continue;
            if (touching(positions, j * stride, xi, yi, zi, ri + (radii[j] ?? 0))) scratch[found++] = j;
          }
        }
      }
    }
    return found;
  }

  /**
   * Every contact pair, each found once, as keys i·count + j (i < j) in `#keys`: drone i against the
   * later drones of its own cell and every drone of the 13 neighbour cells after its own (in x, then y,
   * then z order); the other 13 neighbours find it from their side. Returns how many, or −1 when
   * `#keys` is too small (the full pass answers then).
   */
  #halfPass(
    count: number,
    positions: Float64Array,
    stride: number,
    radii: Float64Array,
    skip: Uint8Array,
  ): number {
    const keys = this.#keys;
    let found = 0;
    for (let i = 0; i < count; i++) {
      if ((skip[i] ?? 0) === 1) continue;
      const p = i * stride;
      if (
        !Number.isFinite(positions[p] ?? NaN) ||
        !Number.isFinite(positions[p + 1] ?? NaN) ||
        !Number.isFinite(positions[p + 2] ?? NaN)
      )
        continue;
      const n = this.#forwardPartners(i, positions, stride, radii);
      if (found + n > keys.length) return -1;
      const scratch = this.#scratch;
      for (let k = 0; k < n; k++) {
        const j = scratch[k] ?? 0;
        keys[found++] = j > i ? i * count + j : j * count + i;
      }
    }
    return found;
  }

  /**
   * Drone i's partners (any index) in its own cell (j > i) and its 13 forward neighbour cells — of
   * those, only the cells across a face drone i is nearer to than its radius plus the largest (a
   * partner across a face is at least the face's distance away on that axis): with cells of twice the
   * contact distance, one side per axis.
   */
  #forwardPartners(i: number, positions: Float64Array, stride: number, radii: Float64Array): number {
    const xi = positions[i * stride] ?? NaN;
    const yi = positions[i * stride + 1] ?? NaN;
    const zi = positions[i * stride + 2] ?? NaN;
    const ri = radii[i] ?? 0;
    const cell = this.#cell;
    const head = this.#head;
    const next = this.#next;
    const scratch = this.#scratch;
    const mask = this.#mask;
    const cs = this.cellSizeM;
    const cx = cell[i * 3] ?? 0;
    const cy = cell[i * 3 + 1] ?? 0;
    const cz = cell[i * 3 + 2] ?? 0;
    // How near a face must be to hold a partner beyond it, with a margin far above the rounding of
    // the cell arithmetic (a drone just below a face may be put in the cell above it).
    const near = ri + this.#maxR + 1e-9 * (cs + Math.abs(xi) + Math.abs(yi) + Math.abs(zi));
    const lowY = yi - cy * cs <= near;
    const highY = (cy + 1) * cs - yi <= near;
    const lowZ = zi - cz * cs <= near;
    const highZ = (cz + 1) * cs - zi <= near;
    const dxEnd = (cx + 1) * cs - xi <= near ? 1 : 0;
    let found = 0;
    for (let dx = 0; dx <= dxEnd; dx++) {
      const nx = cx + dx;
      const hx = Math.imul(nx, HASH_X);
      for (let dy = dx === 0 ? 0 : -1; dy <= 1; dy++) {
        if ((dy === -1 && !lowY) || (dy === 1 && !highY)) continue;
        const ny = cy + dy;
        const hxy = hx ^ Math.imul(ny, HASH_Y);
        for (let dz = dx === 0 && dy === 0 ? 0 : -1; dz <= 1; dz++) {
          if ((dz === -1 && !lowZ) || (dz === 1 && !highZ)) continue;
          const nz = cz + dz;
          const own = dx === 0 && dy === 0 && dz === 0;
          let j = head[(hxy ^ Math.imul(nz, HASH_Z)) & mask] ?? -1;
          for (; j !== -1; j = next[j] ?? -1) {
            if (own && j <= i) continue;
            // A bucket may mix cells (hash collisions): take j only from the cell being visited.
            if (cell[j * 3] !== nx || cell[j * 3 + 1] !== ny || cell[j * 3 + 2] !== nz) continue;
            if (touching(positions, j * stride, xi, yi, zi, ri + (radii[j] ?? 0))) scratch[found++] = j;
          }
        }
      }
    }
    return found;
  }

  /** The first `capPairs` of the `found` keys in (i, j) order, into `outPairs`; returns how many. */
  #writeSorted(found: number, count: number, outPairs: Int32Array, capPairs: number): number {
    if (found === 0) return 0;
    const keys = found === 1 ? this.#keys : this.#keys.subarray(0, found).sort();
    const written = found < capPairs ? found : capPairs;
    for (let k = 0; k < written; k++) {
      const key = keys[k] ?? 0;
      const i = Math.floor(key / count);
      outPairs[2 * k] = i;
      outPairs[2 * k + 1] = key - i * count;
    }
    return written;
  }

  /** Slow path for huge radii: every later, non-skipped, finite drone j (already ascending). */
  #scanPartners(
    i: number,
    count: number,
    xi: number,
    yi: number,
    zi: number,
    ri: number,
    positions: Float64Array,
    stride: number,
    radii: Float64Array,
    skip: Uint8Array,
  ): number {
    let found = 0;
    for (let j = i + 1; j < count; j++) {
      if ((skip[j] ?? 0) === 1) continue;
      const q = j * stride;
      const finite =
        Number.isFinite(positions[q] ?? NaN) &&
        Number.isFinite(positions[q + 1] ?? NaN) &&
        Number.isFinite(positions[q + 2] ?? NaN);
      if (finite && touching(positions, q, xi, yi, zi, ri + (radii[j] ?? 0))) this.#scratch[found++] = j;
    }
    return found;
  }
}

/** The contact test: squared centre distance below the squared (positive) radius sum. */
function touching(
  positions: Float64Array,
  q: number,
  xi: number,
  yi: number,
  zi: number,
  rs: number,
): boolean {
  const ex = (positions[q] ?? 0) - xi;
  const ey = (positions[q + 1] ?? 0) - yi;
  const ez = (positions[q + 2] ?? 0) - zi;
  return rs > 0 && ex * ex + ey * ey + ez * ez < rs * rs;
}

/** Insertion sort of `a[0 .. n)`: the partner lists are short. */
function sortAscending(a: Int32Array, n: number): void {
  for (let k = 1; k < n; k++) {
    const v = a[k] ?? 0;
    let m = k - 1;
    while (m >= 0 && (a[m] ?? 0) > v) {
      a[m + 1] = a[m] ?? 0;
      m--;
    }
    a[m + 1] = v;
  }
}
