//! Per-hit shading against a glam hand loop (glam + `f32::powf`) in one binary: unit-sphere
//! points seen from a camera at (0, 0, 3), `v` per hit, Blinn-Phong α = 100 in `f32`, under a
//! sun and an inverse-square lamp (`*-2`) or a sun, 8 lamps and a spot (`*-10`); the
//! workloads are those of `bench/benches/per_hit/mod.rs`.
//!
//! Instructions per hit (load-independent), one workload per run:
//!
//! ```sh
//! cargo build --release --features glam --example hit_count
//! for w in none glam-2 phong-2 phong-2-fast old-2 glam-10 phong-10 phong-10-fast material-new material-swap gbuffer-2 gbuffer-2-fast gbuffer-2-passes; do
//!   valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.$w target/release/examples/hit_count $w 2>&1 | grep refs
//! done
//! ```
//!
//! (Ir of a workload − Ir of `none`) / (`PASSES` × `HITS`) is its instructions per hit;
//! `hit_count table` prints the table from those runs' files (`/tmp/cg.<workload>`).
//! `hit_count rounds` times every workload in alternating rounds instead (best of 9 rounds
//! per workload, ratios to the glam loop, with `uptime` printed beside them).

#[path = "../bench/benches/per_hit/mod.rs"]
mod hit;

use std::hint::black_box;
use std::time::Instant;

/// Passes over the hits per run under callgrind.
const PASSES: usize = 16;

fn uptime() -> String {
    std::process::Command::new("uptime")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|_| "uptime unavailable".into())
}

/// Total instructions (`summary:`) of a callgrind output file.
fn ir(path: &str) -> Option<f64> {
    let text = std::fs::read_to_string(path).ok()?;
    let line = text.lines().find(|l| l.starts_with("summary:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let w = std::env::args().nth(1).unwrap_or_else(|| "none".into());
    let s = hit::scene();
    // The two sides shade the same light: their sums agree to rounding.
    for (a, b) in [
        ("glam-2", "phong-2"),
        ("glam-10", "phong-10"),
        ("glam-2", "old-2"),
        ("glam-2", "gbuffer-2"),
        ("glam-2", "gbuffer-2-passes"),
    ] {
        let (x, y) = (hit::run(&s, a).unwrap(), hit::run(&s, b).unwrap());
        assert!(
            ((x - y).abs() / x.abs()).max_element() < 1e-4,
            "{a} {x} against {b} {y}"
        );
    }
    match w.as_str() {
        "table" => {
            let base = ir("/tmp/cg.none").expect("run `hit_count none` under callgrind first");
            let per = |name: &str| {
                ir(&format!("/tmp/cg.{name}")).map(|x| (x - base) / (PASSES * hit::HITS) as f64)
            };
            println!("| workload | instructions per hit | × glam |");
            println!("|---|---:|---:|");
            for name in hit::WORKLOADS {
                let glam = per(if name.ends_with("10") || name.ends_with("10-fast") {
                    "glam-10"
                } else {
                    "glam-2"
                });
                if let (Some(x), Some(g)) = (per(name), glam) {
                    println!("| {name} | {x:.1} | {:.2} |", x / g);
                }
            }
        }
        "rounds" => {
            println!("{}", uptime());
            let mut best = vec![f64::INFINITY; hit::WORKLOADS.len()];
            for _ in 0..9 {
                for (k, name) in hit::WORKLOADS.iter().enumerate() {
                    let t = Instant::now();
                    for _ in 0..PASSES {
                        black_box(hit::run(&s, name));
                    }
                    let ns = t.elapsed().as_secs_f64() * 1e9 / (PASSES * hit::HITS) as f64;
                    best[k] = best[k].min(ns);
                }
            }
            println!("| workload | ns per hit (best of 9 alternating rounds) | × glam |");
            println!("|---|---:|---:|");
            for (k, name) in hit::WORKLOADS.iter().enumerate() {
                let g = if name.contains("10") { 4 } else { 0 };
                println!("| {name} | {:.2} | {:.2} |", best[k], best[k] / best[g]);
            }
            println!("{}", uptime());
        }
        name => {
            let mut acc = glam::Vec3::ZERO;
            for _ in 0..PASSES {
                acc += hit::run(&s, name).unwrap_or_else(|| panic!("no workload {name}"));
            }
            black_box(acc);
            println!("{name}: {} hits", PASSES * hit::HITS);
        }
    }
}
