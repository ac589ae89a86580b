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
});
