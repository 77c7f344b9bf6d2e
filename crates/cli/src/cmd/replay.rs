//! `ratolab replay`: a `.ratorun` replay file's run — its statistics, the state at a cycle
//! (re-simulated), or `--verify` (re-simulate all of it and compare every keyframe digest).

use std::io::Read;
use std::path::{Path, PathBuf};

use rato_session::runfile::{self, digest_hex, RunFile};
use rato_session::{RunStats, SessionOptions};

use crate::error::{CliError, CliResult};
use crate::output::Stdout;

/// Replay a `.ratorun` file: print its statistics, the state at a cycle, or verify it.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The replay file (written by `ratolab run --record` or the web app's Save run).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Re-simulate to CYCLE and print the state there (0 … the run's last cycle).
    #[arg(long, value_name = "CYCLE", conflicts_with = "verify")]
    pub at: Option<u32>,
    /// Print JSON.
    #[arg(long, conflicts_with = "verify")]
    pub json: bool,
    /// Re-simulate the whole run with this build and compare every keyframe digest and the
    /// statistics; exit 1 naming the first diverging keyframe when it does not reproduce.
    #[arg(long)]
    pub verify: bool,
}

fn read(path: &Path) -> Result<RunFile, CliError> {
    let file = std::fs::File::open(path).map_err(|e| CliError::io(path, &e))?;
    let mut bytes = Vec::new();
    let limit = u64::try_from(runfile::MAX_FILE_BYTES).unwrap_or(u64::MAX);
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::io(path, &e))?;
    let name = path.display().to_string();
    let text = String::from_utf8(bytes)
        .map_err(|e| CliError::failed(format!("{name}: error: not UTF-8 text ({e})")))?;
    RunFile::parse(&name, &text).map_err(|e| CliError::failed(e.to_string()))
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let name = args.file.display().to_string();
    let run = read(&args.file)?;
    let mut out = Stdout::new();
    if args.verify {
        return verify(&name, &run, out);
    }
    if let Some(cycle) = args.at {
        return at(&name, &run, cycle, args.json, out);
    }
    if args.json {
        let v = serde_json::json!({
            "file": name,
            "maze": run.maze.name,
            "seed": run.seed,
            "agent": run.agent.profile,
            "noise": run.noise,
            "cycles": run.cycles,
            "keyframes": run.keyframes.len(),
            "ratolab": run.ratolab,
            "stats": run.stats,
        });
        out.line(v.to_string())?;
        return out.finish();
    }
    out.line(format_args!(
        "replay         {name} (RatoLab {})",
        run.ratolab
    ))?;
    out.line(format_args!("maze           {}", run.maze.name))?;
    out.line(format_args!(
        "agent          {} (seed {}, noise {})",
        run.agent.profile, run.seed, run.noise
    ))?;
    out.line(format_args!(
        "cycles         {} ({} keyframes, every {})",
        run.cycles,
        run.keyframes.len(),
        run.keyframe_interval
    ))?;
    for s in &run.stats {
        print_stats(s, &mut out)?;
    }
    out.finish()
}

fn print_stats(s: &RunStats, out: &mut Stdout) -> CliResult {
    let opt = |v: Option<u32>| v.map_or("-".to_string(), |c| c.to_string());
    out.line(format_args!(
        "outcome        {} (visited {}, returned {}), final state {}",
        if s.success { "success" } else { "failure" },
        s.visited,
        s.returned,
        s.final_state
    ))?;
    out.line(format_args!("collisions     {}", s.collisions))?;
    out.line(format_args!(
        "cycles         arrival {}, return start {}, finish {}, simulated {}",
        opt(s.arrival_cycle),
        opt(s.return_start_cycle),
        opt(s.finish_cycle),
        s.cycles_simulated
    ))?;
    out.line(format_args!("score          {}", s.score))
}

