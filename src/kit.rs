//! A test kit for renderers: run the model's physical invariants against **your own** shading
//! functions (feature `proptest`).
//!
//! Each check takes a shading closure and one input configuration and returns `Ok(())` or the
//! [`Violation`] it found; it is built on the named checks in
//! [`invariants`], so a failure names the invariant and the two numbers that
//! disagree. Use them inside a `proptest!` block with generated inputs, or over a fixed list
//! such as [`edge::configs`](crate::edge::configs) with [`check_shader`].
//!
//! Closures follow the crate's conventions: every direction points away from the surface,
//! `n`, `l`, `v` are unit length, and they are called as `f(n, l, v)`.
//! - A **shader** `Fn(n, l, v) -> Rgb<T>` is the direct light of one light (diffuse plus
//!   specular, no ambient), e.g. `Rd·Ld·max(0, n·l) + Rs·Ls·lobe`.
//! - A **BRDF** `Fn(n, l, v) -> T` is a reflectance per unit solid angle (e.g.
//!   `(α + 2)/(2π)·max(0, v·r)^α`); reciprocity and energy conservation are properties of a
//!   BRDF, not of the shader (whose diffuse `n·l` factor is not symmetric in `l` and `v`).
//! - A **lobe** `Fn(n, l, v) -> T` is the bare specular factor (`max(0, v·r)^α`), in `[0, 1]`.
//!
//! | invariant | check | catches |
//! |---|---|---|
//! | energy never negative, finite | [`never_negative`] | a negative lobe, NaN from `pow(0, 0)` or `0·∞` |
//! | each term at most `R·L` | [`bounded`] | a missing clamp of a cosine above 1 |
//! | no direct light from below | [`dark_below_surface`] | specular on back faces |
//! | Helmholtz reciprocity | [`reciprocal`] | a lobe that is not symmetric in `l` and `v` |
//! | `h` independent of `n` | [`halfway_independent_of_n`] | a halfway vector built with `n` |
//! | angle in equals angle out | [`reflection_law`], [`peaks_at_mirror`] | GLSL's `reflect(l, n)` for `reflect(−l, n)` |
//! | energy conservation | [`conserves_energy`] | an un-normalised or over-normalised BRDF |

use crate::albedo::{directional_albedo, Frame, GaussLegendre};
use crate::edge::Config;
use crate::invariants::{self, Violation};
use crate::math::Float;
use crate::tolerance::Tolerance;
use crate::{reflect, Rgb, Vec3};

