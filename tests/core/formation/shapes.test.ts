import { describe, it, expect } from 'vitest';
import { minSlotSeparationM, slotOffsets, slotOffsetsForSpec } from '../../../src/core/formation/shapes.ts';
import type { SlotOffset } from '../../../src/core/formation/shapes.ts';
import { FORMATION_SHAPES } from '../../../src/core/formation/types.ts';
import type { FormationShape, FormationSpec } from '../../../src/core/formation/types.ts';

const slots = (shape: FormationShape, n: number, s: number): SlotOffset[] => {
  const r = slotOffsets(shape, n, s);
  if (!r.ok) throw new Error(r.error);
  return r.value;
};
const expectSlots = (actual: readonly SlotOffset[], expected: readonly SlotOffset[], digits = 12): void => {
  expect(actual).toHaveLength(expected.length);
  expected.forEach((e, i) => e.forEach((c, k) => expect(actual[i]?.[k]).toBeCloseTo(c, digits)));
};
const h = 2 / Math.SQRT2; // s/√2 for s = 2

describe('slotOffsets: exact slots for small n (spacing 2 m)', () => {
  it('line: abreast, centred on the reference, slot 0 on the right', () => {
    expect(slots('line', 1, 2)).toEqual([[0, 0, 0]]);
    expect(slots('line', 2, 2)).toEqual([
      [0, -1, 0],
      [0, 1, 0],
    ]);
    expect(slots('line', 3, 2)).toEqual([
      [0, -2, 0],
      [0, 0, 0],
      [0, 2, 0],
    ]);
    expect(slots('line', 4, 2)).toEqual([
      [0, -3, 0],
      [0, -1, 0],
      [0, 1, 0],
      [0, 3, 0],
    ]);
  });

  it('column: leader at the reference, the others behind', () => {
    expect(slots('column', 1, 2)).toEqual([[0, 0, 0]]);
    expect(slots('column', 3, 2)).toEqual([
      [0, 0, 0],
      [-2, 0, 0],
      [-4, 0, 0],
    ]);
  });

  it('v: leader at the reference, alternating right/left arms going back at 45°', () => {
    expect(slots('v', 1, 2)).toEqual([[0, 0, 0]]);
    expectSlots(slots('v', 5, 2), [
      [0, 0, 0],
      [-h, -h, 0],
      [-h, h, 0],
      [-2 * h, -2 * h, 0],
      [-2 * h, 2 * h, 0],
    ]);
    expectSlots(slots('v', 4, 2), [
      [0, 0, 0],
      [-h, -h, 0],
      [-h, h, 0],
      [-2 * h, -2 * h, 0],
    ]);
  });

  it('grid: rows of ⌈√n⌉ abreast going back, short last row aligned to the columns', () => {
    expect(slots('grid', 1, 2)).toEqual([[0, 0, 0]]);
    expect(slots('grid', 2, 2)).toEqual([
      [0, -1, 0],
      [0, 1, 0],
    ]);
    expect(slots('grid', 4, 2)).toEqual([
      [0, -1, 0],
      [0, 1, 0],
      [-2, -1, 0],
      [-2, 1, 0],
    ]);
    expect(slots('grid', 5, 2)).toEqual([
      [0, -2, 0],
      [0, 0, 0],
      [0, 2, 0],
      [-2, -2, 0],
      [-2, 0, 0],
    ]);
  });

  it('circle: centred on the reference, slot 0 forward, counter-clockwise; n = 1 at the centre', () => {
    expect(slots('circle', 1, 2)).toEqual([[0, 0, 0]]);
    expectSlots(slots('circle', 2, 2), [
      [1, 0, 0],
      [-1, 0, 0],
    ]);
    const r3 = 2 / Math.sqrt(3); // s / (2 sin 60°)
    expectSlots(slots('circle', 3, 2), [
      [r3, 0, 0],
      [-r3 / 2, 1, 0],
      [-r3 / 2, -1, 0],
    ]);
    expectSlots(slots('circle', 4, 2), [
      [h, 0, 0],
      [0, h, 0],
      [-h, 0, 0],
      [0, -h, 0],
    ]);
    expectSlots(slots('circle', 6, 2), [
      [2, 0, 0],
      [1, Math.sqrt(3), 0],
      [-1, Math.sqrt(3), 0],
      [-2, 0, 0],
      [-1, -Math.sqrt(3), 0],
      [1, -Math.sqrt(3), 0],
    ]);
  });

  it('offsets: copies the explicit list (spacing ignored)', () => {
    const explicit: [number, number, number][] = [
      [1, 2, 3],
      [-1, 0, 0.5],
    ];
    const r = slotOffsets('offsets', 2, 0, explicit);
    expect(r).toEqual({ ok: true, value: explicit });
    if (r.ok) expect(r.value[0]).not.toBe(explicit[0]);
  });
});

