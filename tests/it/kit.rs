//! The test kit (`phong::kit`) run, with proptest-generated and shrunk inputs, against the
//! crate's own shaders, BRDFs, halfway vector and reflection (they pass) and against
//! deliberately wrong ones (each is caught, by the invariant that names its mistake).
//!
//! Passing runs draw from a fresh seed each time; the wrong functions run with a fixed seed so
//! that "is caught" is deterministic. The tests after the separator run the kit's fixed edge
//! set before the random cases (`kit::run_with_edges`) and show that the mistakes it is built
//! for (a tilted lobe axis, NaN from `exp(α·ln c)` at `α = 0`, a wrong exponent against a
//! reference) are caught for each of 20 seeds, and what the reports say.
#![cfg(feature = "proptest")]

use phong::albedo::{Frame, GaussLegendre};
use phong::invariants::Violation;
use phong::kit::{self, Case, Failure};
use phong::normalized::{
    blinn_phong_brdf, blinn_phong_normalization, blinn_phong_normalization_approx, lambert_brdf,
    phong_brdf, phong_normalization,
};
use phong::tolerance::Tolerance;
use phong::{
    BlinnPhong, Clamped, Exponent, Float, Light, Material, NoDiffuse, NoSpecular, Phong, Rgb,
    TwoSided, Vec3, blinn_phong, blinn_phong_lobe, halfway, phong, phong_lobe, reflect,
    reflect_incident,
};
use phong_support::shade::shade_once as by_type;
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, RngSeed};

/// A shader and a BRDF as the kit calls them.
type ShaderFn<'a, T> = dyn Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T> + 'a;
type BrdfFn<'a, T> = dyn Fn(&Material<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T> + 'a;

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

fn fixed(cases: u32) -> Config {
    Config {
        rng_seed: RngSeed::Fixed(7),
        ..config(cases)
    }
}

fn eps<T: Float>() -> f64 {
    T::EPSILON.to_f64()
}

/// The shader's bound `Rd·Ld + Rs·Ls` is rounded once per product and once for the sum; the
/// shader's `Rd·Ld·c + Rs·Ls·lobe` (`c`, `lobe` ≤ 1) at most once more per term: `4ε`
/// relative covers it; four smallest subnormals cover the rounding of products in the
/// subnormal range.
fn shader_tol<T: Float>() -> Tolerance {
    Tolerance::rel(4.0 * eps::<T>()).or_abs(4.0 * (T::MIN_POSITIVE * T::EPSILON).to_f64())
}

/// Reciprocity and peak tolerance for `Rd/π + Rs·K·c^α` with `K` the lobe's factor: the two
/// sides compute the cosine (`v·r` and `l·r'`, or `v·r` at the mirror and elsewhere) with
/// different roundings, each within `8ε` of the true cosine (plus the inputs' unit-length
/// error, inside that), so they differ by `δ ≤ 16ε`. `c^α` moves by at most `α·δ` for `α ≥ 1`
/// (its slope is at most `α`) and by at most `δ^α` for `α < 1` (Hölder); times the largest
/// value `K + 1/π`; plus `4ε` relative for the factor and the sum.
fn brdf_tol<T: Float>(c: &Case<T>, factor: fn(Exponent<f64>) -> f64) -> Tolerance {
    let a = c.material.lobe.get().to_f64();
    let k = factor(Exponent::new(a).unwrap()) + core::f64::consts::FRAC_1_PI;
    let d = 16.0 * eps::<T>();
    let moved = if a >= 1.0 { a * d } else { Float::powf(d, a) };
    Tolerance::abs(k * moved).or_rel(4.0 * eps::<T>())
}

/// `h` has unit length within `5ε` and bisects `l`, `v` within a few ε (each dot product
/// `3u`, `h`'s own error `4u`, the inputs' unit-length error `u` each): `16ε` covers both.
fn direction_tol<T: Float>() -> Tolerance {
    Tolerance::abs(16.0 * eps::<T>())
}

