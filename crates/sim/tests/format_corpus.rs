//! Corpus: every lab, grid and parameter file and every micromouse maze parses, or fails with
//! the located error this test expects. Covers the repo's own `mazes/` and `tests/data`, and —
//! when the folder exists beside the clone — `../shared/ciberrato-data/` and
//! `../shared/micromouse/` (skipped with a note otherwise). Each file that parses is also
//! written back and re-read (`parse(write(x)) == x`), and micromouse mazes are exported back to
//! text and compared with the original.

use std::path::{Path, PathBuf};

use rato_sim::format::{
    check_file, decode_text, parse_grid, parse_lab, parse_micromouse, parse_params, write_grid,
    write_lab, write_micromouse, write_params, FileKind, MicromouseOptions,
};

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out);
        } else if p.extension().is_some_and(|e| e == "xml" || e == "txt") {
            out.push(p);
        }
    }
}

/// Files that are not labs, grids or parameters: the expected first error message start.
fn expected_failure(path: &Path, text: &str) -> Option<&'static str> {
    if text.trim_start().starts_with("<Viewer") || text.trim_start().starts_with("<Actions") {
        return Some("not a lab, grid or parameters file: the root element is");
    }
    if path.to_string_lossy().contains("micromouse") && !text.contains('S') {
        return Some("no start cell 'S'");
    }
    None
}

struct Tally {
    files: usize,
    ok: usize,
    expected_failures: usize,
    exported_identically: usize,
}

fn check_corpus(dirs: &[PathBuf]) -> Tally {
    let mut files = Vec::new();
    for d in dirs {
        walk(d, &mut files);
    }
    let mut t = Tally {
        files: files.len(),
        ok: 0,
        expected_failures: 0,
        exported_identically: 0,
    };
    for path in files {
        let name = path.display().to_string();
        let bytes = std::fs::read(&path).expect("readable corpus file");
        let text = decode_text(&name, &bytes).expect("corpus files are UTF-8");
        let report = check_file(&name, &bytes);
        match expected_failure(&path, &text) {
            Some(msg) => {
                assert!(!report.is_valid(), "{name} should fail");
                let first = report
                    .diagnostics
                    .iter()
                    .find(|d| d.is_error())
                    .expect("an error");
                assert!(
                    first.message.starts_with(msg),
                    "{name}: unexpected error {first}"
                );
                assert!(
                    first.line >= 1 || report.kind == FileKind::Micromouse,
                    "{name}: error not located: {first}"
                );
                t.expected_failures += 1;
                if report.kind == FileKind::Micromouse {
                    let opts = MicromouseOptions {
                        default_start_goal: true,
                    };
                    let m = parse_micromouse(&name, &text, &opts)
                        .expect("imports with the default start and goal");
                    assert_eq!(
                        m.value.grid.positions[0].position.x, 1.0,
                        "{name}: default start bottom-left"
                    );
                }
            }
            None => {
                assert!(report.is_valid(), "{name}: {:#?}", report.diagnostics);
                if round_trip(&name, &text, report.kind) {
                    t.exported_identically += 1;
                }
                t.ok += 1;
            }
        }
    }
    t
}

/// Returns true when a micromouse export was compared with the original text.
fn round_trip(name: &str, text: &str, kind: FileKind) -> bool {
    match kind {
        FileKind::Lab => {
            let lab = parse_lab(name, text).expect("valid").value;
            assert_eq!(
                parse_lab(name, &write_lab(&lab))
                    .expect("written lab parses")
                    .value,
                lab,
                "{name}"
            );
        }
        FileKind::Grid => {
            let g = parse_grid(name, text).expect("valid").value;
            assert_eq!(
                parse_grid(name, &write_grid(&g))
                    .expect("written grid parses")
                    .value,
                g,
                "{name}"
            );
        }
        FileKind::Params => {
            let p = parse_params(name, text).expect("valid").value;
            assert_eq!(
                parse_params(name, &write_params(&p))
                    .expect("written params parse")
                    .value,
                p,
                "{name}"
            );
        }
        FileKind::Micromouse => {
            let m = parse_micromouse(name, text, &MicromouseOptions::default())
                .expect("valid")
                .value;
            let lab = &m.lab;
            assert_eq!(
                parse_lab(name, &write_lab(lab))
                    .expect("written lab parses")
                    .value,
                *lab,
                "{name}"
            );
            let back = write_micromouse(&m).expect("micromouse imports are on the lattice");
            let goals = text.matches('G').count();
            if matches!(goals, 1 | 2 | 4) && text.matches('S').count() == 1 && !has_border_gap(text)
            {
                assert_eq!(
                    back,
                    normalise(text),
                    "{name}: export differs from the original"
                );
            }
            let again = parse_micromouse(name, &back, &MicromouseOptions::default())
                .expect("export re-imports")
                .value;
            assert_eq!(again.lab.walls, m.lab.walls, "{name}");
            assert_eq!(again.grid, m.grid, "{name}");
            return matches!(goals, 1 | 2 | 4)
                && text.matches('S').count() == 1
                && !has_border_gap(text);
        }
        FileKind::Unknown => panic!("{name}: unknown kind"),
    }
    false
}

fn normalise(text: &str) -> String {
    let mut out: String = text
        .lines()
        .map(|l| l.trim_end())
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("\n");
    out.push('\n');
    out
}

