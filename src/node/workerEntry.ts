/**
 * The file a Node worker thread of quadsim starts: `<name>.js` beside the calling module in tsc's
 * output and in the bundled CLI (vite.cli.config.ts: every chunk in one folder), or, when quadsim runs
 * from its TypeScript sources (vitest, tsx), the bootstrap `<name>.dev.mjs` that registers tsx in the
 * worker (worker threads do not inherit tsx's loader) and loads `<name>.ts`.
 */
import { fileURLToPath } from 'node:url';

/** The worker file `name` beside the module at `moduleUrl` (its `import.meta.url`), as a path. */
export function workerEntry(moduleUrl: string, name: string): string {
  const file = moduleUrl.endsWith('.ts') ? `./${name}.dev.mjs` : `./${name}.js`;
  return fileURLToPath(new URL(file, moduleUrl));
}
