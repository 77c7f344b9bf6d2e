//! Bad input: every parser gets arbitrary bytes, XML-shaped garbage and mutated real files in
//! bounded-time property tests (never a panic; errors are located), plus one named test per
//! bad-input class of the issue (malformed XML, wrong types, NaN, infinities, huge
//! coordinates, empty lab, short walls, a target outside the lab, an unknown micromouse
//! character, a 10 MB file, a non-UTF-8 file), and issue 12's DOCTYPE / entity and element-count
//! cases with time bounds (the memory bound is `format_memory.rs`, a process of its own).

use proptest::prelude::*;
use rato_sim::format::{
    check_file, check_text, check_text_with, convert, load_maze, load_maze_with, parse_grid,
    parse_lab, parse_micromouse, parse_params, write_lab, FormatError, LoadOptions,
    MicromouseOptions, OutputFormat, DEFAULT_LAB_XML, MAX_DIAGNOSTICS,
};

const MAZE: &str = "o---o---o\n| S |   |\no   o   o\n|     G |\no---o---o\n";

/// Runs every entry point on `text`; none may panic, and parse results must be consistent.
fn every_parser(text: &str) {
    let _ = parse_lab("f.xml", text);
    let _ = parse_grid("f.xml", text);
    let _ = parse_params("f.xml", text);
    let _ = parse_micromouse("f.txt", text, &MicromouseOptions::default());
    let _ = parse_micromouse(
        "f.txt",
        text,
        &MicromouseOptions {
            default_start_goal: true,
        },
    );
    let _ = load_maze("f", text, Some(("g", text)), Some(("p", text)));
    let _ = convert("f", text, OutputFormat::Xml, &MicromouseOptions::default());
    let _ = convert(
        "f",
        text,
        OutputFormat::Micromouse,
        &MicromouseOptions::default(),
    );
    let report = check_text("f", text);
    for d in &report.diagnostics {
        assert!(!d.message.is_empty());
        assert!(d.line >= 1 && d.column >= 1, "no 0:0 location: {d}");
    }
    if let Ok(lab) = parse_lab("f.xml", text) {
        let again = parse_lab("w.xml", &write_lab(&lab.value)).expect("a written lab parses");
        assert_eq!(again.value.walls.len(), lab.value.walls.len());
    }
}

fn xmlish() -> impl Strategy<Value = String> {
    let value = prop_oneof![
        Just("NaN".to_string()),
        Just("inf".to_string()),
        Just("-1e308".to_string()),
        Just("".to_string()),
        Just("  3.5 ".to_string()),
        "[-0-9.e]{0,6}",
        "[ |·+/\\\\-]{0,50}",
    ];
    let name = prop_oneof![
        Just("X"),
        Just("Y"),
        Just("Height"),
        Just("Width"),
        Just("Radius"),
        Just("Pos"),
        Just("Pattern"),
        Just("Dir"),
        Just("SimTime"),
        Just("GPS"),
        Just("MotorsNoise"),
        Just("collisionLatency"),
    ];
    let tag = prop_oneof![
        Just("Lab"),
        Just("Wall"),
        Just("Corner"),
        Just("Row"),
        Just("Target"),
        Just("Beacon"),
        Just("Grid"),
        Just("Position"),
        Just("Parameters"),
        Just("Foo"),
    ];
    let element = (
        tag,
        proptest::collection::vec((name, value), 0..4),
        any::<u8>(),
    )
        .prop_map(|(t, attrs, kind)| {
            let a: String = attrs.iter().map(|(n, v)| format!(" {n}=\"{v}\"")).collect();
            match kind % 3 {
                0 => format!("<{t}{a}/>"),
                1 => format!("<{t}{a}>"),
                _ => format!("</{t}>"),
            }
        });
    proptest::collection::vec(element, 0..30).prop_map(|v| v.concat())
}

/// A DOCTYPE with entity definitions (some huge, some nested, some with `>` inside) and
/// references to them, before a real root.
fn doctype_with_entities() -> impl Strategy<Value = String> {
    let value = prop_oneof![
        Just("A".repeat(10_000)),
        Just(">".to_string()),
        Just("&e0;&e0;&e0;&e0;".to_string()),
        "[a-z<>&;]{0,20}",
    ];
    let root = prop_oneof![Just("Lab"), Just("Grid"), Just("Parameters")];
    (proptest::collection::vec(value, 1..4), root, 0usize..2000).prop_map(|(values, root, refs)| {
        let defs: String = values
            .iter()
            .enumerate()
            .map(|(i, v)| format!("<!ENTITY e{i} \"{v}\">"))
            .collect();
        let uses = "&e0;".repeat(refs);
        format!("<?xml version=\"1.0\"?>\n<!DOCTYPE {root} [{defs}]>\n<{root}>{uses}</{root}>")
    })
}

