/** The example scene files, as text, as editable values and as resolved scenes. */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseScene } from '../../src/core/scene/load.ts';
import type { Scene } from '../../src/core/scene/scene.ts';
import type { SceneFile } from '../../src/core/scene/schema.ts';
import { SCENES_DIR, SCHEMA_FILE } from './paths.ts';

/** The text of `scenes/<name>.json`. */
export function sceneText(name: string): string {
  return readFileSync(join(SCENES_DIR, `${name}.json`), 'utf8');
}

/** A fresh, editable copy of `scenes/<name>.json`. */
export function sceneFile(name: string): SceneFile {
  return JSON.parse(sceneText(name)) as SceneFile;
}

/** Every example scene file (`scenes/*.json` except the schema), as [file name, text], by name. */
export function exampleScenes(): [string, string][] {
  const schema = SCHEMA_FILE.slice(SCENES_DIR.length + 1);
  return readdirSync(SCENES_DIR)
    .filter((f) => f.endsWith('.json') && f !== schema)
    .sort()
    .map((f) => [f, readFileSync(join(SCENES_DIR, f), 'utf8')]);
}

/** The first drone entry of a scene file (fails the test if there is none). */
export function firstDroneOf(file: SceneFile): SceneFile['initial']['drones'][number] {
  const d = file.initial.drones[0];
  if (d === undefined) throw new Error('scene has no drone');
  return d;
}

type SceneDroneEntry = SceneFile['initial']['drones'][number];

/**
 * The example scene `name` with its first drone copied `count` times: ids `d0`, `d1`, …, drone `i` at
 * `at(i)` (world ENU, m) and with `more(i)`'s fields on top.
 */
export function withDrones(
  name: string,
  count: number,
  at: (i: number) => { x: number; y: number; z: number },
  more: (i: number) => Partial<SceneDroneEntry> = () => ({}),
): SceneFile {
  const file = sceneFile(name);
  const template = firstDroneOf(file);
  file.initial.drones = Array.from({ length: count }, (_, i) => ({
    ...template,
    id: `d${String(i)}`,
    position: at(i),
    ...more(i),
  }));
  return file;
}

/** Drone `i` of a grid `columns` wide with `spacingM` between neighbours, at height `z` (for `withDrones`). */
export const onGrid =
  (columns: number, spacingM: number, z: number) =>
  (i: number): { x: number; y: number; z: number } => ({
    x: (i % columns) * spacingM,
    y: Math.floor(i / columns) * spacingM,
    z,
  });

/** Validates a scene file (fails the test with every problem if it is rejected). */
export function buildScene(file: SceneFile): Scene {
  const r = parseScene(file);
  if (!r.ok) throw new Error(r.error.map((p) => `${p.path}: ${p.message}`).join('\n'));
  return r.value;
}
