import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseScene, parseSceneText } from '../../../src/core/scene/load.ts';
import type { Result } from '../../../src/core/result.ts';
import type { Scene, SceneProblem } from '../../../src/core/scene/scene.ts';
import { minimalScene } from './helpers.ts';

const wellFormed = (r: Result<Scene, SceneProblem[]>): boolean =>
  r.ok ||
  (r.error.length > 0 &&
    r.error.every(
      (p) => typeof p.path === 'string' && p.path.startsWith('$') && typeof p.message === 'string',
    ));

describe('the loader never throws (fast-check)', () => {
  it('parseScene(anything) gives ok or a non-empty list of $-paths', () => {
    fc.assert(
      fc.property(fc.anything({ withBigInt: true, withNullPrototype: true, withObjectString: true }), (v) => {
        expect(wellFormed(parseScene(v))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('parseSceneText(any string) gives ok or a non-empty list of $-paths', () => {
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.json()), (text) => {
        expect(wellFormed(parseSceneText(text))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('a valid scene with random values in place of its leaves never throws', () => {
    const leaf = fc.oneof(fc.double(), fc.integer(), fc.string(), fc.constant(null), fc.boolean());
    fc.assert(
      fc.property(
        fc.record({ x: leaf, z: leaf, yaw: leaf, mass: leaf, atS: leaf, kind: leaf, id: leaf }),
        ({ x, z, yaw, mass, atS, kind, id }) => {
          const s = minimalScene();
          s['initial'] = {
            drones: [
              { id: 'alpha' },
              { id, position: { x, y: 0, z }, yawDeg: yaw, overrides: { massKg: mass } },
            ],
          };
          s['environment'] = {
            wind: {
              speedMps: 1,
              fromDeg: 0,
              changes: [
                { atS: 5, speedMps: 1, fromDeg: 0 },
                { atS, speedMps: 1, fromDeg: 0 },
              ],
            },
          };
          s['weather'] = { kind };
          expect(wellFormed(parseScene(s))).toBe(true);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('obstacles and formations with random values in place of their leaves never throw', () => {
    const leaf = fc.oneof(
      fc.double(),
      fc.integer({ min: -3, max: 3 }),
      fc.constantFrom('alpha', 'bravo', 'f1', 'box', 'cylinder', 'v', 'offsets', ''),
      fc.constant(null),
      fc.constant(undefined),
      fc.array(fc.constantFrom('alpha', 'bravo', 'zulu', 3), { maxLength: 4 }),
    );
    fc.assert(
      fc.property(fc.array(leaf, { minLength: 16, maxLength: 16 }), (v) => {
        const s = minimalScene();
        s['initial'] = {
          drones: [{ id: 'alpha' }, { id: 'bravo', position: { x: v[0], y: 3, z: v[1] } }],
          obstacles: [
            { kind: v[2], position: { x: v[3], y: 0, z: 0 }, size: { x: v[4], y: 1, z: v[5] }, yawDeg: v[6] },
            { kind: 'cylinder', position: { x: 0, y: v[7], z: 0 }, radiusM: v[8], heightM: 1 },
          ],
          formations: [
            { id: v[9], members: v[10], shape: v[11], spacingM: v[12], offsets: [{ x: v[13], y: 0, z: 0 }] },
            { id: 'f2', members: ['alpha', v[14]], shape: 'offsets', offsets: v[15] },
          ],
        };
        expect(wellFormed(parseScene(s))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
