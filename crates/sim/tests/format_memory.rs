//! The memory bound of issue 12's hostile files, in a test binary of its own (one test, so the
//! process's peak resident size is this test's): the entity bomb that took 1.96 GB, the
//! largest accepted file of tiny elements and the deepest refused nesting all parse or fail
//! within a fixed budget. Linux only (`/proc/self/status`); elsewhere the test checks the
//! results alone.

use rato_sim::format::{check_text, parse_lab, MAX_TEXT_BYTES};

/// Peak resident set size of this process, in kB (`VmHWM`), if the system reports it.
fn peak_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn hostile_files_stay_within_a_memory_budget() {
    let before = peak_kb();
    let bomb = format!(
        "<!DOCTYPE Lab [<!ENTITY b \"{}\">]><Lab Width=\"28\" Height=\"14\">{}</Lab>",
        "A".repeat(100_000),
        "&b;".repeat(30_000)
    );
    assert!(!check_text("qb.xml", &bomb).is_valid());
    // The most nodes a file under the size limit can hold: `<a/>` up to 4 MiB.
    let tiny = format!("<Lab>{}</Lab>", "<a/>".repeat((MAX_TEXT_BYTES - 11) / 4));
    assert!(parse_lab("tiny.xml", &tiny).is_err(), "over the node limit");
    let under = format!(
        "<Lab Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/>{}</Lab>",
        "<Foo/>".repeat(400_000)
    );
    assert!(parse_lab("under.xml", &under).is_ok());
    let deep = format!(
        "<Lab>{}{}</Lab>",
        "<W>".repeat(400_000),
        "</W>".repeat(400_000)
    );
    assert!(parse_lab("deep.xml", &deep).is_err());
    if let (Some(before), Some(after)) = (before, peak_kb()) {
        let grown_mb = after.saturating_sub(before) / 1024;
        assert!(grown_mb < 400, "peak memory grew by {grown_mb} MB");
    }
}
