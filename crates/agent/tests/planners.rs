//! Scenario tables for the flood fill and A* (maze, start, goal, expected length), and property
//! tests: A* length equals BFS length on random grids; no plan crosses a WALL cell; `swift`'s
//! one-search test is optimal against brute force and its incremental reuse is exact; a search
//! window cuts only what lies outside it; with a clearance, A* (and its early "goal in a
//! pocket" refusal) finds a path exactly when a brute-force search under the same rule does.

use proptest::prelude::*;
use rato_agent::astar::{astar, astar_prefer_known};
use rato_agent::flood_fill::{nearest_unknown, nearest_unknown_in, Preference};
use rato_agent::search::{moves, passable};
use rato_agent::{OccupancyGrid, SearchScratch, Traverse};
use rato_types::{CellState, Point};

/// Finds the (column, row) of the first `c` in `rows` (top row first) as a flat index.
fn find(rows: &[&str], c: char) -> usize {
    let h = rows.len();
    let w = rows[0].len();
    for (r, row) in rows.iter().enumerate() {
        if let Some(x) = row.find(c) {
            return (h - 1 - r) * w + x;
        }
    }
    panic!("no {c}");
}

fn grid(rows: &[&str]) -> OccupancyGrid {
    let clean: Vec<String> = rows.iter().map(|r| r.replace(['S', 'G'], ".")).collect();
    let refs: Vec<&str> = clean.iter().map(String::as_str).collect();
    OccupancyGrid::from_rows(&refs)
}

#[test]
fn astar_scenarios() {
    // (maze, mode, clearance, expected moves or None)
    let table: &[(&[&str], Traverse, usize, Option<usize>)] = &[
        (&["S...G"], Traverse::Known, 0, Some(4)),
        (&["S.#.G", "....."], Traverse::Known, 0, Some(6)),
        (&["S.#.G", "..#..", "..#.."], Traverse::Known, 0, None),
        (&["S.?.G"], Traverse::Known, 0, None),
        (&["S.?.G"], Traverse::Optimistic, 0, Some(4)),
        (
            &["S.#.G", "..?..", "....."],
            Traverse::Optimistic,
            0,
            Some(6),
        ),
        (&["S.#.G", "..?..", "....."], Traverse::Known, 0, Some(8)),
        (
            &["S........", "########.", "G........"],
            Traverse::Known,
            0,
            Some(18),
        ),
        // Clearance 1: the one-cell gap is too narrow, the wide bottom corridor is taken.
        (
            &[
                "#########",
                "S...#...G",
                "#########",
                ".........",
                ".........",
                ".........",
            ],
            Traverse::Known,
            0,
            None,
        ),
        (
            &[
                "...........",
                "...........",
                "...........",
                "...#####...",
                "S..##.##..G",
                "...#####...",
                "...........",
                "...........",
                "...........",
            ],
            Traverse::Known,
            1,
            Some(16),
        ),
    ];
    let mut s = SearchScratch::default();
    for (i, (rows, mode, clearance, expected)) in table.iter().enumerate() {
        let g = grid(rows);
        let (a, b) = (find(rows, 'S'), find(rows, 'G'));
        let got = astar(&g, a, b, *mode, *clearance, 0, &mut s).map(|p| moves(&p));
        assert_eq!(got, *expected, "scenario {i}: {rows:?}");
    }
}

#[test]
fn flood_fill_scenarios() {
    // (maze, min cost, clearance, expected moves to the nearest eligible unknown)
    let table: &[(&[&str], u32, usize, Option<usize>)] = &[
        (&["S..?"], 0, 0, Some(3)),
        (&["S?.?"], 2, 0, Some(3)),
        (&["S..#?"], 0, 0, None),
        (&["S....", "###.#", "??.??"], 0, 0, Some(5)),
        (&["S?????????????"], 10, 0, Some(10)),
        (&["......", "S....?", "......"], 0, 1, None),
        (&["......", "S....?", "......"], 0, 0, Some(5)),
    ];
    let mut s = SearchScratch::default();
    for (i, (rows, min, r, expected)) in table.iter().enumerate() {
        let g = grid(rows);
        let got =
            nearest_unknown(&g, find(rows, 'S'), *min, *r, 0, &|_| true, &mut s).map(|p| moves(&p));
        assert_eq!(got, *expected, "scenario {i}: {rows:?}");
    }
}

