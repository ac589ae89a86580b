/**
 * Building blocks of the scene schema (paper §4.4): zod fields that carry their unit, a description
 * for the exported JSON Schema, and error messages that say what was expected and what was found.
 * The schema is written with zod's tree-shakable `zod/mini` API: the browser's simulation worker
 * parses scenes, and classic zod weighed about 10 kB gzip more there (docs/benchmarks.md).
 */
import { z } from 'zod/mini';

/** A short, safe rendering of any value for an error message (`-1`, `"sunny"`, `an object`, `nothing`). */
export function describeValue(value: unknown): string {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  switch (typeof value) {
    case 'number':
      return Number.isNaN(value) ? 'NaN' : String(value);
    case 'string':
      return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
    case 'boolean':
      return String(value);
    case 'bigint':
      return `${value.toString()}n`;
    case 'object':
      return Array.isArray(value) ? `an array of ${value.length}` : 'an object';
    default:
      return `a ${typeof value}`;
  }
}

/** Raw issue shape handed to a zod error function (only the fields we read). */
interface RawIssue {
  readonly code?: string;
  readonly input?: unknown;
}

/** Declaration of one numeric scene field. */
export interface QuantitySpec {
  /** Unit symbol shown in messages and descriptions; '' for dimensionless. */
  readonly unit: string;
  readonly min?: number;
  /** Lower bound excluded (`> min`, e.g. "positive"). */
  readonly minExclusive?: boolean;
  readonly max?: number;
  readonly integer?: boolean;
  /** What the field means (the unit and range are appended). */
  readonly description: string;
  /** Default applied by the loader when the field is omitted (documented in the JSON Schema). */
  readonly default?: number;
}

/** What the exported JSON Schema says of a field: its description, and the default the loader applies. */
interface FieldMeta {
  readonly description: string;
  readonly default?: unknown;
}

/** `schema`, described in zod's global registry (what `z.toJSONSchema` reads); returns `schema`. */
export function described<T extends z.ZodMiniType>(schema: T, meta: FieldMeta | string): T {
  const entry = typeof meta === 'string' ? { description: meta } : meta;
  z.globalRegistry.add(schema, { ...z.globalRegistry.get(schema), ...entry });
  return schema;
}

const unitSuffix = (unit: string): string => (unit === '' ? '' : ` (${unit})`);

/** `[0.01, 100]`, `(0, 0.5]`, `≥ 0`, `any`. */
export function rangeText(spec: QuantitySpec): string {
  const lo = spec.min === undefined ? undefined : `${spec.minExclusive === true ? '(' : '['}${spec.min}`;
  if (lo !== undefined && spec.max !== undefined) return `in ${lo}, ${spec.max}]`;
  if (lo !== undefined) return `${spec.minExclusive === true ? '>' : '≥'} ${spec.min}`;
  if (spec.max !== undefined) return `≤ ${spec.max}`;
  return '';
}

/** The message for a numeric field's issue, e.g. `expected a number ≥ 0.01 (kg), got -1`. */
export function quantityMessage(spec: QuantitySpec, issue: RawIssue): string {
  const kind = spec.integer === true ? 'an integer' : 'a number';
  const got = describeValue(issue.input);
  const u = unitSuffix(spec.unit);
  if (issue.code === 'too_small' && spec.min !== undefined) {
    return `expected ${kind} ${spec.minExclusive === true ? '>' : '≥'} ${spec.min}${u}, got ${got}`;
  }
  if (issue.code === 'too_big' && spec.max !== undefined)
    return `expected ${kind} ≤ ${spec.max}${u}, got ${got}`;
  const range = rangeText(spec);
  return `expected ${kind}${range === '' ? '' : ` ${range}`}${u}, got ${got}`;
}

/** A numeric field with unit, range, description and (documented) default. */
export function quantity(spec: QuantitySpec): z.ZodMiniNumber<number> {
  const error = (issue: RawIssue): string => quantityMessage(spec, issue);
  const checks: z.core.$ZodCheck<number>[] = [];
  if (spec.integer === true) checks.push(z.int({ error }));
  if (spec.min !== undefined)
    checks.push(spec.minExclusive === true ? z.gt(spec.min, { error }) : z.gte(spec.min, { error }));
  if (spec.max !== undefined) checks.push(z.lte(spec.max, { error }));
  const schema = checks.length === 0 ? z.number({ error }) : z.number({ error }).check(...checks);
  const range = rangeText(spec);
  const unit = spec.unit === '' ? '' : `, ${spec.unit}`;
  const dflt = spec.default === undefined ? '' : `; default ${spec.default}`;
  const description = `${spec.description}${unit}${range === '' ? '' : ` (${range})`}${dflt}.`;
  return described(
    schema,
    spec.default === undefined ? { description } : { description, default: spec.default },
  );
}

/** A fixed-length numeric tuple (vectors such as inertia or CoG offset); every element is `element`. */
export function numberTuple3(element: z.ZodMiniNumber<number>, description: string) {
  const error = (issue: RawIssue): string =>
    `expected an array of 3 numbers, got ${describeValue(issue.input)}`;
  return described(z.tuple([element, element, element], { error }), description);
}

/** A string of bounded length. */
export function text(minLength: number, maxLength: number, description: string): z.ZodMiniString<string> {
  const error = (issue: RawIssue): string =>
    `expected a string of ${minLength}…${maxLength} characters, got ${describeValue(issue.input)}`;
  const schema = z
    .string({ error })
    .check(z.minLength(minLength, { error }), z.maxLength(maxLength, { error }));
  return described(schema, description);
}

/** One of a fixed set of strings; message `expected one of clear, rain, got "sunny"`. */
export function oneOf<const T extends readonly [string, ...string[]]>(values: T, meta: FieldMeta | string) {
  const error = (issue: RawIssue): string =>
    `expected one of ${values.join(', ')}, got ${describeValue(issue.input)}`;
  return described(z.enum(values, { error }), meta);
}

/** An array with a bounded number of elements, e.g. `expected 1…1000 drones, got an array of 0`. */
export function list<T extends z.core.SomeType>(
  element: T,
  min: number,
  max: number,
  noun: string,
  description: string,
) {
  const error = (issue: RawIssue): string =>
    `expected an array of ${min}…${max} ${noun}, got ${describeValue(issue.input)}`;
  return described(
    z.array(element, { error }).check(z.minLength(min, { error }), z.maxLength(max, { error })),
    description,
  );
}

/**
 * An optional heading or yaw, ° counter-clockwise from east (0 = east, 90 = north), in [−360, 360],
 * default 0.
 */
export function optionalAngleDeg(description: string) {
  return z.optional(quantity({ unit: '°', min: -360, max: 360, default: 0, description }));
}

/** One horizontal world coordinate, m (±100 km). */
const worldCoordinate = (axis: string) =>
  quantity({ unit: 'm', min: -100000, max: 100000, description: `World ENU ${axis}` });

/**
 * A point `{x, y, z}` in world ENU (x east, y north, z up), m; z ≥ 0 (at most 10 km) is the height
 * above the ground plane.
 */
export function worldPoint(zDescription: string, description: string) {
  return described(
    z.strictObject({
      x: worldCoordinate('x (east)'),
      y: worldCoordinate('y (north)'),
      z: quantity({ unit: 'm', min: 0, max: 10000, description: zDescription }),
    }),
    description,
  );
}