fn at(name: &str, run: &RunFile, cycle: u32, json: bool, mut out: Stdout) -> CliResult {
    if cycle > run.cycles {
        return Err(CliError::usage(format!(
            "error: --at {cycle} is after the run's last cycle ({})",
            run.cycles
        )));
    }
    let options = SessionOptions {
        record_events: false,
        ..SessionOptions::default()
    };
    let mut session = run
        .session(name, options)
        .map_err(|e| CliError::failed(e.to_string()))?;
    session.step_n(cycle);
    if session.time() != cycle {
        return Err(CliError::failed(format!(
            "{name}: error: this build's run ends at cycle {}, before {cycle} (see --verify)",
            session.time()
        )));
    }
    let digest = digest_hex(session.digest());
    let matches = run.digest_at(cycle).map(|d| d == digest);
    let summary = session.summary();
    if json {
        let v = serde_json::json!({
            "cycle": cycle,
            "digest": digest,
            "keyframe_matches": matches,
            "summary": summary,
        });
        out.line(v.to_string())?;
    } else {
        let note = match matches {
            Some(true) => " (the file's keyframe: same)",
            Some(false) => " (the file's keyframe DIFFERS: see --verify)",
            None => "",
        };
        out.line(format_args!("cycle          {cycle}"))?;
        out.line(format_args!("digest         {digest}{note}"))?;
        for r in &summary.robots {
            let pose = |p: rato_types::Pose| {
                format!("({:.3}, {:.3}, {:.1}°)", p.x, p.y, p.heading.to_degrees())
            };
            out.line(format_args!(
                "robot {}        {} [{}], sim state {}",
                r.id, r.agent, r.state, r.sim_state
            ))?;
            out.line(format_args!(
                "pose           {} true, {} estimated",
                pose(r.true_pose),
                r.estimated_pose.map_or("-".into(), pose)
            ))?;
            out.line(format_args!(
                "leds           visiting {}, returning {}, end {}",
                r.leds.visiting, r.leds.returning, r.leds.end
            ))?;
            let ir: Vec<String> =
                r.ir.iter()
                    .map(|v| v.map_or("-".into(), |x| format!("{x:.2}")))
                    .collect();
            out.line(format_args!(
                "sensors        ir [{}], compass {}, ground {}, bumper {}",
                ir.join(", "),
                r.compass.map_or("-".into(), |c| c.to_string()),
                r.ground.map_or("-".into(), |g| g.to_string()),
                r.bumper.map_or("-".into(), |b| b.to_string())
            ))?;
            out.line(format_args!(
                "score          {} ({} collisions)",
                r.score, r.collisions
            ))?;
        }
    }
    if matches == Some(false) {
        return Err(CliError::failed(format!(
            "{name}: error: the state at keyframe cycle {cycle} differs from the file's"
        )));
    }
    out.finish()
}

fn verify(name: &str, run: &RunFile, mut out: Stdout) -> CliResult {
    let v = run
        .verify(name)
        .map_err(|e| CliError::failed(e.to_string()))?;
    if v.reproduced() {
        out.line(format_args!(
            "{name}: reproduced: {} keyframes, {} cycles, the same statistics",
            v.keyframes_checked, v.cycles
        ))?;
        return out.finish();
    }
    let mut lines = Vec::new();
    match &v.divergence {
        Some(d) => lines.push(format!(
            "{name}: error: diverges at keyframe cycle {} (keyframe {} of {}): the file has \
             digest {}, this build {}",
            d.cycle,
            v.keyframes_checked + 1,
            run.keyframes.len(),
            d.expected,
            d.actual
                .as_deref()
                .map_or_else(|| format!("ended at cycle {}", v.cycles), str::to_string)
        )),
        None => lines.push(format!(
            "{name}: error: every keyframe matches but the run's end differs (file: {} cycles, \
             this build: {}; or the statistics)",
            run.cycles, v.cycles
        )),
    }
    if let Some(diff) = &v.config_difference {
        lines.push(format!(
            "{name}: note: agent '{}' is configured differently in this build: {diff}",
            run.agent.profile
        ));
    }
    Err(CliError { code: 1, lines })
}
