import { createReadStream, readFileSync } from "node:fs";
import { resolve } from "node:path";
import { defineConfig, type Plugin } from "vite";

/** The Pyodide runtime files the Python user agents need (npm `pyodide`, no CDN). */
const PYODIDE_DIR = resolve(__dirname, "../node_modules/pyodide");
const PYODIDE_FILES: Record<string, string> = {
  "pyodide.mjs": "text/javascript",
  "pyodide.asm.js": "text/javascript",
  "pyodide.asm.wasm": "application/wasm",
  "python_stdlib.zip": "application/zip",
  "pyodide-lock.json": "application/json",
};

/**
 * Serves npm `pyodide` under `pyodide/` from the app's own files: straight from node_modules
 * in dev, copied into the built app (dist/pyodide/) by the build. Only the worker fetches
 * them, the first time a Python agent runs.
 */
function pyodideFiles(): Plugin {
  return {
    name: "ratolab-pyodide",
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /^\/pyodide\/([^?]+)/.exec(req.url ?? "");
        const type = m ? PYODIDE_FILES[m[1]!] : undefined;
        if (!m || !type) return next();
        res.setHeader("Content-Type", type);
        createReadStream(resolve(PYODIDE_DIR, m[1]!)).pipe(res);
      });
    },
    generateBundle() {
      for (const f of Object.keys(PYODIDE_FILES)) {
        this.emitFile({ type: "asset", fileName: `pyodide/${f}`, source: readFileSync(resolve(PYODIDE_DIR, f)) });
      }
    },
  };
}

/**
 * Starts the WASM download with the page, in parallel with the JS: an inline script picks the
 * build the page will use (`?backend=`, else WebGPU when the browser offers an adapter, else
 * WebGL2; web/src/sim/build.ts makes the same choice and reads this one from
 * `window.__ratoBuild`) and adds a `<link rel="preload">` for that module only (the app's
 * `fetch` then reuses it, and `compileStreaming` compiles it while it streams). The worker's
 * script is not preloaded: a worker fetches with its own destination, so a document preload
 * would be a second download.
 */
function preloadWasm(): Plugin {
  return {
    name: "rato-preload-wasm",
    apply: "build",
    transformIndexHtml: {
      order: "post",
      handler(_html, ctx) {
        const files = Object.keys(ctx.bundle ?? {});
        const url = (b: string) => files.find((f) => new RegExp(`(^|/)rato_${b}_bg-[^/]*\\.wasm$`).test(f));
        const gpu = url("webgpu");
        const gl = url("webgl");
        if (!gpu || !gl) throw new Error(`rato-preload-wasm: the two WASM builds are not in the bundle (${files.join(", ")})`);
        const script = `(() => {
  const url = { webgpu: ${JSON.stringify(`/${gpu}`)}, webgl: ${JSON.stringify(`/${gl}`)} };
  const preload = (b) => {
    const l = document.createElement("link");
    Object.assign(l, { rel: "preload", as: "fetch", type: "application/wasm", crossOrigin: "", href: url[b] });
    document.head.append(l);
    return b;
  };
  const asked = new URLSearchParams(location.search).get("backend");
  const gpu = navigator.gpu;
  window.__ratoBuild =
    asked === "webgpu" || asked === "webgl"
      ? Promise.resolve(preload(asked))
      : !gpu
        ? Promise.resolve(preload("webgl"))
        : gpu.requestAdapter().then((a) => preload(a ? "webgpu" : "webgl"), () => preload("webgl"));
})();`;
        return [{ tag: "script", children: script, injectTo: "head-prepend" as const }];
      },
    },
  };
}

// The app lives in web/; the labs it embeds live in ../mazes (outside the Vite root).
export default defineConfig({
  root: __dirname,
  plugins: [preloadWasm(), pyodideFiles()],
  server: { fs: { allow: [".."] }, host: "127.0.0.1", port: 5173 },
  preview: { host: "127.0.0.1", port: 4173, strictPort: true },
  // The simulation worker is an ES module (it imports the WASM package, which uses import.meta.url).
  // Its worker bundle gets the same plugins (none needed there).
  worker: { format: "es" },
  build: { target: "es2022", outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 4096 },
});
