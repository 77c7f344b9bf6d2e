//! The editor and validation against real labs: every maze in `mazes/` and the official
//! PathFinder labs of `../shared` (when present) validate as their description says, their walls
//! land on the editor's lattice, and editing them loses nothing.

use std::path::{Path, PathBuf};

use rato_sim::edit::{share, EditMaze};
use rato_sim::format::{default_maze, load_maze, parse_grid, parse_lab, write_grid, write_lab};
use rato_sim::validate::{validate, IssueCode, Subject};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn load(lab: &Path, grid: &Path) -> (rato_types::Lab, rato_types::Grid) {
    let lab_text = std::fs::read_to_string(lab).unwrap();
    let grid_text = std::fs::read_to_string(grid).unwrap();
    let m = load_maze("lab", &lab_text, Some(("grid", &grid_text)), None)
        .unwrap()
        .value;
    (m.lab, m.grid)
}

#[test]
fn the_default_maze_is_valid_from_all_five_starts() {
    let m = default_maze();
    let r = validate(&m.lab, &m.grid);
    assert!(r.is_valid(), "{:?}", r.issues);
    assert_eq!(r.paths.len(), 5);
    for p in &r.paths {
        let direct = m.grid.positions[p.start]
            .position
            .distance(m.lab.targets[0].center);
        assert!(
            p.path.length >= direct - 1e-9 && p.path.length < 3.0 * direct,
            "start {}: {}",
            p.start,
            p.path.length
        );
    }
    let e = EditMaze::from_lab(&m.lab, &m.grid);
    assert!(e.extra_walls.is_empty(), "every row wall is on the lattice");
    assert!(e.on_lattice());
    assert_eq!((e.lattice.cols(), e.lattice.rows()), (14, 7));
}

#[test]
fn every_maze_in_the_repository_validates_as_described() {
    let dir = root().join("mazes");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let Some(base) = name.strip_suffix("-lab.xml") else {
            continue;
        };
        let (lab, grid) = load(&path, &dir.join(format!("{base}-grid.xml")));
        let r = validate(&lab, &grid);
        if base == "unreachable-target" {
            let codes: Vec<_> = r
                .issues
                .iter()
                .map(|i| (i.code, i.subject, i.related))
                .collect();
            assert_eq!(
                codes,
                vec![(
                    IssueCode::Unreachable,
                    Subject::Start(0),
                    Some(Subject::Target(0))
                )]
            );
        } else {
            assert!(r.is_valid(), "{name}: {:?}", r.issues);
            assert_eq!(r.paths.len(), grid.positions.len(), "{name}");
        }
        // Lattice import: the editor keeps the maze exactly (same walls, same validation).
        let e = EditMaze::from_lab(&lab, &grid);
        assert!(
            e.extra_walls.is_empty(),
            "{name}: walls off the lattice: {:?}",
            e.extra_walls
        );
        let again = validate(&e.to_lab(), &e.to_grid());
        assert_eq!(again.is_valid(), r.is_valid(), "{name}");
        assert_eq!(share::decode(&share::encode(&e)).unwrap(), e, "{name}");
        let lab2 = parse_lab("x", &write_lab(&e.to_lab())).unwrap().value;
        let grid2 = parse_grid("x", &write_grid(&e.to_grid())).unwrap().value;
        assert_eq!(EditMaze::from_lab(&lab2, &grid2), e, "{name}");
        seen += 1;
    }
    assert!(seen >= 7, "only {seen} mazes");
}

#[test]
fn the_official_pathfinder_labs_validate() {
    let dir = root().join("../shared/ciberrato-data/iris-ua-ciberRatoTools/Labs/PathFinder");
    if !dir.exists() {
        eprintln!("SKIP: {} not present", dir.display());
        return;
    }
    let pairs = [
        ("pathFinderDefault_lab.xml", "pathGrid0.xml"),
        ("pathFinderEval1.xml", "pathGridEval1.xml"),
        ("pathFinderEval3.xml", "pathGridEval3.xml"),
    ];
    for (lab, grid) in pairs {
        let (lab_v, grid_v) = load(&dir.join(lab), &dir.join(grid));
        let r = validate(&lab_v, &grid_v);
        assert!(r.is_valid(), "{lab}: {:?}", r.issues);
        assert!(
            EditMaze::from_lab(&lab_v, &grid_v).extra_walls.is_empty(),
            "{lab}"
        );
    }
}

#[test]
fn validation_paths_agree_with_the_physics_shortest_path() {
    // `world::shortest_disc_path` (the physics helper's tangent graph) is an independent
    // method: the editor's grid-and-string-pulling length is feasible, so it may be longer, by
    // at most 1 % (plus 0.1).
    let dir = root().join("mazes");
    let mut compared = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let Some(base) = name.strip_suffix("-lab.xml") else {
            continue;
        };
        let (lab, grid) = load(&path, &dir.join(format!("{base}-grid.xml")));
        let r = validate(&lab, &grid);
        for p in &r.paths {
            let from = grid.positions[p.start].position;
            let to = lab.targets[p.target].center;
            let exact = rato_sim::world::shortest_disc_path(&lab, from, to, 0.5)
                .unwrap_or_else(|| panic!("{name}: physics finds no path"));
            let turns = p.path.points.len().saturating_sub(2) as f64;
            eprintln!(
                "{name} start {}: editor {:.3}, physics {:.3}, {turns} turns",
                p.start + 1,
                p.path.length,
                exact.length
            );
            assert!(
                p.path.length >= exact.length - 0.05,
                "{name}: {} < {}",
                p.path.length,
                exact.length
            );
            assert!(
                p.path.length <= exact.length * 1.01 + 0.1,
                "{name}: {} vs {}",
                p.path.length,
                exact.length
            );
            compared += 1;
        }
    }
    assert!(compared >= 10, "{compared}");
}
