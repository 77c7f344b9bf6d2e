// Prints the shipped size of web/dist (JS + WASM, raw and gzip -9) and fails above the target.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";

const LIMIT = 1.2e6; // bytes, gzipped: the target
const dir = "web/dist/assets";
let raw = 0;
let gz = 0;
for (const f of readdirSync(dir)) {
  if (!/\.(js|wasm)$/.test(f)) continue;
  const buf = readFileSync(join(dir, f));
  const z = gzipSync(buf, { level: 9 }).length;
  raw += statSync(join(dir, f)).size;
  gz += z;
  console.log(`size: ${f} ${buf.length} B (${z} B gzip)`);
}
console.log(`size: shipped JS+WASM ${raw} B, ${gz} B gzip (target <= ${LIMIT})`);
if (gz > LIMIT) {
  console.error("size: over the 1.2 MB gzip target");
  process.exit(1);
}
