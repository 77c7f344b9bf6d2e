// Keyboard shortcuts: space play/pause, → step, R reset (ignored while typing in a field).

export interface KeyActions {
  togglePlay(): void;
  step(): void;
  reset(): void;
}

export function bindKeys(a: KeyActions): void {
  window.addEventListener("keydown", (e) => {
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA" || t.isContentEditable)) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === " ") {
      e.preventDefault();
      a.togglePlay();
    } else if (e.key === "ArrowRight") {
      e.preventDefault();
      a.step();
    } else if (e.key === "r" || e.key === "R") {
      a.reset();
    }
  });
}
