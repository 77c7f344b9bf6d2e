//! Hand-made labs and maps, with the expected files and scores worked out by hand (and checked
//! against the official awk scripts run by gawk 5.2).

use super::*;
use rato_types::{Beacon, Lab, Point, Target, Wall};

/// 6 × 4 units = 3 × 2 cells, no inner wall.
fn open_room() -> Lab {
    Lab {
        width: 6.0,
        height: 4.0,
        ..Lab::default()
    }
}

/// The open room with a full-height wall at x = 4: the east column of cells is cut off.
fn split_room() -> Lab {
    let mut lab = open_room();
    lab.walls.push(Wall {
        height: 4.0,
        corners: vec![
            Point::new(3.9, 0.0),
            Point::new(4.1, 0.0),
            Point::new(4.1, 4.0),
            Point::new(3.9, 4.0),
        ],
    });
    lab
}

fn with_beacons(mut lab: Lab, at: &[(f64, f64)]) -> Lab {
    for &(x, y) in at {
        lab.beacons.push(Beacon {
            position: Point::new(x, y),
            height: 4.0,
        });
        lab.targets.push(Target {
            center: Point::new(x, y),
            radius: 1.0,
        });
    }
    lab
}

const OPEN_MAPPING: &str =
    "     - - - \n    |XXXXX|\n     X X X \n    |IXXXX|\n     - - - \n           \n           \n";

#[test]
fn mapping_reference_of_an_open_room() {
    let r = CourseReference::for_mode(2, &open_room(), Point::new(1.0, 1.0)).unwrap();
    assert_eq!((r.map.width(), r.map.height()), (11, 7));
    assert_eq!(r.file_name(), "mapping.out");
    assert_eq!(r.text(), OPEN_MAPPING);
}

#[test]
fn walls_that_touch_no_reachable_cell_are_blanked() {
    let r = CourseReference::for_mode(2, &split_room(), Point::new(1.0, 1.0)).unwrap();
    let want = "     - -   \n    |XXX|  \n     X X   \n    |IXX|  \n     - -   \n           \n           \n";
    assert_eq!(r.text(), want);
}

#[test]
fn the_map_is_centred_on_the_start_cell() {
    // From the top-right cell the lab lies down and left of the centre (column 5, row 3).
    let r = CourseReference::for_mode(2, &open_room(), Point::new(5.2, 3.9)).unwrap();
    let want = "           \n           \n - - -     \n|XXXXI|    \n X X X     \n|XXXXX|    \n - - -     \n";
    assert_eq!(r.text(), want);
}

#[test]
fn planning_reference_marks_beacons_and_appends_the_optimal_tour() {
    let lab = with_beacons(open_room(), &[(1.0, 1.0), (5.0, 3.0), (5.0, 1.0)]);
    let r = CourseReference::for_mode(3, &lab, Point::new(1.0, 1.0)).unwrap();
    assert_eq!(r.file_name(), "planning.out");
    // 0 → 2 → 1 → 0 = 4 + 2 + 6 = 12 ties with 0 → 1 → 2 → 0; the first order in
    // next_permutation order (1 2) wins.
    let want = "     - - - \n    |XXXX1|\n     X X X \n    |0XXX2|\n     - - - \n           \n           \n 0 1 2 0\n12.000000\n";
    assert_eq!(r.text(), want);
    let tour = r.tour.unwrap();
    assert_eq!((tour.order, tour.length), (vec![0, 1, 2, 0], 12.0));
}

#[test]
fn planning_with_one_beacon_has_no_tour_and_other_modes_no_reference() {
    let lab = with_beacons(open_room(), &[(1.0, 1.0)]);
    let r = CourseReference::for_mode(3, &lab, Point::new(1.0, 1.0)).unwrap();
    assert!(r.tour.is_none());
    assert!(!r.text().contains('I'));
    assert!(CourseReference::for_mode(1, &lab, Point::new(1.0, 1.0)).is_none());
}