/// [`direction_tol`] plus the bisection's sensitivity to non-unit inputs: in exact
/// arithmetic `h·l − h·v = (|l|² − |v|²)/|l + v|`, and the generated `l`, `v` have lengths
/// within `δ` ([`unit_length_error`](phong::strategies::unit_length_error)) of 1, so that is
/// up to `4δ(1 + δ)/|l + v|`: large for `l` nearly opposite `v`.
fn halfway_tol<T: Float>(c: &Case<T>) -> Tolerance {
    let d = phong::strategies::unit_length_error::<T>();
    let s = [c.l.x + c.v.x, c.l.y + c.v.y, c.l.z + c.v.z].map(|x| x.to_f64());
    let len = Float::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    Tolerance::abs(direction_tol::<T>().abs + 4.0 * d * (1.0 + d) / len)
}

fn phong_full<T: Float>(m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> Rgb<T> {
    lambert_brdf(m.diffuse) + m.specular.rgb() * phong_brdf(n, l, v, m.lobe)
}

fn blinn_phong_full<T: Float>(m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> Rgb<T> {
    lambert_brdf(m.diffuse) + m.specular.rgb() * blinn_phong_brdf(n, l, v, m.lobe)
}

fn pass<C: Clone + std::fmt::Debug>(what: &str, r: Result<(), Failure<C>>) {
    if let Err(e) = r {
        panic!("{what}: {e}");
    }
}

/// The run fails, and by the invariant whose name contains `invariant`.
fn caught<C: Clone + std::fmt::Debug>(what: &str, invariant: &str, r: Result<(), Failure<C>>) {
    let e = r.expect_err(what);
    let v: &Violation = e.violation().unwrap_or_else(|| panic!("{what}: {e}"));
    assert!(
        v.invariant.contains(invariant),
        "{what}: expected {invariant:?}, got {e}"
    );
    eprintln!("{what}: caught: {e}");
}

fn own_shaders_pass<T: Float>() {
    let t = shader_tol::<T>();
    let cases = kit::cases::<T>;
    pass(
        "phong()",
        kit::run(config(256), cases(), |c| kit::check_shader(phong, c, t)),
    );
    pass(
        "blinn_phong()",
        kit::run(config(256), cases(), |c| {
            kit::check_shader(blinn_phong, c, t)
        }),
    );
    for (name, shade) in [
        (
            "Shader<Clamped, Phong>",
            by_type::<Clamped, Phong, T> as fn(&_, &_, _, _, _) -> _,
        ),
        (
            "Shader<Clamped, BlinnPhong>",
            by_type::<Clamped, BlinnPhong, T>,
        ),
        (
            "Shader<NoDiffuse, BlinnPhong>",
            by_type::<NoDiffuse, BlinnPhong, T>,
        ),
        (
            "Shader<Clamped, NoSpecular>",
            by_type::<Clamped, NoSpecular, T>,
        ),
    ] {
        pass(
            name,
            kit::run(config(128), cases(), |c| kit::check_shader(shade, c, t)),
        );
    }
    let dt = direction_tol::<T>();
    pass(
        "halfway",
        kit::run(config(256), cases(), |c| {
            kit::check_halfway(|_, l, v| halfway(l, v), c, halfway_tol(c))
        }),
    );
    pass(
        "reflect",
        kit::run(config(256), cases(), |c| kit::check_reflect(reflect, c, dt)),
    );
}

#[test]
fn the_crates_own_shaders_pass() {
    own_shaders_pass::<f32>();
    own_shaders_pass::<f64>();
}

/// Two-sided diffuse lights back faces on purpose: the kit reports it as light from below.
#[test]
fn two_sided_diffuse_is_reported_as_light_from_below() {
    let shade = by_type::<TwoSided, NoSpecular, f32>;
    let r = kit::run(fixed(64), kit::cases::<f32>(), |c| {
        kit::check_shader(shade, c, shader_tol::<f32>())
    });
    caught("Shader<TwoSided, NoSpecular>", "below the surface", r);
}

fn own_brdfs_pass<T: Float>() {
    let cases = kit::cases::<T>;
    pass(
        "Lambert + normalised Phong",
        kit::run(config(256), cases(), |c| {
            kit::check_brdf(phong_full, c, brdf_tol(c, phong_normalization))
        }),
    );
    pass(
        "Lambert + normalised Blinn-Phong",
        kit::run(config(256), cases(), |c| {
            kit::check_brdf(blinn_phong_full, c, brdf_tol(c, blinn_phong_normalization))
        }),
    );
}

#[test]
fn the_crates_own_brdfs_pass() {
    own_brdfs_pass::<f32>();
    own_brdfs_pass::<f64>();
}

/// 32 nodes: for the crate's normalised Phong and Blinn-Phong, α ∈ {0, 1e-6, 0.5, 1, 3, 10,
/// 100, 1000, 1e4} and every whole degree of incidence from 0° to 89°, within 8e-13 of the
/// 48-node value (measured once, release build), which tests/it/furnace.rs finds within 1e-12 of
/// an independent semi-analytic integral; 1e-9 leaves a factor of 500.
const GL_TOL: Tolerance = Tolerance::abs(1e-9);
const MAX_ALPHA: f64 = 1e4;

fn mirror(a: f64) -> Frame {
    Frame::Mirror { exponent: a }
}

fn halfway_frame(a: f64) -> Frame {
    Frame::Halfway { exponent: a }
}

#[test]
fn the_crates_own_brdfs_conserve_energy() {
    let gl = GaussLegendre::<32>::new();
    let cases = || kit::energy_cases::<f64>(MAX_ALPHA);
    pass(
        "Lambert + normalised Phong",
        kit::run(config(12), cases(), |c| {
            kit::check_energy(&gl, mirror, phong_full, c, GL_TOL)
        }),
    );
    pass(
        "Lambert + normalised Blinn-Phong",
        kit::run(config(12), cases(), |c| {
            kit::check_energy(&gl, halfway_frame, blinn_phong_full, c, GL_TOL)
        }),
    );
}

fn wrong_shaders_are_caught<T: Float>() {
    let t = shader_tol::<T>();
    let rs_ls = |m: &Material<T>, light: &Light<T>| m.specular.rgb() * light.specular.rgb();
    let diffuse = |m: &Material<T>, light: &Light<T>, n: Vec3<T>, l: Vec3<T>| {
        m.diffuse.rgb() * light.diffuse.rgb() * n.dot(l).clamp01()
    };
    let run = |shade: &ShaderFn<'_, T>| {
        kit::run(fixed(256), kit::cases::<T>(), |c| {
            kit::check_shader(shade, c, t)
        })
    };

    // Specular on back faces: the bare lobe without the n·l > 0 cut.
    let back = |m: &Material<T>, light: &Light<T>, n, l, v| {
        diffuse(m, light, n, l) + rs_ls(m, light) * phong_lobe(n, l, v, m.lobe)
    };
    caught("specular on back faces", "below the surface", run(&back));

    // A negative lobe: the cosine v·r not clamped (its first power keeps the sign).
    let negative = |m: &Material<T>, light: &Light<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        let lobe = if n.dot(l) > T::ZERO {
            v.dot(reflect(l, n))
        } else {
            T::ZERO
        };
        diffuse(m, light, n, l) + rs_ls(m, light) * lobe
    };
    caught("a negative lobe", "never negative", run(&negative));

    // An over-bright specular: twice the lobe (still cut below the surface).
    let bright = |m: &Material<T>, light: &Light<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        let lobe = if n.dot(l) > T::ZERO {
            phong_lobe(n, l, v, m.lobe)
        } else {
            T::ZERO
        };
        phong(m, light, n, l, v) + rs_ls(m, light) * lobe
    };
    caught("twice the specular", "at most R·L", run(&bright));

    // A halfway vector built with n, and GLSL's reflect in place of the model's.
    let dt = direction_tol::<T>();
    let wrong_h = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| halfway(l, reflect(v, n));
    let r = kit::run(fixed(256), kit::cases::<T>(), |c| {
        kit::check_halfway(wrong_h, c, dt)
    });
    caught("a halfway vector built with n", "h is independent of n", r);
    let r = kit::run(fixed(256), kit::cases::<T>(), |c| {
        kit::check_reflect(reflect_incident, c, dt)
    });
    caught("GLSL's reflect(l, n)", "angle of incidence", r);
}

