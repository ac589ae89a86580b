/**
 * √(x² + y²) and √(x² + y² + z²) with the bits of `Math.hypot` (V8's algorithm: each term scaled by
 * the largest, a compensated (Kahan) sum, then √ × the largest), without its per-call cost: V8's
 * `Math.hypot` is a builtin that boxes its arguments and allocates an array of their magnitudes on
 * every call, which the control period made several times per drone. The first term's compensation
 * is always 0, so two terms need none. The bits equal `Math.hypot`'s in V8 (Node, Chromium) only:
 * other engines' `Math.hypot` (SpiderMonkey, JavaScriptCore) use other algorithms and may differ in
 * the last bit, while these functions use only + − × ÷ and √, so they give the same results in every
 * engine. tests/core/math/hypot.test.ts checks the bits against Node's `Math.hypot`.
 */

/** `Math.hypot(x, y)`, bit for bit as V8 computes it; the same in every engine. */
export function hypot2(x: number, y: number): number {
  const a = Math.abs(x);
  const b = Math.abs(y);
  if (a === Infinity || b === Infinity) return Infinity;
  if (a !== a || b !== b) return Number.NaN;
  const max = a > b ? a : b;
  if (max === 0) return 0;
  const na = a / max;
  const nb = b / max;
  return Math.sqrt(na * na + nb * nb) * max;
}

/** `Math.hypot(x, y, z)`, bit for bit as V8 computes it; the same in every engine. */
export function hypot3(x: number, y: number, z: number): number {
  const a = Math.abs(x);
  const b = Math.abs(y);
  const c = Math.abs(z);
  if (a === Infinity || b === Infinity || c === Infinity) return Infinity;
  if (a !== a || b !== b || c !== c) return Number.NaN;
  let max = a > b ? a : b;
  if (c > max) max = c;
  if (max === 0) return 0;
  const na = a / max;
  const nb = b / max;
  const nc = c / max;
  const first = na * na;
  const summand = nb * nb;
  const second = first + summand;
  const compensation = second - first - summand;
  return Math.sqrt(second + (nc * nc - compensation)) * max;
}
