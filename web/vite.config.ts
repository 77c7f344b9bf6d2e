import { defineConfig } from "vite";

// The app lives in web/; the labs it embeds live in ../mazes (outside the Vite root).
export default defineConfig({
  root: __dirname,
  server: { fs: { allow: [".."] }, host: "127.0.0.1", port: 5173 },
  preview: { host: "127.0.0.1", port: 4173, strictPort: true },
  // The simulation worker is an ES module (it imports the WASM package, which uses import.meta.url).
  worker: { format: "es" },
  build: { target: "es2022", outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 4096 },
});