#[test]
fn a_perfect_map_scores_ten_per_character() {
    let s = score_mapping(OPEN_MAPPING, "agent.map", OPEN_MAPPING).unwrap();
    assert_eq!((s.raw, s.shift, s.marked), (230, (0, 0), 23));
    assert_eq!(s.awk_line(), "mapping score:230");
}

#[test]
fn a_blank_map_scores_zero_at_the_first_best_shift() {
    let blank = "           \n".repeat(7);
    let s = score_mapping(OPEN_MAPPING, "agent.map", &blank).unwrap();
    // Shifts dj < 0 pay −5 per line for awk's empty map[0]; (−2, 0) is the first zero.
    assert_eq!((s.score, s.shift), (0.0, (-2, 0)));
}

#[test]
fn a_map_one_column_off_is_found_and_discounted() {
    let shifted: String = super::mapping_score::records(OPEN_MAPPING)
        .iter()
        .map(|l| format!(" {}\n", &l[..10]))
        .collect();
    let s = score_mapping(OPEN_MAPPING, "agent.map", &shifted).unwrap();
    assert_eq!((s.raw, s.shift), (210, (0, 1)));
    assert_eq!(s.awk_line(), "mapping score:178.5");
}

#[test]
fn wrong_characters_score_minus_five() {
    // The start marked X instead of I, and a wall drawn where there is none.
    let agent = OPEN_MAPPING.replace('I', "X").replacen("X X X", "X|X X", 1);
    let s = score_mapping(OPEN_MAPPING, "agent.map", &agent).unwrap();
    assert_eq!((s.raw, s.shift), (230 - 15 - 5, (0, 0)));
}

#[test]
fn malformed_maps_are_located_errors() {
    let err = |text: &str| {
        score_mapping(OPEN_MAPPING, "m.txt", text)
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        err(&OPEN_MAPPING.replacen('I', "?", 1)),
        "m.txt:4:6: error: unknown character '?': a map has only spaces, X, |, - and I"
    );
    assert!(err(&OPEN_MAPPING.replacen("|\n", "|  \n", 1))
        .starts_with("m.txt:2:12: error: line 2 has 13 characters, the map is 11 wide"));
    let short = err(&OPEN_MAPPING[..OPEN_MAPPING.len() - 12]);
    assert!(
        short.starts_with("m.txt:6:12: error: the map has 6 lines, the lab's map has 7"),
        "{short}"
    );
    assert!(err(&format!("{OPEN_MAPPING}{}\n", " ".repeat(11)))
        .starts_with("m.txt:8:1: error: the map has 8 lines"));
    assert!(err("").starts_with("m.txt:1:1: error: the map is empty"));
    assert!(err(&OPEN_MAPPING.replace('\n', "\r\n")).contains("carriage return"));
}

fn planning_lab() -> (Lab, String) {
    let lab = with_beacons(open_room(), &[(1.0, 1.0), (5.0, 3.0), (5.0, 1.0)]);
    let text = CourseReference::for_mode(3, &lab, Point::new(1.0, 1.0))
        .unwrap()
        .text();
    (lab, text)
}

fn plan(path: &str, rules: PlanningRules) -> PlanningScore {
    let (_, reference) = planning_lab();
    score_planning("planning.out", &reference, "path.out", path, rules).unwrap()
}

#[test]
fn the_optimal_tour_scores_one() {
    let path = "0 0\n2 0\n4 0 #1\n4 2 #2\n2 2\n0 2\n0 0\n";
    for rules in [PlanningRules::Rules2021, PlanningRules::Iris] {
        let s = plan(path, rules);
        assert_eq!((s.score, s.steps, s.targets), (1.0, 6, 3), "{rules:?}");
        assert_eq!(s.awk_line(), "Planning score: 1");
    }
}

