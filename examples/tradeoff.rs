//! The speed-against-accuracy table of the README, measured in one run:
//!
//! ```sh
//! cargo run --release --example tradeoff
//! ```
//!
//! Rows: every tier of `phong::registry` (named by type; the near-mirror tiers in their
//! `(1 − x)^α` form, the default tier also as one non-inlined call per evaluation), then
//! `f32::powf`, `libm::powf` and micromath's `powf`.
//!
//! Errors: every 257th `f32` in `[0, 1]` and every `f32` in `[1 − 2⁻¹⁰, 1]`, for
//! α ∈ {1, 10, 100, 1000, 10⁴}, against `f64` at the tier's effective exponent
//! (`Pow::effective_exponent`: `Integer<N>` raises to its own `N` whatever `α`, so its row is
//! `c^N`, timed as such). The maximum
//! relative error is taken where the exact `c^α ≥ 2⁻³²` (the fast tier's flush threshold; below
//! it every candidate's absolute error is under `2⁻³²`), the maximum absolute error everywhere.
//!
//! Timings: ns per evaluation over 4096 cosines with `c^α` uniform in `(0, 1]` at α = 100, and
//! ns per pixel of whole-buffer Blinn-Phong on 1024² sphere normals (α = 100) beside the glam
//! `Vec3` + `f32::powf` loop, the crate's struct-of-arrays batch at the default tier
//! (`Shader<Clamped, BlinnPhong>::shade_directional_soa`) and a plain copy of the buffer. The machine is shared and loaded,
//! so every figure is the best of many rounds, and the candidates are interleaved within each
//! round (a burst of load hits all of them alike). A last pair of rows times the glam loop and
//! the default-tier batch on normals that all lie in the highlight, where the batch finds no
//! chunk of pixels whose lobes are all `+0` to leave out: its worst case.

#[path = "../bench/benches/tier_kernels/mod.rs"]
mod common;

use common::*;
use micromath::F32Ext;
use phong::precision::Pow;
use phong::registry::{self, TierVisitor};
use phong::{Exponent, Rgb, Vec3};
use phong_support::tiers::{is_default, label};
use phong_support::ulps::f32_ulp_at;
use std::hint::black_box;
use std::time::Instant;

const ALPHAS: [f32; 5] = [1.0, 10.0, 100.0, 1000.0, 10000.0];
const REL_FROM: f64 = 1.0 / 4_294_967_296.0; // 2^-32

fn bases() -> Vec<f32> {
    let mut v: Vec<f32> = (0..=1.0f32.to_bits())
        .step_by(257)
        .map(f32::from_bits)
        .collect();
    let lo = (1.0f32 - 1.0 / 1024.0).to_bits();
    v.extend((lo..=1.0f32.to_bits()).map(f32::from_bits));
    v
}

/// One candidate for the error sweep: `c^α` (or, for the near-mirror form, `(1 − x)^α` with
/// `x = 1 − c` rounded to `f32`, against its own exact reference), and the exponent its
/// reference is taken at for the table's `α` (`Pow::effective_exponent`: `N` for `Integer<N>`).
#[derive(Clone, Copy)]
enum Eval {
    Plain(Scalar, fn(f64) -> f64),
    OneMinus(Scalar, fn(f64) -> f64),
}

fn tier_fn<P: Pow>(c: f32, a: f32) -> f32 {
    P::pow(c, Exponent::new(a).unwrap())
}
fn one_minus_fn<P: Pow>(x: f32, a: f32) -> f32 {
    P::pow_one_minus(x, Exponent::new(a).unwrap())
}
fn same(a: f64) -> f64 {
    a
}
fn std_fn(c: f32, a: f32) -> f32 {
    c.powf(a)
}
fn libm_fn(c: f32, a: f32) -> f32 {
    libm::powf(c, a)
}
fn micromath_fn(c: f32, a: f32) -> f32 {
    F32Ext::powf(c, a)
}

