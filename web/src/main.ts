// Entry point: loads the WASM module (the simulation worker gets the same compiled module), then
// starts the app on the maze the URL asks for (the built-in default otherwise).
import "./style.css";
import { App } from "./app";
import { load } from "./sim/client";
import { readParams } from "./ui/params";
import { RemoteSim } from "./sim/remote";
import { mountEditor } from "./editor";
import { keepShared, sharedCode, startSource } from "./library/share";
import { runFromHash } from "./timeline/runfile";

async function boot(): Promise<void> {
  // Read before the app starts: writing the run's settings into the address bar drops it.
  const linkedHash = location.hash;
  try {
    const remote = new RemoteSim(); // the worker's script loads while the module compiles
    const module = await load(readParams().backend);
    // Boot phases as user-timing marks (with rato:run-built, rato:renderer-ready, rato:app-built
    // and rato:first-frame), for profilers and the perf report.
    performance.mark("rato:wasm-ready");
    // A shared link (#maze=…), a library maze (?maze=my:NAME) or an opened file kept in this
    // browser (?maze=file:NAME) is the first run's maze; read before anything rewrites the URL.
    const start = startSource(new URLSearchParams(location.search).get("maze"));
    const code = sharedCode();
    const app = await App.start(module, remote, start.source);
    if (start.error) app.banner.show(start.error);
    window.__rato = app.testHandle();
    // A shared maze joins this browser's library (listed under "My mazes").
    if (code && start.source) keepShared(code);
    mountEditor(app);
    // A shared run (#run=…) opens with its maze, settings and whole timeline (also when a
    // link is pasted into this tab: only the fragment changes then).
    const openLinkedRun = async (hash: string) => {
      try {
        const run = await runFromHash(hash);
        if (run !== null) await app.openSharedRun(run);
      } catch (e) {
        app.banner.show(e instanceof Error ? e.message : String(e));
      }
    };
    await openLinkedRun(linkedHash);
    window.addEventListener("hashchange", () => void openLinkedRun(location.hash));
  } catch (e) {
    const box = document.getElementById("error");
    const text = document.getElementById("error-text");
    if (box && text) {
      text.textContent = `RatoLab could not start: ${e instanceof Error ? e.message : String(e)}`;
      box.hidden = false;
    }
    console.error(e);
  }
}

void boot();
