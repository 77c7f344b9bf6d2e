// Shared helpers of the Playwright tests: boot the app, collect console errors, sample canvas
// pixels from a real screenshot (decoded inside the page, so no PNG dependency).
import { expect, type Page, type TestInfo } from "@playwright/test";

export interface Booted {
  errors: string[];
  firstFrameMs: number;
}

/** The backend each Playwright project must end up with. */
export function expectedBackend(info: TestInfo): string {
  return info.project.name === "webgpu" ? "WebGPU" : "WebGL2";
}

/** Opens `url`, waits for the first rendered frame and returns the console errors so far. */
export async function boot(page: Page, url = "/"): Promise<Booted> {
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(`console: ${m.text()}`);
  });
  await page.goto(url);
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null, null, { timeout: 30_000 });
  const firstFrameMs = await page.evaluate(() => window.__rato!.firstFrameMs()!);
  return { errors, firstFrameMs };
}

/** Runs `action` and waits until the app has drawn a frame after it (a change redraws once). */
export async function redrawn(page: Page, action: () => Promise<unknown>): Promise<void> {
  const d0 = await page.evaluate(() => window.__rato!.stats().draws);
  await action();
  await page.waitForFunction((d) => window.__rato!.stats().draws > d, d0);
}

/**
 * RGBA of the canvas at the given lab points, from a screenshot of the canvas element (taken at
 * device resolution, so CSS positions are scaled by the image / CSS width ratio).
 */
export async function labPixels(page: Page, points: [number, number][]): Promise<number[][]> {
  const css = await page.evaluate((pts) => pts.map(([x, y]) => window.__rato!.labToCss(x, y)), points);
  const cssWidth = await page.getByTestId("canvas").evaluate((c) => c.clientWidth);
  const png = await page.getByTestId("canvas").screenshot();
  return page.evaluate(
    async ({ b64, css, cssWidth }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const k = img.width / cssWidth;
      const c = document.createElement("canvas");
      c.width = img.width;
      c.height = img.height;
      const ctx = c.getContext("2d", { willReadFrequently: true })!;
      ctx.drawImage(img, 0, 0);
      return css.map((p) => (p ? Array.from(ctx.getImageData(Math.round(p[0] * k), Math.round(p[1] * k), 1, 1).data) : []));
    },
    { b64: png.toString("base64"), css, cssWidth },
  );
}

/** Channel-wise closeness of two colours. */
export function near(a: number[], b: number[], tol = 4): boolean {
  return a.length >= 3 && [0, 1, 2].every((i) => Math.abs(a[i]! - b[i]!) <= tol);
}

export async function cycle(page: Page): Promise<number> {
  return Number(await page.getByTestId("cycle").textContent());
}

export function assertNoErrors(b: Booted): void {
  expect(b.errors, b.errors.join("\n")).toEqual([]);
}