/// Many copies of one element (known or not, empty or with attributes), on lines or not.
fn many_elements() -> impl Strategy<Value = String> {
    let element = prop_oneof![
        Just("<Foo/>"),
        Just("<Beacon X=\"1\" Y=\"1\"/>"),
        Just("<Target X=\"1\" Y=\"a\"/>"),
        Just("<Position X=\"1\" Y=\"1\" Dir=\"0\"/>"),
        Just("<Wall><Corner X=\"1\" Y=\"1\"/></Wall>"),
    ];
    let root = prop_oneof![Just("Lab"), Just("Grid"), Just("Parameters")];
    (element, root, 0usize..5_000, any::<bool>()).prop_map(|(e, root, n, lines)| {
        let sep = if lines { "\n" } else { "" };
        format!("<{root}>{}</{root}>", format!("{e}{sep}").repeat(n))
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Entities are never expanded: any DOCTYPE is one located error, quickly.
    #[test]
    fn doctypes_are_refused_quickly(text in doctype_with_entities()) {
        let started = std::time::Instant::now();
        let r = check_text("d.xml", &text);
        prop_assert!(!r.is_valid());
        prop_assert!(r.diagnostics[0].message.contains("DOCTYPE"), "{:?}", r.diagnostics);
        prop_assert_eq!((r.diagnostics[0].line, r.diagnostics[0].column), (2, 1));
        prop_assert!(parse_lab("d.xml", &text).is_err());
        prop_assert!(parse_grid("d.xml", &text).is_err());
        prop_assert!(parse_params("d.xml", &text).is_err());
        prop_assert!(started.elapsed().as_secs_f64() < 2.0, "took {:?}", started.elapsed());
    }

    /// Up to 5 000 elements (≤ 200 kB): linear time, at most MAX_DIAGNOSTICS of each
    /// severity kept (memory bounded by the input, not by the diagnostics).
    #[test]
    fn element_counts_parse_in_linear_time(text in many_elements()) {
        let started = std::time::Instant::now();
        let r = check_text("m.xml", &text);
        let errors = r.diagnostics.iter().filter(|d| d.is_error()).count();
        prop_assert!(errors <= MAX_DIAGNOSTICS + 1 && r.diagnostics.len() <= 2 * MAX_DIAGNOSTICS + 2);
        every_parser(&text);
        prop_assert!(started.elapsed().as_secs_f64() < 5.0, "took {:?}", started.elapsed());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let r = check_file("b", &bytes);
        prop_assert!(r.is_valid() || !r.diagnostics.is_empty());
        if let Ok(s) = std::str::from_utf8(&bytes) {
            every_parser(s);
        }
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        every_parser(&text);
    }

    #[test]
    fn xml_shaped_garbage_never_panics(text in xmlish()) {
        every_parser(&text);
    }

    #[test]
    fn mutated_default_lab_never_panics(edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<char>(), 0u8..3), 1..6)) {
        let mut chars: Vec<char> = DEFAULT_LAB_XML.chars().collect();
        for (i, c, op) in edits {
            let at = i.index(chars.len().max(1));
            let last = chars.len().saturating_sub(1);
            match op {
                0 if !chars.is_empty() => { chars.remove(at.min(last)); }
                0 | 1 => chars.insert(at.min(chars.len()), c),
                _ if !chars.is_empty() => chars[at.min(last)] = c,
                _ => chars.push(c),
            }
        }
        every_parser(&chars.into_iter().collect::<String>());
    }

    #[test]
    fn mutated_micromouse_never_panics(edits in proptest::collection::vec((any::<prop::sample::Index>(), "[- oS|G+x\\n]"), 1..6)) {
        let mut chars: Vec<char> = MAZE.chars().collect();
        for (i, c) in edits {
            let at = i.index(chars.len());
            chars[at] = c.chars().next().unwrap_or(' ');
        }
        let text: String = chars.into_iter().collect();
        every_parser(&text);
        // The placement warnings (path search) on whatever maze the mutation left.
        let opts = LoadOptions { validate: true, ..LoadOptions::default() };
        let r = check_text_with("m.txt", &text, None, &opts);
        prop_assert!(r.diagnostics.iter().all(|d| d.line >= 1 && d.column >= 1));
        let _ = load_maze_with("m.txt", &text, None, None, &opts);
    }
}

