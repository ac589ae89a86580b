/**
 * The scene file's JSON Schema (paper §4.4), generated from the zod schema so it can never disagree
 * with the loader. Written to `scenes/scene.schema.json` by `npm run schema` (src/node/exportSchema.ts).
 * Draft-07, input side (optional fields stay optional), `additionalProperties: false` on every object.
 * Cross-field rules (unique ids, spacing, liftability, sorted wind changes, control period, drones
 * clear of obstacles, formation members / spacing / offsets, `spacingM` required unless the shape is
 * `offsets`, mission pad ids unique and pads lying on a surface) are enforced by the loader only.
 */
import { z } from 'zod/mini';
import { sceneSchema } from './schema.ts';

/** The JSON Schema of a scene file, as a plain JSON object. */
export function sceneJsonSchema(): Record<string, unknown> {
  return z.toJSONSchema(sceneSchema, { target: 'draft-07', io: 'input', unrepresentable: 'any' });
}

/** The schema file's text: two-space JSON with a trailing newline. */
export function sceneJsonSchemaText(): string {
  return `${JSON.stringify(sceneJsonSchema(), null, 2)}\n`;
}