fn has_border_gap(text: &str) -> bool {
    let lines: Vec<&str> = text
        .lines()
        .map(|l| l.trim_end())
        .filter(|l| !l.is_empty())
        .collect();
    let (first, last) = (lines[0], lines[lines.len() - 1]);
    first.contains("o   o")
        || last.contains("o   o")
        || lines
            .iter()
            .any(|l| l.starts_with(' ') || l.len() < first.len())
}

#[test]
fn repo_mazes_and_test_data() {
    let root = repo_root();
    let t = check_corpus(&[root.join("mazes"), root.join("crates/sim/tests/data")]);
    assert!(
        t.files >= 25,
        "mazes/ and tests/data hold files, found {}",
        t.files
    );
    assert_eq!(t.expected_failures, 1, "minimaze.txt has no S");
    assert!(
        t.exported_identically >= 2,
        "japan2000 and taiwan2015hef export back identically"
    );
    assert_eq!(t.ok + t.expected_failures, t.files);
}

#[test]
fn shared_ciberrato_data() {
    let dir = repo_root().join("../shared/ciberrato-data");
    if !dir.is_dir() {
        println!("note: {} is absent; shared corpus skipped", dir.display());
        return;
    }
    let t = check_corpus(&[dir]);
    println!(
        "ciberrato-data: {} files, {} parsed, {} expected failures",
        t.files, t.ok, t.expected_failures
    );
    assert!(
        t.files >= 380,
        "the shared corpus has 389 xml files, found {}",
        t.files
    );
    assert_eq!(
        t.expected_failures, 6,
        "4 Viewer configs and 2 Actions samples"
    );
}

#[test]
fn shared_micromouse() {
    let dir = repo_root().join("../shared/micromouse");
    if !dir.is_dir() {
        println!(
            "note: {} is absent; micromouse corpus skipped",
            dir.display()
        );
        return;
    }
    let t = check_corpus(&[dir]);
    println!(
        "micromouse: {} files, {} imported ({} exported back identically), {} without S/G",
        t.files, t.ok, t.exported_identically, t.expected_failures
    );
    assert!(t.files >= 60);
    assert!(t.ok >= 48);
    assert!(
        t.exported_identically >= 40,
        "only {} exports compared",
        t.exported_identically
    );
}

/// A copy of an official file kept in the repo (`tests/data/`), so this runs on a fresh clone.
fn data(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn official_files_read_as_the_official_simulator_reads_them() {
    if let Ok(pathfinder) = std::fs::read_to_string(repo_root().join(
        "../shared/ciberrato-data/nunolau-ciberRatoTools/Labs/PathFinder/pathFinderDefault_lab.xml",
    )) {
        let default = rato_sim::format::default_maze();
        assert_eq!(
            parse_lab("pf", &pathfinder).expect("parses").value,
            default.lab
        );
    }

    // param4.xml: RequestsPerCycle is a typo (ignored), CollisionLatency the writer's spelling (ignored).
    let p4 = data("ciberrato/param4.xml");
    let p = parse_params("param4.xml", &p4).expect("parses");
    assert_eq!(p.value.n_requests_per_cycle, 0);
    assert!(p.value.obstacle_requestable);
    assert_eq!(
        (
            p.value.compass_latency,
            p.value.collision_latency,
            p.value.cycle_time_ms
        ),
        (5, 0, 25)
    );
    assert_eq!(p.warnings.len(), 2, "{:?}", p.warnings);

    // An iris line maze with diagonals: every segment is a height-0 floor line, some oblique.
    let c1 = data("ciberrato/rmi-2324-C1-lab.xml");
    let lab = parse_lab("C1-lab.xml", &c1).expect("parses").value;
    assert!(lab.walls.iter().all(|w| w.height == 0.0));
    let oblique = lab
        .walls
        .iter()
        .filter(|w| w.corners[0].x != w.corners[3].x && w.corners[0].y != w.corners[1].y)
        .count();
    assert!(oblique >= 8, "{oblique} diagonal bands");

    // pc-2425: 4-high row walls plus iris floor lines drawn by '-' runs in cell rows.
    let pc = data("ciberrato/pc-2425-C1-lab.xml");
    let lab = parse_lab("pc.xml", &pc).expect("parses").value;
    let floor = lab.walls.iter().filter(|w| w.height == 0.0).count();
    assert!(
        floor == 5 && lab.walls.iter().any(|w| w.height == 4.0),
        "{floor} floor lines"
    );

    // A 1998 polygon arena and a grid with a 360-degree heading.
    let mr = data("ciberrato/wallsMicRato98.xml");
    let lab = parse_lab("mr98", &mr).expect("parses").value;
    assert_eq!(
        (lab.width, lab.walls.len(), lab.targets[0].radius),
        (17.5, 2, 2.0)
    );
    let g = data("ciberrato/Ciber2005_Manga3Grid.xml");
    assert_eq!(
        parse_grid("g", &g).expect("parses").value.positions[0].heading_deg,
        360.0
    );

    // A classic 16 x 16 micromouse maze.
    let jp = data("micromouse/japan2000.txt");
    let m = parse_micromouse("japan2000.txt", &jp, &MicromouseOptions::default())
        .expect("imports")
        .value;
    assert_eq!((m.lab.width, m.lab.height), (32.0, 32.0));
    assert_eq!(m.lab.targets[0].center, rato_types::Point::new(16.0, 16.0));
    assert_eq!(m.lab.targets[0].radius, 1.0);
    let start = m.grid.positions[0];
    assert_eq!(
        (start.position.x, start.position.y, start.heading_deg),
        (1.0, 1.0, 90.0)
    );
    assert_eq!(m.params.sim_time, 12_000);
}
