//! Developer aid: the agent's thinking time per cycle, next to its outcome, over manifests of
//! mazes — one run at a time on one thread, so the timings are the agent's alone.
//!
//! `cargo run --release -p rato-session --example think -- MANIFEST.json… [--agent NAME]…
//! [--seeds N] [--first-seed S] [--noise maze|default|double] [--per-run] [--by-state]
//! [--return-split] [--worst N] [--set CONFIG.PATH=JSON]…`
//!
//! Each agent's `step` is timed with a wrapper (the clock is read here, never inside the agent
//! or the session). Prints, per agent: success, runs without collision, median and 90th
//! percentile return ratio, median cycles to FINISHED, and the per-cycle thinking time (median,
//! 99.9th percentile, maximum, µs) over every cycle of every run. `--by-state` adds, per agent
//! state, the cycles spent in it and their thinking time (median, 99.9th percentile, maximum,
//! total). `--worst N` prints each run's N dearest cycles (`cycle:µs`). `--return-split` splits each return ratio into the driven distance over the bound's
//! and the time over the driven distance at top speed (and, per run, the planned return's length
//! over the bound's). `--set control.pursuit.lookahead=1.0`
//! changes a field of the profiles' configuration (its JSON form, as in a `.ratorun`).

use std::sync::{Arc, Mutex};

use rato_agent::{AgentConfig, PathfinderAgent};
use rato_session::{agents, Session, SessionOptions};
use rato_sim::format;
use rato_types::{Actions, Agent, AgentDebug, AgentStatus, Measures, RobotSpec, SimParams};

struct Timed {
    inner: Box<dyn Agent>,
    micros: Arc<Mutex<Vec<f32>>>,
}

impl Agent for Timed {
    fn spec(&self) -> RobotSpec {
        self.inner.spec()
    }
    fn start(&mut self, p: &SimParams) {
        self.inner.start(p)
    }
    fn step(&mut self, m: &Measures) -> Actions {
        let t = cpu_time::ThreadTime::now();
        let a = self.inner.step(m);
        self.micros
            .lock()
            .expect("timings")
            .push(t.elapsed().as_secs_f32() * 1e6);
        a
    }
    fn debug(&self) -> Option<AgentDebug> {
        self.inner.debug()
    }
    fn status(&self) -> Option<AgentStatus> {
        self.inner.status()
    }
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let i = ((v.len() - 1) as f64 * q).round() as usize;
    v[i]
}

