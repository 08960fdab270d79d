//! Fixed workloads for instruction counts under `valgrind --tool=callgrind` (load-independent,
//! unlike the timings of `pictures/src/bin/tradeoff.rs`):
//!
//! ```sh
//! cargo build --release --example pow_count
//! for w in none faithful faithful-scalar std libm fast soa-default glam; do
//!   valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.$w target/release/examples/pow_count $w 2>&1 | grep refs
//! done
//! ```
//!
//! Each workload runs its loop `ROUNDS` times over the same inputs as the table (4096 cosines at
//! α = 100; the 1024² sphere-normal buffer); `none` only builds the inputs. (Ir of a workload −
//! Ir of `none`) / evaluations is the figure in `doc/precision.md`.
//!
//! The frame loops of `bench/benches/frame/mod.rs` (`loops()`: the roof, the glam loops, the crate's
//! batches) are workloads too: `pow_count <loop>` shades the 1024² frame once with it, and
//! `pow_count frame-none` only builds that frame. `bash tools/instr_per_pixel.sh` runs every
//! one of them under callgrind and prints instructions per pixel. With `REPS=n` in the
//! environment a frame loop shades the frame `n` times, for a sampling profiler where
//! callgrind cannot run (AVX-512): `REPS=300 perf record target/native/release/examples/pow_count
//! aos-dir-fast`, then `perf annotate`.

#[path = "../bench/benches/tier_kernels/mod.rs"]
mod common;
#[path = "../bench/benches/frame/mod.rs"]
mod frame;

use common::*;
use phong::precision::{Faithful, Fast, Pow};
use phong::{Exponent, Vec3};
use std::hint::black_box;

const ROUNDS: usize = 64;

#[inline(never)]
fn faithful_call(c: f32, a: Exponent<f32>) -> f32 {
    Faithful::pow(c, a)
}

fn main() {
    let w = std::env::args().nth(1).unwrap_or_else(|| "none".into());
    if w == "frame-none" || frame::loops().iter().any(|(name, _)| *name == w) {
        let s = frame::scene();
        let mut f = frame::frame(1024, 1024);
        if let Some((_, run)) = frame::loops().into_iter().find(|(name, _)| *name == w) {
            let reps: usize = std::env::var("REPS")
                .ok()
                .and_then(|r| r.parse().ok())
                .unwrap_or(1);
            for _ in 0..reps {
                run(&s, &mut f);
            }
        }
        black_box((&f.r, &f.out, &f.gout));
        println!("{w}: {} pixels", f.len());
        return;
    }
    let alpha = 100.0f32;
    let a = Exponent::new(alpha).unwrap();
    let cos = cosines(alpha);
    let mut out = vec![0.0f32; LEN];
    let raw = sphere_normals();
    let s = scene();
    let (m, dl) = soa_scene(&s);
    let nx: Vec<f32> = raw.iter().map(|v| v[0]).collect();
    let ny: Vec<f32> = raw.iter().map(|v| v[1]).collect();
    let nz: Vec<f32> = raw.iter().map(|v| v[2]).collect();
    let gnormals: Vec<glam::Vec3> = raw.iter().map(|&v| glam::Vec3::from(v)).collect();
    let (mut r, mut g, mut b) = (
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
    );
    let mut gout = vec![glam::Vec3::ZERO; nx.len()];
    let _ = Vec3::<f32>::Z;
    let (evals, label) = match w.as_str() {
        "none" => (0, "nothing"),
        "faithful" => {
            for _ in 0..ROUNDS {
                tier::<Faithful>(black_box(&cos), a, &mut out);
            }
            (ROUNDS * LEN, "pow evaluations")
        }
        "faithful-scalar" => {
            for _ in 0..ROUNDS {
                for (o, &c) in out.iter_mut().zip(black_box(&cos)) {
                    *o = faithful_call(c, a);
                }
            }
            (ROUNDS * LEN, "pow evaluations")
        }
        "fast" => {
            for _ in 0..ROUNDS {
                tier::<Fast>(black_box(&cos), a, &mut out);
            }
            (ROUNDS * LEN, "pow evaluations")
        }
        "std" => {
            for _ in 0..ROUNDS {
                std_powf(black_box(&cos), alpha, &mut out);
            }
            (ROUNDS * LEN, "pow evaluations")
        }
        "libm" => {
            for _ in 0..ROUNDS {
                libm_powf(black_box(&cos), alpha, &mut out);
            }
            (ROUNDS * LEN, "pow evaluations")
        }
        "soa-default" => {
            shade_soa_default(
                &m,
                &dl,
                [black_box(&nx), &ny, &nz],
                [&mut r, &mut g, &mut b],
            );
            (nx.len(), "pixels")
        }
        "glam" => {
            shade_glam(&s, black_box(&gnormals), &mut gout);
            (nx.len(), "pixels")
        }
        other => panic!("unknown workload {other}"),
    };
    black_box((&out, &r, &gout));
    println!("{w}: {evals} {label}");
}
