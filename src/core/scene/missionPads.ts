/**
 * Mission pads of the initial scene (Tello EDU): flat markers with an id 1–8 lying on the ground or
 * on an obstacle top, placed by their centre (world ENU, m) and the direction of their rocket (+x of
 * the pad frame, counter-clockwise from east). The schema of `initial.missionPads`, its cross-checks
 * (ids unique; each pad on a surface) and its resolution into `MissionPad` (pads/types.ts).
 */
import { z } from 'zod/mini';
import { MISSION_PAD_IDS, type MissionPad } from '../pads/types.ts';
import { isFiniteNumber, isRecord, type LocalProblem } from './checks.ts';
import { described, list, optionalAngleDeg, quantity, worldPoint } from './fields.ts';
import { buryingObstacle, ON_TOP_TOLERANCE_M, surfaceTopsUnder } from './obstacleChecks.ts';

const DEG_TO_RAD = Math.PI / 180;

const padSchema = described(
  z.strictObject({
    id: quantity({
      unit: '',
      min: MISSION_PAD_IDS.min,
      max: MISSION_PAD_IDS.max,
      integer: true,
      description: 'The number printed on the pad (a Tello EDU has four double-sided pads, 1–8), unique',
    }),
    position: worldPoint(
      'World ENU z (up) of the surface the pad lies on: 0 on the ground, or an obstacle top',
      'Centre of the pad, world ENU (x east, y north, z up), m; on the ground or on an obstacle top.',
    ),
    yawDeg: optionalAngleDeg("Direction of the pad's rocket (its frame's +x), counter-clockwise from east"),
  }),
  'One mission pad (Tello EDU): its id, centre and rocket direction.',
);

/** `initial.missionPads`: at most 8 pads (ids 1–8). */
export const missionPadsSchema = list(
  padSchema,
  0,
  MISSION_PAD_IDS.max,
  'mission pads',
  'Mission pads (Tello EDU) for `mon`, `go … mid`, `curve … mid`, `jump`; 0–8, ids unique; default none.',
);

/** One `initial.missionPads` entry as validated. */
export type MissionPadEntry = z.output<typeof padSchema>;

/** A validated entry as the runtime `MissionPad` (yaw in rad; world ENU, m). */
export function resolveMissionPad(p: MissionPadEntry): MissionPad {
  return {
    id: p.id,
    centreM: [p.position.x, p.position.y, p.position.z],
    yawRad: (p.yawDeg ?? 0) * DEG_TO_RAD,
  };
}

const mm = (x: number): string => String(Math.round(x * 1000) / 1000);

/**
 * `initial`: pad ids unique (problem at the later pad's `id`), and every pad lies on a surface: its
 * z is 0 (the ground) or, within ON_TOP_TOLERANCE_M, the top of an obstacle whose footprint holds
 * its centre (problem at its `position.z`), and no obstacle covers it (at its `position`). Read
 * defensively, like checks.ts.
 */
export function checkMissionPads(initial: unknown): LocalProblem[] {
  if (!isRecord(initial) || !Array.isArray(initial['missionPads'])) return [];
  const pads: readonly unknown[] = initial['missionPads'];
  const obstacles = Array.isArray(initial['obstacles']) ? initial['obstacles'] : [];
  const problems: LocalProblem[] = [];
  const firstById = new Map<number, number>();
  pads.forEach((entry, index) => {
    if (!isRecord(entry)) return;
    const id = entry['id'];
    if (isFiniteNumber(id)) {
      const first = firstById.get(id);
      if (first === undefined) firstById.set(id, index);
      else
        problems.push({
          path: ['missionPads', index, 'id'],
          message: `expected a unique pad id, got ${String(id)} again (missionPads[${first}])`,
        });
    }
    const p = entry['position'];
    if (!isRecord(p) || !isFiniteNumber(p['x']) || !isFiniteNumber(p['y']) || !isFiniteNumber(p['z'])) return;
    const z = p['z'];
    if (z < 0) return; // the schema's problem
    const tops = surfaceTopsUnder(obstacles, p['x'], p['y']);
    if (Math.abs(z) <= ON_TOP_TOLERANCE_M || tops.some((t) => Math.abs(z - t) <= ON_TOP_TOLERANCE_M)) {
      const buried = buryingObstacle(obstacles, [p['x'], p['y'], z]);
      if (buried !== undefined)
        problems.push({ path: ['missionPads', index, 'position'], message: `under obstacle ${buried}` });
      return;
    }
    const where =
      tops.length === 0
        ? 'the ground (z = 0); no obstacle top is under it'
        : `the ground (z = 0) or an obstacle top under it (z = ${tops.map(mm).join(', ')})`;
    problems.push({
      path: ['missionPads', index, 'position', 'z'],
      message: `expected the pad to lie on ${where}, got ${mm(z)}`,
    });
  });
  return problems;
}
