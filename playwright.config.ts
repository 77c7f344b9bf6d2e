import { defineConfig } from "@playwright/test";

// Debian's Chromium (apt-get install chromium) through executablePath; never `npx playwright install`.
const CHROMIUM = process.env.CHROMIUM_PATH ?? "/usr/bin/chromium";
// Playwright already adds --no-sandbox, --disable-background-networking, --enable-unsafe-swiftshader, ...
const base = ["--no-first-run", "--disable-quic"];
// The one flag set that gives a working WebGPU adapter (SwiftShader Vulkan) in headless Chromium here.
const webgpu = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-angle=swiftshader", "--use-vulkan=swiftshader"];

// RATO_TEST_PORT moves the preview server (several worktrees on one machine).
const PORT = Number(process.env.RATO_TEST_PORT ?? 4173);

export default defineConfig({
  testDir: "tests",
  testMatch: /.*\.spec\.ts$/,
  timeout: 90_000,
  workers: 1,
  retries: 0,
  reporter: [["list"]],
  use: { baseURL: `http://127.0.0.1:${PORT}`, headless: true, viewport: { width: 1280, height: 900 } },
  webServer: {
    command: `npx vite preview web --host 127.0.0.1 --port ${PORT} --strictPort`,
    url: `http://127.0.0.1:${PORT}`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
  projects: [
    { name: "webgl", use: { launchOptions: { executablePath: CHROMIUM, args: base } } },
    { name: "webgpu", use: { launchOptions: { executablePath: CHROMIUM, args: [...base, ...webgpu] } } },
  ],
});
