// The course challenge panel (scoring modes 2 and 3): the reference mapping.out / planning.out
// the simulator built at Time 0 (a toggle), its download, and "Upload my map / path", scored
// in the page by the same scorer as `ratolab score` (located errors go to the banner); for a
// map, the uploaded characters that differ from the reference at the best shift are marked.
// The agent's own map / path file (the pathfinder hands one in, read off its belief) is scored
// live with the same scorer and can be downloaded; its map is shown with the same marks (the
// view draws it too, on the reference: the renderer's course layers).
import { scoreMapping, scorePlanning, type CourseScore } from "../sim/client";
import { byId, h, setText } from "../ui/dom";

/** Where errors go (the app's banner). */
export interface CourseHost {
  readonly banner: { show(m: string): void };
}

/** Mapping references have every line the same width; planning ones add digits and the tour. */
function isPlanning(reference: string): boolean {
  return /[0-9]/.test(reference);
}

export class CoursePanel {
  private readonly root = byId("course-panel");
  private readonly kind = byId("course-kind");
  private readonly map = byId("course-reference");
  private readonly score = byId("course-score");
  private readonly mismatch = byId("course-mismatch");
  private readonly upload = byId<HTMLInputElement>("course-upload");
  private readonly rules = byId<HTMLSelectElement>("course-rules");
  private readonly download = byId<HTMLButtonElement>("course-download");
  private readonly agentDownload = byId<HTMLButtonElement>("course-agent-download");
  private readonly agentScore = byId("course-agent-score");
  private readonly agentMapToggle = byId("course-agent-map-toggle");
  private readonly agentMap = byId("course-agent-map");
  private reference: string | null = null;
  private agentOutput: string | null = null;
  /** The perfect map's score (mapping), for the live score's "of". */
  private best: number | null = null;

  constructor(private readonly host: CourseHost) {
    this.upload.addEventListener("change", () => void this.scoreUpload());
    this.download.addEventListener("click", () => this.save());
    this.agentDownload.addEventListener("click", () => this.saveAgent());
    this.rules.addEventListener("change", () => this.scoreAgent());
  }

  /**
   * The latest snapshot's reference (null outside modes 2 and 3, or before the start) and the
   * agent's own file so far (null when it hands in none).
   */
  update(reference: string | null, agentOutput: string | null): void {
    if (reference !== this.reference) this.showReference(reference);
    if (agentOutput !== this.agentOutput) {
      this.agentOutput = reference === null ? null : agentOutput;
      this.agentDownload.hidden = this.agentOutput === null;
      this.scoreAgent();
    }
  }

  private showReference(reference: string | null): void {
    this.reference = reference;
    this.best = null;
    this.root.hidden = reference === null;
    setText(this.score, "");
    this.mismatch.hidden = true;
    if (reference === null) return;
    const planning = isPlanning(reference);
    setText(
      this.kind,
      planning
        ? "Mode 3 (planning): upload your path file (\"x y\" per line from 0 0 back to 0 0) to score it."
        : "Mode 2 (mapping): upload your map (the mapping.out format) to score it.",
    );
    setText(this.map, reference);
    this.download.textContent = `Download ${planning ? "planning.out" : "mapping.out"}`;
    this.agentDownload.textContent = `Download the agent's ${planning ? "path" : "map"}`;
    if (!planning) {
      try {
        this.best = scoreMapping(reference, "mapping.out", reference).score;
      } catch {
        this.best = null;
      }
    }
    this.rules.parentElement!.hidden = !planning;
  }

  private save(): void {
    if (this.reference === null) return;
    const a = h("a", {
      href: URL.createObjectURL(new Blob([this.reference], { type: "text/plain" })),
      download: isPlanning(this.reference) ? "planning.out" : "mapping.out",
    });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 0);
  }

  /** The agent's file name for downloads. */
  private agentFileName(): string {
    return this.reference !== null && isPlanning(this.reference) ? "agent-path.out" : "agent-map.out";
  }

  private saveAgent(): void {
    if (this.agentOutput === null) return;
    const a = h("a", {
      href: URL.createObjectURL(new Blob([this.agentOutput], { type: "text/plain" })),
      download: this.agentFileName(),
    });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 0);
  }

  /** The agent's file so far, scored as `ratolab score` scores it (a live score). */
  private scoreAgent(): void {
    this.agentMapToggle.hidden = true;
    if (this.agentOutput === null || this.reference === null) {
      setText(this.agentScore, "");
      return;
    }
    try {
      const s = isPlanning(this.reference)
        ? scorePlanning(this.reference, this.agentFileName(), this.agentOutput, this.rules.value)
        : scoreMapping(this.reference, this.agentFileName(), this.agentOutput);
      const of = this.best !== null ? ` (the perfect map scores ${this.best})` : "";
      setText(this.agentScore, `Agent's ${isPlanning(this.reference) ? "path" : "map"}: ${s.line}${of} — ${s.detail}`);
      if (s.shift !== null) {
        this.agentMap.replaceChildren(...this.marked(this.agentOutput, s.shift));
        this.agentMapToggle.hidden = false;
      }
    } catch (e) {
      setText(this.agentScore, `Agent's file: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  private async scoreUpload(): Promise<void> {
    const file = this.upload.files?.[0];
    this.upload.value = "";
    if (!file || this.reference === null) return;
    const text = await file.text();
    let s: CourseScore;
    try {
      s = isPlanning(this.reference)
        ? scorePlanning(this.reference, file.name, text, this.rules.value)
        : scoreMapping(this.reference, file.name, text);
    } catch (e) {
      this.host.banner.show(e instanceof Error ? e.message : String(e));
      return;
    }
    setText(this.score, `${s.line} — ${s.detail}`);
    this.mismatch.hidden = s.shift === null;
    if (s.shift !== null) this.mismatch.replaceChildren(...this.marked(text, s.shift));
  }

  /** A map with every non-space character that differs from the reference at the best shift marked. */
  private marked(text: string, [di, dj]: [number, number]): (Node | string)[] {
    const ref = this.reference!.split("\n");
    const rows = text.replace(/\n$/, "").split("\n");
    const nodes: (Node | string)[] = [];
    rows.forEach((row, r) => {
      const want = ref[r + di] ?? "";
      let run = "";
      for (let c = 0; c < row.length; c++) {
        const got = row[c]!;
        if (got !== " " && want[c - dj] !== got) {
          if (run) nodes.push(run);
          run = "";
          nodes.push(h("mark", { title: `expected '${want[c - dj] ?? " "}'` }, got));
        } else run += got;
      }
      nodes.push(`${run}\n`);
    });
    return nodes;
  }
}
