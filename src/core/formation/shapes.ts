/**
 * Slot offsets of the formation shapes, in the formation frame (x forward along the heading, y left,
 * z up), m. Slot i belongs to member i (`FormationSpec.members` order). All built-in shapes are flat
 * (z = 0); `offsets` may use z.
 *
 * | shape     | slot i (n members, spacing s)                                                         | reference point          | nearest neighbours |
 * |-----------|---------------------------------------------------------------------------------------|--------------------------|--------------------|
 * | `line`    | abreast: (0, (i − (n−1)/2)·s, 0) — slot 0 on the right, slot n−1 on the left           | centre of the line       | s                  |
 * | `column`  | file: (−i·s, 0, 0)                                                                     | leader (slot 0)          | s                  |
 * | `v`       | wedge: slot 0 at (0, 0, 0); slot i ≥ 1 is k = ⌈i/2⌉ places down the right arm (i odd) or the left arm (i even), arms going back at 45°: (−k·s/√2, ∓k·s/√2, 0) | leader (slot 0) | s (along each arm) |
 * | `grid`    | c = ⌈√n⌉ abreast per row, row r = ⌊i/c⌋, column j = i mod c: (−r·s, (j − (c−1)/2)·s, 0); a short last row keeps the columns aligned | centre of the front row | s |
 * | `circle`  | R = s / (2·sin(π/n)), θ = 2π·i/n counter-clockwise from forward: (R·cos θ, R·sin θ, 0); n = 1 → (0, 0, 0) | centre of the circle | s (around the ring) |
 * | `offsets` | the explicit list, one per member (spacing ignored)                                   | as given                 | as given           |
 *
 * For a collision-free reshape (CAPT, see `assignment.ts`) the spacing should be at least
 * `minFormationSpacingM(airframe)` = 2√2 collision radii; check explicit offsets with
 * {@link minSlotSeparationM}.
 */

import { err, ok } from '../result.ts';
import type { Result } from '../result.ts';
import type { FormationShape, FormationSpec } from './types.ts';

/** A point in the formation frame (x forward, y left, z up), m. */
export type SlotOffset = [number, number, number];

const finite3 = (p: readonly number[]): boolean =>
  p.length === 3 && Number.isFinite(p[0]) && Number.isFinite(p[1]) && Number.isFinite(p[2]);

/**
 * The slot offsets of `count` members in a shape, formation frame, m (see the module table).
 *
 * @param shape the formation shape.
 * @param count number of members, an integer ≥ 1.
 * @param spacingM distance between neighbouring slots, m, finite and > 0 (ignored for `offsets`).
 * @param explicit the slots for `offsets`, formation frame, m: exactly `count` finite points
 *   (ignored by the other shapes).
 * @returns fresh offsets (the caller may keep them), or the reason they cannot be built.
 */
export function slotOffsets(
  shape: FormationShape,
  count: number,
  spacingM: number,
  explicit?: readonly (readonly [number, number, number])[],
): Result<SlotOffset[], string> {
  if (!Number.isInteger(count) || count < 1) {
    return err(`formation needs a whole number of members ≥ 1, got ${String(count)}`);
  }
  if (shape === 'offsets') {
    if (explicit === undefined) return err('shape "offsets" needs an explicit list of offsets');
    if (explicit.length !== count) {
      return err(`shape "offsets" has ${String(explicit.length)} offsets for ${String(count)} members`);
    }
    const out: SlotOffset[] = [];
    for (let i = 0; i < count; i++) {
      const p = explicit[i];
      if (p === undefined || !finite3(p)) return err(`offset ${String(i)} is not three finite numbers`);
      out.push([p[0], p[1], p[2]]);
    }
    return ok(out);
  }
  if (!Number.isFinite(spacingM) || spacingM <= 0) {
    return err(`formation spacing must be a finite number > 0 m, got ${String(spacingM)}`);
  }
  const s = spacingM;
  const out: SlotOffset[] = [];
  switch (shape) {
    case 'line':
      for (let i = 0; i < count; i++) out.push([0, (i - (count - 1) / 2) * s, 0]);
      break;
    case 'column':
      for (let i = 0; i < count; i++) out.push([i === 0 ? 0 : -i * s, 0, 0]);
      break;
    case 'v': {
      const d = s / Math.SQRT2;
      out.push([0, 0, 0]);
      for (let i = 1; i < count; i++) {
        const k = Math.ceil(i / 2);
        out.push([-k * d, i % 2 === 1 ? -k * d : k * d, 0]);
      }
      break;
    }
    case 'grid': {
      const cols = Math.ceil(Math.sqrt(count));
      for (let i = 0; i < count; i++) {
        const r = Math.floor(i / cols);
        out.push([r === 0 ? 0 : -r * s, ((i % cols) - (cols - 1) / 2) * s, 0]);
      }
      break;
    }
    case 'circle': {
      if (count === 1) {
        out.push([0, 0, 0]);
        break;
      }
      const radius = s / (2 * Math.sin(Math.PI / count));
      for (let i = 0; i < count; i++) {
        const theta = (2 * Math.PI * i) / count;
        out.push([radius * Math.cos(theta), radius * Math.sin(theta), 0]);
      }
      break;
    }
  }
  return ok(out);
}

/** The slot offsets of a formation spec, formation frame, m: {@link slotOffsets} on its fields. */
export function slotOffsetsForSpec(spec: FormationSpec): Result<SlotOffset[], string> {
  return slotOffsets(spec.shape, spec.members.length, spec.spacingM, spec.offsetsM);
}

/**
 * Distance between the closest pair of slots (3-vectors: tuples, `number[]` or `Float64Array`), m (any
 * frame, as long as all points share it);
 * `Infinity` for fewer than two slots. O(n²).
 */
export function minSlotSeparationM(offsets: readonly ArrayLike<number>[]): number {
  let best = Infinity;
  for (let i = 0; i < offsets.length; i++) {
    const a = offsets[i];
    if (a === undefined) continue;
    for (let j = i + 1; j < offsets.length; j++) {
      const b = offsets[j];
      if (b === undefined) continue;
      const d = Math.hypot((a[0] ?? 0) - (b[0] ?? 0), (a[1] ?? 0) - (b[1] ?? 0), (a[2] ?? 0) - (b[2] ?? 0));
      if (d < best) best = d;
    }
  }
  return best;
}
