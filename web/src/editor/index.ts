// The maze editor (issue 5): edit mode on the canvas, live validation computed in Rust, random
// generation, the browser library, import / export and share links. Mounted once by main.ts
// with the app as its EditorHost; it enters the controller's Editing state while open.
import "./editor.css";
import type { MazeSource } from "../sim/client";
import { classify } from "../sim/mazes";
import { h, setText } from "../ui/dom";
import * as library from "../library/store";
import { shareUrl } from "../library/share";
import type { EditorHost } from "./host";
import { EditorModel, type MazeFiles, type Report, type View } from "./model";
import { Overlay, type Tool } from "./overlay";
import { Panel } from "./panel";

/** What Playwright reads (never a way around the UI). */
export interface EditorTestHandle {
  open(): boolean;
  labToCss(x: number, y: number): [number, number] | null;
  view(): View | null;
  report(): Report | null;
  shareCode(): string | null;
  /** The share code of the maze being simulated (converted through the editor model). */
  runShareCode(): string;
}

declare global {
  interface Window {
    __ratoEditor?: EditorTestHandle;
  }
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

function fileName(name: string): string {
  return name.replace(/[^A-Za-z0-9._-]+/g, "_").replace(/^_+|_+$/g, "") || "maze";
}

function download(file: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: file.endsWith(".xml") ? "text/xml" : "text/plain" }));
  const a = h("a", { href: url, download: file });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export class Editor {
  private model: EditorModel | null = null;
  private readonly panel = new Panel();
  private readonly overlay: Overlay;
  private readonly mazeSelect: HTMLSelectElement | null;
  private readonly group = h("optgroup", { label: "My mazes", "data-testid": "library-group" });
  private view: View | null = null;
  private report: Report | null = null;
  private savedAs: string | null = null;
  /** Whether the user typed a SimTime (else it follows the maze's size). */
  private simTimeSet = false;
  /** Share code of the run's maze when the editor opened: edits away from it are a draft. */
  private runCode = "";

  constructor(
    private readonly host: EditorHost,
    box: HTMLElement,
    controls: HTMLElement | null,
  ) {
    this.overlay = new Overlay(box, () => this.model!, (err) => this.refresh(err));
    host.slot.append(this.panel.root);
    host.slot.parentElement?.prepend(host.slot); // the tools sit at the top of the side panels
    const edit = h("button", { "data-testid": "edit", id: "edit", type: "button", title: "Edit this maze (walls, target, starts)" }, "✎ Edit");
    edit.addEventListener("click", () => this.open());
    controls?.append(edit);
    this.mazeSelect = document.getElementById("maze") as HTMLSelectElement | null;
    this.mazeSelect?.append(this.group);
    this.mazeSelect?.addEventListener("change", () => this.pickFromSelect());
    this.bind();
    this.fillLibrary();
  }

  // ---- open / close ----

  /** Enters edit mode on the unsaved draft if there is one, else on the run's maze. */
  open(): boolean {
    if (this.model) return true;
    if (!this.host.beginEditing()) return false;
    let note = "";
    const draft = library.draft();
    const run = this.host.currentSource();
    try {
      this.model = EditorModel.fromFiles(run);
    } catch (e) {
      this.model = EditorModel.empty(14, 7);
      note = `The run's maze cannot be edited (${errorText(e)}); starting from an empty maze.`;
    }
    this.runCode = this.model.shareCode();
    if (draft && draft !== this.runCode) {
      try {
        const restored = EditorModel.fromShare(draft);
        this.model.free();
        this.model = restored;
        note = "Your unsaved maze from last time is back. “Edit the run's maze” starts over from the simulated one.";
      } catch (e) {
        note = `An unsaved draft could not be restored (${errorText(e)}); it is kept in storage.`;
      }
    }
    this.host.slot.hidden = false;
    this.overlay.show(true);
    this.panel.select(this.overlay.tool);
    this.refresh(note || undefined);
    return true;
  }

  private close(): void {
    if (!this.model) return;
    this.model.free();
    this.model = null;
    this.view = null;
    this.report = null;
    this.overlay.show(false);
    this.host.slot.hidden = true;
    this.host.endEditing();
  }

  /** Loads the edited maze into the simulator, unless validation finds an error. */
  private async runMaze(): Promise<void> {
    const m = this.model;
    if (!m) return;
    const report = m.validate();
    const errors = report.issues.filter((i) => i.severity === "error");
    if (errors.length > 0) {
      this.say(`The maze cannot be run until these are fixed:\n${errors.map((i) => `• ${i.message}`).join("\n")}`);
      return;
    }
    const code = m.shareCode();
    const f = m.files(this.simTime());
    const name = this.savedAs && library.find(this.savedAs)?.code === code ? `my:${this.savedAs}` : "shared";
    // The maze lives in the URL fragment, so a reload reopens it.
    history.replaceState(null, "", `${location.pathname}${location.search}#maze=${code}`);
    const source: MazeSource = { name, lab: f.lab, grid: f.grid, params: f.params };
    if (!(await this.host.loadSource(source))) {
      this.say("The simulator refused the maze (see the message above); it is still open here.");
      return;
    }
    library.clearDraft();
    this.close();
  }

  // ---- edits ----

  private refresh(error?: string): void {
    const m = this.model;
    if (!m) return;
    this.view = m.view();
    this.report = m.validate();
    // SimTime follows the maze's size until the user sets it.
    if (!this.simTimeSet) this.panel.simTime.value = String(m.defaultSimTime());
    this.overlay.update(this.view, this.report);
    this.show(this.view, this.report);
    // Unsaved work survives a reload; a maze equal to the run's maze is no draft.
    const code = m.shareCode();
    const draft = code === this.runCode ? (library.clearDraft(), { ok: true as const }) : library.saveDraft(code);
    this.say(error ?? (draft.ok ? "" : draft.error));
  }

  /** The SimTime the user set, or 0 for the size-scaled default. */
  private simTime(): number {
    const v = Math.floor(Number(this.panel.simTime.value));
    return this.simTimeSet && Number.isFinite(v) && v > 0 ? v : 0;
  }

  private say(text: string): void {
    setText(this.panel.message, text);
  }

  private act(f: (m: EditorModel) => void): void {
    const m = this.model;
    if (!m) return;
    try {
      f(m);
      this.refresh();
    } catch (e) {
      this.refresh(errorText(e));
    }
  }

  private show(v: View, r: Report): void {
    const p = this.panel;
    if (document.activeElement !== p.name) p.name.value = v.name;
    const t = v.targets[0];
    if (t && document.activeElement !== p.radius) p.radius.value = String(t.radius);
    const sel = Math.min(this.overlay.selectedStart, Math.max(0, v.starts.length - 1));
    this.overlay.selectedStart = sel;
    setText(p.which, v.starts.length > 0 ? `start ${sel + 1}` : "no start");
    const s = v.starts[sel];
    if (s && document.activeElement !== p.heading) p.heading.value = String(s.heading_deg);
    if (document.activeElement !== p.cols) p.cols.value = String(v.cols);
    if (document.activeElement !== p.rows) p.rows.value = String(v.rows);
    p.undo.disabled = !v.can_undo;
    p.redo.disabled = !v.can_redo;
    p.exportMicromouse.disabled = !v.on_lattice;
    p.exportMicromouse.title = v.on_lattice ? "Micromouse text (o---o)" : "Only mazes whose walls all lie on the 2-unit cell lattice";
    const errors = r.issues.filter((i) => i.severity === "error").length;
    const warnings = r.issues.length - errors;
    p.status.dataset.valid = String(errors === 0);
    setText(p.status, errors === 0 ? `valid${warnings ? ` (${warnings} warning${warnings > 1 ? "s" : ""})` : ""}` : `${errors} error${errors > 1 ? "s" : ""}`);
    p.issues.replaceChildren(
      ...r.issues.map((i) => h("li", { "data-code": i.code, "data-severity": i.severity, title: `at (${i.at.x.toFixed(2)}, ${i.at.y.toFixed(2)})` }, i.message)),
    );
    p.paths.replaceChildren(
      ...r.paths.map((q) => h("li", { "data-start": String(q.start), "data-length": q.path.length.toFixed(2) }, `start ${q.start + 1} → target ${q.target + 1}: shortest path ${q.path.length.toFixed(2)} units`)),
    );
    p.run.disabled = false;
  }

  // ---- library ----

  private fillLibrary(): void {
    const entries = library.list();
    this.panel.library.replaceChildren(
      ...entries.map((e) => {
        const open = h("button", { "data-testid": "library-open", type: "button", title: `Open '${e.name}' in the editor` }, "Open");
        const del = h("button", { "data-testid": "library-delete", type: "button", title: "Delete from the library" }, "✕");
        open.addEventListener("click", () => this.openEntry(e.name));
        del.addEventListener("click", () => {
          if (!confirm(`Delete '${e.name}' from the library?`)) return;
          const r = library.remove(e.name);
          this.say(r.ok ? `Deleted '${e.name}'.` : r.error);
          this.fillLibrary();
        });
        return h("li", { "data-name": e.name }, h("span", { title: `saved ${e.saved}` }, e.name), open, del);
      }),
    );
    const current = this.mazeSelect?.value;
    this.group.replaceChildren(...entries.map((e) => h("option", { value: `my:${e.name}` }, e.name)));
    if (this.mazeSelect && current) this.mazeSelect.value = current;
  }

  private openEntry(name: string): void {
    const e = library.find(name);
    if (!e) return this.say(`'${name}' is no longer in the library.`);
    if (!this.open()) return;
    this.act((m) => m.loadShare(e.code));
    this.savedAs = name;
  }

  private saveToLibrary(): void {
    const m = this.model;
    if (!m) return;
    const name = this.panel.name.value.trim() || m.view().name;
    try {
      m.apply({ op: "rename", name });
    } catch {
      /* same name */
    }
    const r = library.save(name, m.shareCode());
    if (r.ok) {
      this.savedAs = name;
      library.clearDraft();
    }
    this.fillLibrary();
    this.view = m.view();
    this.show(this.view, this.report ?? m.validate());
    this.say(r.ok ? `Saved '${name}' in this browser's library.` : r.error);
  }

  /** A library maze picked in the toolbar's maze list runs directly. */
  private pickFromSelect(): void {
    const v = this.mazeSelect?.value ?? "";
    if (!v.startsWith("my:")) return;
    const e = library.find(v.slice(3));
    if (!e) {
      void this.host.loadSource(this.host.currentSource()); // puts the list back on the running maze
      return;
    }
    let m: EditorModel | null = null;
    try {
      m = EditorModel.fromShare(e.code);
      const f = m.files();
      void this.host.loadSource({ name: v, lab: f.lab, grid: f.grid, params: f.params });
    } catch (err) {
      this.say(errorText(err));
    } finally {
      m?.free();
    }
  }

  // ---- import / export / share ----

  private async importFiles(): Promise<void> {
    const input = this.panel.importFiles;
    const list = Array.from(input.files ?? []);
    input.value = "";
    if (list.length === 0) return;
    let texts: { file: string; text: string }[];
    try {
      texts = await Promise.all(list.map(async (f) => ({ file: f.name, text: await f.text() })));
    } catch (e) {
      return this.say(`The files could not be read: ${errorText(e)}. The maze in the editor is unchanged.`);
    }
    const lab = texts.find((t) => ["lab", "micromouse"].includes(classify(t.text))) ?? texts.find((t) => classify(t.text) !== "grid");
    if (!lab) return this.say(`No lab among ${texts.map((t) => t.file).join(", ")}: import a Lab XML (with its Grid XML) or a micromouse text file.`);
    const files: MazeFiles = { lab, grid: texts.find((t) => classify(t.text) === "grid") };
    try {
      this.model?.loadFiles(files);
      this.refresh(`Imported ${texts.map((t) => t.file).join(" + ")}.`);
    } catch (e) {
      this.refresh(`Import failed; the maze in the editor is unchanged.\n${errorText(e)}`);
    }
  }

  private exportAs(kind: "lab" | "grid" | "micromouse"): void {
    const m = this.model;
    if (!m) return;
    const base = fileName(m.view().name);
    try {
      if (kind === "lab") download(`${base}_lab.xml`, m.labXml());
      else if (kind === "grid") download(`${base}_grid.xml`, m.gridXml());
      else download(`${base}.txt`, m.micromouse());
    } catch (e) {
      this.say(`Export failed: ${errorText(e)}`);
    }
  }

  private share(): void {
    const m = this.model;
    if (!m) return;
    const url = shareUrl(m.shareCode());
    const link = this.panel.shareLink;
    link.hidden = false;
    link.value = url;
    link.select();
    navigator.clipboard?.writeText(url).then(
      () => this.say("Share link copied to the clipboard."),
      () => this.say("Copy the share link above."),
    );
  }

  // ---- wiring ----

  private bind(): void {
    const p = this.panel;
    for (const [tool, input] of p.tools) {
      input.addEventListener("change", () => {
        if (input.checked) this.overlay.tool = tool as Tool;
      });
    }
    p.snap.addEventListener("change", () => (this.overlay.snap = p.snap.checked));
    p.name.addEventListener("change", () => this.act((m) => m.apply({ op: "rename", name: p.name.value.trim() || "Custom maze" })));
    p.radius.addEventListener("change", () => this.act((m) => m.apply({ op: "set_target_radius", index: 0, radius: Number(p.radius.value) })));
    p.heading.addEventListener("change", () =>
      this.act((m) => m.apply({ op: "set_heading", index: this.overlay.selectedStart, heading_deg: Number(p.heading.value) })),
    );
    const size = () => [Math.floor(Number(p.cols.value)), Math.floor(Number(p.rows.value))] as const;
    p.resize.addEventListener("click", () => this.act((m) => m.apply({ op: "resize", cols: size()[0], rows: size()[1] })));
    p.clear.addEventListener("click", () => this.act((m) => m.apply({ op: "clear" })));
    p.undo.addEventListener("click", () => this.act((m) => m.undo()));
    p.redo.addEventListener("click", () => this.act((m) => m.redo()));
    p.generate.addEventListener("click", () =>
      this.act((m) => m.generate(size()[0], size()[1], Number(p.loops.value), Number(p.seed.value))),
    );
    p.simTime.addEventListener("change", () => {
      this.simTimeSet = p.simTime.value.trim() !== "";
      if (!this.simTimeSet) this.refresh();
    });
    p.run.addEventListener("click", () => void this.runMaze());
    p.close.addEventListener("click", () => this.close());
    p.fromRun.addEventListener("click", () => this.act((m) => m.loadFiles(this.host.currentSource())));
    p.save.addEventListener("click", () => this.saveToLibrary());
    p.exportLab.addEventListener("click", () => this.exportAs("lab"));
    p.exportGrid.addEventListener("click", () => this.exportAs("grid"));
    p.exportMicromouse.addEventListener("click", () => this.exportAs("micromouse"));
    p.importFiles.addEventListener("change", () => void this.importFiles());
    p.share.addEventListener("click", () => this.share());
    window.addEventListener("keydown", (e) => {
      // Escape leaves the editor (the maze stays as a draft), unless a dialog is open.
      if (this.model && e.key === "Escape" && !document.querySelector("dialog[open]")) {
        e.preventDefault();
        this.close();
        return;
      }
      if (!this.model || !(e.ctrlKey || e.metaKey) || (e.target as HTMLElement).tagName === "INPUT") return;
      const k = e.key.toLowerCase();
      if (k === "z" && !e.shiftKey) this.act((m) => m.undo());
      else if (k === "y" || (k === "z" && e.shiftKey)) this.act((m) => m.redo());
      else return;
      e.preventDefault();
    });
  }

  testHandle(): EditorTestHandle {
    return {
      open: () => this.open(),
      labToCss: (x, y) => this.overlay.labToCss(x, y),
      view: () => this.view,
      report: () => this.report,
      shareCode: () => this.model?.shareCode() ?? null,
      runShareCode: () => {
        const m = EditorModel.fromFiles(this.host.currentSource());
        try {
          return m.shareCode();
        } finally {
          m.free();
        }
      },
    };
  }
}

/** Mounts the editor on the app (once, after the app started). */
export function mountEditor(host: EditorHost): Editor {
  const box = document.getElementById("canvas-box");
  if (!box) throw new Error("page is missing #canvas-box");
  const editor = new Editor(host, box, document.querySelector<HTMLElement>("#maze-group") ?? document.querySelector<HTMLElement>("header .controls"));
  window.__ratoEditor = editor.testHandle();
  return editor;
}
