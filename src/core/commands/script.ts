/**
 * CLI scripts: one command of the language (Tello SDK 2.0 / paper Table 3, plus extensions) per line,
 * with `#` comments, blank lines, and two script-only lines: `wait <seconds>` (simulated time) and
 * `sync` (wait until every drone is idle). A trailing `&` starts a command or a wait without waiting
 * for it. A script is checked like a compiler would: every problem, each with its line number.
 */
import { err, ok } from '../result.ts';
import type { Result } from '../result.ts';
import type { FormationCommand, ParsedCommand } from './command.ts';
import { isEnvironmentCommand, isFormationCommand } from './command.ts';
import { LIMITS } from './limits.ts';
import { parseCommandLine } from './parse.ts';
import { readNumber, tokenize } from './parseTokens.ts';

/** One meaningful line of a script; `lineNumber` is 1-based. */
export type ScriptLine =
  | {
      readonly lineNumber: number;
      readonly kind: 'command';
      readonly parsed: ParsedCommand;
      /** `&`: start it and go on at once instead of waiting until it answers. */
      readonly background: boolean;
    }
  | {
      readonly lineNumber: number;
      readonly kind: 'wait';
      /** Simulated seconds, more than 0 and at most 86400. */
      readonly seconds: number;
      readonly background: boolean;
    }
  | { readonly lineNumber: number; readonly kind: 'sync' };

/** A problem found in a script, with its 1-based line number (0 = the script as a whole). */
export interface ScriptProblem {
  readonly lineNumber: number;
  readonly message: string;
}

type LineResult = { readonly line: ScriptLine } | { readonly problem: string } | undefined;

const parseWait = (lineNumber: number, args: readonly string[], background: boolean): LineResult => {
  if (args.length !== 1) return { problem: `wait takes 1 argument (seconds), got ${String(args.length)}` };
  const read = readNumber(args[0] ?? '', false, 'wait');
  if (!read.ok) return { problem: read.error };
  const seconds = read.value;
  if (seconds <= 0 || seconds > LIMITS.waitMaxS) {
    const max = String(LIMITS.waitMaxS);
    return { problem: `out of range: wait must be more than 0 and at most ${max} s, got ${String(seconds)}` };
  }
  return { line: { lineNumber, kind: 'wait', seconds, background } };
};

const parseLine = (raw: string, lineNumber: number): LineResult => {
  const hash = raw.indexOf('#');
  let code = (hash < 0 ? raw : raw.slice(0, hash)).trim();
  if (code.length === 0) return undefined;
  if (code.length > LIMITS.maxLineLength) {
    return {
      problem: `line too long: ${String(code.length)} characters, at most ${String(LIMITS.maxLineLength)}`,
    };
  }
  const background = code.endsWith('&');
  if (background) code = code.slice(0, -1).trim();
  if (code.includes('&')) return { problem: "unexpected '&': a single '&' may end a line" };
  if (background && code.length === 0) return { problem: "'&' needs a command before it" };
  const words = tokenize(code);
  const keyword = (words[0] ?? '').toLowerCase();
  if (keyword === 'wait') return parseWait(lineNumber, words.slice(1), background);
  if (keyword === 'sync') {
    if (words.length > 1) return { problem: `sync takes no arguments, got ${String(words.length - 1)}` };
    if (background) return { problem: "sync cannot run in the background ('&')" };
    return { line: { lineNumber, kind: 'sync' } };
  }
  const parsed = parseCommandLine(code);
  return parsed.ok
    ? { line: { lineNumber, kind: 'command', parsed: parsed.value, background } }
    : { problem: parsed.error };
};

/** Every line that parses, and every problem of the lines that do not, in line order. */
export interface ScriptParse {
  readonly lines: ScriptLine[];
  readonly problems: ScriptProblem[];
}

/** Parses a whole script, keeping the good lines beside the problems (so targets can be checked too). */
export const parseScriptLines = (text: string): ScriptParse => {
  const lines: ScriptLine[] = [];
  const problems: ScriptProblem[] = [];
  if (typeof text !== 'string')
    return { lines, problems: [{ lineNumber: 0, message: 'script is not text' }] };
  text.split(/\r\n|\r|\n/).forEach((raw, index) => {
    const result = parseLine(raw, index + 1);
    if (result === undefined) return;
    if ('line' in result) lines.push(result.line);
    else problems.push({ lineNumber: index + 1, message: result.problem });
  });
  return { lines, problems };
};

/**
 * Parses a whole CLI script. Returns every line, or every problem (one per bad line) in line order.
 * Never throws. Commands are checked by `parseCommandLine`; drone ids against a scene by
 * `checkScriptTargets`.
 */
export const parseScript = (text: string): Result<ScriptLine[], ScriptProblem[]> => {
  const { lines, problems } = parseScriptLines(text);
  return problems.length > 0 ? err(problems) : ok(lines);
};

/** The ids a formation command names that the scene lacks: the formation, and joining or leaving drones. */
const formationProblems = (
  command: FormationCommand,
  droneIds: ReadonlySet<string>,
  formationIds: ReadonlySet<string>,
): string[] => {
  const problems: string[] = [];
  if (!formationIds.has(command.formationId)) problems.push(`no such formation '${command.formationId}'`);
  const named =
    command.kind === 'formationJoin'
      ? command.droneIds
      : command.kind === 'formationLeave'
        ? [command.droneId]
        : [];
  for (const id of named) if (!droneIds.has(id)) problems.push(`no such drone '${id}'`);
  return problems;
};

/**
 * Checks a parsed script's ids against a scene's drones and formations: a prefix that names neither a
 * drone nor a formation is a problem, and so is a drone command without a prefix when the scene has
 * several drones. Environment commands (`wind`, `weather`, `env`) address the scene and are never a
 * problem here; formation commands are checked for the formation and drone ids they name (one problem
 * per unknown id). Ids compare case-insensitively.
 */
export const checkScriptTargets = (
  lines: readonly ScriptLine[],
  droneIds: readonly string[],
  formationIds: readonly string[] = [],
): ScriptProblem[] => {
  const ids = new Set(droneIds.map((id) => id.toLowerCase()));
  const formations = new Set(formationIds.map((id) => id.toLowerCase()));
  const problems: ScriptProblem[] = [];
  for (const line of lines) {
    if (line.kind !== 'command' || isEnvironmentCommand(line.parsed.command)) continue;
    const { command, target } = line.parsed;
    if (isFormationCommand(command)) {
      for (const message of formationProblems(command, ids, formations)) {
        problems.push({ lineNumber: line.lineNumber, message });
      }
      continue;
    }
    const problem =
      target.kind === 'id'
        ? ids.has(target.id) || formations.has(target.id)
          ? undefined
          : formations.size > 0
            ? `no such drone or formation '${target.id}'`
            : `no such drone '${target.id}'`
        : ids.size === 0
          ? 'no drone in the scene'
          : target.kind === 'default' && ids.size > 1
            ? "several drones: prefix the command with a drone id or 'all:'"
            : undefined;
    if (problem !== undefined) problems.push({ lineNumber: line.lineNumber, message: problem });
  }
  return problems;
};