#[test]
fn flood_fill_ties_follow_the_documented_neighbour_order() {
    // Two unknown cells at equal cost east and west: east is pushed first and wins.
    let g = grid(&["?..S..?"]);
    let mut s = SearchScratch::default();
    let p = nearest_unknown(&g, 3, 0, 0, 0, &|_| true, &mut s).unwrap();
    assert_eq!(*p.last().unwrap(), 6);
}

fn bfs(g: &OccupancyGrid, a: usize, b: usize, mode: Traverse) -> Option<usize> {
    let (w, h) = (g.width(), g.height());
    let ok = |i: usize| match g.state(i) {
        CellState::Wall => false,
        CellState::Unknown => mode == Traverse::Optimistic,
        CellState::Ground => true,
    };
    let mut dist = vec![usize::MAX; w * h];
    let mut q = std::collections::VecDeque::new();
    dist[a] = 0;
    q.push_back(a);
    while let Some(i) = q.pop_front() {
        if i == b {
            return Some(dist[i]);
        }
        let (x, y) = (i % w, i / w);
        let mut n = Vec::new();
        if x + 1 < w {
            n.push(i + 1)
        }
        if x > 0 {
            n.push(i - 1)
        }
        if y + 1 < h {
            n.push(i + w)
        }
        if y > 0 {
            n.push(i - w)
        }
        for j in n {
            if dist[j] == usize::MAX && (j == b || ok(j)) {
                dist[j] = dist[i] + 1;
                q.push_back(j);
            }
        }
    }
    None
}

/// Brute force for A* with a clearance: breadth first, a cell entered from a parent fewer than
/// `relax` moves from `a` needs no clearance, every other one (but `b`) needs `r`.
fn bfs_clear(
    g: &OccupancyGrid,
    a: usize,
    b: usize,
    mode: Traverse,
    r: usize,
    relax: usize,
) -> Option<usize> {
    let (w, h) = (g.width() as isize, g.height() as isize);
    let mut dist = vec![usize::MAX; g.width() * g.height()];
    let mut q = std::collections::VecDeque::from([a]);
    dist[a] = 0;
    while let Some(i) = q.pop_front() {
        if i == b {
            return Some(dist[i]);
        }
        let (x, y) = ((i % g.width()) as isize, (i / g.width()) as isize);
        for (dx, dy) in [(1, 0), (-1, 0), (0, -1), (0, 1)] {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= w || ny >= h {
                continue;
            }
            let j = (ny * w + nx) as usize;
            let rr = if dist[i] < relax { 0 } else { r };
            if dist[j] == usize::MAX && (j == b || passable(g, nx, ny, mode, rr)) {
                dist[j] = dist[i] + 1;
                q.push_back(j);
            }
        }
    }
    None
}

fn random_grid() -> impl Strategy<Value = (usize, usize, Vec<u8>)> {
    (2usize..24, 2usize..24)
        .prop_flat_map(|(w, h)| (Just(w), Just(h), prop::collection::vec(0u8..10, w * h)))
}

