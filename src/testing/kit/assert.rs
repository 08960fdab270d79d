//! Checking a shader against a reference, and the panicking `assert_*` entry points.

use super::{
    Case, Failure, cases, check_brdf, check_energy, check_halfway, check_reflect, check_shader,
    config, edge_cases, energy_cases, energy_edge_cases, run_with_edges,
};
use crate::albedo::{Frame, GaussLegendre};
use crate::invariants::{self, Violation};
use crate::math::Float;
use crate::tolerance::Tolerance;
use crate::{Light, Material, Rgb, Vec3};
use core::fmt;

/// The shader agrees with a reference shader (e.g. [`blinn_phong()`](crate::blinn_phong()), or
/// an `f64` version of the same formulas) on one case, per channel under `tol`: catches what
/// the invariants cannot, such as an exponent off by a factor (`α` for `4α`, a lobe that is
/// still in `[0, 1]`, dark below the surface and peaked at the mirror).
///
/// Two correct implementations of a lobe `c^α` differ by the rounding of their cosines, which
/// the power amplifies by `α`: [`lobe_tolerance`] allows for it.
///
/// # Errors
/// The first channel that differs beyond `tol`, as the invariant
/// `"matches the reference shader"` (found: the shader's value, required: the reference's).
///
/// ```
/// use phong::{blinn_phong, kit, Exponent, Light, Material, Vec3};
/// let sixteen_times = |m: &Material<f32>, light: &Light<f32>, n, l, v| {
///     let m = Material { lobe: Exponent::new(16.0 * m.lobe.get()).unwrap(), ..*m };
///     blinn_phong(&m, light, n, l, v)
/// };
/// let case = kit::Case {
///     material: Material::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap(),
///     light: Light::white(1.0).unwrap(),
///     n: Vec3::Z,
///     l: Vec3::new(0.6, 0.0, 0.8),
///     v: Vec3::Z, // n·h = 3/√10: the lobe is 0.59 at α = 10, 2e-4 at α = 160
///     other_n: Vec3::Z,
///     name: "by hand",
/// };
/// let case = &case;
/// let tol = kit::lobe_tolerance(case, 1.0);
/// assert!(kit::check_matches(blinn_phong, blinn_phong, case, tol).is_ok());
/// assert!(kit::check_matches(sixteen_times, blinn_phong, case, tol).is_err());
/// ```
pub fn check_matches<T: Float>(
    shade: impl Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    reference: impl Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    case: &Case<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    let (m, light, n, l, v) = (&case.material, &case.light, case.n, case.l, case.v);
    invariants::same_rgb(
        "matches the reference shader",
        shade(m, light, n, l, v),
        reference(m, light, n, l, v),
        tol,
    )
}

/// A tolerance for comparing two correct evaluations of a function of the form
/// `K·c^α + (terms without the power)` whose largest value is `peak` (for a shader with one
/// light, `Rd·Ld + Rs·Ls`; for the normalised Phong BRDF, `(α + 2)/(2π) + 1/π`), on one case.
///
/// The two sides compute the cosine `c` with different roundings (`v·r` and `n·h` from other
/// operations, or the same BRDF with `l` and `v` swapped), each within `8ε` of the true
/// cosine for unit inputs, so they differ by `δ ≤ 16ε` (`ε` of `T`). `c^α` moves by at most
/// `α·δ` for `α ≥ 1` (its slope is at most `α`) and by at most `δ^α` for `α < 1` (Hölder):
/// the result is that times `peak`, absolute, or `4ε` relative (the factor and the sum), which
/// ever is larger. Near `α = 0` it allows almost `peak`: the lobe is a step there, 1 for any
/// positive cosine and 0 otherwise, so a cosine that rounds across 0 changes it by 1 (NaN still
/// fails every tolerance).
#[must_use]
pub fn lobe_tolerance<T: Float>(case: &Case<T>, peak: f64) -> Tolerance {
    let a = case.material.lobe.get().to_f64();
    let e = T::EPSILON.to_f64();
    let d = 16.0 * e;
    let moved = if a >= 1.0 { a * d } else { Float::powf(d, a) };
    Tolerance::abs(peak * moved).or_rel(4.0 * e)
}

#[track_caller]
fn report<C: fmt::Debug>(what: &str, r: Result<(), Failure<C>>) {
    if let Err(e) = r {
        panic!("kit::{what} failed: {e}");
    }
}

/// Panics unless the shader passes [`check_shader`] under `tol` on every case of
/// [`edge_cases`], then on 256 random [`cases`] from the fixed seed of [`config`]; the panic
/// message is the [`Failure`] report. A `#[test]` in one line:
///
/// ```
/// use phong::{kit, tolerance::Tolerance};
/// kit::assert_shader(phong::blinn_phong::<f32>, Tolerance::rel(4.0 * f64::from(f32::EPSILON)));
/// ```
///
/// # Panics
/// If a case fails (the invariant, the numbers, the first or smallest case and the worst).
#[track_caller]
pub fn assert_shader<T: Float>(
    shade: impl Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    tol: Tolerance,
) {
    let r = run_with_edges(config(256), edge_cases(), cases(), |c| {
        check_shader(&shade, c, tol)
    });
    report("assert_shader", r);
}

