import { describe, expect, it } from 'vitest';
import { formatSceneProblems, parseScene } from '../../../src/core/scene/load.ts';
import type { SceneProblem } from '../../../src/core/scene/scene.ts';
import { collisionRadiusM, APC_450_AIRFRAME } from '../../../src/core/vehicle/airframe.ts';
import { minimalScene, problemsOf, sceneOf } from './helpers.ts';

type Json = Record<string, unknown>;

/** The minimal scene with these drones (default: one at the origin) and obstacles. */
const scene = (obstacles: unknown, drones: Json[] = [{ id: 'alpha' }]): Json => ({
  ...minimalScene(),
  initial: { drones, obstacles },
});
const problems = (s: unknown): SceneProblem[] => problemsOf(parseScene(s));
const box = (extra: Json = {}): Json => ({
  kind: 'box',
  position: { x: 10, y: 0, z: 0 },
  size: { x: 2, y: 4, z: 3 },
  ...extra,
});
const cylinder = (extra: Json = {}): Json => ({
  kind: 'cylinder',
  position: { x: 10, y: 0, z: 0 },
  radiusM: 1,
  heightM: 5,
  ...extra,
});
const at = (x: number, y: number, z: number, extra: Json = {}): Json => ({
  id: 'alpha',
  position: { x, y, z },
  ...extra,
});

const R = collisionRadiusM(APC_450_AIRFRAME); // 0.352 m

describe('initial.obstacles (paper §4.4): resolution', () => {
  it('absent: Scene.obstacles and Scene.formations are empty', () => {
    const s = sceneOf(parseScene(minimalScene()));
    expect(s.obstacles).toEqual([]);
    expect(s.formations).toEqual([]);
  });

  it('boxes (yaw in rad, default 0) and cylinders, name and colour optional', () => {
    const s = sceneOf(
      parseScene(
        scene([
          box({ name: 'wall', colour: '#8A6d3b', yawDeg: 90 }),
          box({ position: { x: -10, y: 0, z: 2 } }),
          cylinder({ name: 'pillar', colour: '#abc' }),
        ]),
      ),
    );
    expect(s.obstacles).toEqual([
      {
        kind: 'box',
        name: 'wall',
        colour: '#8A6d3b',
        baseCentreM: [10, 0, 0],
        sizeM: [2, 4, 3],
        yawRad: Math.PI / 2,
      },
      {
        kind: 'box',
        name: undefined,
        colour: undefined,
        baseCentreM: [-10, 0, 2],
        sizeM: [2, 4, 3],
        yawRad: 0,
      },
      {
        kind: 'cylinder',
        name: 'pillar',
        colour: '#abc',
        baseCentreM: [10, 0, 0],
        radiusM: 1,
        heightM: 5,
      },
    ]);
  });

  it('an empty list is fine', () => {
    expect(sceneOf(parseScene(scene([]))).obstacles).toEqual([]);
  });
});