#[test]
fn deliberately_wrong_shaders_are_caught() {
    wrong_shaders_are_caught::<f32>();
    wrong_shaders_are_caught::<f64>();
}

fn wrong_brdfs_are_caught<T: Float>() {
    let run = |brdf: &BrdfFn<'_, T>| {
        kit::run(fixed(256), kit::cases::<T>(), |c| {
            kit::check_brdf(brdf, c, brdf_tol(c, phong_normalization))
        })
    };

    // A negative lobe: the cosine v·r not clamped.
    let negative = |m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        lambert_brdf(m.diffuse) + m.specular.rgb() * v.dot(reflect(l, n))
    };
    caught("a negative lobe", "never negative", run(&negative));

    // A non-reciprocal lobe: the Phong BRDF weighted by n·l (the classic model's radiance, not a BRDF).
    let skewed = |m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        m.specular.rgb() * (n.dot(l).clamp01() * phong_brdf(n, l, v, m.lobe))
    };
    caught("a non-reciprocal lobe", "reciprocity", run(&skewed));

    // A reciprocal lobe centred on n instead of the mirror direction.
    let on_n = |m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        let c = n.dot(l).clamp01() * n.dot(v).clamp01();
        m.specular.rgb() * (phong_normalization(m.lobe) * c.powf(m.lobe.get()))
    };
    caught("a lobe centred on n", "mirror direction", run(&on_n));
}

