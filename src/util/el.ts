/**
 * A tiny DOM builder, shared by the lab's shell and the course player. Text always goes in with
 * textContent: nothing is ever parsed as HTML.
 */
type Attrs = Record<string, string | number | boolean | undefined>;

/** An element with attributes (`text` sets its textContent, `class` its className; true is an empty attribute, false or undefined none) and children. */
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