fn build(w: usize, h: usize, cells: &[u8]) -> OccupancyGrid {
    let mut g = OccupancyGrid::new(w, h, 0.25, Default::default(), 0.15);
    for (i, &c) in cells.iter().enumerate() {
        let s = match c {
            0..=2 => CellState::Wall,
            3 => CellState::Unknown,
            _ => CellState::Ground,
        };
        g.set_state(i, s);
    }
    g
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn astar_length_equals_bfs_and_never_crosses_a_wall(
        (w, h, cells) in random_grid(), a in 0usize..576, b in 0usize..576, optimistic in any::<bool>()
    ) {
        let g = build(w, h, &cells);
        let (a, b) = (a % (w * h), b % (w * h));
        let mode = if optimistic { Traverse::Optimistic } else { Traverse::Known };
        let mut s = SearchScratch::default();
        let got = astar(&g, a, b, mode, 0, 0, &mut s);
        prop_assert_eq!(got.as_ref().map(|p| moves(p)), bfs(&g, a, b, mode));
        if let Some(p) = got {
            prop_assert_eq!(p[0], a);
            prop_assert_eq!(*p.last().unwrap(), b);
            for win in p.windows(2) {
                let (i, j) = (win[0], win[1]);
                let d = (i % w).abs_diff(j % w) + (i / w).abs_diff(j / w);
                prop_assert_eq!(d, 1, "4-connected steps");
            }
            for &c in p.iter().skip(1).take(p.len().saturating_sub(2)) {
                prop_assert_ne!(g.state(c), CellState::Wall);
                if mode == Traverse::Known {
                    prop_assert_eq!(g.state(c), CellState::Ground);
                }
            }
        }
    }

    #[test]
    fn astar_with_a_clearance_finds_a_path_exactly_when_brute_force_does(
        (w, h, cells) in random_grid(), a in 0usize..576, b in 0usize..576,
        optimistic in any::<bool>(), r in 1usize..3, relax in 0u32..4
    ) {
        let g = build(w, h, &cells);
        let (a, b) = (a % (w * h), b % (w * h));
        let mode = if optimistic { Traverse::Optimistic } else { Traverse::Known };
        let mut s = SearchScratch::default();
        let got = astar(&g, a, b, mode, r, relax, &mut s).map(|p| moves(&p));
        prop_assert_eq!(got, bfs_clear(&g, a, b, mode, r, relax as usize));
    }

    #[test]
    fn a_cloned_grid_rebuilds_the_kept_wall_counts_exactly(
        (w, h, cells) in random_grid(), flips in prop::collection::vec((0usize..576, 0u8..10), 0..20)
    ) {
        let mut g = build(w, h, &cells);
        let mut c = g.clone();
        // Changes after the clone: the original keeps its counts up to date, the clone has none.
        for &(i, v) in &flips {
            let s = if v < 4 { CellState::Wall } else { CellState::Ground };
            g.set_state(i % (w * h), s);
            c.set_state(i % (w * h), s);
        }
        prop_assert_eq!(c.wall_within(1, 1, 1), None);
        c.refresh_near();
        for y in 0..h as isize {
            for x in 0..w as isize {
                for r in 1..=3 {
                    prop_assert_eq!(c.wall_within(x, y, r), g.wall_within(x, y, r));
                    prop_assert!(g.wall_within(x, y, r).is_some());
                }
            }
        }
    }

    #[test]
    fn flood_fill_reaches_an_unknown_cell_without_crossing_walls(
        (w, h, cells) in random_grid(), a in 0usize..576, r in 0usize..2
    ) {
        let g = build(w, h, &cells);
        let a = a % (w * h);
        let mut s = SearchScratch::default();
        if let Some(p) = nearest_unknown(&g, a, 0, r, 0, &|_| true, &mut s) {
            prop_assert_eq!(g.state(*p.last().unwrap()), CellState::Unknown);
            for &c in &p[1..] {
                prop_assert_ne!(g.state(c), CellState::Wall);
            }
            // Optimal: no unknown cell (reachable under the same rule) is nearer; BFS over
            // non-wall cells bounds it from below.
            if r == 0 {
                let best = (0..w * h)
                    .filter(|&i| g.state(i) == CellState::Unknown)
                    .filter_map(|i| bfs(&g, a, i, Traverse::Optimistic))
                    .min();
                prop_assert_eq!(Some(moves(&p)), best);
            }
        }
    }
}

#[test]
fn a_preference_picks_the_cheapest_goal_within_the_window() {
    // West goal at 2 moves, east goal at 3 moves. Plain flood fill: the nearest (west). A
    // penalty of 5 on the west goal within a window of 4: east (3 < 2 + 5). A window of 0 keeps
    // only the nearest.
    let rows = ["?.S..?"];
    let g = grid(&rows);
    let start = find(&rows, 'S');
    let mut s = SearchScratch::default();
    let plain = nearest_unknown(&g, start, 0, 0, 0, &|_| true, &mut s).unwrap();
    assert_eq!(*plain.last().unwrap(), 0);
    let penalty = |i: usize| if i == 0 { 5 } else { 0 };
    let with = |window| {
        let prefer = Preference {
            penalty: &penalty,
            window,
        };
        let mut s = SearchScratch::default();
        let p = nearest_unknown_in(
            &g,
            Traverse::Optimistic,
            start,
            0,
            0,
            0,
            &|_| true,
            Some(prefer),
            &mut s,
        );
        *p.unwrap().last().unwrap()
    };
    assert_eq!(with(4), 5);
    assert_eq!(with(0), 0);
}