#[test]
fn deliberately_wrong_brdfs_are_caught() {
    wrong_brdfs_are_caught::<f32>();
    wrong_brdfs_are_caught::<f64>();
}

#[test]
fn brdfs_that_do_not_conserve_energy_are_caught() {
    let gl = GaussLegendre::<32>::new();
    let cases = || kit::energy_cases::<f64>(MAX_ALPHA);
    // The classic Phong lobe read as a BRDF: albedo 2π/(α + 2) at normal incidence, above 1 for
    // α < 2π − 2.
    let classic = |m: &Material<f64>, n, l, v| {
        lambert_brdf(m.diffuse) + m.specular.rgb() * phong_lobe(n, l, v, m.lobe)
    };
    let r = kit::run(fixed(32), cases(), |c| {
        kit::check_energy(&gl, mirror, classic, c, GL_TOL)
    });
    caught("the un-normalised classic lobe", "energy is conserved", r);
    // The (α + 8)/(8π) Blinn-Phong factor: up to 7.5 % too bright near normal incidence.
    let approx = |m: &Material<f64>, n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| {
        let k = blinn_phong_normalization_approx(m.lobe);
        lambert_brdf(m.diffuse)
            + m.specular.rgb() * (k * blinn_phong_lobe(n, halfway(l, v), m.lobe))
    };
    let r = kit::run(fixed(64), cases(), |c| {
        kit::check_energy(&gl, halfway_frame, approx, c, GL_TOL)
    });
    caught("the (α + 8)/(8π) factor", "energy is conserved", r);
}

/// The energy sweep covers what it says: incidence from 0° to 89° and energy-conserving
/// materials (Rd + Rs ≤ 1 per channel, up to one rounding).
#[test]
fn energy_cases_sweep_incidence_with_conserving_materials() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::new(fixed(1));
    let s = kit::energy_cases::<f32>(MAX_ALPHA);
    let (mut lo, mut hi) = (90.0f64, 0.0f64);
    for _ in 0..200 {
        let c = s.new_tree(&mut runner).unwrap().current();
        let (n, l) = (c.n, c.l);
        let cos = f64::from(n.dot(l)) / (f64::from(n.length()) * f64::from(l.length()));
        let deg = cos.clamp(-1.0, 1.0).acos().to_degrees();
        lo = lo.min(deg);
        hi = hi.max(deg);
        // l is rounded to f32 from an f64 direction at most 89° from n: within 1e-5° of it.
        assert!(deg <= 89.0 + 1e-3, "{deg}");
        let (rd, rs) = (c.material.diffuse.rgb(), c.material.specular.rgb());
        for k in 0..3 {
            let sum = f64::from(rd.to_array()[k]) + f64::from(rs.to_array()[k]);
            assert!(sum <= 1.0 + f64::from(f32::EPSILON), "{sum}");
        }
        assert!(c.material.lobe.get() <= MAX_ALPHA as f32);
    }
    assert!(lo < 0.1 && hi > 88.9, "{lo}..{hi}");
}

