//! Issue 12's hostile files, each reproduction turned into a bounded test: entity expansion
//! (refused before anything expands), quadratic position lookups (linear now), deep nesting,
//! node counts, and locations (a truncated file ends where it ends, no `0:0`, a short
//! micromouse line is reported within the line, one rule for `check` and `load_maze`).

use std::time::{Duration, Instant};

use rato_sim::format::{
    check_text, load_maze, parse_grid, parse_lab, parse_micromouse, parse_params, FormatError,
    MicromouseOptions, MAX_XML_DEPTH, MAX_XML_NODES,
};

fn first_error(e: &FormatError) -> String {
    e.first_error().map(|d| d.to_string()).unwrap_or_default()
}

/// Fails when `f` takes longer than `limit` (debug build, shared CI machine: generous).
fn within<T>(limit: Duration, what: &str, f: impl FnOnce() -> T) -> T {
    let started = Instant::now();
    let out = f();
    let took = started.elapsed();
    assert!(took < limit, "{what} took {took:?}, more than {limit:?}");
    out
}

/// Item 1: the issue's `qb.xml` (one 100 000-character entity referenced 10 000 times: 1 GB
/// expanded) is refused at its DOCTYPE, before any expansion, in every parser and in `check`.
#[test]
fn entity_expansion_is_refused_before_expanding() {
    let text = format!(
        "<!DOCTYPE Lab [<!ENTITY b \"{}\">]><Lab Width=\"28\" Height=\"14\">{}</Lab>",
        "A".repeat(100_000),
        "&b;".repeat(10_000)
    );
    within(Duration::from_secs(1), "refusing qb.xml", || {
        let e = parse_lab("qb.xml", &text).unwrap_err();
        assert!(
            first_error(&e).starts_with("qb.xml:1:1: error: a <!DOCTYPE> is not accepted"),
            "{e}"
        );
        assert!(parse_grid("qb.xml", &text).is_err());
        assert!(parse_params("qb.xml", &text).is_err());
        let r = check_text("qb.xml", &text);
        assert!(!r.is_valid());
        assert!(r.diagnostics[0].message.contains("DOCTYPE"), "{r:?}");
    });
}

/// Item 4: a DOCTYPE whose internal subset contains `>` confused `check`'s root detection;
/// `check` and the loader now give the same error, located at the declaration.
#[test]
fn a_doctype_gets_one_answer_from_check_and_load() {
    let text = "<?xml version=\"1.0\"?>\n<!DOCTYPE Lab [ <!ENTITY gt2 \">>\"> ]>\n<Lab Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/></Lab>";
    let loaded = load_maze("d.xml", text, None, None).unwrap_err();
    let checked = check_text("d.xml", text);
    assert_eq!(checked.diagnostics, loaded.diagnostics);
    assert!(
        first_error(&loaded).starts_with("d.xml:2:1: error: a <!DOCTYPE>"),
        "{loaded}"
    );
}

/// Item 4: `<Parameters>` under another root was a valid parameters file for `run` and an
/// unknown file for `check`; the root must be `<Parameters>` for both.
#[test]
fn parameters_under_another_root_are_refused_by_both() {
    let text = "<Config>\n  <Parameters SimTime=\"5\"/>\n</Config>";
    let e = parse_params("p.xml", text).unwrap_err();
    assert!(
        first_error(&e).starts_with("p.xml:1:1: error: expected a <Parameters> root element"),
        "{e}"
    );
    assert!(load_maze(
        "l.xml",
        rato_sim::format::DEFAULT_LAB_XML,
        None,
        Some(("p.xml", text))
    )
    .is_err());
    let r = check_text("p.xml", text);
    assert!(!r.is_valid());
    assert!(r.diagnostics[0].message.contains("<Config>"), "{r:?}");
}

/// Item 2: 40 000 unknown elements took 7.3 s (every position scanned from the file's start;
/// 100 000 positions more than 180 s); on separate lines or on one line, and 30 000 grid
/// positions (1 MB), now take well under a second in a release build.
#[test]
fn many_elements_are_located_in_linear_time() {
    let head = "<Lab Width=\"28\" Height=\"14\"><Target X=\"1\" Y=\"1\"/>";
    for sep in ["\n", ""] {
        let junk = format!("<Foo/>{sep}").repeat(40_000);
        let text = format!("{head}{junk}</Lab>");
        let p = within(Duration::from_secs(3), "40 000 unknown elements", || {
            parse_lab("j.xml", &text).expect("unknown elements are warnings")
        });
        let last = p
            .warnings
            .last()
            .map(ToString::to_string)
            .unwrap_or_default();
        assert!(last.contains("more diagnostic(s) not shown"), "{last}");
    }
    let positions: String = (0..30_000)
        .map(|i| format!("<Position X=\"{}\" Y=\"1\" Dir=\"0\"/>\n", i % 20))
        .collect();
    let text = format!("<Grid>{positions}</Grid>");
    let g = within(Duration::from_secs(3), "30 000 positions", || {
        parse_grid("g.xml", &text).expect("parses")
    });
    assert_eq!(g.value.positions.len(), 30_000);
}

