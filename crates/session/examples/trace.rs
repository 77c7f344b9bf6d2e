//! Developer aid: run one agent on one lab and print an ASCII picture of what happened — the
//! agent's occupancy map (`#` wall, `.` ground, ` ` unknown), the true trail (`o`), the estimated
//! trail (`*` where it differs), start `S` and target `T` — plus a state / pose line every
//! `EVERY` cycles.
//!
//! `cargo run --release -p rato-session --example trace -- LAB [GRID] [--agent NAME] [--seed N]
//! [--every N] [--until CYCLE]` (default noise).

use rato_session::{Session, SessionOptions};
use rato_sim::format;
use rato_types::{CellState, SimParams};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut files = Vec::new();
    let mut params: Option<String> = None;
    let (mut agent, mut seed, mut every, mut until) = ("tuned".to_string(), 1u64, 100u32, u32::MAX);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().expect("option value").clone();
        match a.as_str() {
            "--agent" => agent = value(),
            "--seed" => seed = value().parse().expect("seed"),
            "--every" => every = value().parse().expect("every"),
            "--until" => until = value().parse().expect("until"),
            "--params" => params = Some(value()),
            f => files.push(f.to_string()),
        }
    }
    let read = |p: &String| {
        (
            p.clone(),
            std::fs::read_to_string(p).expect("readable file"),
        )
    };
    let lab = read(&files[0]);
    let grid = files.get(1).map(read);
    let params = params.as_ref().map(read);
    let mut maze = format::load_maze(
        &lab.0,
        &lab.1,
        grid.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
        params.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
    )
    .expect("maze")
    .value;
    let d = SimParams::default();
    maze.params.compass_noise_deg = d.compass_noise_deg;
    maze.params.obstacle_noise = d.obstacle_noise;
    maze.params.motors_noise_percent = d.motors_noise_percent;
    let mut s = Session::from_names(maze, seed, &[agent.as_str()], SessionOptions::default())
        .expect("session");
    let mut trail = Vec::new();
    let mut est = Vec::new();
    let mut watched: Option<CellState> = None;
    // WATCH="x,y": report every change of the agent's cell state at lab point (x, y).
    let watch: Option<Vec<f64>> = std::env::var("WATCH")
        .ok()
        .map(|w| w.split(',').map(|t| t.parse().expect("x,y")).collect());
    while !s.is_over() && s.time() < until {
        s.step();
        // The cheap per-cycle view; the full frame (map included) only for WATCH.
        let r = s.summary().robots.swap_remove(0);
        let pose = r.true_pose;
        trail.push(pose);
        if let Some(e) = r.estimated_pose {
            est.push(e);
        }
        if let Some(v) = &watch {
            if let Some(o) = &s.frame().occupancy {
                let (i, j) = (
                    ((v[0] - o.origin.x) / o.cell_size) as usize,
                    ((v[1] - o.origin.y) / o.cell_size) as usize,
                );
                let inside = v[0] >= o.origin.x && v[1] >= o.origin.y && i < o.width;
                let st = if inside {
                    o.cells.get(j * o.width + i).copied()
                } else {
                    None
                };
                if st != watched {
                    println!(
                        "{:5} watch {:?} -> {:?} at true ({:.2},{:.2},{:.0}°) ir {:?}",
                        s.time(),
                        watched,
                        st,
                        pose.x,
                        pose.y,
                        pose.heading.to_degrees(),
                        r.ir
                    );
                    watched = st;
                }
            }
        }
        if s.time().is_multiple_of(every) {
            let st = s.agent(0).and_then(|a| a.status());
            let (state, reason) = st
                .map(|x| (x.state, x.last_replan_reason))
                .unwrap_or_default();
            let e = r.estimated_pose.unwrap_or(pose);
            if std::env::var_os("TRACE_PATHS").is_some() {
                if let Some(d) = s.agent(0).and_then(|a| a.debug()) {
                    let fmt = |v: &[rato_types::Point]| {
                        v.iter()
                            .map(|p| format!("({:.1},{:.1})", p.x, p.y))
                            .collect::<Vec<_>>()
                            .join(" ")
                    };
                    println!(
                        "      expl [{}] known [{}] ret [{}] target {:?}",
                        fmt(&d.exploration_path),
                        fmt(&d.known_path),
                        fmt(&d.return_path),
                        d.target.map(|t| (t.x, t.y))
                    );
                }
            }
            println!(
                "{:5} {:22} true ({:6.2},{:6.2},{:5.0}°) est ({:6.2},{:6.2}) err {:.2}  [{reason}]",
                s.time(),
                state,
                pose.x,
                pose.y,
                pose.heading.to_degrees(),
                e.x,
                e.y,
                ((e.x - pose.x).powi(2) + (e.y - pose.y).powi(2)).sqrt()
            );
        }
    }
    let mut hist = [0u32; 5];
    for w in trail.windows(2) {
        let v = ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2)).sqrt();
        hist[((v / 0.15 * 4.0) as usize).min(4)] += 1;
    }
    println!("speed histogram (quarters of 0.15/cycle): {hist:?}");
    let stats = s.run_stats().remove(0);
    println!(
        "end at {}: success {} state {} collisions {}",
        s.time(),
        stats.success,
        stats.final_state,
        stats.collisions
    );
    let f = s.frame();
    let (w, h) = (f.lab.width, f.lab.height);
    // 4 characters per lab unit across, 2 per unit up.
    let (cx, cy) = (4.0, 2.0);
    let cols = (w * cx) as usize;
    let rows = (h * cy) as usize;
    let mut pic = vec![vec![b' '; cols]; rows];
    let put = |x: f64, y: f64, c: u8, pic: &mut Vec<Vec<u8>>| {
        let i = (x * cx) as isize;
        let j = (h * cy - y * cy) as isize;
        if i >= 0 && j >= 0 && (i as usize) < cols && (j as usize) < rows {
            pic[j as usize][i as usize] = c;
        }
    };
    if let Some(o) = &f.occupancy {
        for (k, c) in o.cells.iter().enumerate() {
            let (x, y) = (
                o.origin.x + ((k % o.width) as f64 + 0.5) * o.cell_size,
                o.origin.y + ((k / o.width) as f64 + 0.5) * o.cell_size,
            );
            match c {
                CellState::Wall => put(x, y, b'#', &mut pic),
                CellState::Ground => put(x, y, b'.', &mut pic),
                CellState::Unknown => {}
            }
        }
    }
    for p in &est {
        put(p.x, p.y, b'*', &mut pic);
    }
    for p in &trail {
        put(p.x, p.y, b'o', &mut pic);
    }
    for t in &f.lab.targets {
        put(t.center.x, t.center.y, b'T', &mut pic);
    }
    for p in &f.starts {
        put(p.x, p.y, b'S', &mut pic);
    }
    for row in pic {
        println!("|{}|", String::from_utf8_lossy(&row));
    }
}