// ---------------------------------------------------------------------------------------------
// The edge set, the reports, and the reference check.

fn seeded(seed: u64, cases: u32) -> Config {
    Config {
        rng_seed: RngSeed::Fixed(seed),
        ..kit::config(cases)
    }
}

/// The run fails, by an invariant whose name contains one of `invariants`.
fn caught_by_one_of<C: Clone + std::fmt::Debug>(
    what: &str,
    invariants: &[&str],
    r: Result<(), Failure<C>>,
) {
    let e = r.expect_err(what);
    let v = e.violation().unwrap_or_else(|| panic!("{what}: {e}"));
    assert!(
        invariants.iter().any(|i| v.invariant.contains(i)),
        "{what}: expected one of {invariants:?}, got {e}"
    );
}

/// `u` turned by `angle` about the unit axis `k` (Rodrigues).
fn turned<T: Float>(u: Vec3<T>, k: Vec3<T>, angle: f64) -> Vec3<T> {
    let (s, c) = (T::from_f64(angle.sin()), T::from_f64(angle.cos()));
    u * c + k.cross(u) * s + k * (k.dot(u) * (T::ONE - c))
}

/// The normalised Phong BRDF with its lobe axis `r` turned by 1e-3 rad, in two ways: about the
/// fixed axis X (as a lobe computed in a slightly rotated frame), and within the plane of
/// incidence, towards `n` (as a reflection about a slightly wrong normal).
fn tilted_about_x<T: Float>(m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> Rgb<T> {
    let r = turned(reflect(l, n), Vec3::X, 1e-3);
    let lobe = v.dot(r).clamp01().powf(m.lobe.get());
    lambert_brdf(m.diffuse) + m.specular.rgb() * (phong_normalization(m.lobe) * lobe)
}

fn tilted_towards_n<T: Float>(m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> Rgb<T> {
    let r = reflect(l, n);
    let axis = r.cross(n).normalize_or(Vec3::X);
    let lobe = v.dot(turned(r, axis, 1e-3)).clamp01().powf(m.lobe.get());
    lambert_brdf(m.diffuse) + m.specular.rgb() * (phong_normalization(m.lobe) * lobe)
}

fn phong_tol<T: Float>(c: &Case<T>) -> Tolerance {
    let a = Exponent::new(c.material.lobe.get().to_f64()).unwrap();
    kit::lobe_tolerance(c, phong_normalization(a) + core::f64::consts::FRAC_1_PI)
}

fn tilted_axes_are_caught<T: Float>() {
    for (name, brdf) in [
        ("about X", tilted_about_x::<T> as fn(&_, _, _, _) -> _),
        ("towards n", tilted_towards_n::<T>),
    ] {
        for seed in 0..20 {
            let r = kit::run_with_edges(seeded(seed, 64), kit::edge_cases(), kit::cases(), |c| {
                kit::check_brdf(brdf, c, phong_tol(c))
            });
            let what = format!("lobe axis tilted by 1e-3 rad {name}, seed {seed}");
            caught_by_one_of(&what, &["reciprocity", "mirror direction"], r);
        }
    }
}

/// A lobe axis tilted by 1e-3 rad is caught by `check_brdf` for 20 of 20 seeds, in `f32` and
/// `f64`: the edge set's near-mirror viewers, at a fraction of the lobe's width, see it.
#[test]
fn a_tilted_lobe_axis_is_caught_for_every_seed() {
    tilted_axes_are_caught::<f32>();
    tilted_axes_are_caught::<f64>();
}

/// `exp(α·ln c)` for `c^α`: NaN where `α = 0` and the clamped cosine is 0.
fn exp_ln_lobe<T: Float>(c: T, alpha: T) -> T {
    (alpha * c.ln()).exp()
}

fn exp_ln_is_caught<T: Float>() {
    let shader = |m: &Material<T>, light: &Light<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        if n.dot(l) <= T::ZERO {
            return Rgb::BLACK;
        }
        let lobe = exp_ln_lobe(v.dot(reflect(l, n)).clamp01(), m.lobe.get());
        m.diffuse.rgb() * light.diffuse.rgb() * n.dot(l).clamp01()
            + m.specular.rgb() * light.specular.rgb() * lobe
    };
    let brdf = |m: &Material<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        let lobe = exp_ln_lobe(v.dot(reflect(l, n)).clamp01(), m.lobe.get());
        lambert_brdf(m.diffuse) + m.specular.rgb() * (phong_normalization(m.lobe) * lobe)
    };
    for seed in 0..20 {
        let r = kit::run_with_edges(seeded(seed, 64), kit::edge_cases(), kit::cases(), |c| {
            kit::check_shader(shader, c, shader_tol::<T>())
        });
        let e = r.expect_err("exp(α·ln c) shader");
        assert!(e.violation().unwrap().found.is_nan(), "seed {seed}: {e}");
        let r = kit::run_with_edges(seeded(seed, 64), kit::edge_cases(), kit::cases(), |c| {
            kit::check_brdf(brdf, c, phong_tol(c))
        });
        let e = r.expect_err("exp(α·ln c) BRDF");
        assert!(e.violation().unwrap().found.is_nan(), "seed {seed}: {e}");
    }
}