/// Energy is never negative and always finite: `shade(n, l, v)` has every channel finite and
/// `≥ 0`. For any input, including non-unit, NaN and infinite ones.
///
/// # Errors
/// The first negative, infinite or NaN channel.
///
/// ```
/// use phong::{kit, Rgb, Vec3};
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let negative_lobe = |n: Vec3<f32>, l: Vec3<f32>, _v| Rgb::splat(n.dot(l) - 0.5);
/// assert!(kit::never_negative(negative_lobe, n, n * 0.1, n).is_err());
/// ```
pub fn never_negative<T: Float>(
    shade: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Result<(), Violation> {
    invariants::energy_is_valid(shade(n, l, v))
}

/// Each channel is at most `bound` (the shader's `Rd·Ld + Rs·Ls`, say), allowing `tol`.
///
/// # Errors
/// The first channel above its bound.
pub fn bounded<T: Float>(
    shade: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    bound: Rgb<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    invariants::bounded_by(shade(n, l, v), bound, tol)
}

/// No direct light from below the surface: where `n·l ≤ 0`, `shade(n, l, v)` is exactly black.
///
/// # Errors
/// The first non-zero channel when `n·l ≤ 0`.
///
/// ```
/// use phong::{kit, phong_lobe, Exponent, Rgb, Vec3};
/// let a = Exponent::new(10.0f64).unwrap();
/// // Specular on back faces: the bare lobe without the n·l > 0 cut.
/// let wrong = |n, l, v| Rgb::splat(phong_lobe(n, l, v, a));
/// let n = Vec3::new(0.0, 0.0, 1.0);
/// let below = Vec3::new(0.8, 0.0, -0.6); // its mirror r = (−0.8, 0, −0.6)
/// let v = Vec3::new(-1.0, 0.0, 0.0); // v·r = 0.8: the lobe is 0.8^10 ≈ 0.11 here
/// assert!(kit::dark_below_surface(wrong, n, below, v).is_err());
/// ```
pub fn dark_below_surface<T: Float>(
    shade: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Result<(), Violation> {
    invariants::dark_below_surface(n.dot(l), shade(n, l, v))
}

/// Helmholtz reciprocity: `brdf(n, l, v) = brdf(n, v, l)` under `tol`.
///
/// # Errors
/// If the two differ beyond `tol`.
///
/// ```
/// use phong::{kit, phong_lobe, tolerance::Tolerance, Exponent, Vec3};
/// let a = Exponent::new(20.0f64).unwrap();
/// let n = Vec3::new(0.0, 0.0, 1.0);
/// let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.48, 0.36, 0.8));
/// let t = Tolerance::ulps(64).or_abs(1e-15);
/// assert!(kit::reciprocal(|n, l, v| phong_lobe(n, l, v, a), n, l, v, t).is_ok());
/// // Weighting the lobe by n·l breaks it (that is the shader, not the BRDF).
/// let shader = |n: Vec3<f64>, l: Vec3<f64>, v| n.dot(l) * phong_lobe(n, l, v, a);
/// assert!(kit::reciprocal(shader, n, l, Vec3::new(0.0, 0.0, 1.0), t).is_err());
/// ```
pub fn reciprocal<T: Float>(
    brdf: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> T,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    invariants::same_rgb(
        "Helmholtz reciprocity (f(l, v) = f(v, l))",
        Rgb::splat(brdf(n, l, v)),
        Rgb::splat(brdf(n, v, l)),
        tol,
    )
}

/// The halfway vector does not depend on the normal: `halfway(n1, l, v) = halfway(n2, l, v)`,
/// and it bisects `l` and `v` with unit length (see
/// [`invariants::halfway_bisects`]), for a user's `halfway(n, l, v)`.
///
/// # Errors
/// The first of the two invariants that fails under `tol`.
///
/// ```
/// use phong::{halfway, kit, tolerance::Tolerance, Vec3};
/// let (n1, n2) = (Vec3::new(0.0f64, 0.0, 1.0), Vec3::new(0.0, 0.6, 0.8));
/// let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8));
/// let t = Tolerance::abs(1e-12);
/// assert!(kit::halfway_independent_of_n(|_, l, v| halfway(l, v), n1, n2, l, v, t).is_ok());
/// // Reflecting v about n instead is not a halfway vector.
/// let wrong = |n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| halfway(l, phong::reflect(v, n));
/// assert!(kit::halfway_independent_of_n(wrong, n1, n2, l, v, t).is_err());
/// ```
pub fn halfway_independent_of_n<T: Float>(
    halfway: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Vec3<T>,
    n1: Vec3<T>,
    n2: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    let h = halfway(n1, l, v);
    invariants::same_vec3("h is independent of n", h, halfway(n2, l, v), tol)?;
    invariants::halfway_bisects(l, v, h, tol)
}

/// Angle in equals angle out, for a user's reflection `reflect(l, n)` in the crate's outgoing
/// convention: `n·r = n·l`, `|r| = |l|`, coplanar (see [`invariants::reflection_law`]).
///
/// # Errors
/// The first equality that fails under `tol`.
///
/// ```
/// use phong::{kit, reflect, reflect_incident, tolerance::Tolerance, Vec3};
/// let (n, l) = (Vec3::new(0.0f32, 0.0, 1.0), Vec3::new(0.6, 0.0, 0.8));
/// let t = Tolerance::abs(1e-6);
/// assert!(kit::reflection_law(reflect, n, l, t).is_ok());
/// assert!(kit::reflection_law(reflect_incident, n, l, t).is_err(), "GLSL convention");
/// ```
pub fn reflection_law<T: Float>(
    reflect: impl Fn(Vec3<T>, Vec3<T>) -> Vec3<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    invariants::reflection_law(n, l, reflect(l, n), tol)
}

/// Angle in equals angle out, for a lobe: `lobe(n, l, r) ≥ lobe(n, l, v)` where
/// `r = reflect(l, n)` is the mirror direction.
///
/// Checked for `n·l > √ε` only (passes otherwise): at grazing light `l + r = 2(n·l)n` is
/// computed with an absolute error of a few ε, so the halfway vector of the mirror
/// configuration is off by about `ε/(n·l)` radians, and a Blinn-Phong lobe evaluated there
/// loses about `α(ε/(n·l))²/2`, which for `n·l > √ε` is within `αε` of its peak.
///
/// # Errors
/// If the lobe is larger at `v` than at the mirror direction, beyond `tol`.
pub fn peaks_at_mirror<T: Float>(
    lobe: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> T,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    let n_dot_l = n.dot(l);
    if n_dot_l.is_nan() || n_dot_l <= T::EPSILON.sqrt() {
        return Ok(());
    }
    invariants::peaks_at_mirror(lobe(n, l, reflect(l, n)), lobe(n, l, v), tol)
}

/// Energy conservation in a white furnace: the directional albedo
/// `ρ(l) = ∫ brdf(n, l, v)(n·v) dω_v`, by [`directional_albedo`] with the rule `gl` in
/// `frame` (the frame and exponent of the lobe; see [`Frame`]), is at most `bound` (1, or the
/// BRDF's reflectance), allowing `tol` for the quadrature's error. For light at or below the
/// horizon (`n·l ≤ 0`) it passes. The quadrature runs in `f64`; the closure is called with the
/// node directions rounded to `T`.
///
/// # Errors
/// If the albedo exceeds `bound` beyond `tol`, or is NaN.
///
/// ```
/// use phong::albedo::{Frame, GaussLegendre};
/// use phong::{kit, phong_lobe, normalized::phong_brdf, tolerance::Tolerance, Exponent, Vec3};
/// let gl = GaussLegendre::<32>::new();
/// let a = Exponent::new(10.0f64).unwrap();
/// let (n, l) = (Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 1.0));
/// let frame = Frame::Mirror { exponent: 10.0 };
/// let t = Tolerance::abs(1e-9);
/// assert!(kit::conserves_energy(&gl, |n, l, v| phong_brdf(n, l, v, a), n, l, frame, 1.0, t).is_ok());
/// // The seed's lobe as a BRDF with α = 1 reflects 2π/3 ≈ 2.09 of the light.
/// let a1 = Exponent::new(1.0).unwrap();
/// let seed = |n, l, v| phong_lobe(n, l, v, a1);
/// let frame = Frame::Mirror { exponent: 1.0 };
/// assert!(kit::conserves_energy(&gl, seed, n, l, frame, 1.0, t).is_err());
/// ```
pub fn conserves_energy<T: Float, const N: usize>(
    gl: &GaussLegendre<N>,
    brdf: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> T,
    n: Vec3<T>,
    l: Vec3<T>,
    frame: Frame,
    bound: f64,
    tol: Tolerance,
) -> Result<(), Violation> {
    let wide = |u: Vec3<T>| Vec3::new(u.x.to_f64(), u.y.to_f64(), u.z.to_f64());
    let narrow = |u: Vec3<f64>| Vec3::new(T::from_f64(u.x), T::from_f64(u.y), T::from_f64(u.z));
    let rho = directional_albedo(gl, wide(n), wide(l), frame, |v| {
        brdf(n, l, narrow(v)).to_f64()
    });
    invariants::albedo_at_most(rho, bound, tol)
}

/// A lobe or BRDF as a trait object, `f(n, l, v)`, for [`check_shader`].
pub type Lobe<'a, T> = &'a dyn Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> T;

/// The pointwise checks over a list of configurations (e.g.
/// [`edge::configs`](crate::edge::configs)): [`never_negative`], [`bounded`] by `bound` and
/// [`dark_below_surface`] for the shader; [`reciprocal`], [`never_negative`] and
/// [`peaks_at_mirror`] for the lobe (pass `None` for a shader without one).
///
/// # Errors
/// The first violation, with the configuration's name.
pub fn check_shader<T: Float>(
    shade: impl Fn(Vec3<T>, Vec3<T>, Vec3<T>) -> Rgb<T>,
    lobe: Option<Lobe<'_, T>>,
    bound: Rgb<T>,
    configs: &[Config<T>],
    tol: Tolerance,
) -> Result<(), (&'static str, Violation)> {
    for c in configs {
        let at = |r: Result<(), Violation>| r.map_err(|e| (c.name, e));
        at(never_negative(&shade, c.n, c.l, c.v))?;
        at(bounded(&shade, bound, c.n, c.l, c.v, tol))?;
        at(dark_below_surface(&shade, c.n, c.l, c.v))?;
        if let Some(lobe) = lobe {
            at(never_negative(
                |n, l, v| Rgb::splat(lobe(n, l, v)),
                c.n,
                c.l,
                c.v,
            ))?;
            at(reciprocal(lobe, c.n, c.l, c.v, tol))?;
            at(peaks_at_mirror(lobe, c.n, c.l, c.v, tol))?;
        }
    }
    Ok(())
}
