//! Format throughput: parsing and writing the built-in default lab, and importing the shared
//! 16 × 16 and 32 × 32 micromouse mazes when `../shared` is present.
//! Run: `cargo bench -p rato-sim --bench format`.

use criterion::{criterion_group, criterion_main, Criterion};
use rato_sim::format::{
    default_maze, parse_lab, parse_micromouse, write_lab, MicromouseOptions, DEFAULT_LAB_XML,
};
use std::hint::black_box;

fn formats(c: &mut Criterion) {
    c.bench_function("parse_lab_default", |b| {
        b.iter(|| parse_lab("d", black_box(DEFAULT_LAB_XML)).map(|p| p.value.walls.len()))
    });
    let lab = default_maze().lab;
    c.bench_function("write_lab_default", |b| {
        b.iter(|| write_lab(black_box(&lab)).len())
    });
    let shared =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/micromouse");
    for (name, rel) in [
        ("parse_micromouse_16x16", "classic/japan2000.txt"),
        ("parse_micromouse_32x32", "halfsize/japan2010hef.txt"),
    ] {
        if let Ok(text) = std::fs::read_to_string(shared.join(rel)) {
            let opts = MicromouseOptions::default();
            c.bench_function(name, |b| {
                b.iter(|| {
                    parse_micromouse("m", black_box(&text), &opts).map(|p| p.value.lab.walls.len())
                })
            });
        }
    }
}

criterion_group!(benches, formats);
criterion_main!(benches);
