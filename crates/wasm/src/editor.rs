//! The maze editor handle: `rato_sim::edit` (lattice model, undo / redo, share codes),
//! `rato_sim::validate` (live validation with the robot's shortest paths) and
//! `rato_sim::generate`, plus Lab / Grid XML and micromouse export. Conversion only: every
//! rule lives in `rato-sim`. Values cross as plain JS objects (serde, snake_case fields).

use rato_sim::edit::{share, Edge, EditMaze, Editor, Op, Orient};
use rato_sim::format::{self, Maze};
use rato_sim::generate::{generate, GenerateOptions};
use rato_sim::validate::validate;
use rato_types::{Beacon, GridPosition, Point, SimParams, Target, Wall};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// What the editor UI draws: the maze with its lattice walls listed, and the history state.
#[derive(Serialize)]
struct View<'a> {
    name: &'a str,
    width: f64,
    height: f64,
    cols: usize,
    rows: usize,
    walls: Vec<Edge>,
    extra_walls: &'a [Wall],
    targets: &'a [Target],
    beacons: &'a [Beacon],
    starts: &'a [GridPosition],
    on_lattice: bool,
    can_undo: bool,
    can_redo: bool,
}

fn js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

fn load(
    lab_file: &str,
    lab_text: &str,
    grid_file: Option<String>,
    grid_text: Option<String>,
) -> Result<EditMaze, JsError> {
    let grid = grid_text
        .as_deref()
        .map(|t| (grid_file.as_deref().unwrap_or("grid.xml"), t));
    let parsed = format::load_maze(lab_file, lab_text, grid, None)
        .map_err(|e| JsError::new(&e.to_string()))?;
    Ok(EditMaze::from_lab(&parsed.value.lab, &parsed.value.grid))
}

/// An opaque maze editor.
#[wasm_bindgen]
pub struct MazeEditor {
    editor: Editor,
}

#[wasm_bindgen]
impl MazeEditor {
    /// An empty maze of `cols` × `rows` cells (start bottom-left, target top-right).
    #[wasm_bindgen(constructor)]
    pub fn new(cols: usize, rows: usize) -> MazeEditor {
        MazeEditor {
            editor: Editor::new(EditMaze::empty(cols, rows)),
        }
    }

    /// An editor on a lab file (CiberRato XML or micromouse text) and an optional grid file.
    /// Errors carry the located message (`file:line:col: error: …`).
    #[wasm_bindgen(js_name = fromFiles)]
    pub fn from_files(
        lab_file: &str,
        lab_text: &str,
        grid_file: Option<String>,
        grid_text: Option<String>,
    ) -> Result<MazeEditor, JsError> {
        Ok(MazeEditor {
            editor: Editor::new(load(lab_file, lab_text, grid_file, grid_text)?),
        })
    }

    /// An editor on a share code (the URL fragment). Errors say where the code is broken.
    #[wasm_bindgen(js_name = fromShare)]
    pub fn from_share(code: &str) -> Result<MazeEditor, JsError> {
        let maze = share::decode(code).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(MazeEditor {
            editor: Editor::new(maze),
        })
    }

    /// Replaces the maze by files (one undo step); on error the maze is unchanged.
    #[wasm_bindgen(js_name = loadFiles)]
    pub fn load_files(
        &mut self,
        lab_file: &str,
        lab_text: &str,
        grid_file: Option<String>,
        grid_text: Option<String>,
    ) -> Result<(), JsError> {
        let maze = load(lab_file, lab_text, grid_file, grid_text)?;
        self.replace(maze)
    }

    /// Replaces the maze by a share code (one undo step); on error the maze is unchanged.
    #[wasm_bindgen(js_name = loadShare)]
    pub fn load_share(&mut self, code: &str) -> Result<(), JsError> {
        let maze = share::decode(code).map_err(|e| JsError::new(&e.to_string()))?;
        self.replace(maze)
    }

    /// Replaces the maze by a generated one (one undo step): `cols` × `rows` cells, `loops`
    /// share of walls removed (0..1), `seed`.
    pub fn generate(
        &mut self,
        cols: usize,
        rows: usize,
        loops: f64,
        seed: u64,
    ) -> Result<(), JsError> {
        let maze = generate(GenerateOptions {
            cols,
            rows,
            loops,
            seed,
        })
        .map_err(|e| JsError::new(&e.to_string()))?;
        self.replace(maze)
    }

    fn replace(&mut self, maze: EditMaze) -> Result<(), JsError> {
        self.apply_op(Op::Replace {
            maze: Box::new(maze),
        })
        .map(|_| ())
    }