fn first_error(e: &FormatError) -> String {
    e.first_error().map(|d| d.to_string()).unwrap_or_default()
}

#[test]
fn malformed_xml() {
    let e = parse_lab(
        "m.xml",
        "<Lab Width=\"28\" Height=\"14\">\n  <Wall>\n    <Corner X=\"1\" Y=\"1\">\n</Lab>",
    )
    .unwrap_err();
    assert!(first_error(&e).starts_with("m.xml:4:"), "{e}");
    assert!(first_error(&e).contains("malformed XML"));
    let e = parse_grid("g.xml", "<Grid><Position X=\"1\" Y=2/></Grid>").unwrap_err();
    assert!(first_error(&e).starts_with("g.xml:1:"), "{e}");
}

#[test]
fn wrong_attribute_types_nan_infinities_and_huge_coordinates() {
    let lab = "<Lab Width=\"28\" Height=\"14\">\n<Target X=\"five\" Y=\"NaN\" Radius=\"inf\"/>\n<Beacon X=\"1e300\" Y=\"1\"/>\n<Row Pos=\"1.5\" Pattern=\"\"/>\n</Lab>";
    let e = parse_lab("t.xml", lab).unwrap_err();
    let errs: Vec<String> = e.errors().map(|d| d.to_string()).collect();
    assert_eq!(errs.len(), 5, "{errs:#?}");
    assert!(
        errs[0].starts_with("t.xml:2:12: error: X=\"five\": expected a number"),
        "{errs:#?}"
    );
    assert!(errs[1].contains("Y=\"NaN\": the value must be a finite number"));
    assert!(errs[2].contains("Radius=\"inf\""));
    assert!(
        errs[3].starts_with("t.xml:3:12: error: X=\"1e300\": the value is out of range"),
        "{errs:#?}"
    );
    assert!(
        errs[4].starts_with("t.xml:4:11: error: Pos=\"1.5\": expected a whole number"),
        "{errs:#?}"
    );
    let e = parse_params(
        "p.xml",
        "<Parameters SimTime=\"1800.5\" CollisionWallPenalty=\"x\"/>",
    )
    .unwrap_err();
    assert_eq!(e.errors().count(), 2, "{e}");
    let e = parse_grid(
        "g.xml",
        "<Grid><Position X=\"1\" Y=\"2\" Dir=\"-inf\"/></Grid>",
    )
    .unwrap_err();
    assert!(first_error(&e).contains("Dir=\"-inf\""), "{e}");
}

#[test]
fn empty_lab() {
    assert!(first_error(&parse_lab("e.xml", "").unwrap_err())
        .starts_with("e.xml:1:1: error: the file is empty"));
    assert!(first_error(&parse_lab("e.xml", "  \n ").unwrap_err()).contains("empty"));
    let e = parse_lab("z.xml", "<Lab Width=\"0\" Height=\"-3\"/>").unwrap_err();
    assert_eq!(e.errors().count(), 2, "{e}");
    // A <Lab/> with nothing: the official 16 x 16 default, with warnings (no size, no target).
    let p = parse_lab("d.xml", "<Lab/>").expect("tolerated as the official loader does");
    assert_eq!((p.value.width, p.value.height), (16.0, 16.0));
    assert_eq!(p.warnings.len(), 3, "{:?}", p.warnings);
}

#[test]
fn wall_with_fewer_than_three_corners() {
    let text = "<Lab Width=\"10\" Height=\"10\"><Target X=\"5\" Y=\"5\"/>\n<Wall><Corner X=\"1\" Y=\"1\"/><Corner X=\"2\" Y=\"1\"/></Wall>\n<Wall/></Lab>";
    let p = parse_lab("w.xml", text).expect("dropped with a warning, as the official loader does");
    assert!(p.value.walls.is_empty());
    let w: Vec<String> = p.warnings.iter().map(|d| d.to_string()).collect();
    assert!(
        w[0].starts_with("w.xml:2:1: warning: wall with 2 corner(s) dropped"),
        "{w:?}"
    );
    assert!(
        w[1].starts_with("w.xml:3:1: warning: wall with 0 corner(s) dropped"),
        "{w:?}"
    );
}