/// Brute force for [`astar_prefer_known`]: breadth-first layers over optimistic cells give the
/// shortest length; a dynamic programme over those layers gives the fewest UNKNOWN cells any
/// shortest path can cross (the goal counts as a cell of the path, like every other one).
fn fewest_unknown_on_a_shortest_path(
    g: &OccupancyGrid,
    a: usize,
    b: usize,
) -> Option<(usize, u32)> {
    let (w, h) = (g.width(), g.height());
    let n = w * h;
    let mut dist = vec![usize::MAX; n];
    let mut unk = vec![u32::MAX; n];
    let cost = |i: usize| u32::from(g.state(i) == CellState::Unknown);
    dist[a] = 0;
    unk[a] = 0;
    let mut layer = vec![a];
    while !layer.is_empty() {
        let mut next = Vec::new();
        for &i in &layer {
            let (x, y) = (i % w, i / w);
            let mut nb = Vec::new();
            if x + 1 < w {
                nb.push(i + 1)
            }
            if x > 0 {
                nb.push(i - 1)
            }
            if y + 1 < h {
                nb.push(i + w)
            }
            if y > 0 {
                nb.push(i - w)
            }
            for j in nb {
                if j != b && g.state(j) == CellState::Wall {
                    continue;
                }
                if dist[j] == usize::MAX {
                    dist[j] = dist[i] + 1;
                    next.push(j);
                }
                if dist[j] == dist[i] + 1 {
                    unk[j] = unk[j].min(unk[i] + cost(j));
                }
            }
        }
        layer = next;
    }
    (dist[b] != usize::MAX).then(|| (dist[b], unk[b]))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// `astar_prefer_known` is optimal against brute force: shortest, and among the shortest
    /// the fewest UNKNOWN cells (the one-search known-versus-unknown test of `swift`).
    #[test]
    fn prefer_known_is_shortest_then_fewest_unknown(
        (w, h, cells) in random_grid(), a in 0usize..576, b in 0usize..576
    ) {
        let g = build(w, h, &cells);
        let (a, b) = (a % (w * h), b % (w * h));
        let mut s = SearchScratch::default();
        let got = astar_prefer_known(&g, a, b, 0, 0, &mut s);
        let want = fewest_unknown_on_a_shortest_path(&g, a, b);
        let unknown = |p: &Vec<usize>| {
            p[1..].iter().filter(|&&c| g.state(c) == CellState::Unknown).count() as u32
        };
        prop_assert_eq!(got.as_ref().map(|p| (moves(p), unknown(p))), want);
        // Its length is the plain optimistic A*'s.
        let plain = astar(&g, a, b, Traverse::Optimistic, 0, 0, &mut s);
        prop_assert_eq!(got.map(|p| moves(&p)), plain.map(|p| moves(&p)));
    }

    /// The incremental refresh of `swift` keeps its path while no wall lands on it: after random
    /// walls elsewhere (and UNKNOWN cells turning GROUND), the kept path is still as short as a
    /// search from scratch finds.
    #[test]
    fn a_path_no_new_wall_touches_stays_shortest(
        (w, h, cells) in random_grid(), a in 0usize..576, b in 0usize..576,
        changes in prop::collection::vec((0usize..576, any::<bool>()), 1..40)
    ) {
        let mut g = build(w, h, &cells);
        let (a, b) = (a % (w * h), b % (w * h));
        let mut s = SearchScratch::default();
        let Some(path) = astar_prefer_known(&g, a, b, 0, 0, &mut s) else { return Ok(()) };
        for (c, wall) in changes {
            let c = c % (w * h);
            if path.contains(&c) {
                continue;
            }
            let st = if wall {
                CellState::Wall
            } else if g.state(c) == CellState::Unknown {
                CellState::Ground
            } else {
                continue;
            };
            g.set_state(c, st);
        }
        let fresh = astar_prefer_known(&g, a, b, 0, 0, &mut s).map(|p| moves(&p));
        prop_assert_eq!(fresh, Some(moves(&path)));
    }

    /// A search window never changes a path that lies inside it, and nothing outside is entered.
    #[test]
    fn the_search_window_only_cuts_what_lies_outside(
        (w, h, cells) in random_grid(), a in 0usize..576, b in 0usize..576, m in 0isize..4
    ) {
        let g = build(w, h, &cells);
        let (a, b) = (a % (w * h), b % (w * h));
        let (ax, ay, bx, by) = ((a % w) as isize, (a / w) as isize, (b % w) as isize, (b / w) as isize);
        let window = (ax.min(bx) - m, ay.min(by) - m, ax.max(bx) + m, ay.max(by) + m);
        let mut s = SearchScratch::default();
        let whole = astar(&g, a, b, Traverse::Optimistic, 0, 0, &mut s);
        s.window = Some(window);
        let inside = astar(&g, a, b, Traverse::Optimistic, 0, 0, &mut s);
        if let Some(p) = &inside {
            for &c in p {
                prop_assert!(s.in_window((c % w) as isize, (c / w) as isize));
            }
            prop_assert!(whole.as_ref().is_some_and(|q| moves(q) <= moves(p)));
        }
        if let Some(q) = &whole {
            if q.iter().all(|&c| s.in_window((c % w) as isize, (c / w) as isize)) {
                prop_assert_eq!(inside.map(|p| moves(&p)), Some(moves(q)));
            }
        }
    }
}

