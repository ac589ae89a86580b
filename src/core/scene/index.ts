/** Scenes (paper §4.4): the schema, the loader and the resolved `Scene` the simulation consumes. */
export type { Scene, SceneDrone, SceneMetadata, SceneProblem, SimulationSettings } from './scene.ts';
export { formatSceneProblems, jsonPath, parseScene, parseSceneText } from './load.ts';
export {
  RESERVED_DRONE_IDS,
  SCENE_DEFAULTS,
  sceneSchema,
  type ParsedSceneFile,
  type SceneFile,
} from './schema.ts';
export { sceneJsonSchema, sceneJsonSchemaText } from './jsonSchema.ts';
export { SAME_HEIGHT_TOLERANCE_M } from './checks.ts';
export { MAX_OBSTACLES } from './obstacles.ts';
export { MAX_FORMATIONS, MAX_FORMATION_SPACING_M } from './formations.ts';
export { ON_TOP_TOLERANCE_M } from './obstacleChecks.ts';
