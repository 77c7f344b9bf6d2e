// Entry point: loads the WASM module, then starts the app on the maze the URL asks for (the
// built-in default otherwise).
import "./style.css";
import { App } from "./app";
import { load } from "./sim/client";

async function boot(): Promise<void> {
  try {
    await load();
    const app = await App.start();
    window.__rato = app.testHandle();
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
