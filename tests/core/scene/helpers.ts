/** Shared fixtures for the scene tests. */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Result } from '../../../src/core/result.ts';
import type { Scene, SceneProblem } from '../../../src/core/scene/scene.ts';

export const SCENES_DIR = resolve(dirname(fileURLToPath(import.meta.url)), '../../../scenes');
export const SCHEMA_FILE = join(SCENES_DIR, 'scene.schema.json');

/** Every example scene file (`scenes/*.json` except the schema), as [file name, text]. */
export function exampleScenes(): [string, string][] {
  return readdirSync(SCENES_DIR)
    .filter((f) => f.endsWith('.json') && f !== 'scene.schema.json')
    .sort()
    .map((f) => [f, readFileSync(join(SCENES_DIR, f), 'utf8')]);
}

/** A small valid scene as a plain value; tests mutate a fresh copy. */
export function minimalScene(): Record<string, unknown> {
  return {
    metadata: { name: 'test' },
    environment: {},
    initial: { drones: [{ id: 'alpha' }] },
    weather: { kind: 'clear' },
  };
}

/** The problems of a failed result (fails the test when it succeeded). */
export function problemsOf(r: Result<Scene, SceneProblem[]>): SceneProblem[] {
  if (r.ok) throw new Error('expected the scene to be rejected');
  return r.error;
}

/** The scene of a successful result (fails the test with the problems otherwise). */
export function sceneOf(r: Result<Scene, SceneProblem[]>): Scene {
  if (!r.ok) throw new Error(r.error.map((p) => `${p.path}: ${p.message}`).join('\n'));
  return r.value;
}