describe('slotOffsets: nearest-neighbour distance is the spacing', () => {
  const regular = FORMATION_SHAPES.filter((s) => s !== 'offsets');
  for (const shape of regular) {
    it(`${shape}, n = 2…12, s ∈ {0.5, 1.5, 3.7}`, () => {
      for (const s of [0.5, 1.5, 3.7]) {
        for (let n = 2; n <= 12; n++) {
          const offsets = slots(shape, n, s);
          expect(offsets).toHaveLength(n);
          expect(Math.abs(minSlotSeparationM(offsets) - s)).toBeLessThan(1e-9);
          // every slot has a neighbour exactly s away (the shape is connected at spacing s)
          for (const a of offsets) {
            const nearest = Math.min(
              ...offsets.filter((b) => b !== a).map((b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2])),
            );
            expect(Math.abs(nearest - s)).toBeLessThan(1e-9);
          }
        }
      }
    });
  }
});

describe('slotOffsets: errors', () => {
  it('offsets: count mismatch, missing list, non-finite point', () => {
    const r = slotOffsets('offsets', 3, 1, [
      [0, 0, 0],
      [1, 0, 0],
    ]);
    expect(r).toEqual({ ok: false, error: 'shape "offsets" has 2 offsets for 3 members' });
    expect(slotOffsets('offsets', 1, 1).ok).toBe(false);
    const bad = slotOffsets('offsets', 2, 1, [
      [0, 0, 0],
      [1, NaN, 0],
    ]);
    expect(bad).toEqual({ ok: false, error: 'offset 1 is not three finite numbers' });
  });

  it('spacing ≤ 0 or not finite', () => {
    for (const shape of FORMATION_SHAPES.filter((s) => s !== 'offsets')) {
      for (const s of [0, -1, NaN, Infinity]) {
        const r = slotOffsets(shape, 3, s);
        expect(r.ok).toBe(false);
        if (!r.ok) expect(r.error).toMatch(/spacing/);
      }
    }
  });

  it('count not a whole number ≥ 1', () => {
    for (const n of [0, -2, 1.5, NaN]) {
      const r = slotOffsets('line', n, 1);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error).toMatch(/members/);
    }
  });
});

describe('slotOffsetsForSpec and minSlotSeparationM', () => {
  it('builds the slots of a spec', () => {
    const spec: FormationSpec = {
      id: 'f1',
      members: ['a', 'b', 'c'],
      shape: 'column',
      spacingM: 1.5,
      offsetsM: undefined,
      referenceM: [0, 0, 0],
      headingRad: 0,
    };
    expect(slotOffsetsForSpec(spec)).toEqual({
      ok: true,
      value: [
        [0, 0, 0],
        [-1.5, 0, 0],
        [-3, 0, 0],
      ],
    });
  });

  it('closest pair, Infinity below two slots', () => {
    expect(minSlotSeparationM([])).toBe(Infinity);
    expect(minSlotSeparationM([[1, 2, 3]])).toBe(Infinity);
    expect(
      minSlotSeparationM([
        [0, 0, 0],
        [10, 0, 0],
        [10, 3, 4],
      ]),
    ).toBe(5);
  });
});
