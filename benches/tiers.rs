//! Precision tiers against what users would pick instead, in one binary:
//!
//! - `pow/<α>/<candidate>`: ns per evaluation of `c^α` over 4096 cosines drawn so that `c^α` is
//!   uniform in `(0, 1]` (the lobe's visible range: no candidate gets the underflow fast path
//!   for free), for α ∈ {1, 10, 100, 1000, 10000};
//! - `blinn_phong_1024/<candidate>`: ns per pixel of whole-buffer Blinn-Phong (ambient +
//!   diffuse + specular, one directional light, fixed viewer, α = 100) over 1024² sphere
//!   normals, with the crate's `BlinnPhong::<P>::lobe`, the glam `Vec3` + `f32::powf` loop a
//!   user would write, and a copy of the same buffer as the roof.
//!
//! Run: `cargo bench --bench tiers` (a few minutes; short measurement times).

#[path = "tier_kernels/mod.rs"]
mod common;

use common::*;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use phong::precision::{Exact, Faithful, Fast, Integer, NearMirror, SchlickPow, SphericalGaussian};
use phong::{Exponent, Rgb, Vec3};
use std::time::Duration;

type TierKernel = fn(&[f32], Exponent<f32>, &mut [f32]);
type PlainKernel = fn(&[f32], f32, &mut [f32]);
type ShadeKernel = fn(&Scene, &[Vec3<f32>], &mut [Rgb<f32>]);

const ALPHAS: [f32; 5] = [1.0, 10.0, 100.0, 1000.0, 10000.0];

fn bench_pow(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("pow");
    g.throughput(Throughput::Elements(LEN as u64));
    for alpha in ALPHAS {
        let c = cosines(alpha);
        let mut out = vec![0.0f32; LEN];
        let a = Exponent::new(alpha).unwrap();
        let tiers: [(&str, TierKernel); 7] = [
            ("faithful", tier::<Faithful>),
            ("exact", tier::<Exact>),
            ("fast", tier::<Fast>),
            ("integer", integer_for(alpha)),
            ("spherical_gaussian", tier::<SphericalGaussian>),
            ("schlick", tier::<SchlickPow>),
            ("near_mirror_fast", tier::<NearMirror<Fast>>),
        ];
        for (name, f) in tiers {
            g.bench_with_input(BenchmarkId::new(name, alpha), &c, |b, c| {
                b.iter(|| f(black_box(c), black_box(a), &mut out));
            });
        }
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

fn bench_buffer(cr: &mut Criterion) {
    let raw = sphere_normals();
    let normals: Vec<Vec3<f32>> = raw.iter().map(|&a| Vec3::from(a)).collect();
    let gnormals: Vec<glam::Vec3> = raw.iter().map(|&a| glam::Vec3::from(a)).collect();
    let mut out = vec![Rgb::<f32>::BLACK; SIDE * SIDE];
    let mut gout = vec![glam::Vec3::ZERO; SIDE * SIDE];
    let s = scene();
    let mut g = cr.benchmark_group("blinn_phong_1024");
    g.throughput(Throughput::Elements((SIDE * SIDE) as u64));
    let tiers: [(&str, ShadeKernel); 7] = [
        ("faithful", shade_crate::<Faithful>),
        ("exact", shade_crate::<Exact>),
        ("fast", shade_crate::<Fast>),
        ("integer_100", shade_crate::<Integer<100>>),
        ("spherical_gaussian", shade_crate::<SphericalGaussian>),
        ("schlick", shade_crate::<SchlickPow>),
        ("near_mirror_fast", shade_crate::<NearMirror<Fast>>),
    ];
    for (name, f) in tiers {
        g.bench_function(name, |b| b.iter(|| f(&s, black_box(&normals), &mut out)));
    }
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