/// The NaN of `exp(α·ln c)` at `α = 0`, `c = 0` is caught for 20 of 20 seeds, as a shader and
/// as a BRDF: the edge set has `α = 0` with `v·r < 0`.
#[test]
fn nan_from_exp_ln_at_alpha_zero_is_caught_for_every_seed() {
    exp_ln_is_caught::<f32>();
    exp_ln_is_caught::<f64>();
}

/// A Phong factor `(α + 2)/(2π)` on a Blinn-Phong lobe: its albedo at normal incidence tends
/// to 4 for large `α` (the lobe `cos^α(θ/2) ≈ exp(−αθ²/8)` integrates with `cos θ` to about
/// `8π/α`, times `(α + 2)/(2π)`). The report's worst case says so, not a 1e-7 excess at a tiny
/// exponent.
#[test]
fn the_worst_violation_is_reported() {
    let gl = GaussLegendre::<32>::new();
    let wrong = |m: &Material<f64>, n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| {
        let lobe = blinn_phong_lobe(n, halfway(l, v), m.lobe);
        lambert_brdf(m.diffuse) + m.specular.rgb() * (phong_normalization(m.lobe) * lobe)
    };
    let check = |c: &Case<f64>| kit::check_energy(&gl, halfway_frame, wrong, c, GL_TOL);
    let r = kit::run_with_edges(
        kit::config(8),
        kit::energy_edge_cases(MAX_ALPHA),
        kit::energy_cases(MAX_ALPHA),
        check,
    );
    let e = r.expect_err("a Phong factor on a Blinn-Phong lobe");
    let (case, worst) = e.worst().unwrap();
    assert!(worst.found / worst.required > 3.5, "{e}");
    assert!(case.material.lobe.get() >= 1000.0, "{e}");
    let text = e.to_string();
    assert!(text.contains("worst of "), "{text}");
    // Random cases alone, shrunk: the worst is still reported beside the smallest.
    let r = kit::run(kit::config(8), kit::energy_cases(MAX_ALPHA), check);
    let e = r.expect_err("random cases");
    let (_, worst) = e.worst().unwrap();
    let smallest = e.violation().unwrap();
    assert!(kit::severity(worst) >= kit::severity(smallest), "{e}");
}

/// With two mistakes (specular on back faces and twice the specular), the report is the same
/// for every seed (the edge set fails first) and from one run to the next.
#[test]
fn reports_are_deterministic() {
    let two_bugs = |m: &Material<f32>, light: &Light<f32>, n, l, v| {
        phong(m, light, n, l, v)
            + m.specular.rgb() * light.specular.rgb() * phong_lobe(n, l, v, m.lobe)
    };
    let report = |config: Config| {
        kit::run_with_edges(config, kit::edge_cases(), kit::cases(), |c| {
            kit::check_shader(two_bugs, c, shader_tol::<f32>())
        })
        .expect_err("two bugs")
        .to_string()
    };
    let first = report(kit::config(64));
    for seed in 0..20 {
        assert_eq!(report(seeded(seed, 64)), first);
    }
    // Random cases only, from kit::config's fixed seed: the same report twice.
    let random = || {
        kit::run(kit::config(64), kit::cases::<f32>(), |c| {
            kit::check_shader(two_bugs, c, shader_tol::<f32>())
        })
        .expect_err("two bugs")
        .to_string()
    };
    assert_eq!(random(), random());
}

