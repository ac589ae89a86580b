/**
 * Lexical helpers of the command language: splitting a line into words, reading numbers as Tello
 * clients send them (Tello SDK 2.0: plain integers) and as our extensions need them (plain decimals),
 * and quoting user text safely inside an error message.
 */
import { err, ok } from '../result.ts';
import type { Result } from '../result.ts';
import type { Range } from './limits.ts';
import { LIMITS } from './limits.ts';

const INTEGER = /^[+-]?\d+$/;
/** Plain decimal notation only: no exponent, no hex, no `NaN`/`Infinity` (so `1e999` is not a number). */
const DECIMAL = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)$/;
const DRONE_ID = /^[a-z][a-z0-9_-]*$/;
const MAX_QUOTED = 24;

/** Splits a line into words on any run of whitespace; no empty words. */
export const tokenize = (text: string): string[] => text.split(/\s+/).filter((word) => word.length > 0);

/**
 * Quotes user text for an error message: at most 24 characters, and everything outside printable
 * ASCII escaped as `\uXXXX`, so a reply is always one printable ASCII line.
 */
export const quote = (text: string): string => {
  const cut = text.length > MAX_QUOTED ? `${text.slice(0, MAX_QUOTED)}...` : text;
  const safe = cut.replace(/[^\x20-\x7e]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
  return `'${safe}'`;
};

/**
 * Whether `id` is a valid drone id: a lower-case letter, then lower-case letters, digits, `_` or `-`,
 * at most 32 characters in all. `all` is reserved (it addresses every drone).
 */
export const isDroneId = (id: string): boolean =>
  id.length <= LIMITS.maxDroneIdLength && DRONE_ID.test(id) && id !== 'all';

/** How a numeric argument is read and checked. */
export interface NumberSpec {
  /** What it is, for messages: `up distance`, `wind speed`. */
  readonly name: string;
  readonly range: Range;
  /** Appended to the range in messages: ` cm`, `°`, ` m/s`. */
  readonly unit: string;
  /** Tello SDK 2.0 arguments are integers; the physical extensions take decimals. */
  readonly integer: boolean;
}

/** Formats a limit for a message (`-500`, `0.5`). */
const showLimit = (n: number): string => String(n);

/** The range as messages show it: `20–500 cm`, `-500–500 cm`, `1–3600°`. */
export const showRange = (range: Range, unit: string): string =>
  `${showLimit(range.min)}–${showLimit(range.max)}${unit}`;

/** Reads one number token (plain decimal or integer notation) without checking a range. */
export const readNumber = (token: string, integer: boolean, name: string): Result<number, string> => {
  if (!DECIMAL.test(token)) return err(`not a number: ${quote(token)}`);
  if (integer && !INTEGER.test(token))
    return err(`not an integer: ${quote(token)} (${name} takes whole numbers)`);
  const value = Number(token);
  if (!Number.isFinite(value)) return err(`not a finite number: ${quote(token)}`);
  // `-0` reads as 0 so that equal commands compare equal.
  return ok(value === 0 ? 0 : value);
};

/** Reads one numeric argument and checks it against its inclusive range. */
export const readArg = (token: string, spec: NumberSpec): Result<number, string> => {
  const read = readNumber(token, spec.integer, spec.name);
  if (!read.ok) return read;
  const value = read.value;
  if (value < spec.range.min || value > spec.range.max) {
    return err(
      `out of range: ${spec.name} must be ${showRange(spec.range, spec.unit)}, got ${String(value)}`,
    );
  }
  return ok(value);
};

/** Reads several numeric arguments in order; the first problem wins. */
export const readArgs = (
  tokens: readonly string[],
  specs: readonly NumberSpec[],
): Result<readonly number[], string> => {
  const values: number[] = [];
  for (let i = 0; i < specs.length; i++) {
    const spec = specs[i];
    const token = tokens[i];
    if (spec === undefined || token === undefined) break;
    const read = readArg(token, spec);
    if (!read.ok) return read;
    values.push(read.value);
  }
  return ok(values);
};
