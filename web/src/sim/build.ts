// Which WASM build the page uses. There is one per graphics backend (scripts/build-wasm.sh):
// the WebGPU build leaves out wgpu's WebGL2 path (wgpu-core, wgpu-hal, the naga shader
// compiler), about half the bytes; both hold the same simulator, so a run is the same in either.
// The built page's inline script (web/vite.config.ts) makes this choice before any JS loads, to
// preload that module, and leaves it in `window.__ratoBuild`.
import type * as Pkg from "../../pkg/webgpu/rato_webgpu.js";

export type Build = "webgpu" | "webgl";
/** The generated package's exports (both builds export the same API). */
export type Package = typeof Pkg;

declare global {
  interface Window {
    __ratoBuild?: Promise<Build>;
  }
}

/** The package's JS glue and the URL of its module, per build (each its own lazy chunk). */
const PACKAGES: Record<Build, { glue: () => Promise<Package>; url: () => URL }> = {
  webgpu: {
    glue: () => import("../../pkg/webgpu/rato_webgpu.js"),
    url: () => new URL("../../pkg/webgpu/rato_webgpu_bg.wasm", import.meta.url),
  },
  webgl: {
    glue: () => import("../../pkg/webgl/rato_webgl.js") as unknown as Promise<Package>,
    url: () => new URL("../../pkg/webgl/rato_webgl_bg.wasm", import.meta.url),
  },
};

export function glue(build: Build): Promise<Package> {
  return PACKAGES[build].glue();
}

export function moduleUrl(build: Build): URL {
  return PACKAGES[build].url();
}

let adapter: Promise<boolean> | null = null;

/**
 * Whether the browser offers a WebGPU adapter (asked once). When the page's inline script chose
 * the build itself (no `?backend=`), its answer is used: it picked WebGPU only if an adapter was
 * given, and asking again costs a round trip to the GPU process (hundreds of ms on a software
 * GPU) on the way to the first frame.
 */
export function webgpuAdapterAvailable(): Promise<boolean> {
  const early = typeof window !== "undefined" ? window.__ratoBuild : undefined;
  const asked = typeof location !== "undefined" ? new URLSearchParams(location.search).get("backend") : null;
  if (early && asked !== "webgpu" && asked !== "webgl") adapter ??= early.then((b) => b === "webgpu");
  adapter ??= (async () => {
    const gpu = (navigator as Navigator & { gpu?: { requestAdapter(): Promise<unknown> } }).gpu;
    if (!gpu) return false;
    try {
      return (await gpu.requestAdapter()) != null;
    } catch {
      return false;
    }
  })();
  return adapter;
}

/** The build for a backend preference: the asked one, else WebGPU when it has an adapter. */
export async function chooseBuild(pref: "auto" | Build): Promise<Build> {
  if (pref !== "auto") return pref;
  const early = typeof window !== "undefined" ? window.__ratoBuild : undefined;
  if (early) return early;
  return (await webgpuAdapterAvailable()) ? "webgpu" : "webgl";
}
