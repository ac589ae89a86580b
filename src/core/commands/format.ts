/**
 * The inverse of the parser: a typed command back to its canonical text (Tello SDK 2.0 / paper Table 3
 * forms, plus our extensions), so that `parseCommandLine(formatCommand(c))` gives `c` again. Used for
 * logs, command echoes and the Tello bridge.
 */
import type { Command, ParsedCommand, Target } from './command.ts';

/**
 * A number in plain decimal notation (the only notation the parser reads): `1e-7` → `0.0000001`,
 * `1e+21` → `1000000000000000000000`. Exact: it spells the same shortest decimal as `String(n)`.
 */
export const formatNumber = (n: number): string => {
  const text = String(n === 0 ? 0 : n);
  const match = /^(-?)(\d)(?:\.(\d+))?e([+-]\d+)$/.exec(text);
  if (match === null) return text;
  const [, sign = '', lead = '', rest = '', expText = '0'] = match;
  const digits = lead + rest;
  const exponent = Number(expText);
  if (exponent < 0) return `${sign}0.${'0'.repeat(-exponent - 1)}${digits}`;
  const point = exponent + 1;
  return point >= digits.length
    ? `${sign}${digits}${'0'.repeat(point - digits.length)}`
    : `${sign}${digits.slice(0, point)}.${digits.slice(point)}`;
};

const nums = (...values: readonly number[]): string => values.map(formatNumber).join(' ');

/** The canonical text of a command (lower case, single spaces, no prefix). */
export const formatCommand = (c: Command): string => {
  switch (c.kind) {
    case 'command':
    case 'takeoff':
    case 'land':
    case 'emergency':
    case 'stop':
    case 'keepalive':
      return c.kind;
    case 'move':
      return `${c.direction} ${nums(c.distanceCm)}`;
    case 'rotate':
      return `${c.clockwise ? 'cw' : 'ccw'} ${nums(c.angleDeg)}`;
    case 'go':
    case 'goto': {
      const speed = c.speedCmPerS === undefined ? '' : ` ${nums(c.speedCmPerS)}`;
      return `${c.kind} ${nums(c.xCm, c.yCm, c.zCm)}${speed}`;
    }
    case 'curve':
      return `curve ${nums(c.x1Cm, c.y1Cm, c.z1Cm, c.x2Cm, c.y2Cm, c.z2Cm, c.speedCmPerS)}`;
    case 'flip':
      return `flip ${c.direction}`;
    case 'speed':
      return `speed ${nums(c.speedCmPerS)}`;
    case 'rc':
      return `rc ${nums(c.leftRight, c.forwardBack, c.upDown, c.yaw)}`;
    case 'read':
      return `${c.query}?`;
    case 'motors':
      return `motors ${nums(...c.rotorSpeedsRadPerS)}`;
    case 'wind':
      return `wind ${nums(c.speedMps, c.fromDeg)}`;
    case 'windOff':
      return 'wind off';
    case 'weather':
      return `weather ${c.weather} ${nums(c.intensity)}`;
    case 'env':
      return `env ${c.quantity} ${nums(c.value)}`;
    case 'formationShape': {
      const spacing = c.spacingM === undefined ? '' : ` ${nums(c.spacingM)}`;
      return `formation ${c.formationId} ${c.shape}${spacing}`;
    }
    case 'formationJoin':
      return `formation ${c.formationId} join ${c.droneIds.join(' ')}`;
    case 'formationLeave':
      return `formation ${c.formationId} leave ${c.droneId}`;
  }
};

/** The prefix of a target: `''`, `'all: '` or `'alpha: '`. */
export const formatTarget = (t: Target): string =>
  t.kind === 'default' ? '' : t.kind === 'all' ? 'all: ' : `${t.id}: `;

/** A whole line: prefix and canonical command text. */
export const formatParsedCommand = (p: Pick<ParsedCommand, 'target' | 'command'>): string =>
  formatTarget(p.target) + formatCommand(p.command);
