//! A frame shaded at memory speed? Every loop of `bench/benches/frame/mod.rs` in one run: the roof
//! (three `memcpy`s of the same bytes), the glam `Vec3` + `f32::powf` hand loops (`h` fixed for
//! a sun; `l` and `h` per pixel for a point light) and the crate's batches (SoA and AoS,
//! directional and point lights, fast and default tiers, 1, 4 and 16 lights), on 1024² sphere
//! normals, Blinn-Phong `α = 100`, `f32`; then the main rows again on a 3840×2160 frame.
//!
//! `cargo bench -p phong-bench --bench frame`; criterion reports pixels per second. `bash
//! tools/instr_per_pixel.sh` gives the same loops' instructions per pixel (callgrind).

#[path = "frame/mod.rs"]
mod frame;

use criterion::{Criterion, SamplingMode, Throughput, criterion_group, criterion_main};
use std::time::Duration;

fn frames(c: &mut Criterion) {
    let s = frame::scene();
    for (w, h) in [(1024, 1024), (3840, 2160)] {
        let mut f = frame::frame(w, h);
        let mut group = c.benchmark_group(format!("frame/{w}x{h}"));
        group
            .throughput(Throughput::Elements(f.len() as u64))
            .measurement_time(Duration::from_secs(2))
            .warm_up_time(Duration::from_millis(300))
            .sample_size(10)
            .sampling_mode(SamplingMode::Flat);
        for (name, run) in frame::loops() {
            if w > 1024 && !frame::BIG.contains(&name) {
                continue;
            }
            group.bench_function(name, |b| b.iter(|| run(&s, &mut f)));
        }
        group.finish();
    }
}

criterion_group!(benches, frames);
criterion_main!(benches);