/// Elements nested deeper than any CiberRato file are refused where the nesting goes too deep
/// (every walk up the tree is then bounded).
#[test]
fn deep_nesting_is_refused() {
    let n = 10_000;
    let text = format!("<Lab>{}{}</Lab>", "<Wall>".repeat(n), "</Wall>".repeat(n));
    let e = within(Duration::from_secs(2), "10 000 nested walls", || {
        parse_lab("n.xml", &text).unwrap_err()
    });
    let col = 6 + 6 * (MAX_XML_DEPTH - 1) as u32;
    assert_eq!(
        first_error(&e),
        format!("n.xml:1:{col}: error: elements are nested more than {MAX_XML_DEPTH} deep; lab, grid and parameters files nest at most 3")
    );
}

/// More XML nodes than [`MAX_XML_NODES`] is a located error, not a huge tree.
#[test]
fn node_count_is_bounded() {
    let n = MAX_XML_NODES as usize + 1;
    let text = format!("<Lab>{}</Lab>", "<a/>".repeat(n));
    let e = within(Duration::from_secs(4), "too many nodes", || {
        parse_lab("c.xml", &text).unwrap_err()
    });
    assert!(
        first_error(&e).starts_with("c.xml:1:1: error: more than 500000 XML nodes"),
        "{e}"
    );
}

/// Item 4: a truncated file reports where it ends, not `1:1`.
#[test]
fn truncated_file_reports_its_end() {
    let e = parse_lab("t.xml", "<Lab Width=\"28\">\n<Target X=\"1\"").unwrap_err();
    assert!(
        first_error(&e).starts_with("t.xml:2:14: error: malformed XML: the file ends"),
        "{e}"
    );
    let e = parse_grid("t.xml", "<Grid>\n  <Position X=\"1\"/>\n").unwrap_err();
    assert!(
        first_error(&e).starts_with("t.xml:3:1: error: malformed XML"),
        "{e}"
    );
}

/// Item 4: whole-file problems are at 1:1 (or where they show), never `0:0`.
#[test]
fn no_diagnostic_is_at_line_zero() {
    let no_start = "o---o---o\n|     G |\no---o---o\n";
    let two_starts = "o---o---o\n| S   S |\no   o   o\n|     G |\no---o---o\n";
    let far = "<Grid><Position X=\"1\" Y=\"1\"/>\n<Position X=\"90\" Y=\"1\"/></Grid>";
    let junk = format!(
        "<Lab Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/>{}</Lab>",
        "\n<Foo/>".repeat(300)
    );
    let big = " ".repeat(5 << 20);
    let mut all = Vec::new();
    for (name, text) in [
        ("n.txt", no_start),
        ("s.txt", two_starts),
        ("j.xml", &junk),
        ("b.xml", &big),
    ] {
        all.extend(check_text(name, text).diagnostics);
    }
    let loaded = load_maze(
        "l.xml",
        rato_sim::format::DEFAULT_LAB_XML,
        Some(("g.xml", far)),
        None,
    )
    .expect("loads");
    all.extend(loaded.warnings.clone());
    for d in &all {
        assert!(d.line >= 1 && d.column >= 1, "{d}");
    }
    let text: Vec<String> = all.iter().map(ToString::to_string).collect();
    assert!(
        text.iter()
            .any(|d| d.starts_with("n.txt:1:1: error: no start cell 'S'")),
        "{text:#?}"
    );
    assert!(
        text.iter()
            .any(|d| d.starts_with("s.txt:2:7: warning: 2 start cells")),
        "{text:#?}"
    );
    assert!(
        text.iter()
            .any(|d| d.starts_with("j.xml:202:1: warning: 100 more diagnostic(s)")),
        "{text:#?}"
    );
    assert!(
        text.iter()
            .any(|d| d.starts_with("g.xml:2:1: warning: start position 2 at (90, 1)")),
        "{text:#?}"
    );
}

/// Item 4: the "no S" message names the CLI flag; with the option the maze loads.
#[test]
fn missing_start_names_the_flag() {
    let text = "o---o---o\n|     G |\no---o---o\n";
    let e = parse_micromouse("n.txt", text, &MicromouseOptions::default()).unwrap_err();
    assert!(first_error(&e).contains("--default-start-goal"), "{e}");
    let opts = MicromouseOptions {
        default_start_goal: true,
    };
    assert!(parse_micromouse("n.txt", text, &opts).is_ok());
}

/// Item 4: a short micromouse post line is reported within the line (its last character),
/// not at the column of a post it does not have.
#[test]
fn short_micromouse_line_is_located_within_it() {
    let text = "o---o---o\n| S   G |\no---o\n";
    let e = parse_micromouse("s.txt", text, &MicromouseOptions::default()).unwrap_err();
    assert_eq!(
        first_error(&e),
        "s.txt:3:5: error: post line is 5 characters long; it needs 9 ('o' posts every 4 columns, as the first line)"
    );
}
