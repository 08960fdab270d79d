//! ns per pixel of every composition in `bench/benches/common/mod.rs` (scalar loop, AoS and SoA
//! batch) on 1024² sphere normals and on a 64×64 tile, in the same run as a glam `Vec3` +
//! `f32::powf` Blinn-Phong loop and a copy of the same bytes (the roof).
//!
//! `cargo bench -p phong-bench --bench compose`; criterion reports elements (pixels) per second. For the
//! README's table, `cargo run --release --example compose_table` times the same list.

mod common;

use criterion::{Criterion, SamplingMode, Throughput, criterion_group, criterion_main};
use std::time::Duration;

fn compose(c: &mut Criterion) {
    let s = common::scene();
    for (label, side) in [("1024x1024", common::BIG), ("64x64", common::TILE)] {
        let mut b = common::sphere(side);
        let mut group = c.benchmark_group(format!("compose/{label}"));
        group
            .throughput(Throughput::Elements(b.len() as u64))
            .measurement_time(Duration::from_secs(2))
            .warm_up_time(Duration::from_millis(500))
            .sample_size(20)
            // Flat: the same iteration count per sample, so the slow (exact-tier, 1024²) cases
            // need 20 passes, not criterion's linear 1 + 2 + … + 20.
            .sampling_mode(SamplingMode::Flat);
        for case in common::cases() {
            for (form, f) in [
                ("scalar", case.scalar),
                ("aos", case.aos),
                ("soa", case.soa),
            ] {
                group.bench_function(format!("{} [{form}]", case.name), |bench| {
                    bench.iter(|| f(&s, &mut b));
                });
            }
        }
        group.bench_function("glam Vec3 + f32::powf Blinn-Phong", |bench| {
            bench.iter(|| common::glam_blinn_phong(&s, &mut b));
        });
        group.bench_function("copy (roof)", |bench| {
            bench.iter(|| common::copy(&s, &mut b));
        });
        group.finish();
    }
}

criterion_group!(benches, compose);
criterion_main!(benches);
