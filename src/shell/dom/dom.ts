/** A tiny DOM builder. Text always goes in with textContent: nothing is ever parsed as HTML. */
type Attrs = Record<string, string | number | boolean | undefined>;

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K, attrs: Attrs & { class?: string; text?: string } = {}, children: (Node | string | null | undefined)[] = [],
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'class') e.className = String(v);
    else if (k === 'text') e.textContent = String(v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

let counter = 0;
/** A unique id for aria-* references (unique per page, across every mounted lab). */
export function uid(prefix: string): string {
  counter++;
  return `${prefix}-${counter}`;
}

/**
 * Runs `f` once the next frame has been drawn (a task after the next animation frame): code
 * and typesetting that can wait for the picture (KaTeX, lil-gui) start loading only then.
 */
export function afterNextFrame(f: () => void): void {
  requestAnimationFrame(() => setTimeout(f, 0));
}
