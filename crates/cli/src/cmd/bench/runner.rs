//! One benchmark run: a session of the named agent (wrapped to time its `step`) on one maze and
//! seed, run to the end, turned into a [`RunRecord`].

use std::time::Instant;

use rato_session::{agents, EventKind, Session, SessionOptions};
use rato_sim::format::Maze;

use super::area::ReachableArea;
use super::record::RunRecord;
use super::row::step_figures;
use super::timing::TimedAgent;

/// The agent state whose entry `finished_cycle` records.
pub const FINISHED_STATE: &str = "FINISHED";

/// Cycles between two drains of the session's event trace.
const EVENT_DRAIN_CYCLES: u32 = 1024;

/// A loaded maze, ready to be run with any seed.
pub struct Prepared {
    /// Display name.
    pub name: String,
    /// Lab file path as given.
    pub lab: String,
    /// The maze with the noise preset applied.
    pub maze: Maze,
    /// Its reachable floor (`None`: no start or no free space at it).
    pub area: Option<ReachableArea>,
}

/// What every run of a bench shares.
#[derive(Debug, Clone, Copy)]
pub struct RunSettings<'a> {
    /// Agent registry name.
    pub agent: &'a str,
    /// Cycle cap (`None`: the maze's SimTime).
    pub max_cycles: Option<u32>,
}

/// Runs `maze` with `seed` to the end; `index` is its place in the run list. An error (the
/// session refused the robot) is a located message.
pub fn run_one(
    index: u64,
    maze: &Prepared,
    seed: u64,
    settings: RunSettings<'_>,
) -> Result<RunRecord, String> {
    let started = Instant::now();
    let inner = agents::by_name(settings.agent).map_err(|e| e.to_string())?;
    let (agent, clock) = TimedAgent::new(inner);
    let options = SessionOptions {
        trail_len: 0,
        history_len: 0,
        max_cycles: settings.max_cycles,
        ..SessionOptions::default()
    };
    let named: Vec<(String, Box<dyn rato_types::Agent>)> =
        vec![(settings.agent.to_string(), Box::new(agent))];
    let mut session = Session::with_options(maze.maze.clone(), seed, named, options)
        .map_err(|e| format!("{}: seed {seed}: {e}", maze.lab))?;
    // The trace is drained as the run goes (its memory stays small); only the entry into
    // FINISHED is kept.
    let mut finished_cycle = None;
    loop {
        session.step_n(EVENT_DRAIN_CYCLES);
        if finished_cycle.is_none() {
            finished_cycle = session.take_events().iter().find_map(|e| match &e.kind {
                EventKind::State { to, .. } if to == FINISHED_STATE => Some(e.cycle),
                _ => None,
            });
        } else {
            session.take_events();
        }
        if session.is_over() {
            break;
        }
    }
    let mut stats = session
        .run_stats()
        .into_iter()
        .next()
        .ok_or_else(|| format!("{}: no robot", maze.lab))?;
    stats.lab = maze.lab.clone();
    let map = session.agent_debug(0).and_then(|d| d.occupancy);
    let exploration_share = match (&maze.area, &map) {
        (Some(area), Some(map)) => Some(area.mapped_share(map)),
        _ => None,
    };
    let steps = clock.borrow().clone();
    let [step_us_median, step_us_p999, step_us_max] = step_figures(&steps);
    stats.wall_ms = started.elapsed().as_secs_f64() * 1e3;
    Ok(RunRecord {
        index,
        maze: maze.name.clone(),
        return_ratio: stats.return_ratio(),
        finished_cycle,
        exploration_share,
        reachable_area: maze.area.as_ref().map(ReachableArea::area),
        step_us_median,
        step_us_p999,
        step_us_max,
        step_ns: steps.to_sparse(),
        stats,
    })
}
