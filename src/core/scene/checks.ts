/**
 * Cross-field checks of a scene (paper §4.4) that zod's per-field rules cannot express. They read their
 * input defensively (as `unknown`), so they also run when other parts of the scene are invalid and every
 * problem is reported at once. Paths are relative to the checked node.
 */
import { AIRFRAMES, DEFAULT_AIRFRAME_NAME, collisionRadiusM, type Airframe } from '../vehicle/airframe.ts';

/** A problem found by a cross-field check; `path` is relative to the node that was checked. */
export interface LocalProblem {
  readonly path: readonly (string | number)[];
  readonly message: string;
}

/** Two drones whose heights differ by less than this count as "at the same height", m. */
export const SAME_HEIGHT_TOLERANCE_M = 0.5;

/** Whether `v` is a plain (non-array) object. */
export const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);
/** Whether `v` is a finite number. */
export const isFiniteNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/** The airframe a (possibly invalid) drone entry names, or the default one. */
function baseAirframe(name: unknown): Airframe {
  const key = typeof name === 'string' && Object.hasOwn(AIRFRAMES, name) ? name : DEFAULT_AIRFRAME_NAME;
  const found = AIRFRAMES[key];
  if (found === undefined)
    throw new Error(`default airframe ${DEFAULT_AIRFRAME_NAME} missing from AIRFRAMES`);
  return found;
}

/** A positive, finite override of `key` in a (possibly invalid) drone entry, if it has one. */
function positiveOverride(entry: Record<string, unknown>, key: keyof Airframe): number | undefined {
  const overrides = entry['overrides'];
  const value = isRecord(overrides) ? overrides[key] : undefined;
  return isFiniteNumber(value) && value > 0 ? value : undefined;
}

/**
 * The airframe of a (possibly invalid) drone entry as far as its size goes: the named (or default)
 * airframe with the entry's `armLengthM` and `propellerRadiusM` overrides applied when they are valid.
 */
export function entrySizedAirframe(entry: Record<string, unknown>): Airframe {
  const base = baseAirframe(entry['airframe']);
  return {
    ...base,
    armLengthM: positiveOverride(entry, 'armLengthM') ?? base.armLengthM,
    propellerRadiusM: positiveOverride(entry, 'propellerRadiusM') ?? base.propellerRadiusM,
  };
}

/** Collision radius of a (possibly invalid) drone entry, m (`collisionRadiusM`, arm + propeller). */
export function entryCollisionRadiusM(entry: Record<string, unknown>): number {
  return collisionRadiusM(entrySizedAirframe(entry));
}

/** Start position of a (possibly invalid) drone entry, world ENU, m (default the origin). */
export function entryPositionM(entry: Record<string, unknown>): [number, number, number] | undefined {
  const pos = entry['position'] ?? { x: 0, y: 0, z: 0 };
  if (!isRecord(pos)) return undefined;
  const { x, y, z } = pos;
  return isFiniteNumber(x) && isFiniteNumber(y) && isFiniteNumber(z) ? [x, y, z] : undefined;
}

interface Footprint {
  readonly index: number;
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly armLengthM: number;
}

function footprint(entry: Record<string, unknown>, index: number): Footprint | undefined {
  const position = entryPositionM(entry);
  if (position === undefined) return undefined;
  const [x, y, z] = position;
  const armLengthM = positiveOverride(entry, 'armLengthM') ?? baseAirframe(entry['airframe']).armLengthM;
  const id = typeof entry['id'] === 'string' ? entry['id'] : `#${index}`;
  return { index, id, x, y, z, armLengthM };
}

/**
 * The list `initial.drones`: ids unique (problem at the later duplicate's `id`), and no two drones at
 * the same height (within SAME_HEIGHT_TOLERANCE_M) closer horizontally than the sum of their arm
 * lengths, i.e. 2 × armLength for equal airframes (problem at the later drone's `position`).
 */
export function checkDroneList(drones: unknown): LocalProblem[] {
  if (!Array.isArray(drones)) return [];
  const problems: LocalProblem[] = [];
  const firstById = new Map<string, number>();
  const placed: Footprint[] = [];
  drones.forEach((entry: unknown, index) => {
    if (!isRecord(entry)) return;
    const id = entry['id'];
    if (typeof id === 'string') {
      const first = firstById.get(id);
      if (first === undefined) firstById.set(id, index);
      else
        problems.push({
          path: [index, 'id'],
          message: `expected a unique id, got "${id}" again (drones[${first}])`,
        });
    }
    const me = footprint(entry, index);
    if (me === undefined) return;
    const clash = placed.find(
      (o) =>
        Math.abs(o.z - me.z) < SAME_HEIGHT_TOLERANCE_M &&
        Math.hypot(o.x - me.x, o.y - me.y) < o.armLengthM + me.armLengthM,
    );
    if (clash !== undefined) {
      const gap = Math.hypot(clash.x - me.x, clash.y - me.y);
      problems.push({
        path: [index, 'position'],
        message:
          `expected at least ${clash.armLengthM + me.armLengthM} m horizontally from drones[${clash.index}] ` +
          `("${clash.id}") at the same height, got ${Math.round(gap * 1000) / 1000} m`,
      });
    }
    placed.push(me);
  });
  return problems;
}

/** `environment.wind.changes` must be in strictly increasing `atS` (problem at the out-of-order `atS`). */
export function checkWindChanges(changes: unknown): LocalProblem[] {
  if (!Array.isArray(changes)) return [];
  const problems: LocalProblem[] = [];
  let last: number | undefined;
  changes.forEach((change: unknown, index) => {
    const atS = isRecord(change) ? change['atS'] : undefined;
    if (!isFiniteNumber(atS)) return;
    if (last !== undefined && !(atS > last)) {
      problems.push({
        path: [index, 'atS'],
        message: `expected atS > ${last} s (changes sorted by time), got ${atS}`,
      });
    }
    last = last === undefined ? atS : Math.max(last, atS);
  });
  return problems;
}

/** Whether `periodS` is a whole number (≥ 1) of `stepS` steps, to a relative 1e-9. */
export function isWholeMultiple(periodS: number, stepS: number): boolean {
  const ratio = periodS / stepS;
  const n = Math.round(ratio);
  return n >= 1 && Math.abs(ratio - n) <= 1e-9 * n;
}
