//! Precision tiers against what users would pick instead, in one binary:
//!
//! - `pow/<candidate>/<α>`: ns per evaluation of `c^α` over 4096 cosines drawn so that `c^α` is
//!   uniform in `(0, 1]` (the lobe's visible range: no candidate gets the underflow fast path
//!   for free), for α ∈ {1, 10, 100, 1000, 10000}, for every tier of `phong::registry` (named
//!   by type: `Fast`, `NearMirror<Fast>`, `Integer<8>`, which raises to its own `N = 8` at
//!   every `α`; the near-mirror tiers in their `(1 − x)^α` form on `x = 1 − c`) and for `f32::powf`, `libm::powf` and micromath's `powf`;
//! - `blinn_phong_1024/<candidate>`: ns per pixel of whole-buffer Blinn-Phong (ambient +
//!   diffuse + specular, one directional light, fixed viewer, α = 100) over 1024² sphere
//!   normals, with the crate's `BlinnPhong::<P>::lobe` for every registered tier `P`, the glam `Vec3` + `f32::powf` loop a
//!   user would write, and a copy of the same buffer as the roof.
//!
//! Run: `cargo bench -p phong-bench --bench tiers` (a few minutes; short measurement times).

#[path = "tier_kernels/mod.rs"]
mod common;

use common::*;
use criterion::measurement::WallTime;
use criterion::{
    BenchmarkGroup, BenchmarkId, Criterion, Throughput, black_box, criterion_group, criterion_main,
};
use phong::registry::{self, TierVisitor};
use phong::{Exponent, Pow, Rgb, Vec3};
use phong_support::tiers::label;
use std::time::Duration;

type PlainKernel = fn(&[f32], f32, &mut [f32]);

const ALPHAS: [f32; 5] = [1.0, 10.0, 100.0, 1000.0, 10000.0];

/// `pow/<α>/<tier>` for every registered tier (a tier whose exponent is fixed by its type,
/// `Integer<N>`, raises to its own `N` at every `α`).
struct PowGroup<'a, 'g> {
    g: &'a mut BenchmarkGroup<'g, WallTime>,
    alpha: f32,
    c: &'a [f32],
    /// `1 − c`, for the near-mirror tiers (timed in their `(1 − x)^α` form).
    x: &'a [f32],
    out: &'a mut [f32],
}

impl TierVisitor for PowGroup<'_, '_> {
    fn visit<P: Pow>(&mut self) {
        let a = Exponent::new(self.alpha).unwrap();
        let out = &mut *self.out;
        let id = BenchmarkId::new(label::<P>().to_string(), self.alpha);
        if P::NEAR_MIRROR {
            self.g.bench_with_input(id, self.x, |b, x| {
                b.iter(|| one_minus::<P>(black_box(x), black_box(a), out));
            });
        } else {
            self.g.bench_with_input(id, self.c, |b, c| {
                b.iter(|| tier::<P>(black_box(c), black_box(a), out));
            });
        }
    }
}

fn bench_pow(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("pow");
    g.throughput(Throughput::Elements(LEN as u64));
    for alpha in ALPHAS {
        let c = cosines(alpha);
        let x: Vec<f32> = c.iter().map(|&c| 1.0 - c).collect();
        let mut out = vec![0.0f32; LEN];
        registry::for_each_tier(&mut PowGroup {
            g: &mut g,
            alpha,
            c: &c,
            x: &x,
            out: &mut out,
        });
        let others: [(&str, PlainKernel); 3] = [
            ("std_f32_powf", std_powf),
            ("libm_powf", libm_powf),
            ("micromath_powf", micromath_powf),
        ];
        for (name, f) in others {
            g.bench_with_input(BenchmarkId::new(name, alpha), &c, |b, c| {
                b.iter(|| f(black_box(c), black_box(alpha), &mut out));
            });
        }
    }
    g.finish();
}

/// `blinn_phong_1024/<tier>` for every registered tier.
struct BufferGroup<'a, 'g> {
    g: &'a mut BenchmarkGroup<'g, WallTime>,
    s: &'a Scene,
    normals: &'a [Vec3<f32>],
    out: &'a mut [Rgb<f32>],
}

impl TierVisitor for BufferGroup<'_, '_> {
    fn visit<P: Pow>(&mut self) {
        let (s, normals, out) = (self.s, self.normals, &mut *self.out);
        self.g.bench_function(label::<P>().to_string(), |b| {
            b.iter(|| shade_crate::<P>(s, black_box(normals), out));
        });
    }
}

fn bench_buffer(cr: &mut Criterion) {
    let raw = sphere_normals();
    let normals: Vec<Vec3<f32>> = raw.iter().map(|&a| Vec3::from(a)).collect();
    let gnormals: Vec<glam::Vec3> = raw.iter().map(|&a| glam::Vec3::from(a)).collect();
    let mut out = vec![Rgb::<f32>::BLACK; SIDE * SIDE];
    let mut gout = vec![glam::Vec3::ZERO; SIDE * SIDE];
    let s = scene();
    let mut g = cr.benchmark_group("blinn_phong_1024");
    g.throughput(Throughput::Elements((SIDE * SIDE) as u64));
    registry::for_each_tier(&mut BufferGroup {
        g: &mut g,
        s: &s,
        normals: &normals,
        out: &mut out,
    });
    g.bench_function("glam_std_powf", |b| {
        b.iter(|| shade_glam(&s, black_box(&gnormals), &mut gout));
    });
    g.bench_function("copy_roof", |b| {
        b.iter(|| copy_roof(black_box(&gnormals), &mut gout));
    });
    g.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(800))
}

criterion_group! {
    name = benches;
    config = config();
    targets = bench_pow, bench_buffer
}
criterion_main!(benches);