/// (max abs error, max rel error and max error in ulps of `f32` at the exact value, both
/// where the exact value is at least 2^-32).
fn errors(eval: Eval, bases: &[f32]) -> (f64, f64, f64) {
    let (mut abs, mut rel, mut ulps) = (0.0f64, 0.0f64, 0.0f64);
    for &a in &ALPHAS {
        for &c in bases {
            let (got, exact) = match eval {
                Eval::Plain(f, power) => {
                    let a64 = power(f64::from(a));
                    let e = if c > 0.0 { f64::from(c).powf(a64) } else { 0.0 };
                    (f(c, a), e)
                }
                Eval::OneMinus(f, power) => {
                    let a64 = power(f64::from(a));
                    let x = (1.0 - f64::from(c)) as f32;
                    let e = if x < 1.0 {
                        (a64 * (-f64::from(x)).ln_1p()).exp()
                    } else {
                        0.0
                    };
                    (f(x, a), e)
                }
            };
            let got = f64::from(got);
            let err = if got.is_finite() {
                (got - exact).abs()
            } else {
                f64::INFINITY
            };
            abs = abs.max(err);
            if exact >= REL_FROM {
                ulps = ulps.max(err / f32_ulp_at(exact));
                rel = rel.max(err / exact);
            }
        }
    }
    (abs, rel, ulps)
}

/// One call at a time (not inlined, so not vectorised): the scalar cost of a tier.
#[inline(never)]
fn scalar_call<P: Pow>(c: f32, a: Exponent<f32>) -> f32 {
    P::pow(c, a)
}

#[inline(never)]
fn scalar<P: Pow>(c: &[f32], a: Exponent<f32>, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = scalar_call::<P>(c, a);
    }
}

type Kernel = Box<dyn Fn(&[f32], &mut [f32])>;
type Shade = fn(&Scene, &[Vec3<f32>], &mut [Rgb<f32>]);
type Scalar = fn(f32, f32) -> f32;

/// The table's rows for every registered tier, in the registry's order: the near-mirror tiers
/// in their `(1 − x)^α` form on `x = 1 − c`, the default tier also as scalar calls.
struct TierRows {
    a: Exponent<f32>,
    x: std::rc::Rc<Vec<f32>>,
    rows: Vec<(String, Eval, Kernel)>,
}

impl TierVisitor for TierRows {
    fn visit<P: Pow>(&mut self) {
        let (a, name) = (self.a, label::<P>());
        let power = P::effective_exponent;
        if P::NEAR_MIRROR {
            let x = self.x.clone();
            self.rows.push((
                format!("{name} ((1-x)^a)"),
                Eval::OneMinus(one_minus_fn::<P>, power),
                Box::new(move |_, o| one_minus::<P>(&x, a, o)),
            ));
            return;
        }
        let default = if is_default::<P>() { " (default)" } else { "" };
        self.rows.push((
            format!("{name}{default}"),
            Eval::Plain(tier_fn::<P>, power),
            Box::new(move |c, o| tier::<P>(c, a, o)),
        ));
        if is_default::<P>() {
            self.rows.push((
                format!("{name}, scalar calls (not inlined)"),
                Eval::Plain(tier_fn::<P>, power),
                Box::new(move |c, o| scalar::<P>(c, a, o)),
            ));
        }
    }
}

/// Whole-buffer Blinn-Phong for every registered tier.
struct BufferLoops(Vec<(String, Shade)>);

impl TierVisitor for BufferLoops {
    fn visit<P: Pow>(&mut self) {
        let default = if is_default::<P>() { " (default)" } else { "" };
        self.0.push((
            format!("BlinnPhong<{}>{default}", label::<P>()),
            shade_crate::<P>,
        ));
    }
}

