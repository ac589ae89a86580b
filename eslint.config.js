// @ts-check
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

/** Hosts reach the core through its one front door; the modules behind it are internal. */
const CORE_FRONT_DOOR = {
  regex: '(^|/)core/(?!index\\.ts$).+',
  message: 'hosts import the core only through src/core/index.ts',
};

export default tseslint.config(
  { ignores: ['node_modules/**', 'dist/**', 'lib/**', 'test-output/**', '.venv/**', 'coverage/**'] },
  js.configs.recommended,
  ...tseslint.configs.strict,
  {
    languageOptions: { parserOptions: { ecmaVersion: 2022, sourceType: 'module' } },
    rules: {
      '@typescript-eslint/no-explicit-any': 'error',
      '@typescript-eslint/consistent-type-imports': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', ignoreRestSiblings: true }],
    },
  },
  {
    // The examples' plain JavaScript: a browser page and a Node script.
    files: ['examples/embed/**/*.js'],
    languageOptions: { globals: { document: 'readonly', window: 'readonly' } },
  },
  {
    files: ['examples/node-script/**/*.mjs'],
    languageOptions: { globals: { console: 'readonly', process: 'readonly' } },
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
              regex: '^zod(/v4)?$',
              message:
                "the core's schemas use zod/mini: classic zod weighs ~10 kB gzip more in the page's simulation worker (docs/page.md)",
            },
            {
              group: ['**/node/**', '**/view/**', '**/worker/**', '**/app/**', '**/host/**', '**/lib/**'],
              message: 'core imports nothing from the hosts',
            },
          ],
        },
      ],
    },
  },
  // One-way layers (docs/design.md "Layout"): the rules match the import text, so they hold for `import type` too.
  {
    // The shared host layer: the loop, the protocol, the snapshot; the core (front door) and itself only.
    files: ['src/host/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { regex: '^(?!\\.)', message: 'host imports only src/core/index.ts and src/host (no packages)' },
            {
              regex: '(^|/)(app|view|node|worker)(/|$)',
              message: 'host imports nothing from the hosts above it',
            },
            CORE_FRONT_DOOR,
          ],
        },
      ],
    },
  },
  {
    // The worker is the Web Worker entry only: it wires the worker scope to the host layer's loop.
    files: ['src/worker/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '^(?!\\.)',
              message: 'worker imports only src/core/index.ts and src/host (no packages)',
            },
            {
              regex: '(^|/)(app|view|node)(/|$)',
              message: 'worker imports only src/core/index.ts and src/host',
            },
            CORE_FRONT_DOOR,
          ],
        },
      ],
    },
  },
  {
    // The view: three.js, gl-matrix, the core (front door) and the host layer's message/snapshot contracts.
    files: ['src/view/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '^(?!\\.|three($|/)|gl-matrix($|/))',
              message: 'view imports only three, gl-matrix, src/core/index.ts, src/view and src/host',
            },
            {
              regex: '(^|/)(app|node|worker)(/|$)',
              message: 'view imports nothing from app, node or worker',
            },
            {
              regex: '(^|/)host/(?!(protocol|snapshot)\\.ts$)',
              message: 'view imports only host/protocol.ts and host/snapshot.ts from the host layer',
            },
            CORE_FRONT_DOOR,
          ],
        },
      ],
    },
  },
  {
    // Node hosts: the core (front door), the host layer and Node; never the browser layers.
    files: ['src/node/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: '(^|/)(app|view|worker)(/|$)',
              message: 'node imports nothing from app, view or worker',
            },
            CORE_FRONT_DOOR,
          ],
        },
      ],
    },
  },
  {
    // The page and the embedding API wire the view, the worker and the host layer; never Node.
    files: ['src/app/**/*.ts', 'src/lib/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { regex: '(^|/)node(/|$)', message: 'the browser layers import nothing from node' },
            CORE_FRONT_DOOR,
          ],
        },
      ],
    },
  },
);
