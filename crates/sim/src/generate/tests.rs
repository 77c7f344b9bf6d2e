//! Generator tests: determinism, perfect-maze structure, loops, and properties over many seeds
//! (every maze valid and solvable; editing model and share code round trips).

use proptest::prelude::*;

use super::*;
use crate::edit::{share, EditMaze};
use crate::validate::validate;

fn opts(cols: usize, rows: usize, loops: f64, seed: u64) -> GenerateOptions {
    GenerateOptions {
        cols,
        rows,
        loops,
        seed,
    }
}

/// Cells reachable from cell 0 through open sides.
fn connected_cells(m: &EditMaze) -> usize {
    let (c, r) = (m.lattice.cols(), m.lattice.rows());
    let mut seen = vec![false; c * r];
    let mut stack = vec![0];
    seen[0] = true;
    let mut count = 0;
    while let Some(k) = stack.pop() {
        count += 1;
        for (d, e, _) in neighbours(c, r, k) {
            if !m.lattice.wall(e) && !seen[d] {
                seen[d] = true;
                stack.push(d);
            }
        }
    }
    count
}

#[test]
fn one_seed_gives_one_maze() {
    let a = generate(opts(14, 7, 0.1, 42)).unwrap();
    assert_eq!(a, generate(opts(14, 7, 0.1, 42)).unwrap());
    assert_ne!(a.lattice, generate(opts(14, 7, 0.1, 43)).unwrap().lattice);
    assert_eq!((a.width, a.height), (28.0, 14.0));
    assert_eq!(a.name, "Generated 14x7 loops 0.1 seed 42");
}

#[test]
fn a_golden_maze_stays_the_same() {
    // Pins the RNG stream and the algorithm: a change here changes every shared seed.
    let m = generate(opts(4, 3, 0.0, 7)).unwrap();
    let code = share::encode(&m);
    assert_eq!(code, GOLDEN_4X3_SEED_7, "regenerate only on purpose");
}
const GOLDEN_4X3_SEED_7: &str =
    "ARRHZW5lcmF0ZWQgNHgzIHNlZWQgN4D6AcC7AWIlAAHg2gGgH6AfAeDaAaAfgH0B4F2gHwAA";

#[test]
fn a_perfect_maze_is_a_spanning_tree() {
    let m = generate(opts(10, 8, 0.0, 3)).unwrap();
    let edges = m.lattice.edges().count();
    assert_eq!(
        m.lattice.walls().len(),
        edges - (80 - 1),
        "exactly n - 1 open sides"
    );
    assert_eq!(connected_cells(&m), 80);
}

#[test]
fn loops_remove_that_share_of_walls() {
    let perfect = generate(opts(10, 8, 0.0, 3)).unwrap().lattice.walls().len();
    let looped = generate(opts(10, 8, 0.25, 3))
        .unwrap()
        .lattice
        .walls()
        .len();
    assert_eq!(looped, perfect - (0.25 * perfect as f64).round() as usize);
    assert!(generate(opts(10, 8, 1.0, 3))
        .unwrap()
        .lattice
        .walls()
        .is_empty());
}

#[test]
fn bad_options_are_refused() {
    assert_eq!(
        generate(opts(1, 1, 0.0, 0)),
        Err(GenerateError::BadSize(1, 1))
    );
    assert_eq!(
        generate(opts(0, 5, 0.0, 0)),
        Err(GenerateError::BadSize(0, 5))
    );
    assert_eq!(
        generate(opts(65, 5, 0.0, 0)),
        Err(GenerateError::BadSize(65, 5))
    );
    assert!(matches!(
        generate(opts(5, 5, 1.5, 0)),
        Err(GenerateError::BadLoops(_))
    ));
    assert!(matches!(
        generate(opts(5, 5, f64::NAN, 0)),
        Err(GenerateError::BadLoops(_))
    ));
}

#[test]
fn the_start_faces_an_open_side_and_the_target_is_far() {
    for seed in 0..20 {
        let m = generate(opts(6, 5, 0.0, seed)).unwrap();
        let s = m.starts[0];
        let ahead = rato_types::Point::new(
            s.position.x + 1.0 * s.heading_deg.to_radians().cos(),
            s.position.y + 1.0 * s.heading_deg.to_radians().sin(),
        );
        let edge = m
            .lattice
            .nearest_edge(ahead, 0.01)
            .expect("faces a cell side");
        assert!(!m.lattice.wall(edge), "seed {seed}: start faces a wall");
        assert_ne!(s.position, m.targets[0].center);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    #[test]
    fn every_generated_maze_is_valid_and_solvable(
        cols in 2usize..12, rows in 1usize..10, loops in 0.0f64..0.5, seed in any::<u64>()
    ) {
        let m = generate(opts(cols, rows, loops, seed)).unwrap();
        let r = validate(&m.to_lab(), &m.to_grid());
        prop_assert!(r.is_valid(), "{:?}", r.issues);
        let p = r.path(0, 0).expect("a path to the target");
        let direct = m.starts[0].position.distance(m.targets[0].center);
        prop_assert!(p.length >= direct - 1e-9);
        prop_assert_eq!(connected_cells(&m), cols * rows);
    }

    #[test]
    fn generated_mazes_survive_the_lab_and_the_share_code(
        cols in 1usize..20, rows in 2usize..20, loops in 0.0f64..=1.0, seed in any::<u64>()
    ) {
        let m = generate(opts(cols, rows, loops, seed)).unwrap();
        prop_assert_eq!(&EditMaze::from_lab(&m.to_lab(), &m.to_grid()), &m);
        prop_assert_eq!(&share::decode(&share::encode(&m)).unwrap(), &m);
        prop_assert!(m.on_lattice());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    /// Export then import gives the identical maze: Lab + Grid XML, and micromouse text.
    #[test]
    fn export_then_import_gives_the_identical_maze(
        cols in 1usize..24, rows in 2usize..24, loops in 0.0f64..=1.0, seed in any::<u64>()
    ) {
        use crate::format::{parse_grid, parse_lab, parse_micromouse, write_grid, write_lab, write_micromouse};
        use crate::format::{Maze, MicromouseOptions};
        let m = generate(opts(cols, rows, loops, seed)).unwrap();
        let (lab, grid) = (m.to_lab(), m.to_grid());
        let lab_back = parse_lab("lab.xml", &write_lab(&lab)).unwrap().value;
        let grid_back = parse_grid("grid.xml", &write_grid(&grid)).unwrap().value;
        prop_assert_eq!(&lab_back, &lab);
        prop_assert_eq!(&grid_back, &grid);
        prop_assert_eq!(&EditMaze::from_lab(&lab_back, &grid_back), &m);
        let maze = Maze { lab, grid, params: rato_types::SimParams::default() };
        let text = write_micromouse(&maze).unwrap();
        let mm = parse_micromouse("maze.txt", &text, &MicromouseOptions::default()).unwrap().value;
        prop_assert_eq!(&EditMaze::from_lab(&mm.lab, &maze.grid).lattice, &m.lattice);
    }
}