/// `.unwrap()` prints the report: the invariant on the first line, the numbers on the second,
/// then the cases on one line each.
#[test]
fn unwrap_leads_with_the_invariant_and_the_numbers() {
    let back = |m: &Material<f32>, light: &Light<f32>, n, l, v| {
        m.specular.rgb() * light.specular.rgb() * phong_lobe(n, l, v, m.lobe)
    };
    let e = kit::run_with_edges(kit::config(64), kit::edge_cases(), kit::cases(), |c| {
        kit::check_shader(back, c, shader_tol::<f32>())
    })
    .unwrap_err();
    let debug = format!("{e:?}");
    assert_eq!(debug, e.to_string());
    let lines: Vec<&str> = debug.lines().collect();
    assert_eq!(
        lines[0],
        "no direct light from below the surface (n·l ≤ 0 gives 0)"
    );
    assert!(lines[1].starts_with("  found "), "{debug}");
    assert!(lines[2].starts_with("  at case \"edge set: "), "{debug}");
    assert!(lines.iter().all(|l| l.len() < 600), "{debug}");
}

/// A correct shader that does not clamp `n·h` to 1 exceeds `R·L` by a rounding; the report
/// says so. Clamped, the same shader passes. Its halfway vector is the usual hand-written one,
/// `(l + v)·(1/|l + v|)` (three roundings, so `n·h` can round above 1).
#[test]
fn an_unclamped_cosine_gets_a_hint() {
    fn halfway(l: Vec3<f32>, v: Vec3<f32>) -> Vec3<f32> {
        let s = l + v;
        let len2 = s.length_squared();
        if len2 > 0.0 && len2.is_finite() {
            s * (1.0 / len2.sqrt())
        } else {
            Vec3::ZERO
        }
    }
    fn shader<const CLAMP: bool>(
        m: &Material<f32>,
        light: &Light<f32>,
        n: Vec3<f32>,
        l: Vec3<f32>,
        v: Vec3<f32>,
    ) -> Rgb<f32> {
        if n.dot(l) <= 0.0 {
            return Rgb::BLACK;
        }
        let c = n.dot(halfway(l, v)).max(0.0);
        let c = if CLAMP { c.min(1.0) } else { c };
        m.diffuse.rgb() * light.diffuse.rgb() * n.dot(l).min(1.0)
            + m.specular.rgb() * light.specular.rgb() * c.powf(m.lobe.get())
    }
    let t = shader_tol::<f32>();
    let run = |clamp: bool, edges: Vec<Case<f32>>| -> Result<(), String> {
        let shade = if clamp {
            shader::<true>
        } else {
            shader::<false>
        };
        kit::run_with_edges(kit::config(256), edges, kit::cases(), |c| {
            kit::check_shader(shade, c, t)
        })
        .map_err(|e| e.to_string())
    };
    let text = run(false, kit::edge_cases()).expect_err("unclamped n·h");
    assert!(text.contains("at most R·L"), "{text}");
    assert!(
        text.contains("hint: ") && text.contains("Clamp cosines"),
        "{text}"
    );
    // Found by the random cases alone too (shrunk to a few ulps): the hint is there as well.
    let e = run(false, Vec::new()).expect_err("unclamped n·h, random cases");
    assert!(e.contains("hint: "), "{e}");
    assert_eq!(run(true, kit::edge_cases()), Ok(()), "clamped n·h");
    // A genuinely over-bright term (twice the specular) gets no such hint.
    let bright = |m: &Material<f32>, light: &Light<f32>, n, l, v| {
        blinn_phong(m, light, n, l, v)
            + m.specular.rgb() * light.specular.rgb() * blinn_phong_lobe(n, halfway(l, v), m.lobe)
    };
    let e = kit::run_with_edges(kit::config(64), kit::edge_cases(), kit::cases(), |c| {
        kit::check_shader(bright, c, t)
    })
    .expect_err("twice the specular");
    assert!(!e.to_string().contains("hint: "), "{e}");
}

