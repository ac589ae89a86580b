import { describe, expect, it } from 'vitest';
import { FORMATION_SHAPES } from '../../../src/core/formation/types.ts';
import { SCENE_FORMATION_SHAPES } from '../../../src/core/scene/formations.ts';
import { formatSceneProblems, parseScene } from '../../../src/core/scene/load.ts';
import type { SceneProblem } from '../../../src/core/scene/scene.ts';
import {
  APC_450_AIRFRAME,
  TELLO_AIRFRAME,
  collisionRadiusM,
  minFormationSpacingM,
} from '../../../src/core/vehicle/airframe.ts';
import { minimalScene, problemsOf, sceneOf } from './helpers.ts';

type Json = Record<string, unknown>;

const IDS = ['alpha', 'bravo', 'charlie', 'delta', 'echo'];
/** Five drones on the ground in a row along y, 2.5 m apart (alpha at y = 0). */
const row = (extra: (i: number) => Json = () => ({})): Json[] =>
  IDS.map((id, i) => ({ id, position: { x: 0, y: 2.5 * i, z: 0 }, ...extra(i) }));
const scene = (formations: unknown, drones: Json[] = row()): Json => ({
  ...minimalScene(),
  initial: { drones, formations },
});
const v = (extra: Json = {}): Json => ({ id: 'f1', members: IDS, shape: 'v', spacingM: 2, ...extra });
const problems = (s: unknown): SceneProblem[] => problemsOf(parseScene(s));
const lines = (s: unknown): string[] => formatSceneProblems(problems(s)).split('\n');
const formationsOf = (s: unknown) => sceneOf(parseScene(s)).formations;

const APC_MIN = minFormationSpacingM(APC_450_AIRFRAME); // ≈ 0.996 m
const mm = (x: number): number => Math.round(x * 1000) / 1000;

describe('initial.formations: resolution into FormationSpec', () => {
  it('defaults: reference = centroid of the members, heading 0; members keep their start positions', () => {
    const s = sceneOf(parseScene(scene([v()])));
    expect(s.formations).toEqual([
      {
        id: 'f1',
        members: IDS,
        shape: 'v',
        spacingM: 2,
        offsetsM: undefined,
        referenceM: [0, 5, 0],
        headingRad: 0,
      },
    ]);
    expect(s.drones.map((d) => d.positionWorldM)).toEqual(IDS.map((_, i) => [0, 2.5 * i, 0]));
  });

  it('the centroid is of the members only, including their heights', () => {
    const drones = row((i) => (i === 1 ? { position: { x: 3, y: 0, z: 6 } } : {}));
    const [f] = formationsOf(scene([v({ members: ['alpha', 'bravo'] })], drones));
    expect(f?.referenceM).toEqual([1.5, 0, 3]);
  });

  it('reference and heading given: heading in rad, counter-clockwise from east', () => {
    const [f] = formationsOf(scene([v({ reference: { x: 10, y: -4, z: 2 }, headingDeg: 90 })]));
    expect(f?.referenceM).toEqual([10, -4, 2]);
    expect(f?.headingRad).toBeCloseTo(Math.PI / 2, 15);
  });

  it('offsets: one slot per member; spacing defaults to the least distance between two offsets', () => {
    const offsets = [
      { x: 0, y: 0, z: 0 },
      { x: -3, y: 3, z: 0 },
      { x: -3, y: -3, z: 0 },
      { x: -6, y: 6, z: 1 },
      { x: -6, y: -2, z: 0 },
    ];
    const [f] = formationsOf(scene([{ id: 'f1', members: IDS, shape: 'offsets', offsets }]));
    expect(f?.shape).toBe('offsets');
    expect(f?.offsetsM).toEqual(offsets.map((o) => [o.x, o.y, o.z]));
    expect(f?.spacingM).toBeCloseTo(Math.hypot(3, 1), 12); // (-3,-3) to (-6,-2)
    const [g] = formationsOf(scene([{ id: 'f1', members: IDS, shape: 'offsets', offsets, spacingM: 3 }]));
    expect(g?.spacingM).toBe(3);
    const [h] = formationsOf(
      scene([{ id: 'f1', members: ['alpha'], shape: 'offsets', offsets: [{ x: 1, y: 0, z: 0 }] }]),
    );
    expect(h?.spacingM).toBe(APC_MIN);
  });

  it('several formations, every shape; a drone may stay out of every formation', () => {
    const shapes = ['line', 'column', 'grid', 'circle'];
    const f = formationsOf(
      scene([
        ...shapes.map((shape, i) => ({ id: `f${i}`, members: [IDS[i]], shape, spacingM: 1 })),
        { id: 'solo', members: ['echo'], shape: 'offsets', offsets: [{ x: 0, y: 0, z: 0 }] },
      ]),
    );
    expect(f.map((x) => [x.id, x.shape])).toEqual([
      ['f0', 'line'],
      ['f1', 'column'],
      ['f2', 'grid'],
      ['f3', 'circle'],
      ['solo', 'offsets'],
    ]);
    expect(formationsOf(scene([v({ members: ['alpha', 'bravo'] })]))[0]?.members).toEqual(['alpha', 'bravo']);
  });

  it('the scene shapes are FORMATION_SHAPES', () => {
    expect([...SCENE_FORMATION_SHAPES]).toEqual([...FORMATION_SHAPES]);
  });
});

