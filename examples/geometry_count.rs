//! Fixed per-hit workloads for instruction counts under `valgrind --tool=callgrind`: the
//! geometry a ray tracer computes at one surface point at a time (unit-sphere points seen from
//! a camera at `(0, 0, 3)`, `v` per hit, a sun and an inverse-square lamp, Blinn-Phong at
//! `α = 100`, `f32`), by glam's arithmetic and by the crate's, in one binary.
//!
//! ```sh
//! cargo build --release --example geometry_count
//! for w in none glam-v phong-v glam-ld phong-ld glam-h phong-h glam-hit phong-hit phong-hit-fast; do
//!   valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.$w target/release/examples/geometry_count $w 2>&1 | grep refs
//! done
//! ```
//!
//! (Ir of a workload − Ir of `none`) / hits is the figure per hit in `doc/performance.md`
//! (`bash tools/instr_per_hit.sh` prints the table). Each workload reads its inputs through
//! `black_box` and folds every result into a sink, so nothing is hoisted or left out; the loop
//! and the loads are the same for glam and the crate.

use glam::Vec3 as G;
use phong::batch::{Perspective, View};
use phong::precision::Fast;
use phong::{
    BlinnPhong, Clamped, DirectionalLight, InverseSquare, Light, Material, PointLight, Shader, Vec3,
};
use std::hint::black_box;

/// Points per round: the visible half of the unit sphere on a 256 × 256 grid.
const GRID: usize = 256;
/// Rounds over the points.
const ROUNDS: usize = 16;
const ALPHA: f32 = 100.0;

/// A glam vector as the crate's (a copy of the components, so this needs no Cargo feature).
fn ours(g: G) -> Vec3<f32> {
    Vec3::new(g.x, g.y, g.z)
}

fn points() -> Vec<G> {
    let mut ps = Vec::new();
    for j in 0..GRID {
        for i in 0..GRID {
            let x = (i as f32 + 0.5) / GRID as f32 * 2.0 - 1.0;
            let y = (j as f32 + 0.5) / GRID as f32 * 2.0 - 1.0;
            let r2 = x * x + y * y;
            if r2 < 1.0 {
                ps.push(G::new(x, y, (1.0 - r2).sqrt()));
            }
        }
    }
    ps
}

/// The hand-written shading of one hit (glam + `f32::powf`), as a renderer writes it.
#[inline(always)]
fn glam_hit(p: G, n: G, eye: G, sun: G, lamp: G) -> G {
    let (ka, kd, ks) = (G::splat(0.1), G::new(0.6, 0.2, 0.2), G::splat(0.3));
    let v = (eye - p).normalize();
    let mut c = ka * 0.2;
    // The sun.
    let nl = n.dot(sun);
    if nl > 0.0 {
        let h = (sun + v).normalize();
        c += kd * nl + ks * n.dot(h).max(0.0).powf(ALPHA);
    }
    // The lamp: inverse square.
    let d = lamp - p;
    let dist = d.length();
    let l = d / dist;
    let nl = n.dot(l);
    if nl > 0.0 {
        let h = (l + v).normalize();
        let w = 4.0 / (dist * dist);
        c += (kd * nl + ks * n.dot(h).max(0.0).powf(ALPHA)) * w;
    }
    c
}

// Each workload calls one of these per hit, out of line, so that each is compiled as a
// renderer's per-hit code is (not vectorised across hits by the workload's loop) and the call
// costs the same for glam and the crate.

#[inline(never)]
fn glam_v(e: G, p: G) -> G {
    (e - p).normalize()
}

#[inline(never)]
fn glam_v_or_zero(e: G, p: G) -> G {
    (e - p).normalize_or_zero()
}

#[inline(never)]
fn phong_v(e: Vec3<f32>, p: Vec3<f32>) -> Vec3<f32> {
    (e - p).normalize_or_zero()
}

#[inline(never)]
fn phong_v_perspective(c: &Perspective<f32>, p: Vec3<f32>) -> Vec3<f32> {
    c.v_at(p)
}

#[inline(never)]
fn glam_ld(q: G, p: G) -> (G, f32) {
    let d = q - p;
    let dist = d.length();
    (d / dist, dist)
}

#[inline(never)]
fn phong_ld(q: &PointLight<f32, InverseSquare>, p: Vec3<f32>) -> (Vec3<f32>, f32) {
    q.incident_at(p)
}

#[inline(never)]
fn glam_h(l: G, v: G) -> G {
    (l + v).normalize()
}

#[inline(never)]
fn phong_h(l: Vec3<f32>, v: Vec3<f32>) -> Vec3<f32> {
    Shader::<Clamped, BlinnPhong>::prepare(l, v).h()
}

#[inline(never)]
fn phong_h_fast(l: Vec3<f32>, v: Vec3<f32>) -> Vec3<f32> {
    Shader::<Clamped, BlinnPhong<Fast>>::prepare(l, v).h()
}

