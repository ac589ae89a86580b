/**
 * Cross-checks of `initial.formations` against `initial.drones` (paper §4.4, multi-aircraft formation
 * flight) that zod's per-field rules cannot express. Read defensively (as `unknown`), like checks.ts,
 * so they run even when other parts of the scene are invalid. Paths are relative to `initial`.
 */
import { collisionRadiusM, minFormationSpacingM } from '../vehicle/airframe.ts';
import { entrySizedAirframe, isFiniteNumber, isRecord, type LocalProblem } from './checks.ts';
import { SCENE_FORMATION_SHAPES } from './formations.ts';
import { ID_PATTERN } from './ids.ts';

const mm = (x: number): string => String(Math.round(x * 1000) / 1000);

const isId = (v: unknown): v is string => typeof v === 'string' && ID_PATTERN.test(v);

type Vec3 = readonly [number, number, number];

/** An offset entry as a point, or undefined when it cannot be read. */
function offsetPoint(o: unknown): Vec3 | undefined {
  if (!isRecord(o)) return undefined;
  const { x, y, z } = o;
  return isFiniteNumber(x) && isFiniteNumber(y) && isFiniteNumber(z) ? [x, y, z] : undefined;
}

/** The least formation spacing of a set of members: that of the largest collision radius, m. */
interface SpacingNeed {
  readonly minSpacingM: number;
  readonly radiusM: number;
  readonly droneId: string;
}

function spacingNeed(
  members: readonly { id: string; entry: Record<string, unknown> }[],
): SpacingNeed | undefined {
  let need: SpacingNeed | undefined;
  for (const { id, entry } of members) {
    const airframe = entrySizedAirframe(entry);
    const radiusM = collisionRadiusM(airframe);
    if (need === undefined || radiusM > need.radiusM) {
      need = { minSpacingM: minFormationSpacingM(airframe), radiusM, droneId: id };
    }
  }
  return need;
}

const needText = (n: SpacingNeed): string =>
  `minFormationSpacingM ${mm(n.minSpacingM)} m of drone '${n.droneId}' (collision radius ${mm(n.radiusM)} m)`;

/** Shape-dependent fields: `spacingM` unless offsets; `offsets` if and only if offsets, one per member. */
function checkShapeFields(f: Record<string, unknown>, i: number, problems: LocalProblem[]): void {
  const shape = f['shape'];
  if (!SCENE_FORMATION_SHAPES.some((s) => s === shape)) return;
  const offsets = f['offsets'];
  const members = f['members'];
  if (shape !== 'offsets') {
    if (f['spacingM'] === undefined) {
      problems.push({
        path: ['formations', i, 'spacingM'],
        message: `expected a spacing in m for shape "${String(shape)}" (only "offsets" may omit it), got nothing`,
      });
    }
    if (offsets !== undefined) {
      problems.push({
        path: ['formations', i, 'offsets'],
        message: `expected no offsets for shape "${String(shape)}" (explicit slots need shape "offsets")`,
      });
    }
  } else if (offsets === undefined) {
    problems.push({
      path: ['formations', i, 'offsets'],
      message: 'expected one offset per member for shape "offsets", got nothing',
    });
  } else if (Array.isArray(offsets) && Array.isArray(members) && offsets.length !== members.length) {
    problems.push({
      path: ['formations', i, 'offsets'],
      message: `expected ${members.length} offsets (one per member), got ${offsets.length}`,
    });
  }
}

/** Spacing and offsets at least the members' minFormationSpacingM. */
function checkSpacing(
  f: Record<string, unknown>,
  i: number,
  need: SpacingNeed,
  problems: LocalProblem[],
): void {
  const spacing = f['spacingM'];
  if (isFiniteNumber(spacing) && spacing > 0 && spacing < need.minSpacingM) {
    problems.push({
      path: ['formations', i, 'spacingM'],
      message: `expected a spacing of at least ${needText(need)}, got ${spacing} m`,
    });
  }
  const offsets = f['offsets'];
  if (!Array.isArray(offsets)) return;
  const points = offsets.map(offsetPoint);
  points.forEach((a, j) => {
    if (a === undefined) return;
    for (let k = 0; k < j; k++) {
      const b = points[k];
      if (b === undefined) continue;
      const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      if (d < need.minSpacingM) {
        problems.push({
          path: ['formations', i, 'offsets', j],
          message: `expected at least ${needText(need)} from offsets[${k}], got ${mm(d)} m`,
        });
        return;
      }
    }
  });
}

/**
 * `initial`: formation ids distinct from every drone id and every other formation id (problem at the
 * later `id`); members unique within a formation, naming drones, each drone in at most one formation
 * (problem at the later member); `spacingM` required unless shape is offsets, `offsets` iff it is, one
 * per member; spacing and offset distances at least `minFormationSpacingM` of the member airframe with
 * the largest collision radius.
 */
export function checkFormations(initial: unknown): LocalProblem[] {
  if (!isRecord(initial)) return [];
  const formations = initial['formations'];
  if (!Array.isArray(formations)) return [];
  const drones = initial['drones'];
  const droneIndex = new Map<string, { index: number; entry: Record<string, unknown> }>();
  if (Array.isArray(drones)) {
    drones.forEach((entry: unknown, index) => {
      if (isRecord(entry) && isId(entry['id']) && !droneIndex.has(entry['id'])) {
        droneIndex.set(entry['id'], { index, entry });
      }
    });
  }
  const problems: LocalProblem[] = [];
  const firstFormation = new Map<string, number>();
  const memberOf = new Map<string, number>();
  const formationName = (k: number): string => {
    const f: unknown = formations[k];
    const id = isRecord(f) ? f['id'] : undefined;
    return isId(id) ? `'${id}' (formations[${k}])` : `formations[${k}]`;
  };
  formations.forEach((f: unknown, i) => {
    if (!isRecord(f)) return;
    const id = f['id'];
    if (isId(id)) {
      const drone = droneIndex.get(id);
      const other = firstFormation.get(id);
      if (drone !== undefined) {
        problems.push({
          path: ['formations', i, 'id'],
          message: `expected an id that no drone has, got "${id}" (drones[${drone.index}])`,
        });
      } else if (other !== undefined) {
        problems.push({
          path: ['formations', i, 'id'],
          message: `expected a unique formation id, got "${id}" again (formations[${other}])`,
        });
      } else firstFormation.set(id, i);
    }
    const members = Array.isArray(f['members']) ? (f['members'] as unknown[]) : [];
    const seen = new Map<string, number>();
    const known: { id: string; entry: Record<string, unknown> }[] = [];
    members.forEach((m, j) => {
      if (!isId(m)) return;
      const path = ['formations', i, 'members', j];
      const earlier = seen.get(m);
      if (earlier !== undefined) {
        problems.push({ path, message: `expected a unique member, got "${m}" again (members[${earlier}])` });
        return;
      }
      seen.set(m, j);
      const drone = droneIndex.get(m);
      if (drone === undefined) {
        problems.push({ path, message: `no such drone '${m}'` });
        return;
      }
      known.push({ id: m, entry: drone.entry });
      const already = memberOf.get(m);
      if (already !== undefined) {
        problems.push({ path, message: `drone '${m}' is already in formation ${formationName(already)}` });
      } else memberOf.set(m, i);
    });
    checkShapeFields(f, i, problems);
    const need = spacingNeed(known);
    if (need !== undefined) checkSpacing(f, i, need, problems);
  });
  return problems;
}
