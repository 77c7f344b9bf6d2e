//! Flood fill and A* on the original's 224 × 112 grid (a 14 × 7-cell maze at 8 grid cells per
//! maze cell, walls one grid cell thick), each benchmarked separately.

use criterion::{criterion_group, criterion_main, Criterion};
use rato_agent::astar::astar;
use rato_agent::flood_fill::nearest_unknown;
use rato_agent::{OccupancyGrid, SearchScratch, Traverse};
use rato_types::{CellState, Point};

const W: usize = 224;
const H: usize = 112;

/// A deterministic perfect maze (depth-first, LCG-driven) over 28 × 14 cells of 8 grid cells,
/// drawn into the central part of the grid; everything is known (GROUND / WALL) except one
/// far unknown pocket, so the flood fill must sweep the whole maze.
fn maze_grid() -> OccupancyGrid {
    let (cw, ch, k) = (W / 8, H / 8, 8);
    let mut g = OccupancyGrid::new(W, H, 0.25, Point::default(), 0.15);
    for i in 0..W * H {
        g.set_state(i, CellState::Wall);
    }
    let mut visited = vec![false; cw * ch];
    let mut stack = vec![0usize];
    visited[0] = true;
    let mut seed: u64 = 12345;
    let carve = |g: &mut OccupancyGrid, x0: usize, y0: usize, x1: usize, y1: usize| {
        for y in y0..y1 {
            for x in x0..x1 {
                g.set_state(y * W + x, CellState::Ground);
            }
        }
    };
    carve(&mut g, 1, 1, k, k);
    while let Some(&c) = stack.last() {
        let (cx, cy) = (c % cw, c / cw);
        let mut nbrs = Vec::new();
        if cx + 1 < cw && !visited[c + 1] {
            nbrs.push(c + 1)
        }
        if cx > 0 && !visited[c - 1] {
            nbrs.push(c - 1)
        }
        if cy + 1 < ch && !visited[c + cw] {
            nbrs.push(c + cw)
        }
        if cy > 0 && !visited[c - cw] {
            nbrs.push(c - cw)
        }
        if nbrs.is_empty() {
            stack.pop();
            continue;
        }
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let n = nbrs[(seed >> 33) as usize % nbrs.len()];
        visited[n] = true;
        let (nx, ny) = (n % cw, n / cw);
        carve(&mut g, nx * k + 1, ny * k + 1, nx * k + k, ny * k + k);
        let (x0, y0) = (cx.min(nx) * k + 1, cy.min(ny) * k + 1);
        carve(
            &mut g,
            x0,
            y0,
            (cx.max(nx) * k + k).min(W),
            (cy.max(ny) * k + k).min(H),
        );
        stack.push(n);
    }
    let pocket = (H - 3) * W + (W - 3);
    g.set_state(pocket, CellState::Unknown);
    g
}

fn benches(c: &mut Criterion) {
    let g = maze_grid();
    let start = 4 * W + 4;
    let goal = (H - 4) * W + (W - 4);
    let mut s = SearchScratch::default();
    let p = astar(&g, start, goal, Traverse::Known, 0, 0, &mut s).expect("maze is connected");
    eprintln!("A* 224x112: {} moves, {} expanded", p.len() - 1, s.expanded);
    let f = nearest_unknown(&g, start, 10, 0, 0, &|_| true, &mut s).expect("pocket reachable");
    eprintln!(
        "flood fill 224x112: {} moves, {} expanded",
        f.len() - 1,
        s.expanded
    );
    c.bench_function("astar_224x112_known_corner_to_corner", |b| {
        b.iter(|| astar(&g, start, goal, Traverse::Known, 0, 0, &mut s))
    });
    c.bench_function("astar_224x112_optimistic_clearance2", |b| {
        b.iter(|| astar(&g, start, goal, Traverse::Optimistic, 2, 2, &mut s))
    });
    c.bench_function("flood_fill_224x112_whole_maze", |b| {
        b.iter(|| nearest_unknown(&g, start, 10, 0, 0, &|_| true, &mut s))
    });
    c.bench_function("flood_fill_224x112_whole_maze_clearance2", |b| {
        b.iter(|| nearest_unknown(&g, start, 10, 2, 2, &|_| true, &mut s))
    });
}

criterion_group!(planners, benches);
criterion_main!(planners);
