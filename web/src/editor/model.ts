// Typed wrapper of the WASM maze editor (rato_sim::edit + validate + generate behind
// rato_wasm::MazeEditor). Every rule lives in Rust; this file only names the shapes.
import { mazeEditor, type MazeEditor } from "../sim/client";

export type Orient = "horizontal" | "vertical";
export interface Edge {
  orient: Orient;
  i: number;
  j: number;
}
export interface Point {
  x: number;
  y: number;
}
export interface Wall {
  height: number;
  corners: Point[];
}
export interface Target {
  center: Point;
  radius: number;
}
export interface Beacon {
  position: Point;
  height: number;
}
export interface Start {
  position: Point;
  heading_deg: number;
}

/** What the editor draws (rato_wasm::editor::View). */
export interface View {
  name: string;
  width: number;
  height: number;
  cols: number;
  rows: number;
  walls: Edge[];
  extra_walls: Wall[];
  targets: Target[];
  beacons: Beacon[];
  starts: Start[];
  on_lattice: boolean;
  can_undo: boolean;
  can_redo: boolean;
}

export type Subject =
  | { kind: "lab" }
  | { kind: "border" }
  | { kind: "start" | "target" | "wall"; index: number };

/** One validation problem (rato_sim::validate::Issue). */
export interface Issue {
  severity: "error" | "warning";
  code: string;
  subject: Subject;
  related: Subject | null;
  at: Point;
  message: string;
}

/** The validation report (rato_sim::validate::Report). */
export interface Report {
  issues: Issue[];
  paths: { start: number; target: number; path: { length: number; points: Point[] } }[];
  resolution: number;
}

/** One edit (rato_sim::edit::Op). */
export type Op =
  | { op: "set_wall"; edge: Edge; on: boolean }
  | { op: "toggle_wall"; edge: Edge }
  | { op: "move_target"; index: number; to: Point }
  | { op: "set_target_radius"; index: number; radius: number }
  | { op: "add_start"; at: Point; heading_deg: number }
  | { op: "move_start"; index: number; to: Point }
  | { op: "set_heading"; index: number; heading_deg: number }
  | { op: "remove_start"; index: number }
  | { op: "resize"; cols: number; rows: number }
  | { op: "clear" }
  | { op: "rename"; name: string };

/** Files of a maze, as the app loads them. */
export interface MazeFiles {
  lab: { file: string; text: string };
  grid?: { file: string; text: string } | undefined;
  params?: { file: string; text: string } | undefined;
}

function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/** The maze being edited. Methods that can fail throw an Error with the located message. */
export class EditorModel {
  private constructor(private inner: MazeEditor) {}

  static empty(cols: number, rows: number): EditorModel {
    return new EditorModel(new (mazeEditor())(cols, rows));
  }

  static fromFiles(f: MazeFiles): EditorModel {
    try {
      return new EditorModel(mazeEditor().fromFiles(f.lab.file, f.lab.text, f.grid?.file, f.grid?.text));
    } catch (e) {
      throw new Error(message(e));
    }
  }

  static fromShare(code: string): EditorModel {
    try {
      return new EditorModel(mazeEditor().fromShare(code));
    } catch (e) {
      throw new Error(message(e));
    }
  }

  /** Applies an edit; false when nothing changed. Throws when refused. */
  apply(op: Op): boolean {
    try {
      return this.inner.apply(op);
    } catch (e) {
      throw new Error(message(e));
    }
  }

  /** Replaces the maze (one undo step); the maze is unchanged on error. */
  loadFiles(f: MazeFiles): void {
    try {
      this.inner.loadFiles(f.lab.file, f.lab.text, f.grid?.file, f.grid?.text);
    } catch (e) {
      throw new Error(message(e));
    }
  }

  loadShare(code: string): void {
    try {
      this.inner.loadShare(code);
    } catch (e) {
      throw new Error(message(e));
    }
  }

  generate(cols: number, rows: number, loops: number, seed: number): void {
    try {
      this.inner.generate(cols, rows, loops, BigInt(Math.max(0, Math.floor(seed))));
    } catch (e) {
      throw new Error(message(e));
    }
  }

  begin(): void {
    this.inner.begin();
  }
  end(): void {
    this.inner.end();
  }
  undo(): boolean {
    return this.inner.undo();
  }
  redo(): boolean {
    return this.inner.redo();
  }
  view(): View {
    return this.inner.view() as View;
  }
  validate(): Report {
    return this.inner.validate() as Report;
  }
  labXml(): string {
    return this.inner.labXml();
  }
  gridXml(): string {
    return this.inner.gridXml();
  }
  /** Micromouse text, or an Error explaining why the maze is not on the lattice. */
  micromouse(): string {
    try {
      return this.inner.micromouse();
    } catch (e) {
      throw new Error(message(e));
    }
  }
  shareCode(): string {
    return this.inner.shareCode();
  }
  nearestEdge(x: number, y: number, tolerance: number): Edge | null {
    return (this.inner.nearestEdge(x, y, tolerance) as Edge | null) ?? null;
  }
  hasWall(e: Edge): boolean {
    return this.inner.hasWall(e.orient, e.i, e.j);
  }
  /** SimTime (cycles) by the micromouse rule for this maze's size (16 × 16: 12 000). */
  defaultSimTime(): number {
    return this.inner.defaultSimTime();
  }
  /**
   * The maze as the files a run is made of; the parameters hold SimTime `simTime`, or the
   * size-scaled default when it is 0.
   */
  files(simTime = 0): MazeFiles {
    return {
      lab: { file: "edited_lab.xml", text: this.labXml() },
      grid: { file: "edited_grid.xml", text: this.gridXml() },
      params: { file: "edited_params.xml", text: this.inner.paramsXml(simTime) },
    };
  }
  free(): void {
    this.inner.free();
  }
}
