/** The example scenes offered by the picker (pure: the page passes Vite's `import.meta.glob`). */

/** One example scene: its file name without `.json`, and how to get its text. */
export interface ExampleScene {
  readonly name: string;
  readonly path: string;
  readonly load: () => Promise<string>;
}

/**
 * The scenes of a glob result (`{ '/scenes/default.json': () => text }`), without the JSON Schema,
 * `default` first then by name.
 */
export function exampleScenes(files: Readonly<Record<string, () => Promise<string>>>): ExampleScene[] {
  const scenes: ExampleScene[] = [];
  for (const [path, load] of Object.entries(files)) {
    const name = (path.split('/').pop() ?? path).replace(/\.json$/, '');
    if (name === 'scene.schema' || name.endsWith('.schema')) continue;
    scenes.push({ name, path, load });
  }
  return scenes.sort((a, b) =>
    a.name === 'default' ? -1 : b.name === 'default' ? 1 : a.name.localeCompare(b.name),
  );
}

/** `<path>: <message>` lines of scene problems, as `#scene-errors` lists them. */
export function problemLines(
  problems: readonly { readonly path: string; readonly message: string }[],
): string[] {
  return problems.map((p) => `${p.path === '' ? '$' : p.path}: ${p.message}`);
}