/// Profile `name` with every `--set a.b.c=JSON` applied to its configuration's JSON form.
fn with_sets(name: &str, sets: &[(String, serde_json::Value)]) -> AgentConfig {
    let mut v = serde_json::to_value(AgentConfig::profile(name).expect("profile")).expect("json");
    for (path, x) in sets {
        let mut at = &mut v;
        for key in path.split('.') {
            at = at
                .get_mut(key)
                .unwrap_or_else(|| panic!("no field {key} in {path}"));
        }
        *at = x.clone();
    }
    serde_json::from_value(v).expect("configuration")
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut manifests, mut names) = (Vec::new(), Vec::new());
    let (mut seeds, mut first, mut noise, mut per_run) = (5u64, 1u64, "default".to_string(), false);
    let (mut by_state, mut split) = (false, false);
    let mut sets: Vec<(String, serde_json::Value)> = Vec::new();
    let mut worst_n = 0usize;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().expect("option value").clone();
        match a.as_str() {
            "--agent" => names.push(value()),
            "--seeds" => seeds = value().parse().expect("seeds"),
            "--first-seed" => first = value().parse().expect("first seed"),
            "--noise" => noise = value(),
            "--per-run" => per_run = true,
            "--by-state" => by_state = true,
            "--return-split" => split = true,
            "--worst" => worst_n = value().parse().expect("--worst N"),
            "--set" => {
                let v = value();
                let (k, x) = v.split_once('=').expect("--set PATH=JSON");
                sets.push((k.to_string(), serde_json::from_str(x).expect("JSON value")));
            }
            f => manifests.push(f.to_string()),
        }
    }
    if names.is_empty() {
        names.push(agents::DEFAULT_AGENT.to_string());
    }
    let mut mazes = Vec::new();
    for m in &manifests {
        let dir = std::path::Path::new(m).parent().expect("manifest folder");
        let list: Vec<serde_json::Value> =
            serde_json::from_str(&std::fs::read_to_string(m).expect("manifest")).expect("json");
        for e in list {
            let path = |k: &str| {
                e.get(k)
                    .and_then(|v| v.as_str())
                    .map(|p| dir.join(p).to_string_lossy().into_owned())
            };
            let read = |p: String| {
                let t = std::fs::read_to_string(&p).expect("readable maze file");
                (p, t)
            };
            let lab = read(path("lab").expect("lab"));
            let grid = path("grid").map(read);
            let params = path("params").map(read);
            let mut maze = format::load_maze(
                &lab.0,
                &lab.1,
                grid.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
                params.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
            )
            .expect("maze")
            .value;
            let d = SimParams::default();
            let k = match noise.as_str() {
                "maze" => None,
                "none" => Some(0.0),
                "double" => Some(2.0),
                _ => Some(1.0),
            };
            if let Some(k) = k {
                maze.params.compass_noise_deg = k * d.compass_noise_deg;
                maze.params.obstacle_noise = k * d.obstacle_noise;
                maze.params.motors_noise_percent = k * d.motors_noise_percent;
            }
            let name = e["name"].as_str().unwrap_or("?").to_string();
            mazes.push((name, maze));
        }
    }
    for agent in &names {
        let (mut ratios, mut finish, mut micros) = (Vec::new(), Vec::new(), Vec::new());
        let mut splits: Vec<(f64, f64)> = Vec::new();
        let mut states: std::collections::BTreeMap<String, Vec<f64>> = Default::default();
        let (mut runs, mut ok, mut clean, mut worst) = (0, 0, 0, (0.0f64, String::new()));
        for (name, maze) in &mazes {
            for seed in first..first + seeds {
                let inner: Box<dyn Agent> = if sets.is_empty() {
                    agents::by_name(agent).expect("agent")
                } else {
                    Box::new(PathfinderAgent::new(with_sets(agent, &sets)))
                };
                let times = Arc::new(Mutex::new(Vec::new()));
                let timed = Timed {
                    inner,
                    micros: times.clone(),
                };
                let mut s = Session::with_options(
                    maze.clone(),
                    seed,
                    vec![(agent.clone(), Box::new(timed))],
                    SessionOptions::default(),
                )
                .expect("session");
                // The true position each cycle, for `--return-split`.
                let id = s.simulator().robot_ids()[0];
                let mut trail = Vec::new();
                while !s.is_over() {
                    s.step();
                    if split {
                        let p = s.simulator().robot(id).pose;
                        let planned = s.agent_debug(0).map_or(0.0, |d| {
                            d.return_path
                                .windows(2)
                                .map(|w| w[0].distance(w[1]))
                                .sum::<f64>()
                        });
                        trail.push((s.time(), p.x, p.y, planned));
                    }
                }
                let st = s.run_stats().remove(0);
                if let (true, Some(a), Some(b), Some(lb)) = (
                    split,
                    st.return_start_cycle,
                    st.finish_cycle,
                    st.return_distance_lower_bound,
                ) {
                    let leg: Vec<_> = trail.iter().filter(|t| t.0 >= a && t.0 <= b).collect();
                    let step =
                        |w: &[&(u32, f64, f64, f64)]| (w[1].1 - w[0].1).hypot(w[1].2 - w[0].2);
                    let driven: f64 = leg.windows(2).map(step).sum();
                    let slow = leg.windows(2).filter(|w| step(w) < 0.075).count();
                    let cycles = f64::from(b - a);
                    let planned = leg.iter().find(|t| t.3 > 0.0).map_or(0.0, |t| t.3);
                    splits.push((driven / lb, cycles * 0.15 / driven.max(1e-9)));
                    if per_run {
                        println!(
                            "  split {name} s{seed}: ratio {:.3} = path {:.3} × speed {:.3}; planned/bound {:.3}; cycles {} slow(<0.075) {}",
                            st.return_ratio().unwrap_or(0.0),
                            driven / lb,
                            cycles * 0.15 / driven.max(1e-9),
                            planned / lb,
                            b - a,
                            slow
                        );
                    }
                }
                runs += 1;
                ok += usize::from(st.success);
                clean += usize::from(st.collisions == 0);
                if let Some(r) = st.return_ratio() {
                    ratios.push(r);
                }
                if let (true, Some(f)) = (st.success, st.finish_cycle) {
                    finish.push(f as f64);
                }
                let m = times.lock().expect("timings");
                if std::env::var_os("THINK_FIRST").is_some() {
                    println!("first cycles µs: {:?}", &m[..m.len().min(6)]);
                }
                if worst_n > 0 {
                    let mut v: Vec<(usize, f32)> = m.iter().copied().enumerate().collect();
                    v.sort_by(|a, b| b.1.total_cmp(&a.1));
                    let worst: Vec<String> = v
                        .iter()
                        .take(worst_n)
                        .map(|(k, x)| format!("{k}:{x:.0}"))
                        .collect();
                    println!("  worst cycles {name} s{seed}: {}", worst.join(" "));
                }
                let (arg, run_max) = m
                    .iter()
                    .copied()
                    .enumerate()
                    .fold((0, 0.0f32), |b, (i, x)| if x > b.1 { (i, x) } else { b });
                let run_max = run_max as f64;
                if run_max > worst.0 {
                    worst = (run_max, format!("{name} seed {seed} cycle {arg}"));
                }
                micros.extend(m.iter().map(|&x| x as f64));
                if by_state {
                    // The state of cycle k: the last transition at or before it.
                    let mut changes: Vec<(u32, String)> = vec![(0, String::new())];
                    for e in s.events() {
                        if let rato_session::EventKind::State { to, .. } = &e.kind {
                            changes.push((e.cycle, to.clone()));
                        }
                    }
                    let mut at = 0;
                    for (k, &x) in m.iter().enumerate() {
                        while at + 1 < changes.len() && changes[at + 1].0 as usize <= k {
                            at += 1;
                        }
                        states
                            .entry(changes[at].1.clone())
                            .or_default()
                            .push(x as f64);
                    }
                }
                if per_run && st.collisions > 0 {
                    let mut state = String::new();
                    for e in s.events() {
                        if let rato_session::EventKind::State { to, .. } = &e.kind {
                            state = to.clone();
                        }
                        if matches!(e.kind, rato_session::EventKind::Collision) {
                            print!(" {}@{}", e.cycle, state);
                        }
                    }
                    println!();
                }
                if per_run {
                    println!(
                        "{agent:10} {name:34} s{seed:<3} {:5} coll {:3} ratio {:5} finish {:6} max {:8.0} µs  {}",
                        if st.success { "ok" } else { "FAIL" },
                        st.collisions,
                        st.return_ratio()
                            .map_or("-".into(), |r| format!("{r:.2}")),
                        st.finish_cycle.map_or("-".into(), |f| f.to_string()),
                        run_max,
                        st.final_state
                    );
                }
            }
        }
        for (state, v) in &mut states {
            let total: f64 = v.iter().sum();
            println!(
                "  {state:24} cycles {:8}  µs median {:7.1} p99.9 {:7.0} max {:7.0}  total {:8.1} ms",
                v.len(),
                quantile(v, 0.5),
                quantile(v, 0.999),
                quantile(v, 1.0),
                total / 1000.0
            );
        }
        if split {
            let mut p: Vec<f64> = splits.iter().map(|x| x.0).collect();
            let mut v: Vec<f64> = splits.iter().map(|x| x.1).collect();
            println!(
                "  return split: driven/bound median {:.3} p90 {:.3}; cycles×0.15/driven median {:.3} p90 {:.3}",
                quantile(&mut p.clone(), 0.5),
                quantile(&mut p, 0.9),
                quantile(&mut v.clone(), 0.5),
                quantile(&mut v, 0.9)
            );
        }
        let pct = |n: usize| 100.0 * n as f64 / runs.max(1) as f64;
        println!(
            "{agent:10} runs {runs:4}  success {:5.1}%  no-coll {:5.1}%  ratio median {:.3} p90 {:.3}  finish median {:.0}  think µs median {:.1} p99.9 {:.0} max {:.0} ({})",
            pct(ok),
            pct(clean),
            quantile(&mut ratios.clone(), 0.5),
            quantile(&mut ratios, 0.9),
            quantile(&mut finish, 0.5),
            quantile(&mut micros.clone(), 0.5),
            quantile(&mut micros.clone(), 0.999),
            quantile(&mut micros, 1.0),
            worst.1
        );
    }
}