describe('initial.obstacles: field problems with their paths', () => {
  it.each([
    [
      [{ position: { x: 0, y: 0, z: 0 } }],
      '$.initial.obstacles[0].kind',
      'expected kind "box" or "cylinder", got nothing',
    ],
    [[box({ kind: 'cone' })], '$.initial.obstacles[0].kind', 'expected kind "box" or "cylinder", got "cone"'],
    [[5], '$.initial.obstacles[0]', 'expected an obstacle object, got 5'],
    [[box({ radiusM: 1 })], '$.initial.obstacles[0].radiusM', "unknown key 'radiusM'"],
    [[cylinder({ size: { x: 1, y: 1, z: 1 } })], '$.initial.obstacles[0].size', "unknown key 'size'"],
    [
      [box({ size: { x: 0, y: 1, z: 1 } })],
      '$.initial.obstacles[0].size.x',
      'expected a number > 0 (m), got 0',
    ],
    [
      [box({ size: { x: 1, y: 1, z: -1 } })],
      '$.initial.obstacles[0].size.z',
      'expected a number > 0 (m), got -1',
    ],
    [[box({ yawDeg: 361 })], '$.initial.obstacles[0].yawDeg', 'expected a number ≤ 360 (°), got 361'],
    [
      [box({ position: { x: 10, y: 0, z: -1 } })],
      '$.initial.obstacles[0].position.z',
      'expected a number ≥ 0 (m), got -1',
    ],
    [[cylinder({ radiusM: 0 })], '$.initial.obstacles[0].radiusM', 'expected a number > 0 (m), got 0'],
    [
      [cylinder({ heightM: 'tall' })],
      '$.initial.obstacles[0].heightM',
      'expected a number in (0, 10000] (m), got "tall"',
    ],
    [
      [box({ colour: 'red' })],
      '$.initial.obstacles[0].colour',
      'expected a CSS hex colour "#rgb" or "#rrggbb", got "red"',
    ],
    [
      [box({ colour: '#abcd' })],
      '$.initial.obstacles[0].colour',
      'expected a CSS hex colour "#rgb" or "#rrggbb", got "#abcd"',
    ],
    [
      [box({ name: 'n'.repeat(65) })],
      '$.initial.obstacles[0].name',
      expect.stringMatching(/^expected a string of 1…64 characters/),
    ],
    [{}, '$.initial.obstacles', 'expected an array of 0…1000 obstacles, got an object'],
  ])('%j → %s', (obstacles, path, message) => {
    expect(problems(scene(obstacles))).toEqual([{ path, message }]);
  });

  it('at most 1000 obstacles', () => {
    const many = Array.from({ length: 1001 }, (_, i) => box({ position: { x: 10 + 3 * i, y: 0, z: 0 } }));
    expect(problems(scene(many))).toEqual([
      { path: '$.initial.obstacles', message: 'expected an array of 0…1000 obstacles, got an array of 1001' },
    ]);
    expect(sceneOf(parseScene(scene(many.slice(0, 1000)))).obstacles).toHaveLength(1000);
  });
});

