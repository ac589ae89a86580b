import { describe, expect, it } from 'vitest';
import { COMMAND_HELP } from '../../../src/core/commands/help.ts';
import { parseCommandLine } from '../../../src/core/commands/parse.ts';
import { COMMAND_TABLE } from '../../../src/core/commands/parseTable.ts';

/** Every literal keyword a help line documents (a usage may list several read queries). */
const documented = new Set(
  COMMAND_HELP.flatMap((h) => h.usage.split(' ').filter((w) => /^[a-z]+\??$/.test(w))),
);

describe('COMMAND_HELP', () => {
  it('documents every keyword of the parser', () => {
    const missing = [...COMMAND_TABLE.keys()].filter((k) => !documented.has(k));
    expect(missing).toEqual([]);
  });

  it('documents only the language: every leading keyword parses or is script-only / a prefix', () => {
    const special = new Set(['wait', 'sync', 'all:', '<id>:', '<line>', '#']);
    for (const { usage } of COMMAND_HELP) {
      const first = usage.split(' ')[0] ?? '';
      expect(COMMAND_TABLE.has(first) || special.has(first), usage).toBe(true);
    }
  });

  it('has short, non-empty, single-line entries', () => {
    for (const { usage, description } of COMMAND_HELP) {
      expect(usage.length).toBeGreaterThan(0);
      expect(description.length).toBeGreaterThan(0);
      expect(`${usage}${description}`).not.toMatch(/[\r\n]/);
    }
  });

  it('states the ranges the parser enforces', () => {
    const up = COMMAND_HELP.find((h) => h.usage === 'up <cm>');
    expect(up?.description).toContain('20–500 cm');
    expect(parseCommandLine('up 500').ok).toBe(true);
    expect(parseCommandLine('up 501').ok).toBe(false);
  });
});
