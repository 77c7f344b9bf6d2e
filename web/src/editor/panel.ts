// The editor's tool panel (in the app's #editor-slot): tools, size, generate, validation list,
// library, import / export and share. It only builds elements and reports user intent; the
// Editor (index.ts) decides what happens.
import { h } from "../ui/dom";
import type { Tool } from "./overlay";

const TOOLS: [Tool, string, string][] = [
  ["wall", "Wall", "Click or drag over cell sides to toggle walls"],
  ["erase", "Erase", "Drag over walls to remove them"],
  ["target", "Target", "Click or drag to place the target"],
  ["start", "Start", "Click to add a start (up to 5), drag one to move it"],
  ["remove-start", "Remove start", "Click a start to remove it"],
];

function button(testid: string, text: string, title = ""): HTMLButtonElement {
  return h("button", { "data-testid": testid, type: "button", title }, text);
}

function number(testid: string, value: string, attrs: Record<string, string> = {}): HTMLInputElement {
  return h("input", { "data-testid": testid, type: "number", value, ...attrs });
}

/** Every control of the panel, by role. */
export class Panel {
  readonly root = h("div", { class: "editor-panel", "data-testid": "editor-panel" });
  readonly name = h("input", { "data-testid": "editor-name", class: "name", type: "text", maxlength: "80" });
  readonly tools = new Map<Tool, HTMLInputElement>();
  readonly snap = h("input", { "data-testid": "editor-snap", type: "checkbox" });
  readonly radius = number("target-radius", "1", { min: "0.6", max: "20", step: "0.1" });
  readonly heading = number("start-heading", "0", { min: "-180", max: "360", step: "15" });
  readonly which = h("span", { "data-testid": "start-selected" }, "start 1");
  readonly cols = number("editor-cols", "14", { min: "1", max: "64" });
  readonly rows = number("editor-rows", "7", { min: "1", max: "64" });
  readonly resize = button("editor-resize", "Resize", "Resize the lab to W × H cells (walls that fit are kept)");
  readonly clear = button("editor-clear", "Clear", "Remove every wall");
  readonly undo = button("editor-undo", "↶ Undo", "Undo (Ctrl+Z)");
  readonly redo = button("editor-redo", "↷ Redo", "Redo (Ctrl+Shift+Z / Ctrl+Y)");
  readonly loops = number("gen-loops", "0.1", { min: "0", max: "1", step: "0.05" });
  readonly seed = number("gen-seed", "1", { min: "0", step: "1" });
  readonly simTime = number("editor-simtime", "", { min: "1", max: "10000000", step: "100" });
  readonly generate = button("editor-generate", "Generate", "A random W × H maze: perfect maze plus this share of loops");
  readonly status = h("span", { "data-testid": "editor-status", class: "status" });
  readonly issues = h("ol", { "data-testid": "editor-issues", class: "issues" });
  readonly paths = h("ul", { "data-testid": "editor-paths", class: "issues" });
  readonly message = h("div", { "data-testid": "editor-message", class: "message", role: "status" });
  readonly run = button("editor-run", "▶ Run this maze", "Load the edited maze into the simulator");
  readonly close = button("editor-close", "Close", "Leave the editor; the edited maze stays as an unsaved draft");
  readonly fromRun = button("editor-from-run", "Edit the run's maze", "Replace the draft by the maze being simulated");
  readonly save = button("library-save", "Save to library", "Save under the name above, in this browser");
  readonly library = h("ul", { "data-testid": "library-list", class: "library" });
  readonly exportLab = button("export-lab", "Lab XML");
  readonly exportGrid = button("export-grid", "Grid XML");
  readonly exportMicromouse = button("export-micromouse", "Micromouse");
  readonly importFiles = h("input", { "data-testid": "editor-import", type: "file", multiple: "", accept: ".xml,.txt,text/xml,text/plain" });
  readonly share = button("editor-share", "Share link", "A link that opens this maze (the maze is in the link)");
  readonly shareLink = h("input", { "data-testid": "share-link", class: "share", type: "text", readonly: "", hidden: "", "aria-label": "Share link" });

  constructor() {
    const toolRow = h("div", { class: "row tools", role: "radiogroup" });
    for (const [tool, label, title] of TOOLS) {
      const input = h("input", { type: "radio", name: "editor-tool", value: tool });
      this.tools.set(tool, input);
      toolRow.append(h("label", { title, "data-testid": `tool-${tool}` }, input, label));
    }
    this.snap.checked = true;
    this.root.append(
      h("h2", {}, "Maze editor"),
      h("div", { class: "row" }, h("label", {}, "Name ", this.name)),
      toolRow,
      h("div", { class: "row" }, h("label", { title: "Place starts and the target at cell centres" }, this.snap, " snap to cells")),
      h("div", { class: "row" }, h("label", {}, "Target radius ", this.radius), h("label", {}, "Heading° of ", this.which, " ", this.heading)),
      h("div", { class: "row" }, h("label", {}, "W ", this.cols), h("label", {}, "× H ", this.rows), this.resize, this.clear),
      h("div", { class: "row" }, this.undo, this.redo),
      h("div", { class: "row" }, h("label", {}, "Loops ", this.loops), h("label", {}, "Seed ", this.seed), this.generate),
      h(
        "div",
        { class: "row" },
        h("label", { title: "Cycles the run may take. Follows the maze's size (the micromouse rule: 16 × 16 → 12 000) until you set it; clear it to follow again." }, "SimTime ", this.simTime, " cycles"),
      ),
      h("div", { class: "row" }, h("b", {}, "Validation: "), this.status),
      this.issues,
      this.paths,
      this.message,
      h("div", { class: "row" }, this.run, this.close, this.fromRun),
      h("h2", {}, "Library"),
      h("div", { class: "row" }, this.save),
      this.library,
      h("div", { class: "row" }, h("span", {}, "Export:"), this.exportLab, this.exportGrid, this.exportMicromouse),
      h("div", { class: "row" }, h("label", {}, "Import ", this.importFiles)),
      h("div", { class: "row" }, this.share),
      this.shareLink,
    );
  }

  /** Marks the active tool. */
  select(tool: Tool): void {
    const input = this.tools.get(tool);
    if (input) input.checked = true;
  }
}
