//! What the renderer is asked to draw over a run: triangles per layer and in all, and the
//! snapshot size, every N cycles. A tool for keeping the scene cheap on software GPUs.
//!
//! `cargo run --release -p rato-wasm --example scene_stats -- LAB GRID [PARAMS] [--every N]`
//! (agent `paper`, seed 1, default noise, a 954 × 477 viewport as in the Playwright tests).

use rato_render::{scene, Layers, Viewport};
use rato_session::Session;
use rato_sim::format::load_maze;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut every = 500u32;
    if let Some(i) = args.iter().position(|a| a == "--every") {
        every = args.get(i + 1).ok_or("--every needs a number")?.parse()?;
        args.drain(i..i + 2);
    }
    if args.len() < 2 || args.len() > 3 {
        return Err("usage: scene_stats LAB GRID [PARAMS] [--every N]".into());
    }
    let read = |p: &String| -> Result<(String, String), std::io::Error> {
        let name = p.rsplit('/').next().unwrap_or(p).to_string();
        Ok((name, std::fs::read_to_string(p)?))
    };
    let lab = read(&args[0])?;
    let grid = read(&args[1])?;
    let params = args.get(2).map(read).transpose()?;
    let maze = load_maze(
        &lab.0,
        &lab.1,
        Some((&grid.0, &grid.1)),
        params.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
    )?
    .value;
    let mut s = Session::new(maze, 1, vec![rato_session::by_name("paper")?])?;
    let vp = Viewport::new(954, 477, 1.0);
    println!("cycle  all  walls  occupancy  paths  trail  ir  snapshot-bytes");
    loop {
        let f = s.frame();
        let only = |bits: u32| scene::build(&f, Layers(bits), vp).triangle_count();
        let base = only(0);
        let paths = Layers::EXPLORATION_PATH
            | Layers::KNOWN_PATH
            | Layers::UNKNOWN_PATH
            | Layers::RETURN_PATH
            | Layers::SHORTEST_PATH;
        println!(
            "{:5} {:5} {:5} {:9} {:6} {:6} {:3} {:8}",
            s.time(),
            only(Layers::ALL),
            only(Layers::WALLS) - base,
            only(Layers::OCCUPANCY) - base,
            only(paths) - base,
            only(Layers::TRAIL) - base,
            only(Layers::IR_CONES) - base,
            postcard::to_allocvec(&f)?.len()
        );
        if s.is_over() {
            break;
        }
        s.step_n(every);
    }
    Ok(())
}
