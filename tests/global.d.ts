// The app's read-only test handle, as the page exposes it (window.__rato).
import type { TestHandle } from "../web/src/app";

declare global {
  interface Window {
    __rato?: TestHandle;
  }
}