#[inline(never)]
fn glam_hit_call(p: G, e: G, s: G, q: G) -> G {
    glam_hit(p, p, e, s, q)
}

#[inline(never)]
fn phong_hit<S: phong::Specular<Params<f32> = phong::Exponent<f32>>>(
    m: &Material<f32>,
    sun: &[DirectionalLight<f32>],
    lamp: &[PointLight<f32, InverseSquare>],
    e: Vec3<f32>,
    p: Vec3<f32>,
) -> phong::Rgb<f32> {
    let v = (e - p).normalize_or_zero();
    Shader::<Clamped, S>::shade_directional(m, sun, v, p)
        + Shader::<Clamped, S>::shade_point(m, lamp, v, p, p)
}

fn main() {
    let w = std::env::args().nth(1).unwrap_or_else(|| "none".into());
    let ps = points();
    let pv: Vec<Vec3<f32>> = ps.iter().map(|&p| ours(p)).collect();
    let eye = G::new(0.0, 0.0, 3.0);
    let sun_dir = G::new(1.0, 1.0, 1.0).normalize();
    let lamp_pos = G::new(2.0, 2.0, 3.0);
    let m = Material::<f32>::new([0.1; 3], [0.6, 0.2, 0.2], [0.3; 3], ALPHA).unwrap();
    let sun = DirectionalLight::new(
        Light::new([0.2; 3], [1.0; 3], [1.0; 3]).unwrap(),
        ours(sun_dir),
    )
    .unwrap();
    let lamp = PointLight::new(
        Light::new([0.0; 3], [4.0; 3], [4.0; 3]).unwrap(),
        ours(lamp_pos),
    )
    .unwrap()
    .with_attenuation(InverseSquare);
    let camera = Perspective::new(ours(eye));
    // The viewer per point, for the halfway workloads.
    let vs: Vec<G> = ps.iter().map(|&p| (eye - p).normalize()).collect();
    let vv: Vec<Vec3<f32>> = vs.iter().map(|&v| ours(v)).collect();
    let mut sink = 0.0f32;
    let mut fold = |x: f32| sink += x;
    let hits = ps.len() * ROUNDS;
    for _ in 0..ROUNDS {
        match w.as_str() {
            "none" => {
                for &p in black_box(&ps) {
                    fold(p.x);
                }
            }
            "glam-v" => {
                let e = black_box(eye);
                for &p in black_box(&ps) {
                    fold(glam_v(e, p).x);
                }
            }
            "glam-v-or-zero" => {
                let e = black_box(eye);
                for &p in black_box(&ps) {
                    fold(glam_v_or_zero(e, p).x);
                }
            }
            "phong-v" => {
                let e = black_box(ours(eye));
                for &p in black_box(&pv) {
                    fold(phong_v(e, p).x);
                }
            }
            "phong-v-perspective" => {
                let c = black_box(camera);
                for &p in black_box(&pv) {
                    fold(phong_v_perspective(&c, p).x);
                }
            }
            "glam-ld" => {
                let q = black_box(lamp_pos);
                for &p in black_box(&ps) {
                    let (l, d) = glam_ld(q, p);
                    fold(l.x + d);
                }
            }
            "phong-ld" => {
                let q = black_box(lamp);
                for &p in black_box(&pv) {
                    let (l, d) = phong_ld(&q, p);
                    fold(l.x + d);
                }
            }
            "glam-h" => {
                let l = black_box(sun_dir);
                for &v in black_box(&vs) {
                    fold(glam_h(l, v).x);
                }
            }
            "phong-h" => {
                let l = black_box(sun.l());
                for &v in black_box(&vv) {
                    fold(phong_h(l, v).x);
                }
            }
            "phong-h-fast" => {
                let l = black_box(sun.l());
                for &v in black_box(&vv) {
                    fold(phong_h_fast(l, v).x);
                }
            }
            "glam-hit" => {
                let (e, s, q) = black_box((eye, sun_dir, lamp_pos));
                for &p in black_box(&ps) {
                    fold(glam_hit_call(p, e, s, q).x);
                }
            }
            "phong-hit" => {
                let (e, s, q) = black_box((ours(eye), [sun], [lamp]));
                for &p in black_box(&pv) {
                    fold(phong_hit::<BlinnPhong>(&m, &s, &q, e, p).r);
                }
            }
            "phong-hit-fast" => {
                let (e, s, q) = black_box((ours(eye), [sun], [lamp]));
                for &p in black_box(&pv) {
                    fold(phong_hit::<BlinnPhong<Fast>>(&m, &s, &q, e, p).r);
                }
            }
            other => panic!("unknown workload {other}"),
        }
    }
    black_box(sink);
    println!("{w}: {hits} hits");
}