describe('a drone must not start inside or touching an obstacle', () => {
  it('inside: an error at the drone position naming the obstacle', () => {
    const drones = [
      at(0, 0, 0),
      { id: 'bravo', position: { x: 0, y: 5, z: 0 } },
      { id: 'charlie', position: { x: 0, y: 10, z: 0 } },
      { id: 'delta', position: { x: 10, y: 0, z: 1 } },
    ];
    const r = parseScene(scene([box({ position: { x: 30, y: 0, z: 0 } }), box({ name: 'wall' })], drones));
    expect(formatSceneProblems(problemsOf(r))).toBe(
      "$.initial.drones[3].position: inside obstacle 'wall' (initial.obstacles[1])",
    );
  });

  it('an unnamed obstacle is named by its index', () => {
    expect(problems(scene([cylinder()], [at(10, 0.5, 4)]))).toEqual([
      { path: '$.initial.drones[0].position', message: 'inside obstacle initial.obstacles[0]' },
    ]);
  });

  it('touching: closer to the solid than the collision radius (arm + propeller)', () => {
    // Box faces at x = 9 and 11: a drone 0.2 m west of the west face.
    expect(problems(scene([box({ name: 'wall' })], [at(8.8, 0, 0)]))).toEqual([
      {
        path: '$.initial.drones[0].position',
        message: `touching obstacle 'wall' (initial.obstacles[0]): 0.2 m from it, expected at least the drone's collision radius ${R} m`,
      },
    ]);
    expect(sceneOf(parseScene(scene([box()], [at(9 - R, 0, 0)]))).drones).toHaveLength(1);
  });

  it('the collision radius follows the overrides', () => {
    const drone = at(8.8, 0, 0, { overrides: { armLengthM: 0.1, propellerRadiusM: 0.05 } });
    expect(sceneOf(parseScene(scene([box()], [drone]))).drones).toHaveLength(1);
    const bigger = at(8.5, 0, 0, { overrides: { propellerRadiusM: 0.5 } });
    expect(problems(scene([box()], [bigger]))[0]?.message).toMatch(
      /^touching obstacle initial\.obstacles\[0\]: 0\.5 m/,
    );
  });

  it('resting exactly on a top, centre over the footprint, is fine; hovering just above is touching', () => {
    expect(sceneOf(parseScene(scene([box()], [at(10, 0, 3)]))).drones).toHaveLength(1);
    expect(sceneOf(parseScene(scene([box()], [at(11, 2, 3)]))).drones).toHaveLength(1); // on a corner
    expect(sceneOf(parseScene(scene([cylinder()], [at(10.7, -0.7, 5)]))).drones).toHaveLength(1);
    expect(problems(scene([box()], [at(10, 0, 3.1)]))[0]?.message).toMatch(/^touching obstacle .*: 0\.1 m/);
    // At the top's height but beside the footprint: the rotors touch the edge.
    expect(problems(scene([box()], [at(11.1, 0, 3)]))[0]?.message).toMatch(/^touching obstacle .*: 0\.1 m/);
    // A raised box: resting on it is fine, under it is touching.
    const raised = box({ position: { x: 10, y: 0, z: 2 } });
    expect(sceneOf(parseScene(scene([raised], [at(10, 0, 5)]))).drones).toHaveLength(1);
    expect(problems(scene([raised], [at(10, 0, 1.8)]))[0]?.message).toMatch(/^touching obstacle .*: 0\.2 m/);
    expect(sceneOf(parseScene(scene([raised], [at(10, 0, 0)]))).drones).toHaveLength(1);
  });

  it('a yawed box is checked in its own axes', () => {
    // A 10 × 1 box yawed 90°: it extends 5 m north and south, 0.5 m east and west.
    const wall = box({ size: { x: 10, y: 1, z: 3 }, yawDeg: 90 });
    expect(problems(scene([wall], [at(10, 4, 0)]))[0]?.message).toBe('inside obstacle initial.obstacles[0]');
    expect(sceneOf(parseScene(scene([wall], [at(12, 0, 0)]))).drones).toHaveLength(1);
    expect(
      sceneOf(parseScene(scene([box({ size: { x: 10, y: 1, z: 3 } })], [at(10, 4, 0)]))).drones,
    ).toHaveLength(1);
    // Yawed 45°: the corner region beside the unrotated footprint is clear.
    const diamond = box({ size: { x: 2, y: 2, z: 3 }, yawDeg: 45 });
    expect(sceneOf(parseScene(scene([diamond], [at(11, 1, 0)]))).drones).toHaveLength(1);
    expect(problems(scene([diamond], [at(11, 0, 0)]))[0]?.message).toBe(
      'inside obstacle initial.obstacles[0]',
    );
  });

  it('cylinders: radial distance from the axis', () => {
    expect(problems(scene([cylinder({ name: 'pillar' })], [at(11.2, 0, 0)]))).toEqual([
      {
        path: '$.initial.drones[0].position',
        message: `touching obstacle 'pillar' (initial.obstacles[0]): 0.2 m from it, expected at least the drone's collision radius ${R} m`,
      },
    ]);
    expect(sceneOf(parseScene(scene([cylinder()], [at(11 + R, 0, 0)]))).drones).toHaveLength(1);
  });

  it('one problem per drone and obstacle, every drone checked', () => {
    const drones = [at(10, 0, 1), { id: 'bravo', position: { x: 20, y: 0, z: 1 } }];
    const p = problems(
      scene([box(), cylinder({ position: { x: 20, y: 0, z: 0 } }), box({ name: 'twin' })], drones),
    );
    expect(p.map((x) => `${x.path}: ${x.message}`)).toEqual([
      '$.initial.drones[0].position: inside obstacle initial.obstacles[0]',
      "$.initial.drones[0].position: inside obstacle 'twin' (initial.obstacles[2])",
      '$.initial.drones[1].position: inside obstacle initial.obstacles[1]',
    ]);
  });

  it('runs alongside field problems elsewhere in the scene', () => {
    const s = scene([box(), box({ kind: 'cone' })], [at(10, 0, 1)]);
    (s['weather'] as Json)['kind'] = 'sunny';
    expect(problems(s).map((p) => p.path)).toEqual([
      '$.initial.obstacles[1].kind',
      '$.initial.drones[0].position',
      '$.weather.kind',
    ]);
  });
});