/// `check_matches`: the crate's `f32` shaders match `f64` references within
/// `lobe_tolerance`; an exponent sixteen times too large (a lobe still in `[0, 1]`, dark below
/// the surface and peaked at the mirror: every invariant holds) does not.
#[test]
fn check_matches_catches_a_wrong_exponent() {
    let wide = |u: Vec3<f32>| Vec3::new(f64::from(u.x), f64::from(u.y), f64::from(u.z));
    let widen_m = |m: &Material<f32>| {
        let r = |x: phong::Reflectance<f32>| {
            let c = x.rgb();
            [f64::from(c.r), f64::from(c.g), f64::from(c.b)]
        };
        Material::<f64>::new(
            r(m.ambient),
            r(m.diffuse),
            r(m.specular),
            f64::from(m.lobe.get()),
        )
        .unwrap()
    };
    let widen_l = |light: &Light<f32>| {
        let i = |x: phong::Intensity<f32>| {
            let c = x.rgb();
            [f64::from(c.r), f64::from(c.g), f64::from(c.b)]
        };
        Light::<f64>::new(i(light.ambient), i(light.diffuse), i(light.specular)).unwrap()
    };
    type Shader64 = fn(&Material<f64>, &Light<f64>, Vec3<f64>, Vec3<f64>, Vec3<f64>) -> Rgb<f64>;
    let reference = |f: Shader64| {
        move |m: &Material<f32>, light: &Light<f32>, n, l, v| {
            let c = f(&widen_m(m), &widen_l(light), wide(n), wide(l), wide(v));
            Rgb::new(c.r as f32, c.g as f32, c.b as f32)
        }
    };
    let peak = |c: &Case<f32>| {
        let b = c.material.diffuse.rgb() * c.light.diffuse.rgb()
            + c.material.specular.rgb() * c.light.specular.rgb();
        f64::from(b.r.max(b.g).max(b.b))
    };
    let tol = |c: &Case<f32>| kit::lobe_tolerance(c, peak(c));
    for (name, mine, theirs) in [
        (
            "phong",
            phong::<f32> as fn(&_, &_, _, _, _) -> _,
            phong::<f64> as fn(&_, &_, _, _, _) -> _,
        ),
        ("blinn_phong", blinn_phong::<f32>, blinn_phong::<f64>),
    ] {
        let r = kit::run_with_edges(kit::config(256), kit::edge_cases(), kit::cases(), |c| {
            kit::check_matches(mine, reference(theirs), c, tol(c))
        });
        pass(name, r);
        let sixteen = |m: &Material<f32>, light: &Light<f32>, n, l, v| {
            let a = Exponent::new(16.0 * m.lobe.get()).unwrap();
            mine(&Material { lobe: a, ..*m }, light, n, l, v)
        };
        for seed in 0..20 {
            let r = kit::run_with_edges(seeded(seed, 64), kit::edge_cases(), kit::cases(), |c| {
                kit::check_matches(sixteen, reference(theirs), c, tol(c))
            });
            caught(
                &format!("{name} with 16α, seed {seed}"),
                "matches the reference",
                r,
            );
        }
    }
}

/// The edge set is what its documentation counts: 10 exponents × 2 materials × (2 normals × 2
/// planes × (4 angles × 16 viewers + 2 angles × 3 viewers) + 13 crate edge configurations).
#[test]
fn the_edge_set_has_the_documented_cases() {
    assert_eq!(
        kit::edge_cases::<f32>().len(),
        10 * 2 * (2 * 2 * (4 * 16 + 2 * 3) + 13)
    );
    assert_eq!(kit::energy_edge_cases::<f64>(1e4).len(), 7 * 4);
    assert_eq!(kit::energy_edge_cases::<f64>(100.0).len(), 5 * 4);
    for c in kit::edge_cases::<f64>() {
        for u in [c.n, c.l, c.v, c.other_n] {
            assert!((u.length() - 1.0).abs() < 1e-15, "{c:?}");
        }
    }
}