    fn apply_op(&mut self, op: Op) -> Result<bool, JsError> {
        self.editor
            .apply(op)
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// Applies one edit, given as `{op: "toggle_wall", edge: {orient, i, j}}` and so on
    /// (`rato_sim::edit::Op`, snake_case). Returns whether the maze changed.
    pub fn apply(&mut self, op: JsValue) -> Result<bool, JsError> {
        let op: Op = serde_wasm_bindgen::from_value(op)
            .map_err(|e| JsError::new(&format!("bad edit: {e}")))?;
        self.apply_op(op)
    }

    /// Starts a gesture (a drag): edits until `end` undo as one step.
    pub fn begin(&mut self) {
        self.editor.begin();
    }

    /// Ends the gesture.
    pub fn end(&mut self) {
        self.editor.end();
    }

    /// Undoes one step; false when there is nothing to undo.
    pub fn undo(&mut self) -> bool {
        self.editor.undo()
    }

    /// Redoes one step; false when there is nothing to redo.
    pub fn redo(&mut self) -> bool {
        self.editor.redo()
    }

    /// The maze to draw (see the `View` fields: lattice `walls` as edges, `extra_walls` as
    /// polygons, targets, beacons, starts, `on_lattice`, `can_undo`, `can_redo`).
    pub fn view(&self) -> Result<JsValue, JsError> {
        let m = self.editor.maze();
        js(&View {
            name: &m.name,
            width: m.width,
            height: m.height,
            cols: m.lattice.cols(),
            rows: m.lattice.rows(),
            walls: m.lattice.walls(),
            extra_walls: &m.extra_walls,
            targets: &m.targets,
            beacons: &m.beacons,
            starts: &m.starts,
            on_lattice: m.on_lattice(),
            can_undo: self.editor.undo_len() > 0,
            can_redo: self.editor.redo_len() > 0,
        })
    }

    /// Validates the maze: `{issues, paths, resolution}` (`rato_sim::validate::Report`).
    pub fn validate(&self) -> Result<JsValue, JsError> {
        let m = self.editor.maze();
        js(&validate(&m.to_lab(), &m.to_grid()))
    }

    /// Whether the maze may be run (no validation error).
    #[wasm_bindgen(js_name = isValid)]
    pub fn is_valid(&self) -> bool {
        let m = self.editor.maze();
        validate(&m.to_lab(), &m.to_grid()).is_valid()
    }

    /// The lab as CiberRato Lab XML.
    #[wasm_bindgen(js_name = labXml)]
    pub fn lab_xml(&self) -> String {
        format::write_lab(&self.editor.maze().to_lab())
    }

    /// The SimTime (cycles) an edited maze gets by default: the micromouse rule scaled by its
    /// cell count (`rato_sim::format::scaled_params`; 14 × 7: 3800, 16 × 16: 12 000).
    #[wasm_bindgen(js_name = defaultSimTime)]
    pub fn default_sim_time(&self) -> u32 {
        let l = &self.editor.maze().lattice;
        format::scaled_params(l.cols() * l.rows()).sim_time
    }

    /// Parameters XML for the maze: the scaled defaults with SimTime `sim_time` (KeyTime 3/4
    /// of it), or the scaled SimTime when `sim_time` is 0 or above `MAX_SIM_TIME`.
    #[wasm_bindgen(js_name = paramsXml)]
    pub fn params_xml(&self, sim_time: u32) -> String {
        let l = &self.editor.maze().lattice;
        let mut p = format::scaled_params(l.cols() * l.rows());
        if sim_time > 0 && sim_time <= format::MAX_SIM_TIME {
            p.sim_time = sim_time;
            p.key_time = sim_time / 4 * 3;
        }
        format::write_params(&p)
    }

    /// The start positions as CiberRato Grid XML.
    #[wasm_bindgen(js_name = gridXml)]
    pub fn grid_xml(&self) -> String {
        format::write_grid(&self.editor.maze().to_grid())
    }

    /// The maze as micromouse text (only for mazes on the lattice).
    pub fn micromouse(&self) -> Result<String, JsError> {
        let m = self.editor.maze();
        let maze = Maze {
            lab: m.to_lab(),
            grid: m.to_grid(),
            params: SimParams::default(),
        };
        format::write_micromouse(&maze).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The compact share code of the maze (base64url, for the URL fragment).
    #[wasm_bindgen(js_name = shareCode)]
    pub fn share_code(&self) -> String {
        share::encode(self.editor.maze())
    }

    /// The interior wall segment a click at (x, y) lab units means, within `tolerance`
    /// units of its line, or `null`.
    #[wasm_bindgen(js_name = nearestEdge)]
    pub fn nearest_edge(&self, x: f64, y: f64, tolerance: f64) -> Result<JsValue, JsError> {
        js(&self
            .editor
            .maze()
            .lattice
            .nearest_edge(Point::new(x, y), tolerance))
    }

    /// Whether a segment carries a wall (`orient` is "horizontal" or "vertical").
    #[wasm_bindgen(js_name = hasWall)]
    pub fn has_wall(&self, orient: &str, i: usize, j: usize) -> bool {
        let orient = if orient == "horizontal" {
            Orient::Horizontal
        } else {
            Orient::Vertical
        };
        self.editor.maze().lattice.wall(Edge { orient, i, j })
    }
}