#[test]
fn a_longer_tour_scores_the_optimum_over_its_length() {
    // Out and back along the bottom, then up and around: 8 steps = 16 units.
    let path = "0 0\n2 0\n4 0\n2 0\n4 0\n4 2\n2 2\n0 2\n0 0\n";
    assert_eq!(plan(path, PlanningRules::Rules2021).score, 0.75);
    assert_eq!(plan(path, PlanningRules::Iris).score, 0.75);
}

#[test]
fn missing_targets_cost_their_share_and_the_rules_differ_on_short_paths() {
    // Target 1 (top right) never visited: 4 steps = 8 < 12.
    let path = "0 0\n2 0\n4 0\n2 0\n0 0\n";
    let old = plan(path, PlanningRules::Rules2021);
    assert_eq!(old.not_visited, vec!["1".to_string()]);
    // 2021: robDist raised to 12: 1 − 1/3. iris: 12/8 − 1/3 capped at 2/3: the same.
    assert_eq!(old.awk_line(), "Planning score: 0.666667");
    assert_eq!(
        plan(path, PlanningRules::Iris).awk_line(),
        "Planning score: 0.666667"
    );
    // Only the start: 2021 gives 1 − 2/3, iris 0 (no distance).
    assert_eq!(
        plan("0 0\n", PlanningRules::Rules2021).awk_line(),
        "Planning score: 0.333333"
    );
    assert_eq!(plan("0 0\n", PlanningRules::Iris).score, 0.0);
}

#[test]
fn broken_rules_score_zero_with_the_reason() {
    let s = plan("2 0\n0 0\n", PlanningRules::Rules2021);
    assert_eq!(
        (s.score, s.failure.unwrap().reason.as_str()),
        (0.0, "Path does not start at 0 0")
    );
    let s = plan("0 0\n2 0\n", PlanningRules::Iris);
    assert_eq!(s.failure.unwrap().line, 2);
    // Through the outer wall, below the start.
    let s = plan("0 0\n0 -2\n0 0\n", PlanningRules::Rules2021);
    let f = s.failure.unwrap();
    assert_eq!(f.line, 2);
    assert!(f.reason.starts_with("Error in path"), "{}", f.reason);
    // Through the wall of the split room.
    let lab = with_beacons(split_room(), &[(1.0, 1.0), (3.0, 3.0)]);
    let reference = CourseReference::for_mode(3, &lab, Point::new(1.0, 1.0))
        .unwrap()
        .text();
    let s = score_planning(
        "p",
        &reference,
        "q",
        "0 0\n2 0\n4 0\n2 0\n2 2\n0 2\n0 0\n",
        PlanningRules::Rules2021,
    )
    .unwrap();
    assert_eq!(s.failure.unwrap().line, 3);
}

#[test]
fn malformed_paths_are_located_errors() {
    let (_, reference) = planning_lab();
    let err = |text: &str| {
        score_planning(
            "planning.out",
            &reference,
            "p.out",
            text,
            PlanningRules::Rules2021,
        )
        .unwrap_err()
        .to_string()
    };
    assert!(err("0 0\n4 0\n0 0\n")
        .starts_with("p.out:2:1: error: the step from 0 0 to 4 0 is not one cell long"));
    assert!(err("0 0\n2 2\n").contains("not one cell long"));
    assert!(err("0 0\n0 0\n").contains("not one cell long"));
    assert!(err("0 0\n\n0 0\n").starts_with("p.out:2:1: error: empty line"));
    assert_eq!(
        err("0 0\n2 zz\n"),
        "p.out:2:3: error: y is \"zz\", not a number"
    );
    assert!(err("0 0\n2\n").starts_with("p.out:2:2: error: missing y"));
    assert!(err("").starts_with("p.out:1:1: error: the path is empty"));
    // A mapping.out is not a planning reference.
    let mapping = CourseReference::for_mode(2, &planning_lab().0, Point::new(1.0, 1.0))
        .unwrap()
        .text();
    let e = score_planning("mapping.out", &mapping, "p", "0 0\n", PlanningRules::Iris).unwrap_err();
    assert!(e.to_string().contains("no optimal tour"), "{e}");
}
