/**
 * Ids in a scene (paper §4.4 initial scene): drone ids and formation ids share one syntax and one
 * namespace, because both are command prefixes (`alpha: up 50`, `f1: forward 200`).
 */
import { z } from 'zod/mini';
import { described, describeValue } from './fields.ts';

/** Ids that address something other than one drone (`all <command>` addresses every drone). */
export const RESERVED_DRONE_IDS: readonly string[] = ['all'];

/** A lowercase letter then [a-z0-9_-], at most 32 characters in all, never "all". */
export const ID_PATTERN = /^(?!all$)[a-z][a-z0-9_-]{0,31}$/;

/** An id field (`noun`: "drone id", "formation id") with the shared syntax and its error messages. */
export function idSchema(noun: string, description: string) {
  const schema = z.string({ error: (i) => `expected a ${noun} string, got ${describeValue(i.input)}` }).check(
    z.regex(ID_PATTERN, {
      error: (i) =>
        RESERVED_DRONE_IDS.includes(String(i.input))
          ? `expected a ${noun} other than "all" (it addresses every drone), got "all"`
          : `expected a lowercase letter then a-z, 0-9, _ or - (at most 32 characters), got ${describeValue(i.input)}`,
    }),
  );
  return described(schema, description);
}