describe('initial.formations: problems with their JSON paths', () => {
  it('unknown member', () => {
    expect(lines(scene([v({ members: ['alpha', 'bravo', 'zulu'] })]))).toEqual([
      "$.initial.formations[0].members[2]: no such drone 'zulu'",
    ]);
  });

  it('a drone in two formations: at the later one', () => {
    const s = scene([v({ members: ['alpha', 'bravo'] }), v({ id: 'f2', members: ['charlie', 'bravo'] })]);
    expect(lines(s)).toEqual([
      "$.initial.formations[1].members[1]: drone 'bravo' is already in formation 'f1' (formations[0])",
    ]);
  });

  it('duplicate member: at the later one', () => {
    expect(lines(scene([v({ members: ['alpha', 'bravo', 'alpha'] })]))).toEqual([
      '$.initial.formations[0].members[2]: expected a unique member, got "alpha" again (members[0])',
    ]);
  });

  it('spacing too small for the airframes: both numbers in the message', () => {
    expect(problems(scene([v({ spacingM: 0.9 })]))).toEqual([
      {
        path: '$.initial.formations[0].spacingM',
        message: `expected a spacing of at least minFormationSpacingM ${mm(APC_MIN)} m of drone 'alpha' (collision radius ${mm(collisionRadiusM(APC_450_AIRFRAME))} m), got 0.9 m`,
      },
    ]);
    expect(formationsOf(scene([v({ spacingM: APC_MIN })]))[0]?.spacingM).toBe(APC_MIN);
  });

  it('the member with the largest collision radius sets the minimum', () => {
    const drones = row((i) => (i === 3 ? {} : { airframe: TELLO_AIRFRAME.name }));
    const telloMin = minFormationSpacingM(TELLO_AIRFRAME);
    expect(telloMin).toBeLessThan(0.5);
    expect(formationsOf(scene([v({ members: ['alpha', 'bravo'], spacingM: 0.5 })], drones))).toHaveLength(1);
    expect(problems(scene([v({ spacingM: 0.5 })], drones))[0]?.message).toMatch(
      /^expected a spacing of at least minFormationSpacingM 0\.996 m of drone 'delta' .*, got 0\.5 m$/,
    );
    // Overrides count: bigger propellers on alpha.
    const big = row((i) => (i === 0 ? { overrides: { propellerRadiusM: 0.5 } } : {}));
    expect(problems(scene([v()], big))[0]?.message).toMatch(
      /at least minFormationSpacingM 2\.051 m of drone 'alpha'/,
    );
  });

  it('offsets closer than the minimum spacing: at the later offset', () => {
    const offsets = [
      { x: 0, y: 0, z: 0 },
      { x: 0, y: 2, z: 0 },
      { x: 0, y: 2.5, z: 0.3 },
    ];
    const s = scene([{ id: 'f1', members: ['alpha', 'bravo', 'charlie'], shape: 'offsets', offsets }]);
    expect(problems(s)).toEqual([
      {
        path: '$.initial.formations[0].offsets[2]',
        message: `expected at least minFormationSpacingM ${mm(APC_MIN)} m of drone 'alpha' (collision radius 0.352 m) from offsets[1], got 0.583 m`,
      },
    ]);
  });

  it('id clash with a drone, and duplicate formation ids: at the later id', () => {
    expect(lines(scene([v({ id: 'charlie', members: ['alpha'] })]))).toEqual([
      '$.initial.formations[0].id: expected an id that no drone has, got "charlie" (drones[2])',
    ]);
    expect(lines(scene([v({ members: ['alpha'] }), v({ members: ['bravo'] })]))).toEqual([
      '$.initial.formations[1].id: expected a unique formation id, got "f1" again (formations[0])',
    ]);
  });

  it('offsets count must match the members', () => {
    const s = scene([
      { id: 'f1', members: ['alpha', 'bravo'], shape: 'offsets', offsets: [{ x: 0, y: 0, z: 0 }] },
    ]);
    expect(lines(s)).toEqual(['$.initial.formations[0].offsets: expected 2 offsets (one per member), got 1']);
  });

  it('spacing required unless offsets; offsets only with shape offsets', () => {
    expect(lines(scene([{ id: 'f1', members: ['alpha'], shape: 'grid' }]))).toEqual([
      '$.initial.formations[0].spacingM: expected a spacing in m for shape "grid" (only "offsets" may omit it), got nothing',
    ]);
    expect(lines(scene([{ id: 'f1', members: ['alpha'], shape: 'offsets' }]))).toEqual([
      '$.initial.formations[0].offsets: expected one offset per member for shape "offsets", got nothing',
    ]);
    expect(lines(scene([v({ members: ['alpha'], offsets: [{ x: 0, y: 0, z: 0 }] })]))).toEqual([
      '$.initial.formations[0].offsets: expected no offsets for shape "v" (explicit slots need shape "offsets")',
    ]);
  });

  it.each([
    [
      { shape: 'wedge' },
      '$.initial.formations[0].shape',
      'expected one of line, column, v, grid, circle, offsets, got "wedge"',
    ],
    [
      { members: [] },
      '$.initial.formations[0].members',
      'expected an array of 1…1000 member drone ids, got an array of 0',
    ],
    [
      { members: ['Alpha'] },
      '$.initial.formations[0].members[0]',
      'expected a lowercase letter then a-z, 0-9, _ or - (at most 32 characters), got "Alpha"',
    ],
    [
      { id: 'all' },
      '$.initial.formations[0].id',
      'expected a formation id other than "all" (it addresses every drone), got "all"',
    ],
    [{ id: 7 }, '$.initial.formations[0].id', 'expected a formation id string, got 7'],
    [{ spacingM: 0 }, '$.initial.formations[0].spacingM', 'expected a number > 0 (m), got 0'],
    [{ spacingM: 101 }, '$.initial.formations[0].spacingM', 'expected a number ≤ 100 (m), got 101'],
    [{ headingDeg: -361 }, '$.initial.formations[0].headingDeg', 'expected a number ≥ -360 (°), got -361'],
    [
      { reference: { x: 0, y: 0, z: -1 } },
      '$.initial.formations[0].reference.z',
      'expected a number ≥ 0 (m), got -1',
    ],
    [{ colour: 'red' }, '$.initial.formations[0].colour', "unknown key 'colour'"],
  ])('field %j', (edit, path, message) => {
    expect(problems(scene([v(edit)]))).toEqual([{ path, message }]);
  });

  it('at most 100 formations', () => {
    const many = Array.from({ length: 101 }, (_, i) => ({
      id: `f${i}`,
      members: ['alpha'],
      shape: 'v',
      spacingM: 2,
    }));
    expect(problems(scene(many))).toEqual([
      { path: '$.initial.formations', message: 'expected an array of 0…100 formations, got an array of 101' },
    ]);
  });

  it('reports every problem at once, with field problems elsewhere', () => {
    const s = scene([
      v({ members: ['alpha', 'zulu', 'alpha'], spacingM: 0.5 }),
      v({ id: 'bravo', members: ['alpha'], shape: 'offsets', spacingM: undefined }),
    ]);
    (s['weather'] as Json)['kind'] = 'sunny';
    expect(lines(s)).toEqual([
      "$.initial.formations[0].members[1]: no such drone 'zulu'",
      '$.initial.formations[0].members[2]: expected a unique member, got "alpha" again (members[0])',
      expect.stringMatching(/^\$\.initial\.formations\[0\]\.spacingM: expected a spacing of at least/),
      '$.initial.formations[1].id: expected an id that no drone has, got "bravo" (drones[1])',
      "$.initial.formations[1].members[0]: drone 'alpha' is already in formation 'f1' (formations[0])",
      '$.initial.formations[1].offsets: expected one offset per member for shape "offsets", got nothing',
      '$.weather.kind: expected one of clear, rain, snow, fog, got "sunny"',
    ]);
  });
});