/// Panics unless the BRDF passes [`check_brdf`] under `tol(case)` (e.g. a
/// [`lobe_tolerance`]) on every case of [`edge_cases`], then on 256 random [`cases`] from
/// the fixed seed of [`config`].
///
/// ```
/// use phong::{kit, normalized::{lambert_brdf, phong_brdf, phong_normalization}, Material, Vec3};
/// let brdf = |m: &Material<f64>, n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| {
///     lambert_brdf(m.diffuse) + m.specular.rgb() * phong_brdf(n, l, v, m.lobe)
/// };
/// kit::assert_brdf(brdf, |c| {
///     kit::lobe_tolerance(c, phong_normalization(c.material.lobe) + 1.0 / core::f64::consts::PI)
/// });
/// ```
///
/// # Panics
/// If a case fails.
#[track_caller]
pub fn assert_brdf<T: Float>(
    brdf: impl Fn(&Material<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    tol: impl Fn(&Case<T>) -> Tolerance,
) {
    let r = run_with_edges(config(256), edge_cases(), cases(), |c| {
        check_brdf(&brdf, c, tol(c))
    });
    report("assert_brdf", r);
}

/// Panics unless the shader matches `reference` ([`check_matches`]) under `tol(case)` (e.g. a
/// [`lobe_tolerance`]) on every case of [`edge_cases`], then on 256 random [`cases`] from the
/// fixed seed of [`config`].
///
/// ```
/// use phong::{kit, Light, Material, Rgb, Vec3, Float};
/// // A hand-written Blinn-Phong against the crate's.
/// let mine = |m: &Material<f32>, light: &Light<f32>, n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>| {
///     if n.dot(l) <= 0.0 {
///         return Rgb::BLACK;
///     }
///     let lobe = n.dot(phong::halfway(l, v)).clamp01().powf(m.lobe.get());
///     m.diffuse.rgb() * light.diffuse.rgb() * n.dot(l).min(1.0)
///         + m.specular.rgb() * light.specular.rgb() * lobe
/// };
/// kit::assert_matches(mine, phong::blinn_phong, |c| {
///     let peak = c.material.diffuse.rgb() * c.light.diffuse.rgb() + c.material.specular.rgb() * c.light.specular.rgb();
///     kit::lobe_tolerance(c, f64::from(peak.r.max(peak.g).max(peak.b)))
/// });
/// ```
///
/// # Panics
/// If a case fails.
#[track_caller]
pub fn assert_matches<T: Float>(
    shade: impl Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    reference: impl Fn(&Material<T>, &Light<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    tol: impl Fn(&Case<T>) -> Tolerance,
) {
    let r = run_with_edges(config(256), edge_cases(), cases(), |c| {
        check_matches(&shade, &reference, c, tol(c))
    });
    report("assert_matches", r);
}

/// Panics unless the halfway vector passes [`check_halfway`] under `tol(case)` on every case
/// of [`edge_cases`], then on 256 random [`cases`] from the fixed seed of [`config`].
///
/// # Panics
/// If a case fails.
#[track_caller]
pub fn assert_halfway<T: Float>(
    halfway: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Vec3<T>,
    tol: impl Fn(&Case<T>) -> Tolerance,
) {
    let r = run_with_edges(config(256), edge_cases(), cases(), |c| {
        check_halfway(&halfway, c, tol(c))
    });
    report("assert_halfway", r);
}

/// Panics unless the reflection passes [`check_reflect`] under `tol` on every case of
/// [`edge_cases`], then on 256 random [`cases`] from the fixed seed of [`config`].
///
/// ```should_panic
/// use phong::{kit, tolerance::Tolerance};
/// // GLSL's reflect(i, n) = i − 2(n·i)n takes the incident direction, −l.
/// kit::assert_reflect(phong::reflect_incident::<f32>, Tolerance::abs(1e-6));
/// ```
///
/// # Panics
/// If a case fails.
#[track_caller]
pub fn assert_reflect<T: Float>(reflect: impl Fn(Vec3<T>, Vec3<T>) -> Vec3<T>, tol: Tolerance) {
    let r = run_with_edges(config(256), edge_cases(), cases(), |c| {
        check_reflect(&reflect, c, tol)
    });
    report("assert_reflect", r);
}

/// Panics unless the BRDF passes [`check_energy`] (rule `gl`, lobe frame `frame(α)`, under
/// `tol`) on every case of [`energy_edge_cases`], then on 16 random [`energy_cases`] from the
/// fixed seed of [`config`], exponents up to `max_exponent`.
///
/// ```
/// use phong::albedo::{Frame, GaussLegendre};
/// use phong::{kit, normalized::{blinn_phong_brdf, lambert_brdf}, tolerance::Tolerance, Material, Vec3};
/// let brdf = |m: &Material<f64>, n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| {
///     lambert_brdf(m.diffuse) + m.specular.rgb() * blinn_phong_brdf(n, l, v, m.lobe)
/// };
/// let gl = GaussLegendre::<24>::new();
/// kit::assert_energy(&gl, |a| Frame::Halfway { exponent: a }, brdf, 1000.0, Tolerance::abs(1e-9));
/// ```
///
/// # Panics
/// If a case fails.
#[track_caller]
pub fn assert_energy<T: Float, const N: usize>(
    gl: &GaussLegendre<N>,
    frame: impl Fn(f64) -> Frame,
    brdf: impl Fn(&Material<T>, Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    max_exponent: f64,
    tol: Tolerance,
) {
    let r = run_with_edges(
        config(16),
        energy_edge_cases(max_exponent),
        energy_cases(max_exponent),
        |c| check_energy(gl, &frame, &brdf, c, tol),
    );
    report("assert_energy", r);
}
