//! ns per hit of the per-hit workloads of `bench/benches/per_hit/mod.rs` (the crate's one call per hit
//! at the default and the `Fast` tier, the per-kind calls, per-hit materials) in the same run
//! as the glam hand loop (glam + `f32::powf`): `cargo bench -p phong-bench --bench hit`.
//! Instructions per hit: `examples/hit_count.rs`.

mod per_hit;
use per_hit as hit;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn per_hit(c: &mut Criterion) {
    let s = hit::scene();
    let mut group = c.benchmark_group("hit");
    group
        .throughput(Throughput::Elements(hit::HITS as u64))
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    for name in hit::WORKLOADS {
        group.bench_function(*name, |b| b.iter(|| black_box(hit::run(&s, name))));
    }
    group.finish();
}

criterion_group!(benches, per_hit);
criterion_main!(benches);