#[test]
fn target_outside_the_lab() {
    let text = "<Lab Width=\"28\" Height=\"14\">\n<Target X=\"40\" Y=\"7\" Radius=\"1\"/></Lab>";
    let p = parse_lab("o.xml", text).expect("tolerated with a warning");
    assert!(
        p.warnings[0]
            .to_string()
            .starts_with("o.xml:2:1: warning: target 0 at (40, 7) is outside the 28×14 lab"),
        "{:?}",
        p.warnings
    );
}

#[test]
fn unknown_micromouse_character() {
    let text = "o---o---o\n| S | x |\no   o   o\n|     G |\no---o---o\n";
    let e = parse_micromouse("u.txt", text, &MicromouseOptions::default()).unwrap_err();
    assert_eq!(first_error(&e), "u.txt:2:7: error: unknown micromouse character 'x' in a cell: expected 'S', 'G' or a space");
    let e = parse_micromouse(
        "u.txt",
        "o-x-o\n| S |\no---o\n",
        &MicromouseOptions::default(),
    )
    .unwrap_err();
    assert!(
        first_error(&e).starts_with("u.txt:1:2: error: unknown wall segment"),
        "{e}"
    );
    let e = parse_micromouse(
        "n.txt",
        "o---o\n|   |\no---o\n",
        &MicromouseOptions::default(),
    )
    .unwrap_err();
    assert!(first_error(&e).contains("no start cell 'S'"), "{e}");
}

#[test]
fn ten_megabyte_file() {
    let mut big = String::from("<Lab Width=\"28\" Height=\"14\">");
    while big.len() < 10 << 20 {
        big.push_str("<Beacon X=\"1\" Y=\"1\"/>\n");
    }
    big.push_str("</Lab>");
    let started = std::time::Instant::now();
    let r = check_file("big.xml", big.as_bytes());
    assert!(!r.is_valid());
    assert!(
        r.diagnostics[0].message.contains("limit"),
        "{:?}",
        r.diagnostics
    );
    assert!(parse_lab("big.xml", &big).is_err());
    assert!(parse_micromouse("big.txt", &big, &MicromouseOptions::default()).is_err());
    assert!(started.elapsed().as_secs() < 5, "rejected quickly");
}

#[test]
fn non_utf8_file() {
    let r = check_file("l1.xml", b"<Lab Name=\"Ciber\xe7\"/>");
    assert!(!r.is_valid());
    assert_eq!(r.diagnostics[0].to_string(), "l1.xml:1:17: error: the file is not valid UTF-8 (byte 0xE7 at offset 16); save it as UTF-8");
    // A declared Latin-1 file is read as Qt reads it.
    let r = check_file("l1.xml", b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><Lab Name=\"Ciber\xe7\" Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/></Lab>");
    assert!(r.is_valid(), "{:?}", r.diagnostics);
}

#[test]
fn hostile_sizes_are_bounded() {
    let long = format!(
        "<Lab Width=\"28\" Height=\"14\"><Row Pos=\"0\" Pattern=\"{}\"/></Lab>",
        "|".repeat(5000)
    );
    let e = parse_lab("l.xml", &long).unwrap_err();
    assert!(first_error(&e).contains("at most 4096"), "{e}");
    let rows: String = (0..30)
        .map(|i| format!("<Row Pos=\"{i}\" Pattern=\"{}\"/>", "|".repeat(4000)))
        .collect();
    let many = format!("<Lab Width=\"28\" Height=\"14\">{rows}</Lab>");
    let e = parse_lab("m.xml", &many).unwrap_err();
    assert!(
        e.to_string().contains("more than 100000 walls"),
        "{}",
        first_error(&e)
    );
    let junk: String = (0..500).map(|_| "<Foo/>").collect();
    let p = parse_lab(
        "j.xml",
        &format!("<Lab Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/>{junk}</Lab>"),
    )
    .expect("parses");
    assert_eq!(p.warnings.len(), 201, "200 kept and a note");
    assert!(p.warnings[200]
        .message
        .starts_with("300 more diagnostic(s)"));
}
