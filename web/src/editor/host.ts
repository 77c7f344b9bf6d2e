// The seam for the maze editor (issue 5). The editor module lives in this folder; it gets an
// EditorHost from the app, enters the controller's Editing state, reads and replaces the maze
// as text (CiberRato XML or micromouse text) and maps canvas CSS pixels to lab coordinates.
import type { MazeSource } from "../sim/client";

export interface EditorHost {
  /** The maze being simulated, as its source texts. */
  currentSource(): MazeSource;
  /** Loads a maze from text; on a parse error shows it in the banner, keeps the old maze, resolves false. */
  loadSource(source: MazeSource): Promise<boolean>;
  /** Enters the Editing state (pauses the run); false if the controller refuses. */
  beginEditing(): boolean;
  /** Leaves the Editing state (back to Idle). */
  endEditing(): void;
  /** Lab point under a canvas CSS-pixel position, or null before the first frame. */
  cssToLab(x: number, y: number): [number, number] | null;
  /** Canvas CSS-pixel position of a lab point, or null before the first frame. */
  labToCss(x: number, y: number): [number, number] | null;
  /** The element the editor may fill with its tools (hidden until the editor shows it). */
  readonly slot: HTMLElement;
}
