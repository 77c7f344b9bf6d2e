//! The repo's `mazes/`: naming and pairing (`<name>-lab.xml` + `<name>-grid.xml`
//! [+ `<name>-params.xml`], or a self-contained `<name>.txt`), the built-in default copies, and
//! the property each lab is meant to have (checked by a breadth-first search over its cells).

use std::collections::VecDeque;
use std::path::{Path, PathBuf};

use rato_sim::format::{
    default_maze, load_maze, parse_micromouse, write_micromouse, Maze, MicromouseOptions,
    DEFAULT_GRID_XML, DEFAULT_LAB_XML,
};

fn mazes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../mazes")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(mazes_dir().join(name)).unwrap_or_else(|e| panic!("mazes/{name}: {e}"))
}

fn load(name: &str) -> Maze {
    let lab = read(&format!("{name}-lab.xml"));
    let grid = read(&format!("{name}-grid.xml"));
    let params_name = format!("{name}-params.xml");
    let params = mazes_dir()
        .join(&params_name)
        .is_file()
        .then(|| read(&params_name));
    let p = load_maze(
        name,
        &lab,
        Some(("grid", &grid)),
        params.as_deref().map(|t| ("params", t)),
    )
    .expect("loads");
    assert!(p.warnings.is_empty(), "{name}: {:?}", p.warnings);
    p.value
}

/// Reachable cells, BFS distance (in cells) from the start to the target cell, number of
/// independent cycles, and dead ends, computed on the maze's micromouse rendering.
struct Shape {
    reachable: usize,
    target_distance: Option<usize>,
    cycles: usize,
    dead_ends: usize,
}

fn shape(maze: &Maze) -> Shape {
    let text = write_micromouse(maze).expect("on the lattice");
    let lines: Vec<Vec<char>> = text.lines().map(|l| l.chars().collect()).collect();
    let (rows, cols) = ((lines.len() - 1) / 2, (lines[0].len() - 1) / 4);
    let open = |r: usize, c: usize| {
        let mut n = Vec::new();
        if lines[2 * r][4 * c + 2] == ' ' && r > 0 {
            n.push((r - 1, c));
        }
        if lines[2 * r + 2][4 * c + 2] == ' ' && r + 1 < rows {
            n.push((r + 1, c));
        }
        if lines[2 * r + 1][4 * c] == ' ' && c > 0 {
            n.push((r, c - 1));
        }
        if lines[2 * r + 1][4 * c + 4] == ' ' && c + 1 < cols {
            n.push((r, c + 1));
        }
        n
    };
    let find = |ch: char| {
        (0..rows)
            .flat_map(|r| (0..cols).map(move |c| (r, c)))
            .find(|&(r, c)| lines[2 * r + 1][4 * c + 2] == ch)
            .expect("marked cell")
    };
    let (start, goal) = (find('S'), find('G'));
    let mut dist = vec![vec![None; cols]; rows];
    dist[start.0][start.1] = Some(0usize);
    let mut q = VecDeque::from([start]);
    let (mut edges, mut reachable, mut dead_ends) = (0, 0, 0);
    while let Some((r, c)) = q.pop_front() {
        reachable += 1;
        let n = open(r, c);
        edges += n.len();
        dead_ends += usize::from(n.len() == 1);
        for (nr, nc) in n {
            if dist[nr][nc].is_none() {
                dist[nr][nc] = dist[r][c].map(|d| d + 1);
                q.push_back((nr, nc));
            }
        }
    }
    Shape {
        reachable,
        target_distance: dist[goal.0][goal.1],
        cycles: edges / 2 + 1 - reachable,
        dead_ends,
    }
}

#[test]
fn default_copies_match_the_built_in_maze() {
    assert_eq!(read("default-lab.xml"), DEFAULT_LAB_XML);
    assert_eq!(read("default-grid.xml"), DEFAULT_GRID_XML);
    assert_eq!(load("default"), default_maze());
    let mm = parse_micromouse(
        "default.txt",
        &read("default.txt"),
        &MicromouseOptions::default(),
    )
    .expect("imports")
    .value;
    assert_eq!(
        write_micromouse(&mm).expect("lattice"),
        write_micromouse(&default_maze()).expect("lattice")
    );
}

#[test]
fn every_lab_has_its_grid() {
    let mut labs = 0;
    for entry in std::fs::read_dir(mazes_dir()).expect("mazes/ exists") {
        let name = entry
            .expect("entry")
            .file_name()
            .to_string_lossy()
            .to_string();
        if let Some(stem) = name.strip_suffix("-lab.xml") {
            assert!(
                mazes_dir().join(format!("{stem}-grid.xml")).is_file(),
                "{stem}-grid.xml missing"
            );
            load(stem);
            labs += 1;
        } else if let Some(stem) = name.strip_suffix(".txt") {
            parse_micromouse(&name, &read(&name), &MicromouseOptions::default())
                .unwrap_or_else(|e| panic!("{stem}: {e}"));
        }
    }
    assert!(labs >= 7, "default + six own labs, found {labs}");
}

#[test]
fn labs_have_the_shape_their_name_promises() {
    let open = shape(&load("open-room"));
    assert_eq!((open.reachable, open.dead_ends), (98, 0));
    assert!(open.cycles > 50);

    let corridor = shape(&load("long-corridor"));
    assert_eq!(
        (
            corridor.reachable,
            corridor.target_distance,
            corridor.cycles
        ),
        (14, Some(13), 0)
    );

    let dead = shape(&load("dead-ends"));
    assert!(
        dead.dead_ends >= 15 && dead.target_distance.is_some(),
        "{} dead ends",
        dead.dead_ends
    );

    let loops = shape(&load("loops"));
    assert!(
        loops.cycles >= 10 && loops.target_distance.is_some(),
        "{} cycles",
        loops.cycles
    );

    let far = shape(&load("far-target"));
    assert_eq!(far.reachable, 98);
    assert!(far.target_distance >= Some(70), "{:?}", far.target_distance);
    assert_eq!(
        load("far-target").params.sim_time,
        5000,
        "a 156-unit trip each way needs more than 1800 cycles"
    );

    let unreachable = shape(&load("unreachable-target"));
    assert_eq!(unreachable.target_distance, None);
    assert!(unreachable.reachable > 80);

    let default = shape(&default_maze());
    assert!(default.target_distance.is_some());
}
