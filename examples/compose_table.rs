//! Prints the ns-per-pixel table of the README's "Composition and batch" section: every
//! composition in `bench/benches/common/mod.rs` as the scalar loop, the array-of-structs batch and
//! the struct-of-arrays batch, on 1024² sphere normals and on a 64×64 tile, beside a glam
//! `Vec3` + `f32::powf` Blinn-Phong loop and a copy of the same bytes (the roof).
//!
//! Each figure is the best of several timed passes (`std::time::Instant`); the tile is shaded
//! 256 times per pass so a pass lasts long enough to time. Run with
//! `cargo run --release --example compose_table`; `cargo bench -p phong-bench --bench compose` measures the
//! same list with criterion.

#[path = "../bench/benches/common/mod.rs"]
mod common;

use common::{Bufs, Run, Scene};
use std::time::Instant;

/// Best-of-`passes` time per pixel, in ns, of `reps` runs of `f` per pass.
fn ns_per_pixel(f: Run, s: &Scene, b: &mut Bufs, reps: usize, passes: usize) -> f64 {
    f(s, b); // warm up caches and page in the outputs
    (0..passes)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f(s, b);
            }
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
        * 1e9
        / (reps * b.len()) as f64
}

fn main() {
    let s = common::scene();
    let mut big = common::sphere(common::BIG);
    let mut tile = common::sphere(common::TILE);
    let mut row = |name: &str, runs: [Run; 3]| {
        let mut cells = Vec::new();
        for (b, reps) in [(&mut big, 1), (&mut tile, 256)] {
            for f in runs {
                cells.push(format!("{:.2}", ns_per_pixel(f, &s, b, reps, 9)));
            }
        }
        println!("| {name} | {} |", cells.join(" | "));
    };
    println!("ns per pixel (f32, best of 9 passes)\n");
    println!(
        "| composition | 1024² scalar | 1024² AoS | 1024² SoA | 64² scalar | 64² AoS | 64² SoA |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for c in common::cases() {
        row(c.name, [c.scalar, c.aos, c.soa]);
    }
    let g: Run = common::glam_blinn_phong;
    row(
        "glam `Vec3` + `f32::powf` Blinn-Phong, 1 sun (same in every column)",
        [g, g, g],
    );
    let c: Run = common::copy;
    row(
        "copy of the same bytes (roof; same in every column)",
        [c, c, c],
    );
}
