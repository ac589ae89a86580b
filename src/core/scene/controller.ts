/**
 * A drone's controller in a scene (`initial.drones[].controller`): `{ "kind": …, "gains": { … } }`.
 * The shape is checked by the schema; the kind and its gains by `checkControllers` against the kinds
 * the loader knows (the built-ins and any a host registers), so a user kind loads like a built-in.
 */
import { z } from 'zod/mini';
import { BUILT_IN_CONTROLLERS, DEFAULT_CONTROLLER_KIND } from '../control/builtins.ts';
import { checkGains, type ControllerRegistry } from '../control/kinds.ts';
import { described } from './fields.ts';
import type { SceneController, SceneProblem } from './scene.ts';

/** The built-in kinds and their gains, for the schema's documentation. */
function builtInsDescription(): string {
  const kinds = [...BUILT_IN_CONTROLLERS.values()].map((k) => {
    const gains = Object.entries(k.gains)
      .map(([name, g]) => `${name} (${g.unit}, default ${String(g.default)})`)
      .join(', ');
    return `'${k.name}': ${k.description}; gains: ${gains}`;
  });
  return kinds.join('. ');
}

export const controllerSchema = described(
  z.strictObject({
    kind: z.optional(
      described(
        z.string().check(
          z.regex(/^[a-z][a-z0-9-]{0,63}$/, {
            error: 'expected a controller kind: a lowercase letter then [a-z0-9-], ≤ 64 characters',
          }),
        ),
        `The controller kind: a built-in (${[...BUILT_IN_CONTROLLERS.keys()].join(', ')}) or one a host registers. Default ${DEFAULT_CONTROLLER_KIND}.`,
      ),
    ),
    gains: described(
      z.optional(z.record(z.string(), z.number())),
      `Gains overridden by name, in the kind's units. ${builtInsDescription()}.`,
    ),
  }),
  "The drone's flight controller (docs/control.md); default the paper's Table 4 cascade.",
);

export const DEFAULT_SCENE_CONTROLLER: SceneController = { kind: DEFAULT_CONTROLLER_KIND, gains: {} };

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/**
 * Problems of the controllers of a scene value (raw JSON): unknown kinds and bad gains, each at its
 * JSON path. Shapes the schema refuses are left to it.
 */
export function checkControllers(json: unknown, registry: ControllerRegistry): SceneProblem[] {
  const problems: SceneProblem[] = [];
  const drones = isRecord(json) && isRecord(json['initial']) ? json['initial']['drones'] : undefined;
  if (!Array.isArray(drones)) return problems;
  drones.forEach((drone: unknown, i) => {
    const controller = isRecord(drone) ? drone['controller'] : undefined;
    if (!isRecord(controller)) return;
    const name = controller['kind'] ?? DEFAULT_CONTROLLER_KIND;
    if (typeof name !== 'string') return;
    const path = `$.initial.drones[${String(i)}].controller`;
    const kind = registry.get(name);
    if (kind === undefined) {
      problems.push({
        path: `${path}.kind`,
        message: `unknown controller kind '${name}' (known: ${[...registry.keys()].join(', ')})`,
      });
      return;
    }
    const gains = controller['gains'];
    if (!isRecord(gains)) return;
    for (const [name, message] of checkGains(kind, gains)) {
      const key = /^[A-Za-z_$][A-Za-z0-9_$]*$/.test(name) ? `.${name}` : `[${JSON.stringify(name)}]`;
      problems.push({ path: `${path}.gains${key}`, message });
    }
  });
  return problems;
}
