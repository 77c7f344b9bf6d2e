//! Load test (its own test binary: it takes 100 s of wall time): 5 robots at 50 ms cycles for
//! 2 000 cycles in real time. Every robot receives every Measures (Time 1..=2000, once each)
//! and the process memory stays bounded.

mod common;

use std::time::{Duration, Instant};

use common::{time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;

const ROBOTS: u32 = 5;
const CYCLES: u32 = 2000;

/// Resident set size of this process, kB (Linux); 0 elsewhere.
fn rss_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse().ok()))
        })
        .unwrap_or(0)
}

#[test]
fn five_robots_2000_cycles_at_50ms_no_measures_missed() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 50;
    maze.params.sim_time = CYCLES;
    let config = ServeConfig {
        autostart: Some(ROBOTS as usize),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 11, config);
    let addr = server.addr;
    let t0 = Instant::now();
    let handles: Vec<_> = (1..=ROBOTS)
        .map(|id| {
            std::thread::spawn(move || {
                let raw = Raw::new();
                raw.send(addr, &format!("<Robot Name=\"load{id}\" Id=\"{id}\"/>"));
                let (_, port) = raw
                    .recv_starting("<Reply", Duration::from_secs(2))
                    .expect("reply");
                let mut seen = vec![0u32; CYCLES as usize + 1];
                let mut rss_early = 0;
                while let Some((m, _)) = raw.recv_starting("<Measures", Duration::from_secs(2)) {
                    let t = time_of(&m) as usize;
                    if t < seen.len() {
                        seen[t] += 1;
                    }
                    if id == 1 && t == 200 && rss_early == 0 {
                        rss_early = rss_kb();
                    }
                    // Spin in place (no collisions), one Actions per Measures.
                    raw.send(port, "<Actions LeftMotor=\"-0.03\" RightMotor=\"0.03\"/>");
                    if t == CYCLES as usize && !m.contains("Start=\"On\"") {
                        break;
                    }
                }
                (seen, rss_early)
            })
        })
        .collect();
    let results: Vec<_> = handles
        .into_iter()
        .map(|h| h.join().expect("robot thread"))
        .collect();
    let wall = t0.elapsed();
    let rss_end = rss_kb();
    let report = server.join(Duration::from_secs(10));
    for (i, (seen, _)) in results.iter().enumerate() {
        let missing: Vec<usize> = (1..=CYCLES as usize).filter(|&t| seen[t] != 1).collect();
        assert!(
            missing.is_empty(),
            "robot {}: cycles missing or repeated: {:?}",
            i + 1,
            &missing[..missing.len().min(20)]
        );
    }
    assert_eq!(report.cycles, CYCLES);
    assert_eq!(report.ignored, 0);
    let rss_early = results[0].1;
    let growth = rss_end.saturating_sub(rss_early);
    eprintln!(
        "load: {ROBOTS} robots x {CYCLES} cycles at 50 ms in {:.1} s; {} Measures sent; RSS {} kB at \
         cycle 200, {} kB at the end (+{} kB)",
        wall.as_secs_f64(),
        report.measures_sent,
        rss_early,
        rss_end,
        growth
    );
    assert!(report.measures_sent >= u64::from(ROBOTS * CYCLES));
    assert!(growth < 16 * 1024, "memory grew by {growth} kB");
    // Real time: 2000 cycles of 50 ms take about 100 s (the timer never catches up in bursts).
    assert!(wall >= Duration::from_secs(99), "{wall:?}");
}
