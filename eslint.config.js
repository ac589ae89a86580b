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
);
