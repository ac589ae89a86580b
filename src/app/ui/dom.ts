/** A tiny element builder for the page UI (the DOM code stays thin; logic lives in pure modules). */

/** Attribute values: a string sets it, `true` sets it empty, `false`/undefined leaves it out. */
export type Attrs = Readonly<Record<string, string | boolean | undefined>>;

/** Creates `<tag attrs…>children…</tag>` in `doc`; string children become text. */
export function el<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  attrs: Attrs = {},
  ...children: readonly (Node | string)[]
): HTMLElementTagNameMap[K] {
  const element = doc.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === true) element.setAttribute(name, '');
    else if (typeof value === 'string') element.setAttribute(name, value);
  }
  for (const child of children) element.append(child);
  return element;
}

/** A `<select>` of `options` (value, label), `selected` chosen. */
export function select(
  doc: Document,
  attrs: Attrs,
  options: readonly (readonly [value: string, label: string])[],
  selected?: string,
): HTMLSelectElement {
  const s = el(doc, 'select', attrs);
  for (const [value, label] of options) {
    const o = el(doc, 'option', { value }, label);
    if (value === selected) o.selected = true;
    s.append(o);
  }
  return s;
}

/** Sets `node`'s text only when it changed (cheap HUD updates). */
export function setText(node: Node, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** Adds a listener and returns its removal. */
export function listen<K extends keyof HTMLElementEventMap>(
  target: HTMLElement,
  type: K,
  handler: (event: HTMLElementEventMap[K]) => void,
): () => void {
  target.addEventListener(type, handler);
  return () => target.removeEventListener(type, handler);
}

/** Min-interval limiter on a millisecond clock (the HUD and plots update at ≤ 10 Hz). */
export class RateLimiter {
  private last = Number.NEGATIVE_INFINITY;
  constructor(readonly minIntervalMs: number) {}

  /** True (and restarts the interval) when at least `minIntervalMs` passed since the last true. */
  ready(nowMs: number): boolean {
    if (nowMs - this.last < this.minIntervalMs) return false;
    this.last = nowMs;
    return true;
  }

  /** The next `ready` is true. */
  reset(): void {
    this.last = Number.NEGATIVE_INFINITY;
  }
}