fn main() {
    let bases = bases();
    let alpha = 100.0f32;
    let a = Exponent::new(alpha).unwrap();
    let cos = cosines(alpha);
    let x: Vec<f32> = cos.iter().map(|&c| 1.0 - c).collect();

    // (name, error evaluation, timed kernel at α = 100)
    let mut tiers = TierRows {
        a,
        x: std::rc::Rc::new(x),
        rows: Vec::new(),
    };
    registry::for_each_tier(&mut tiers);
    let mut rows = tiers.rows;
    let others: [(&str, Scalar, Kernel); 3] = [
        (
            "f32::powf (std)",
            std_fn,
            Box::new(move |c, o| std_powf(c, alpha, o)),
        ),
        (
            "libm::powf",
            libm_fn,
            Box::new(move |c, o| libm_powf(c, alpha, o)),
        ),
        (
            "micromath F32Ext::powf",
            micromath_fn,
            Box::new(move |c, o| micromath_powf(c, alpha, o)),
        ),
    ];
    let first_other = rows.len();
    rows.extend(
        others
            .into_iter()
            .map(|(name, f, k)| (name.to_string(), Eval::Plain(f, same), k)),
    );

    // Timings first (interleaved, best of ROUNDS), then the error sweeps.
    const ROUNDS: usize = 400;
    let mut out = vec![0.0f32; LEN];
    let mut best = vec![f64::INFINITY; rows.len()];
    for round in 0..ROUNDS {
        for k in 0..rows.len() {
            let i = (k + round) % rows.len();
            let t = Instant::now();
            (rows[i].2)(black_box(&cos), &mut out);
            black_box(&out);
            best[i] = best[i].min(t.elapsed().as_secs_f64() * 1e9 / LEN as f64);
        }
    }
    let (std_ns, libm_ns) = (best[first_other], best[first_other + 1]);

    println!(
        "pow: c^a for c in [0, 1], f32; errors over a in {{1, 10, 100, 1000, 1e4}}, timing at a = 100"
    );
    println!(
        "(max rel error and ulps where the exact value >= 2^-32; best of {ROUNDS} interleaved rounds)"
    );
    println!();
    println!(
        "| tier | max abs error | max rel error | max ulps (f32) | ns/eval | vs libm::powf | vs f32::powf |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (i, (name, eval, _)) in rows.iter().enumerate() {
        let (abs, rel, ulps) = errors(*eval, &bases);
        println!(
            "| {name} | {abs:.2e} | {rel:.2e} | {ulps:.3} | {:.2} | {:.1}x | {:.2}x |",
            best[i],
            libm_ns / best[i],
            std_ns / best[i]
        );
    }

    // Whole-buffer Blinn-Phong.
    let raw = sphere_normals();
    let normals: Vec<Vec3<f32>> = raw.iter().map(|&a| Vec3::from(a)).collect();
    let gnormals: Vec<glam::Vec3> = raw.iter().map(|&a| glam::Vec3::from(a)).collect();
    let mut rgb = vec![Rgb::<f32>::BLACK; SIDE * SIDE];
    let mut gout = vec![glam::Vec3::ZERO; SIDE * SIDE];
    let s = scene();
    let mut loops = BufferLoops(Vec::new());
    registry::for_each_tier(&mut loops);
    let loops = loops.0;
    // The batch API at the default tier, struct of arrays.
    let (m, dl) = soa_scene(&s);
    let nx: Vec<f32> = raw.iter().map(|a| a[0]).collect();
    let ny: Vec<f32> = raw.iter().map(|a| a[1]).collect();
    let nz: Vec<f32> = raw.iter().map(|a| a[2]).collect();
    let (mut or, mut og, mut ob) = (
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
    );
    const BUF_ROUNDS: usize = 9;
    let n = loops.len() + 3;
    let mut bbest = vec![f64::INFINITY; n];
    let px = (SIDE * SIDE) as f64;
    for round in 0..BUF_ROUNDS {
        for k in 0..n {
            let i = (k + round) % n;
            let t = Instant::now();
            if i < loops.len() {
                (loops[i].1)(&s, black_box(&normals), &mut rgb);
                black_box(&rgb);
            } else if i == loops.len() {
                shade_glam(&s, black_box(&gnormals), &mut gout);
                black_box(&gout);
            } else if i == loops.len() + 2 {
                shade_soa_default(
                    &m,
                    &dl,
                    [black_box(&nx), &ny, &nz],
                    [&mut or, &mut og, &mut ob],
                );
                black_box(&or);
            } else {
                copy_roof(black_box(&gnormals), &mut gout);
                black_box(&gout);
            }
            bbest[i] = bbest[i].min(t.elapsed().as_secs_f64() * 1e9 / px);
        }
    }
    let (glam_ns, copy_ns) = (bbest[loops.len()], bbest[loops.len() + 1]);
    println!();
    println!(
        "Whole-buffer Blinn-Phong, 1024^2 sphere normals, a = 100, f32 RGB out (best of {BUF_ROUNDS} interleaved rounds)"
    );
    println!();
    println!("| loop | ns/pixel | vs copy roof | vs glam + f32::powf |");
    println!("|---|---|---|---|");
    let names = loops.iter().map(|l| l.0.as_str()).chain([
        "glam Vec3 + f32::powf",
        "copy of the buffer (roof)",
        "Shader<Clamped, BlinnPhong> (default) shade_directional_soa",
    ]);
    for (i, name) in names.enumerate() {
        println!(
            "| {name} | {:.2} | {} | {} |",
            bbest[i],
            versus(copy_ns, bbest[i]),
            versus(glam_ns, bbest[i])
        );
    }

    // The worst case for the batch: every pixel in the highlight, so no chunk of pixels is
    // dark (the sphere's normals pulled to within 19.5° of h: n' = (n + 3h)/|n + 3h|, where
    // (n'·h)^100 ≥ 0.0029, far above the default tier's cut) and every pixel raises its `pow`.
    let h = glam::Vec3::from(s.h);
    let lit: Vec<glam::Vec3> = gnormals
        .iter()
        .map(|&n| (n + 3.0 * h).normalize())
        .collect();
    let (lx, ly, lz): (Vec<f32>, Vec<f32>, Vec<f32>) = (
        lit.iter().map(|n| n.x).collect(),
        lit.iter().map(|n| n.y).collect(),
        lit.iter().map(|n| n.z).collect(),
    );
    let mut wbest = [f64::INFINITY; 2];
    for round in 0..BUF_ROUNDS {
        for k in 0..2 {
            let i = (k + round) % 2;
            let t = Instant::now();
            if i == 0 {
                shade_glam(&s, black_box(&lit), &mut gout);
                black_box(&gout);
            } else {
                shade_soa_default(
                    &m,
                    &dl,
                    [black_box(&lx), &ly, &lz],
                    [&mut or, &mut og, &mut ob],
                );
                black_box(&or);
            }
            wbest[i] = wbest[i].min(t.elapsed().as_secs_f64() * 1e9 / px);
        }
    }
    println!();
    println!(
        "The same, every pixel in the highlight (normals within 19.5 degrees of h: no dark chunk)"
    );
    println!();
    println!("| loop | ns/pixel | vs glam + f32::powf |");
    println!("|---|---|---|");
    println!(
        "| glam Vec3 + f32::powf | {:.2} | {} |",
        wbest[0],
        versus(wbest[0], wbest[0])
    );
    println!(
        "| Shader<Clamped, BlinnPhong> (default) shade_directional_soa | {:.2} | {} |",
        wbest[1],
        versus(wbest[0], wbest[1])
    );
}

/// A loop that takes `ns` per pixel against one that takes `other_ns`, as a ratio of at least
/// one: "1.59x faster", "4.76x slower", or "1.00x" (the same to two digits).
fn versus(other_ns: f64, ns: f64) -> String {
    let r = other_ns / ns;
    if format!("{r:.2}") == "1.00" {
        "1.00x".to_string()
    } else if r > 1.0 {
        format!("{r:.2}x faster")
    } else {
        format!("{:.2}x slower", 1.0 / r)
    }
}
