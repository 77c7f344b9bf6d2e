// Keyboard shortcuts: space play/pause, → step, ← one cycle back, Shift+← / Shift+→ the
// previous / next timeline event, R reset (ignored while typing in a field).

export interface KeyActions {
  togglePlay(): void;
  step(): void;
  reset(): void;
  back(): void;
  /** The previous (−1) or next (+1) event of the timeline. */
  toEvent(dir: -1 | 1): void;
}

export function bindKeys(a: KeyActions): void {
  window.addEventListener("keydown", (e) => {
    const t = e.target as HTMLElement | null;
    const timeline = t?.id === "timeline"; // the range's own arrow keys are the app's here
    if (t && !timeline && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA" || t.isContentEditable)) return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === " ") {
      e.preventDefault();
      a.togglePlay();
    } else if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
      e.preventDefault();
      const dir = e.key === "ArrowRight" ? 1 : -1;
      if (e.shiftKey) a.toEvent(dir);
      else if (dir > 0) a.step();
      else a.back();
    } else if (e.key === "r" || e.key === "R") {
      a.reset();
    }
  });
}
