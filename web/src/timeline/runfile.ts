// `.ratorun` replay files in the browser: download one (Save run), recognise one among opened or
// dropped files, and carry a small one in a share link's fragment (`#run=<deflate-raw,
// base64url>`), so it never reaches a server log.

const PREFIX = "#run=";
/** Longest fragment a share link may carry (characters); longer runs are saved as files. */
export const MAX_LINK_CHARS = 64 * 1024;

/** Whether a file is a replay file: by its extension, or a JSON object naming the format. */
export function isRunFile(name: string, text: string): boolean {
  return /\.ratorun$/i.test(name) || (/^\s*\{/.test(text) && /"format"\s*:\s*"ratorun"/.test(text.slice(0, 512)));
}

/** The download name of a run: maze, seed and agent. */
export function runFileName(maze: string, seed: number, agent: string): string {
  const base = maze.replace(/^(file|run|my):/, "").replace(/\.[a-z]+$/i, "").replace(/[^\w.-]+/g, "_");
  return `${base || "run"}-seed${seed}-${agent}.ratorun`;
}

/** Offers `text` as a file download named `name`. */
export function download(name: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: "application/json" }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

async function pipe(bytes: Uint8Array, stream: CompressionStream | DecompressionStream): Promise<Uint8Array> {
  const out = new Blob([bytes as BlobPart]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

function toBase64Url(bytes: Uint8Array): string {
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(s: string): Uint8Array {
  const bin = atob(s.replace(/-/g, "+").replace(/_/g, "/"));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

/** The share link of a run, or an Error when it is too long for a link. */
export async function shareLink(text: string, loc: Location = location): Promise<string> {
  const packed = toBase64Url(await pipe(new TextEncoder().encode(text), new CompressionStream("deflate-raw")));
  if (packed.length > MAX_LINK_CHARS) {
    throw new Error(
      `this run is too long for a link (${Math.round(packed.length / 1024)} KB compressed, at most ${MAX_LINK_CHARS / 1024} KB): use Save run`,
    );
  }
  return `${loc.origin}${loc.pathname}${loc.search}${PREFIX}${packed}`;
}

/** The replay file a link's fragment carries (null: none); throws an Error when it is damaged. */
export async function runFromHash(hash: string = location.hash): Promise<string | null> {
  if (!hash.startsWith(PREFIX) || hash.length <= PREFIX.length) return null;
  try {
    const bytes = await pipe(fromBase64Url(decodeURIComponent(hash.slice(PREFIX.length))), new DecompressionStream("deflate-raw"));
    return new TextDecoder("utf-8", { fatal: true }).decode(bytes);
  } catch (e) {
    throw new Error(`the link's run is damaged (cut short or edited): ${e instanceof Error ? e.message : String(e)}`);
  }
}
