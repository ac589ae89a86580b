// @ts-check
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['node_modules/**', 'dist/**', 'test-output/**', '.venv/**', 'coverage/**'] },
  js.configs.recommended,
  ...tseslint.configs.strict,
  {
    languageOptions: { parserOptions: { ecmaVersion: 2022, sourceType: 'module' } },
    rules: {
      '@typescript-eslint/no-explicit-any': 'error',
      '@typescript-eslint/consistent-type-imports': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    // The core is pure and deterministic: no clocks, no randomness, no hosts.
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-properties': [
        'error',
        { object: 'Math', property: 'random', message: 'core is deterministic: use the seeded Rng' },
        { object: 'Date', property: 'now', message: 'core never reads a clock' },
        { object: 'performance', property: 'now', message: 'core never reads a clock' },
      ],
      'no-restricted-syntax': [
        'error',
        { selector: "NewExpression[callee.name='Date']", message: 'core never reads a clock' },
      ],
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['node:*', 'fs', 'path', 'os', 'dgram', 'child_process'],
              message: 'core is pure: no Node APIs',
            },
            { group: ['three', 'three/*'], message: 'core never imports the renderer' },
            {
              group: ['**/node/**', '**/view/**', '**/worker/**', '**/app/**'],
              message: 'core imports nothing from the hosts',
            },
          ],
        },
      ],
    },
  },
  // One-way layers (README "Layout"): the rules match the import text, so they hold for `import type` too.
  {
    // The worker hosts a core Simulation: core and its own folder, nothing else (no packages).
    files: ['src/worker/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { regex: '^(?!\\.)', message: 'worker imports only src/core and src/worker (no packages)' },
            {
              regex: '(^|/)(app|view|node)(/|$)',
              message: 'worker imports only src/core and src/worker',
            },
          ],
        },
      ],
    },
  },
  {
    // The view: three.js, gl-matrix, core types and the worker's message/snapshot contracts only.
    files: ['src/view/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '^(?!\\.|three($|/)|gl-matrix($|/))',
              message: 'view imports only three, gl-matrix, src/core, src/view and the worker contracts',
            },
            { regex: '(^|/)(app|node)(/|$)', message: 'view imports nothing from app or node' },
            {
              regex: '(^|/)worker/(?!(protocol|snapshot)\\.ts$)',
              message: 'view imports only worker/protocol.ts and worker/snapshot.ts from the worker',
            },
          ],
        },
      ],
    },
  },
  {
    // Node hosts: core (and Node), never the browser layers.
    files: ['src/node/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '(^|/)(app|view)(/|$)',
              message: 'node imports nothing from app or view',
            },
            {
              // The worker's host-agnostic modules (message types, snapshot layout, the stepping loop)
              // serve the Node server too; its Web Worker entry does not.
              regex: '(^|/)worker/(?!(protocol|snapshot|pack|loop)\\.ts$)',
              message: 'node may use only the worker protocol, snapshot, pack and loop modules',
            },
          ],
        },
      ],
    },
  },
);
