//! The row expansion of the built-in default lab must give exactly the wall polygons the
//! official simulator answers to `<LabReq/>` (shared/conformance/official-traces/default-labreq.xml,
//! copied to tests/data), and the writer must reproduce that answer byte for byte.

use rato_sim::format::{default_maze, parse_lab, write_lab, DEFAULT_LAB_XML};

const LABREQ: &str = include_str!("data/default-labreq.xml");

#[test]
fn default_lab_rows_expand_to_the_official_polygons() {
    let official = parse_lab("default-labreq.xml", LABREQ).expect("official answer parses");
    assert!(official.warnings.is_empty(), "{:?}", official.warnings);
    let ours = parse_lab("default-lab.xml", DEFAULT_LAB_XML)
        .expect("default lab parses")
        .value;
    let official = official.value;
    // Exact f64 equality: the official %g output parses to the very values we compute.
    assert_eq!(ours.walls, official.walls);
    assert_eq!(ours.targets, official.targets);
    assert_eq!(ours.beacons, official.beacons);
    assert_eq!(
        (ours.width, ours.height, ours.name.as_str()),
        (official.width, official.height, official.name.as_str())
    );
}

#[test]
fn writer_reproduces_the_official_labreq_answer_byte_for_byte() {
    assert_eq!(write_lab(&default_maze().lab), LABREQ);
}
