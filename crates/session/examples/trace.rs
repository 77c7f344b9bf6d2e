//! Developer aid: run one agent on one lab and print an ASCII picture of what happened — the
//! agent's occupancy map (`#` wall, `.` ground, ` ` unknown), the true trail (`o`), the estimated
//! trail (`*` where it differs), start `S` and target `T` — plus a state / pose line every
//! `EVERY` cycles.
//!
//! `cargo run --release -p rato-session --example trace -- LAB [GRID] [--params P]
//! [--agent NAME] [--seed N] [--every N] [--until CYCLE] [--noise maze|default|double|none]
//! [--scoring N]`; the noise presets are `ratolab run`'s (default `maze`: the parameters as
//! loaded) and `double` (every noise source at twice CiberRato's default, as the think
//! example's). At the end it lists the false walls of the agent's map (lattice sides it reads
//! WALL where the lab has none).

use std::process::ExitCode;

use rato_session::{Session, SessionOptions};
use rato_sim::format;
use rato_types::{CellState, SimParams};

/// The options, as `ratolab run` takes them.
struct Options {
    files: Vec<String>,
    params: Option<String>,
    agent: String,
    seed: u64,
    every: u32,
    until: u32,
    noise: String,
    scoring: Option<u32>,
}

fn parse_args() -> Result<Options, String> {
    let mut o = Options {
        files: Vec::new(),
        params: None,
        agent: "tuned".to_string(),
        seed: 1,
        every: 100,
        until: u32::MAX,
        noise: "maze".to_string(),
        scoring: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or(format!("{a} needs a value"));
        let number = |v: String| v.parse::<u64>().map_err(|e| format!("{a} {v}: {e}"));
        match a.as_str() {
            "--agent" => o.agent = value()?,
            "--seed" => o.seed = number(value()?)?,
            "--every" => o.every = u32::try_from(number(value()?)?.max(1)).unwrap_or(u32::MAX),
            "--until" => o.until = u32::try_from(number(value()?)?).unwrap_or(u32::MAX),
            "--params" => o.params = Some(value()?),
            "--noise" => o.noise = value()?,
            "--scoring" => o.scoring = Some(u32::try_from(number(value()?)?).unwrap_or(0)),
            f if f.starts_with("--") => return Err(format!("unknown option {f}")),
            f => o.files.push(f.to_string()),
        }
    }
    if o.files.is_empty() {
        return Err("usage: trace LAB [GRID] [--params P] [--agent NAME] [--seed N] [--every N] [--until CYCLE] [--noise maze|default|double|none] [--scoring N]".into());
    }
    Ok(o)
}

/// `ratolab run --noise`: `maze` keeps the loaded parameters, `default` / `none` set every
/// noise source to CiberRato's defaults / to zero.
fn apply_noise(preset: &str, params: &mut SimParams) -> Result<(), String> {
    let reference = match preset {
        "maze" => return Ok(()),
        "default" => SimParams::default(),
        "none" => SimParams::noiseless(),
        "double" => {
            let d = SimParams::default();
            SimParams {
                compass_noise_deg: 2.0 * d.compass_noise_deg,
                obstacle_noise: 2.0 * d.obstacle_noise,
                motors_noise_percent: 2.0 * d.motors_noise_percent,
                ..d
            }
        }
        other => {
            return Err(format!(
                "--noise {other}: expected maze, default, double or none"
            ))
        }
    };
    *params = params.clone().with_noise_of(&reference);
    Ok(())
}

