/**
 * The text rules of the Tello wire: datagrams in are checked before anything parses them, answers out
 * are plain ASCII that no client can misread (djitellopy takes any answer containing `ok` as success).
 */

/** Largest command datagram accepted, bytes (a Tello command is a few dozen). */
export const MAX_DATAGRAM_BYTES = 1024;

/** A datagram's command text, or why it is refused. */
export type DecodedDatagram =
  { readonly ok: true; readonly text: string } | { readonly ok: false; readonly error: string };

/**
 * Checks one datagram: 1–1024 bytes of printable ASCII (tabs allowed), optionally ending with `\r\n`
 * or `\n`, one line only. Anything else (empty, oversized, control bytes, non-ASCII or invalid UTF-8)
 * is refused with a reason.
 */
export function decodeDatagram(bytes: Uint8Array): DecodedDatagram {
  if (bytes.length === 0) return { ok: false, error: 'empty datagram' };
  if (bytes.length > MAX_DATAGRAM_BYTES)
    return { ok: false, error: `datagram too long (more than ${String(MAX_DATAGRAM_BYTES)} bytes)` };
  let end = bytes.length;
  if (bytes[end - 1] === 0x0a) end--;
  if (end > 0 && bytes[end - 1] === 0x0d) end--;
  let text = '';
  for (let i = 0; i < end; i++) {
    const b = bytes[i] ?? 0;
    if (b === 0x0a || b === 0x0d) return { ok: false, error: 'one command per datagram' };
    if (b > 0x7e) return { ok: false, error: 'not ASCII text' };
    if (b < 0x20 && b !== 0x09) return { ok: false, error: 'control characters in the command' };
    text += String.fromCharCode(b);
  }
  text = text.trim();
  if (text === '') return { ok: false, error: 'empty command' };
  return { ok: true, text };
}

const ASCII_FOR: Readonly<Record<string, string>> = {
  '–': '-',
  '—': '-',
  '−': '-',
  '°': ' deg',
  '≥': '>=',
  '≤': '<=',
  '±': '+/-',
  '×': 'x',
  '·': '*',
  '³': '^3',
  '²': '^2',
  '‘': "'",
  '’': "'",
  '“': '"',
  '”': '"',
};

/**
 * An answer as it goes on the wire: ASCII only (the core's messages use –, °, ≥ …, which become
 * -, deg, >= …; anything else non-ASCII becomes ?), one line, and an `error …` answer never contains
 * the letters `ok` (djitellopy would read it as success): they are written `o_k` there.
 */
export function toWireText(reply: string): string {
  let out = '';
  for (const ch of reply) {
    const code = ch.codePointAt(0) ?? 0x3f;
    if (code >= 0x20 && code <= 0x7e) out += ch;
    else if (ch === '\n' || ch === '\r' || ch === '\t') out += ' ';
    else out += ASCII_FOR[ch] ?? '?';
  }
  if (/^error/i.test(out)) out = out.replace(/ok/gi, (m) => `${m.charAt(0)}_${m.charAt(1)}`);
  return out;
}
