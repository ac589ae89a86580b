/** The README stays true to the code: its command table, its Quick start, its telemetry header. */
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { COMMAND_HELP } from '../../src/core/commands/help.ts';
import { TELEMETRY_HEADER } from '../../src/core/sim/telemetry.ts';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const readme = readFileSync(join(root, 'README.md'), 'utf8');

describe('README', () => {
  it('lists every command of the language as COMMAND_HELP does', () => {
    for (const { usage } of COMMAND_HELP) expect(readme).toContain(`\`${usage.replace(/\|/g, '\\|')}\``);
  });

  it('has a Quick start of exactly two commands: the main job and the tests', () => {
    const section = readme.split('## Quick start')[1]?.split('\n## ')[0] ?? '';
    const block = /```sh\n([\s\S]*?)```/.exec(section)?.[1] ?? '';
    const commands = block.split('\n').filter((l) => l.trim() !== '');
    expect(commands).toHaveLength(2);
    expect(commands[0]).toBe('npm ci && npm start');
    expect(commands[1]).toBe('npm ci && npm test');
  });

  it('quotes the telemetry header exactly', () => {
    expect(readme).toContain(TELEMETRY_HEADER);
  });

  it('has no unfilled placeholder', () => {
    expect(readme).not.toMatch(/[A-Z]+_(SECTION|TABLE)/);
  });
});