/// Prints every side of the 2-unit maze lattice (lab frame) the agent's map reads WALL at its
/// midpoint where the lab has no wall: the false walls that can cut a loop-free maze in two.
fn false_walls(f: &rato_types::Frame) {
    let Some(o) = &f.occupancy else { return };
    let state = |x: f64, y: f64| {
        let (i, j) = (
            (x - o.origin.x) / o.cell_size,
            (y - o.origin.y) / o.cell_size,
        );
        if i < 0.0 || j < 0.0 || i as usize >= o.width || j as usize >= o.height {
            return CellState::Unknown;
        }
        o.cells[j as usize * o.width + i as usize]
    };
    // Within 0.05 of a wall (the validator's distance: 0 inside its polygon).
    let solid = |x: f64, y: f64| {
        let p = rato_types::Point::new(x, y);
        f.lab
            .walls
            .iter()
            .any(|w| rato_sim::validate::clearance::wall_distance(w, p) < 0.05)
    };
    let (w, h) = (f.lab.width, f.lab.height);
    let mut found = Vec::new();
    for vertical in [true, false] {
        let (nx, ny) = ((w / 2.0) as i64, (h / 2.0) as i64);
        for a in 1..(if vertical { nx } else { ny }) {
            for b in 0..(if vertical { ny } else { nx }) {
                let (x, y) = if vertical {
                    (2.0 * a as f64, 2.0 * b as f64 + 1.0)
                } else {
                    (2.0 * b as f64 + 1.0, 2.0 * a as f64)
                };
                if state(x, y) == CellState::Wall && !solid(x, y) {
                    found.push(format!("({x:.0},{y:.0})"));
                }
            }
        }
    }
    println!(
        "false walls (open lattice sides the map reads WALL): {}",
        found.join(" ")
    );
}

fn main() -> ExitCode {
    match trace() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn trace() -> Result<(), String> {
    let o = parse_args()?;
    let (seed, every, until, agent) = (o.seed, o.every, o.until, o.agent.clone());
    let read = |p: &String| {
        std::fs::read_to_string(p)
            .map(|t| (p.clone(), t))
            .map_err(|e| format!("{p}: {e}"))
    };
    let lab = read(&o.files[0])?;
    let grid = o.files.get(1).map(read).transpose()?;
    let params = o.params.as_ref().map(read).transpose()?;
    let mut maze = format::load_maze(
        &lab.0,
        &lab.1,
        grid.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
        params.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
    )
    .map_err(|e| e.to_string())?
    .value;
    apply_noise(&o.noise, &mut maze.params)?;
    if let Some(mode) = o.scoring {
        maze.params.scoring_mode = mode;
    }
    let mut s = Session::from_names(maze, seed, &[agent.as_str()], SessionOptions::default())
        .map_err(|e| e.to_string())?;
    let mut trail = Vec::new();
    let mut est = Vec::new();
    let mut watched: Option<CellState> = None;
    // WATCH="x,y": report every change of the agent's cell state at lab point (x, y).
    let watch: Option<Vec<f64>> = std::env::var("WATCH")
        .ok()
        .map(|w| w.split(',').filter_map(|t| t.trim().parse().ok()).collect())
        .filter(|v: &Vec<f64>| v.len() == 2);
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
            let st = s.agent_status(0);
            let (state, reason) = st
                .map(|x| (x.state, x.last_replan_reason))
                .unwrap_or_default();
            let e = r.estimated_pose.unwrap_or(pose);
            if std::env::var_os("TRACE_PATHS").is_some() {
                if let Some(d) = s.agent_debug(0) {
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
                "{:5} {:22} true ({:6.2},{:6.2},{:5.0}°) est ({:6.2},{:6.2},{:5.1}°) err {:.2} score {} coll {}  [{reason}]",
                s.time(),
                state,
                pose.x,
                pose.y,
                pose.heading.to_degrees(),
                e.x,
                e.y,
                e.heading.to_degrees(),
                ((e.x - pose.x).powi(2) + (e.y - pose.y).powi(2)).sqrt(),
                r.score,
                r.collisions
            );
        }
    }
    let mut hist = [0u32; 5];
    for w in trail.windows(2) {
        let v = ((w[1].x - w[0].x).powi(2) + (w[1].y - w[0].y).powi(2)).sqrt();
        hist[((v / 0.15 * 4.0) as usize).min(4)] += 1;
    }
    println!("speed histogram (quarters of 0.15/cycle): {hist:?}");
    let stats = s
        .run_stats()
        .into_iter()
        .next()
        .ok_or("the session has no robot")?;
    println!(
        "end at {}: success {} state {} collisions {}",
        s.time(),
        stats.success,
        stats.final_state,
        stats.collisions
    );
    let f = s.frame();
    false_walls(&f);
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
    Ok(())
}
