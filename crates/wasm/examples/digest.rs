//! Native side of the WASM parity check: prints the state digest of a run so the Playwright
//! test can compare it with the browser's (`Sim.digest()`) after the same cycles.
//!
//! `cargo run -p rato-wasm --example digest -- LAB GRID SEED CYCLES AGENT NOISE`
//! prints one line per checkpoint: `cycle <n> digest <16 hex digits>` at cycle 0 and `CYCLES`.

use rato_session::Session;
use rato_sim::format::load_maze;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    if a.len() != 6 {
        return Err("usage: digest LAB GRID SEED CYCLES AGENT NOISE".into());
    }
    let lab = std::fs::read_to_string(&a[0])?;
    let grid = std::fs::read_to_string(&a[1])?;
    let (seed, cycles, agent, noise): (u64, u32, &str, f64) =
        (a[2].parse()?, a[3].parse()?, &a[4], a[5].parse()?);
    let file = |p: &str| p.rsplit('/').next().unwrap_or(p).to_string();
    let (lab_file, grid_file) = (file(&a[0]), file(&a[1]));
    let mut maze = load_maze(&lab_file, &lab, Some((&grid_file, &grid)), None)?.value;
    maze.params = maze.params.with_noise_scale(noise);
    let agent = rato_session::by_name(agent)?;
    let mut s = Session::new(maze, seed, vec![agent])?;
    println!("cycle {} digest {:016x}", s.time(), s.digest());
    s.step_n(cycles);
    println!("cycle {} digest {:016x}", s.time(), s.digest());
    Ok(())
}
