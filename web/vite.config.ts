import { defineConfig, type Plugin } from "vite";

/**
 * Starts the WASM download with the page, in parallel with the JS: a `<link rel="preload">`
 * for the built module (the app's `fetch` then reuses it, and `compileStreaming` compiles it
 * while it streams). The worker's script is not preloaded: a worker fetches with its own
 * destination, so a document preload would be a second download.
 */
function preloadWasm(): Plugin {
  return {
    name: "rato-preload-wasm",
    apply: "build",
    transformIndexHtml: {
      order: "post",
      handler(_html, ctx) {
        const files = Object.keys(ctx.bundle ?? {});
        const wasm = files.filter((f) => f.endsWith(".wasm"));
        return wasm.map((f) => ({
          tag: "link",
          attrs: { rel: "preload", href: `/${f}`, as: "fetch", type: "application/wasm", crossorigin: "" },
          injectTo: "head-prepend" as const,
        }));
      },
    },
  };
}

// The app lives in web/; the labs it embeds live in ../mazes (outside the Vite root).
export default defineConfig({
  root: __dirname,
  plugins: [preloadWasm()],
  server: { fs: { allow: [".."] }, host: "127.0.0.1", port: 5173 },
  preview: { host: "127.0.0.1", port: 4173, strictPort: true },
  // The simulation worker is an ES module (it imports the WASM package, which uses import.meta.url).
  worker: { format: "es" },
  build: { target: "es2022", outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 4096 },
});
