//! The course challenges on the shipped course labs (`mazes/course/`, copies of the official
//! `Labs/rmi-*` files): the reference files follow the official `mapping.out` rules, the
//! simulator builds them at Time 0 in modes 2 and 3, and the official sample path
//! `simulator/pathC3.out` (nunolau) scores as the official scorer scores it on its lab.

use std::path::PathBuf;

use rato_sim::course::{score_planning, CourseReference, PlanningRules, ReferenceKind};
use rato_sim::format::{load_maze_with, LoadOptions, Maze};
use rato_sim::{SimState, Simulator};
use rato_types::RobotSpec;

fn course_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../mazes/course")
}

fn read(rel: &str) -> String {
    let p = course_dir().join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn maze(year: &str, lab: &str, grid: &str) -> Maze {
    let lab_text = read(&format!("{year}/{lab}"));
    let grid_text = read(&format!("{year}/{grid}"));
    load_maze_with(
        lab,
        &lab_text,
        Some((grid, &grid_text)),
        None,
        &LoadOptions::default(),
    )
    .unwrap()
    .value
}

/// The official mapping.out rules, checked on the characters.
fn check_mapping_rules(name: &str, text: &str) {
    let rows: Vec<&[u8]> = text.lines().map(str::as_bytes).collect();
    assert_eq!(rows.len(), 27, "{name}: 27 rows");
    assert!(rows.iter().all(|r| r.len() == 55), "{name}: 55 columns");
    assert_eq!(rows[13][27], b'I', "{name}: I at row 14, column 28");
    assert_eq!(text.matches('I').count(), 1, "{name}: one I");
    let at = |r: i64, c: i64| {
        (0..27)
            .contains(&r)
            .then(|| (0..55).contains(&c).then(|| rows[r as usize][c as usize]))
            .flatten()
    };
    let open = |r: i64, c: i64| matches!(at(r, c), Some(b'X' | b'I'));
    for r in 0..27i64 {
        for c in 0..55i64 {
            let ch = rows[r as usize][c as usize];
            // Row 14 / column 28 (1-based) hold cell centres: posts are at odd offsets.
            let (dr, dc) = ((r - 13).rem_euclid(2), (c - 27).rem_euclid(2));
            match ch {
                b' ' | b'X' | b'I' | b'|' | b'-' => {}
                _ => panic!("{name}: unexpected {:?}", ch as char),
            }
            if dr == 1 && dc == 1 {
                assert_eq!(ch, b' ', "{name}: corner post at {r},{c}");
            }
            if ch == b'|' {
                assert_eq!((dr, dc), (0, 1), "{name}: | between horizontal neighbours");
                assert!(
                    open(r, c - 1) || open(r, c + 1),
                    "{name}: | touching no X at {r},{c}"
                );
            }
            if ch == b'-' {
                assert_eq!((dr, dc), (1, 0), "{name}: - between vertical neighbours");
                assert!(
                    open(r - 1, c) || open(r + 1, c),
                    "{name}: - touching no X at {r},{c}"
                );
            }
            if ch == b'X' && dr == 1 {
                assert!(
                    open(r - 1, c) && open(r + 1, c),
                    "{name}: X gap joins two X cells"
                );
            }
            if ch == b'X' && dc == 1 {
                assert!(
                    open(r, c - 1) && open(r, c + 1),
                    "{name}: X gap joins two X cells"
                );
            }
            // Between two reachable cells there is a wall or an open X gap, never a space.
            if dr == 0 && dc == 1 && open(r, c - 1) && open(r, c + 1) {
                assert_ne!(ch, b' ', "{name}: gap between two X cells at {r},{c}");
            }
        }
    }
}

#[test]
fn reference_maps_of_three_course_labs_follow_the_official_rules() {
    for (year, lab, grid) in [
        ("rmi-2425", "C2-lab.xml", "C2-grid.xml"),
        ("rmi-2122", "C2-lab.xml", "C2-grid.xml"),
        ("rmi-2122", "C4-lab.xml", "C4-grid.xml"),
    ] {
        let m = maze(year, lab, grid);
        let start = m.grid.positions[0].position;
        let r = CourseReference::for_mode(2, &m.lab, start).unwrap();
        let name = format!("{year}/{lab}");
        check_mapping_rules(&name, &r.text());
        // The C2 labs have unreachable pockets: some walls are blanked.
        let p = CourseReference::for_mode(3, &m.lab, start).unwrap();
        assert_eq!(p.kind, ReferenceKind::Planning);
        let digits = p
            .text()
            .lines()
            .take(27)
            .flat_map(str::chars)
            .filter(char::is_ascii_digit)
            .count();
        assert_eq!(digits, m.lab.beacons.len(), "{name}: one digit per beacon");
    }
}

#[test]
fn the_simulator_builds_the_reference_at_time_zero_in_modes_2_and_3() {
    for mode in [2, 3] {
        let mut m = maze("rmi-2425", "C4-lab.xml", "C4-grid.xml");
        m.params.scoring_mode = mode;
        let mut sim = Simulator::new(&m, 1);
        let id = sim.register(&RobotSpec::default()).unwrap();
        assert!(sim.course_reference(id).is_none(), "not before the start");
        sim.start();
        assert_eq!(sim.state(), SimState::Running);
        let want = CourseReference::for_mode(mode, &m.lab, m.grid.positions[0].position).unwrap();
        assert_eq!(sim.course_reference(id), Some(&want));
        // Modes 2 and 3 keep the competitive updater from P = 0 (official setSimulator).
        assert_eq!(sim.stats(id).score, 0);
    }
    let m = maze("rmi-2425", "C4-lab.xml", "C4-grid.xml");
    let mut sim = Simulator::new(&m, 1);
    let id = sim.register(&RobotSpec::default()).unwrap();
    sim.start();
    assert!(
        sim.course_reference(id).is_none(),
        "mode 0 has no reference"
    );
}

#[test]
fn the_official_sample_path_scores_as_the_official_scorer_on_its_lab() {
    // nunolau simulator/pathC3.out: the RMI 2021/22 C3 tour 0 → 1 → 2 → 0, 38 steps of one
    // cell, = the optimum of 76 (gawk with planning_score.awk on this planning.out: 1 for
    // both versions).
    let m = maze("rmi-2122", "C3-lab.xml", "C3-grid.xml");
    let r = CourseReference::for_mode(3, &m.lab, m.grid.positions[0].position).unwrap();
    let tour = r.tour.clone().unwrap();
    assert_eq!(
        (tour.order.as_slice(), tour.length),
        (&[0, 1, 2, 0][..], 76.0)
    );
    let path = read("rmi-2122/pathC3.out");
    for rules in [PlanningRules::Rules2021, PlanningRules::Iris] {
        let s = score_planning("planning.out", &r.text(), "pathC3.out", &path, rules).unwrap();
        assert_eq!(s.awk_line(), "Planning score: 1", "{rules:?}");
        assert_eq!((s.steps, s.targets, s.not_visited.len()), (38, 3, 0));
    }
    // The same tour cut short before its last two steps does not finish at 0 0.
    let cut: String = path.lines().take(37).map(|l| format!("{l}\n")).collect();
    let s = score_planning(
        "planning.out",
        &r.text(),
        "cut",
        &cut,
        PlanningRules::Rules2021,
    )
    .unwrap();
    assert_eq!((s.score, s.failure.map(|f| f.line)), (0.0, Some(37)));
}
