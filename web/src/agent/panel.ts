// The agent panel ("My agent", data-testid="agent-panel"; this module is its own chunk, loaded
// when the button is first pressed): language, templates, the code editor (data-testid=
// "agent-code", CodeMirror), Run (data-testid="agent-run"),
// export / import / share, the Python loading progress and the located error of the last run
// (banner + editor marker). The code is saved on every edit (agent/store.ts).
import type { Language } from "../user/api";
import { byId, h, setText } from "../ui/dom";
import type { CodeEditor } from "./editor";
import * as store from "./store";
import { TEMPLATES } from "./templates";

/** What the panel drives (the App). */
export interface AgentHost {
  /** Starts a run of the current maze with this agent; false when it could not start. */
  runUser(language: Language, code: string): Promise<boolean>;
  readonly banner: { show(m: string): void };
}

/** `agent.js:12:5: error: …` / `mainRob.py:7: error: …` → where. */
export function locate(message: string): { line: number; column: number | null } | null {
  const m = /(?:agent\.js|mainRob\.py):(\d+)(?::(\d+))?: error:/.exec(message);
  return m ? { line: Number(m[1]), column: m[2] ? Number(m[2]) : null } : null;
}

export class AgentPanel {
  private readonly box = byId("agent-box");
  private readonly button = byId<HTMLButtonElement>("agent-panel");
  private doc = store.load();
  private editor: CodeEditor | null = null;
  private readonly language = h("select", { "data-testid": "agent-language", "aria-label": "Agent language" },
    h("option", { value: "javascript" }, "JavaScript"), h("option", { value: "python" }, "Python (Pyodide)"));
  private readonly template = h("select", { "data-testid": "agent-template", "aria-label": "Template" });
  private readonly run = h("button", { "data-testid": "agent-run", title: "Run this agent on the current maze and seed" }, "▶ Run my agent");
  private readonly status = h("span", { "data-testid": "agent-status", class: "agent-status", role: "status" });
  private readonly progress = h("progress", { "data-testid": "agent-progress", max: "1", value: "0" });
  private readonly host: HTMLElement = h("div", { "data-testid": "agent-code", class: "agent-code" });
  private saveTimer = 0;

  constructor(private readonly app: AgentHost) {
    this.progress.hidden = true;
    const load = h("button", { "data-testid": "agent-template-load", title: "Replace the code with this template" }, "Load template");
    const exp = h("button", { "data-testid": "agent-export", title: "Download the code as a file" }, "Export");
    const imp = h("input", { type: "file", "data-testid": "agent-import", accept: ".js,.mjs,.py,text/plain,text/javascript" });
    const share = h("button", { "data-testid": "agent-share", title: "Put a link to this agent in the address bar" }, "Share link");
    this.box.append(
      h("div", { class: "agent-bar" }, this.language, this.template, load, this.run, exp,
        h("label", { class: "file" }, "Import…", imp), share, this.progress, this.status),
      this.host,
    );
    this.language.value = this.doc.language;
    this.fillTemplates();
    this.language.addEventListener("change", () => this.switchLanguage(this.language.value as Language));
    load.addEventListener("click", () => {
      const t = TEMPLATES.find((x) => x.id === this.template.value);
      if (t) this.setCode(t.code);
    });
    this.run.addEventListener("click", () => void this.start());
    exp.addEventListener("click", () => this.export());
    imp.addEventListener("change", () => void this.import(imp));
    share.addEventListener("click", () => {
      history.replaceState(null, "", store.shareUrl(this.doc.language, this.current()));
      setText(this.status, "link in the address bar");
    });
  }

  /** Opens or closes the panel (the "My agent" button). */
  toggle(): void {
    void (this.box.hidden ? this.open() : this.close());
  }

  /** Opens the panel (loading the editor the first time). A shared link's agent is loaded first. */
  async open(): Promise<void> {
    this.box.hidden = false;
    this.button.setAttribute("aria-expanded", "true");
    if (this.editor) return;
    const link = store.shared();
    if (link && "error" in link) this.app.banner.show(link.error);
    else if (link) {
      this.doc.language = link.language;
      this.doc.code[link.language] = link.code;
      this.language.value = link.language;
      this.fillTemplates();
      this.persist();
    }
    const { createEditor } = await import("./editor");
    if (this.editor) return; // opened twice while the editor chunk loaded
    this.editor = createEditor(this.host, this.current(), this.doc.language, (code) => {
      this.doc.code[this.doc.language] = code;
      window.clearTimeout(this.saveTimer);
      this.saveTimer = window.setTimeout(() => this.persist(), 300);
    });
  }

  close(): void {
    this.persist();
    this.box.hidden = true;
    this.button.setAttribute("aria-expanded", "false");
  }

  /** Shows a user agent's failure: the banner, and a marker on its line. */
  showError(message: string): void {
    this.app.banner.show(message);
    setText(this.status, "stopped");
    const at = locate(message);
    if (at && this.editor) this.editor.mark(at.line, at.column, message.replace(/^.*?: error: /, ""));
  }

  /** Python runtime loading progress. */
  showProgress(stage: string, loaded: number, total: number): void {
    this.progress.hidden = false;
    this.progress.value = total > 0 ? loaded / total : 0;
    setText(this.status, total > 1 ? `${stage}… ${(loaded / 1e6).toFixed(1)} / ${(total / 1e6).toFixed(1)} MB` : `${stage}…`);
  }

  private current(): string {
    return this.doc.code[this.doc.language];
  }

  private async start(): Promise<void> {
    this.persist();
    this.editor?.clearMarks();
    this.run.disabled = true;
    setText(this.status, this.doc.language === "python" ? "starting Python…" : "starting…");
    try {
      const ok = await this.app.runUser(this.doc.language, this.current());
      this.progress.hidden = true;
      setText(this.status, ok ? "running" : "not started");
    } finally {
      this.run.disabled = false;
    }
  }

  private setCode(code: string): void {
    this.doc.code[this.doc.language] = code;
    this.editor?.setCode(code, this.doc.language);
    this.persist();
  }

  private switchLanguage(l: Language): void {
    this.persist();
    this.doc.language = l;
    this.fillTemplates();
    this.editor?.setCode(this.current(), l);
    this.persist();
  }

  private fillTemplates(): void {
    this.template.replaceChildren(
      ...TEMPLATES.filter((t) => t.language === this.doc.language).map((t) => h("option", { value: t.id }, t.label)),
    );
  }

  private persist(): void {
    const r = store.save(this.doc);
    if (!r.ok) this.app.banner.show(r.error);
  }

  private export(): void {
    const blob = new Blob([this.current()], { type: "text/plain" });
    const a = h("a", { href: URL.createObjectURL(blob), download: store.fileName(this.doc.language) });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  private async import(input: HTMLInputElement): Promise<void> {
    const f = input.files?.[0];
    input.value = "";
    if (!f) return;
    const l: Language = f.name.endsWith(".py") ? "python" : "javascript";
    if (l !== this.doc.language) {
      this.language.value = l;
      this.switchLanguage(l);
    }
    this.setCode(await f.text());
  }
}