proptest! {
    /// A grid grown on the way answers every question as one allocated at full size from the
    /// start: states, clearance counts, centres, and the cells of every point.
    #[test]
    fn a_grown_grid_matches_a_full_size_one(
        marks in proptest::collection::vec((-40i32..40, -40i32..40, 0u8..3), 1..120),
        grows in proptest::collection::vec((0usize..6, 0usize..6, 0usize..6, 0usize..6), 1..4),
    ) {
        let mut big = OccupancyGrid::around_start(30.0, 30.0, 4, 0.15);
        let mut small = OccupancyGrid::around_start(2.0, 2.0, 4, 0.15);
        let cs = 0.25;
        let mark = |g: &mut OccupancyGrid, (x, y, k): (i32, i32, u8)| {
            let p = Point::new((x as f64 + 0.5) * cs, (y as f64 + 0.5) * cs);
            if let Some(i) = g.index_of(p) {
                match k {
                    0 => g.add_wall(i),
                    1 => g.add_ground(i),
                    _ => g.force_wall(i),
                }
            }
        };
        let chunk = marks.len().div_ceil(grows.len());
        for (part, &(l, b, r, t)) in marks.chunks(chunk).zip(&grows) {
            // Marks land where both grids have room (the small one grows first).
            small.grow(l * 4, b * 4, r * 4, t * 4);
            for &m in part {
                let p = Point::new((m.0 as f64 + 0.5) * cs, (m.1 as f64 + 0.5) * cs);
                if small.index_of(p).is_some() {
                    mark(&mut big, m);
                    mark(&mut small, m);
                }
            }
        }
        let (sx0, sy0, sx1, sy1) = small.extent();
        let (bx0, by0, _, _) = big.extent();
        for gy in sy0..=sy1 {
            for gx in sx0..=sx1 {
                let (x, y) = (gx - sx0, gy - sy0);
                let (bx, by) = (gx - bx0, gy - by0);
                prop_assert_eq!(small.state_xy(x, y), big.state_xy(bx, by));
                let si = y as usize * small.width() + x as usize;
                let bi = by as usize * big.width() + bx as usize;
                prop_assert_eq!(small.center(si), big.center(bi));
                // Clearance counts agree away from the small grid's border (outside reads WALL).
                let r_ok = |r: isize| x >= r && y >= r && x + r < small.width() as isize && y + r < small.height() as isize;
                for r in 1..=3usize {
                    if r_ok(r as isize) {
                        prop_assert_eq!(small.wall_within(x, y, r), big.wall_within(bx, by, r));
                    }
                }
            }
        }
        // The debug view too, when its margin fits in the small grid (the agent keeps 48 cells).
        let fits = small.observed().is_none_or(|(x0, y0, x1, y1)| {
            x0 >= 4 && y0 >= 4 && x1 + 4 < small.width() && y1 + 4 < small.height()
        });
        if fits {
            prop_assert_eq!(small.view(Point::default(), 4), big.view(Point::default(), 4));
        }
    }
}
