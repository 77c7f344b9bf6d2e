// Small DOM helpers.

/** The element with `id`, typed; throws if the page lacks it (a build error, not user input). */
export function byId<T extends HTMLElement = HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`page is missing #${id}`);
  return el as T;
}

/** Sets text only when it changed (cheap to call every frame). */
export function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<Record<string, string>> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) if (v !== undefined) el.setAttribute(k, v);
  el.append(...children);
  return el;
}

/**
 * Calls `onSize(width, height)` (CSS px) whenever `el`'s content box changes size: reading
 * `clientWidth` once a frame instead would force a layout mid-frame.
 */
export function observeCssSize(el: Element, onSize: (w: number, h: number) => void): void {
  new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]?.contentRect;
    if (box) onSize(box.width, box.height);
  }).observe(el);
}
