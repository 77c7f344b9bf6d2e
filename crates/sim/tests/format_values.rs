//! Issue 12 items 5, 8 and 9 (files): meaningless values are located errors or warnings
//! (negative noise, absurd motor noise, an unbounded SimTime), and a loaded maze warns about
//! starts and targets the robot cannot use (a start inside a wall, a walled-off goal), located
//! where they were written.

use rato_sim::format::{
    check_text_with, load_maze_with, parse_params, FormatError, LoadOptions, MicromouseOptions,
    DEFAULT_LAB_XML, MAX_SIM_TIME,
};

fn errors(e: &FormatError) -> Vec<String> {
    e.errors().map(ToString::to_string).collect()
}

const VALIDATE: LoadOptions = LoadOptions {
    micromouse: MicromouseOptions {
        default_start_goal: false,
    },
    validate: true,
};

#[test]
fn negative_and_absurd_noise_are_located_errors() {
    let text = "<Parameters\n CompassNoise=\"-2\" MotorsNoise=\"1e9\" ObstacleNoise=\"-0.1\"/>";
    let e = parse_params("p.xml", text).unwrap_err();
    let v = errors(&e);
    assert_eq!(v.len(), 3, "{v:#?}");
    assert!(
        v[0].starts_with("p.xml:2:16: error: CompassNoise=\"-2\": a noise level is a standard deviation and cannot be negative"),
        "{v:#?}"
    );
    assert!(
        v[1].starts_with("p.xml:2:33: error: MotorsNoise=\"1e9\": at most 100"),
        "{v:#?}"
    );
    let p = parse_params(
        "w.xml",
        "<Parameters BeaconNoise=\"720\" ObstacleNoise=\"500\"/>",
    )
    .expect("large sensor noise is only suspicious");
    assert_eq!(p.warnings.len(), 2, "{:?}", p.warnings);
    assert!(parse_params(
        "ok.xml",
        "<Parameters MotorsNoise=\"100\" CompassNoise=\"0\"/>"
    )
    .is_ok());
}

#[test]
fn sim_time_is_bounded() {
    let e = parse_params("t.xml", "<Parameters SimTime=\"4294967295\"/>").unwrap_err();
    assert!(
        errors(&e)[0]
            .starts_with("t.xml:1:22: error: SimTime=\"4294967295\": at most 10000000 cycles"),
        "{e}"
    );
    let at_max = format!("<Parameters SimTime=\"{MAX_SIM_TIME}\"/>");
    assert_eq!(
        parse_params("m.xml", &at_max).map(|p| p.value.sim_time),
        Ok(MAX_SIM_TIME)
    );
}

#[test]
fn a_start_inside_a_wall_is_a_located_warning() {
    // Default lab, its first wall's corner region: (5, 7) is start 1 of the default grid; put
    // start 2 at the centre of a 1 x 1 wall added around it.
    let lab = DEFAULT_LAB_XML.replace(
        "</Lab>",
        "<Wall Height=\"4\"><Corner X=\"12\" Y=\"6\"/><Corner X=\"14\" Y=\"6\"/><Corner X=\"14\" Y=\"8\"/><Corner X=\"12\" Y=\"8\"/></Wall></Lab>",
    );
    let grid = "<Grid>\n<Position X=\"5\" Y=\"7\" Dir=\"0\"/>\n  <Position X=\"13\" Y=\"7\" Dir=\"0\"/>\n</Grid>";
    let p = load_maze_with("l.xml", &lab, Some(("g.xml", grid)), None, &VALIDATE).expect("runs");
    let w: Vec<String> = p.warnings.iter().map(ToString::to_string).collect();
    assert!(
        w.iter().any(|w| w.starts_with("g.xml:3:3: warning: start 2 at (13.00, 7.00) lies inside wall")),
        "{w:#?}"
    );
    let quiet = load_maze_with(
        "l.xml",
        &lab,
        Some(("g.xml", grid)),
        None,
        &LoadOptions::default(),
    )
    .expect("runs");
    assert!(quiet.warnings.is_empty(), "validation only when asked");
    // check: the same warning for the lab checked with that grid.
    let r = check_text_with("l.xml", &lab, Some(("g.xml", grid)), &VALIDATE);
    assert!(r.is_valid());
    assert!(
        r.diagnostics
            .iter()
            .any(|d| d.message.contains("inside wall")),
        "{:?}",
        r.diagnostics
    );
}

/// Item 8: a micromouse goal the robot cannot reach (walled off) is a warning at the S.
#[test]
fn a_walled_off_goal_warns() {
    let maze = "o---o---o---o\n| S |     G |\no   o   o   o\n|   |       |\no---o---o---o\n";
    let r = check_text_with("w.txt", maze, None, &VALIDATE);
    assert!(r.is_valid(), "{:?}", r.diagnostics);
    let w: Vec<String> = r.diagnostics.iter().map(ToString::to_string).collect();
    assert!(
        w.iter().any(|w| w.starts_with(
            "w.txt:2:3: warning: target 1 at (5.00, 3.00) cannot be reached from start 1"
        )),
        "{w:#?}"
    );
    let open = maze.replace("| S |     G |", "| S       G |");
    let r = check_text_with("o.txt", &open, None, &VALIDATE);
    assert!(r.diagnostics.is_empty(), "{:?}", r.diagnostics);
    // The sample maze of the issue, where it is present.
    let anomaly = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/micromouse/classic/001-anomaly-test.txt"
    );
    if let Ok(text) = std::fs::read_to_string(anomaly) {
        let r = check_text_with("001-anomaly-test.txt", &text, None, &VALIDATE);
        assert!(
            r.diagnostics
                .iter()
                .any(|d| d.message.contains("cannot be reached")),
            "{:?}",
            r.diagnostics
        );
    }
}
