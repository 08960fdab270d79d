//! Energy-normalised forms: the constant factors that turn the classic lobes into BRDFs whose
//! directional albedo is at most 1.
//!
//! The classic model's terms (`Rd·max(0, n·l)`, `Rs·max(0, v·r)^α`, `Rs·max(0, n·h)^α`) are not BRDFs:
//! their energy grows or shrinks with `α` (an un-normalised Phong lobe with `α = 1` reflects
//! about twice the energy it receives, one with `α = 10000` about 1/1600 of it; see the furnace
//! table in the README). Multiplying a lobe by the factor below makes its directional albedo
//! `ρ(l) = ∫ f(l, v) (n·v) dω_v` equal to 1 at normal incidence (exactly, for the first three)
//! and below 1 elsewhere:
//!
//! | BRDF | factor | source |
//! |---|---|---|
//! | Lambert `R/π` | `1/π` | Lambert (1760); any radiometry text |
//! | Phong `N·max(0, v·r)^α` | `(α + 2)/(2π)` | Lafortune & Willems (1994) |
//! | Blinn-Phong `N·max(0, n·h)^α`, exact | `(α + 2)(α + 4) / (8π(2^(−α/2) + α))` | Giesen (2009) |
//! | Blinn-Phong, approximate | `(α + 8)/(8π)` | Akenine-Möller, Haines & Hoffman (2008) |
//!
//! These BRDFs replace `R·L·lobe` with `R·L·N·lobe·(n·l)` in a renderer's light loop (the
//! `n·l` comes from the rendering equation; the classic model's specular omits it). Both
//! specular BRDFs take `(n, l, v, α)`.
//!
//! ## The physically based light loop
//! [`Shader::brdf`](crate::Shader::brdf) and [`Shader::radiance`](crate::Shader::radiance)
//! compose it for a shader's lobe: `f = Rd/π + Rs·N(α)·lobe(n, l, v)^α` (the lobe's own
//! normalisation `N`, [`Specular::normalization`](crate::Specular::normalization)) and the
//! reflected radiance `L_o = f · E · max(0, n·l)`, with no light where `n·l ≤ 0`.
//!
//! **What a light's intensity means here.** `E` is the light's *irradiance* on a surface
//! facing it (W/m² for a sun; for a point light of intensity `I`, `E = I/d²`,
//! [`InverseSquare`](crate::InverseSquare)). A light's colours in the classic model are
//! not radiometric quantities, so one value `E` replaces `Ld` and `Ls`, and ambient is not part
//! of this mode (use an environment term of your own).
//!
//! **Where π goes.** It is in the BRDF: a white Lambert surface facing a light of irradiance
//! `E` reflects radiance `E/π`. To reuse a scene tuned for the classic model (where the same
//! surface shows `Ld`), give the light `E = π·Ld`; a renderer that writes `E = π` for a
//! "unit" sun does exactly that. Never put a second `1/π` on the light.
//!
//! ```
//! use phong::{BlinnPhong, Clamped, DirectionalLight, Intensity, Light, Material, Shader, Vec3};
//! type Pbr = Shader<Clamped, BlinnPhong>;
//! // Rd + Rs ≤ 1 per channel, checked: the BRDF then reflects at most what it receives.
//! let m = Material::<f64>::new([0.0; 3], [0.5, 0.3, 0.2], [0.4; 3], 100.0)?.energy_conserving()?;
//! let sun = DirectionalLight::new(Light::white(1.0)?, [0.0, 0.3, 1.0])?;
//! let e = Intensity::new([core::f64::consts::PI; 3])?; // E = π: a white Lambert surface shows 1
//! let (n, v) = (Vec3::Z, Vec3::new(0.0, -0.3, 1.0).try_normalize()?);
//! let mut radiance = phong::Rgb::BLACK;
//! for light in [sun] {
//!     let visible = 1.0; // the shadow ray's answer
//!     radiance += Pbr::radiance(&m, e, &Pbr::prepare(light.l(), v), n) * visible;
//! }
//! // Viewer at the mirror direction: diffuse Rd·cos θ plus the lobe's peak, π·Rs·N·cos θ.
//! let cos = sun.l().z;
//! let peak = phong::normalized::blinn_phong_normalization(m.lobe);
//! let want = (0.5 + core::f64::consts::PI * 0.4 * peak) * cos;
//! assert!((radiance.r - want).abs() < 1e-12 * want);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! **Energy: the rule `Rd + Rs ≤ 1`.** With the exact normalisations each lobe's albedo is at
//! most 1 (exactly 1 at normal incidence), so a material with `Rd + Rs ≤ 1` per channel
//! reflects at most the energy it receives; [`Material::energy_conserving`](crate::Material::energy_conserving)
//! checks it (`0.35 + 0.9` is refused). The approximate Blinn-Phong factor reflects up to
//! [`BLINN_PHONG_APPROX_MAX_RATIO`] times more, so with it keep `Rd + 1.0752·Rs ≤ 1`.
//!
//! ## Derivations (checked numerically by `tests/it/furnace.rs`)
//! - Lambert: `∫ (n·v) dω_v = π` over the hemisphere.
//! - Phong: at normal incidence `r = n`, and `∫ cos^α θ cos θ dω = 2π ∫₀^{π/2} cos^{α+1} θ
//!   sin θ dθ = 2π/(α + 2)`. At oblique incidence the lobe is cut by the horizon and the albedo
//!   falls below 1.
//! - Blinn-Phong: at normal incidence (`l = n`) the half-angle is `θ_h = θ_v/2`, and with
//!   `c = cos θ_h`, `∫ cos^α(θ_v/2) cos θ_v dω_v = 8π ∫_{1/√2}^1 (2c^{α+3} − c^{α+1}) dc
//!   = 8π(α + 2^{−α/2}) / ((α + 2)(α + 4))`: Giesen's factor is its reciprocal.
//! - The approximation `(α + 8)/(8π)` (Real-Time Rendering, 3rd ed., §7.6) matches the exact
//!   factor at `α = 0` and as `α → ∞`, and in real arithmetic is never below it (computed, the
//!   two can cross by their rounding where the ratio is within it of 1): the ratio approximate/exact is
//!   `(α + 8)(α + 2^{−α/2}) / ((α + 2)(α + 4))`, which is 1 at `α = 0`, rises to its maximum
//!   [`BLINN_PHONG_APPROX_MAX_RATIO`] ≈ 1.07520 at `α ≈ 8.76`, and falls as `1 + 2/α` for large
//!   `α` (1.018 at 100, 1.0020 at 1000, 1.0002 at 10000). So the approximate form reflects up
//!   to 7.52 % **more** energy than it receives at normal incidence for mid-range exponents:
//!   it does not strictly conserve energy.
//!
//! ## Sources
//! - Fabian Giesen, "Derivation of the normalization factor for Blinn-Phong", 2009,
//!   <https://www.farbrausch.de/~fg/stuff/phong.pdf>.
//! - Eric P. Lafortune and Yves D. Willems, "Using the modified Phong reflectance model for
//!   physically based rendering", Technical Report CW 197, KU Leuven, 1994.
//! - Tomas Akenine-Möller, Eric Haines and Naty Hoffman, *Real-Time Rendering*, 3rd ed.,
//!   A K Peters, 2008, §7.6.
//!
//! Every factor is total: finite and positive for every valid exponent (finite, `≥ 0`), from
//! `α = 0` (where all four are `1/π`, the Lambert factor) up to `T::MAX`, with no intermediate
//! overflow.

use crate::math::Float;
use crate::{Exponent, Reflectance, Rgb, Vec3, blinn_phong_lobe, halfway, phong_lobe};

/// The largest ratio [`blinn_phong_normalization_approx`] / [`blinn_phong_normalization`] over
/// all `α ≥ 0`, rounded up: the approximate factor is in `[1, 1.07521)` times the exact one.
///
/// Measured in `f64` by `normalized::tests::approx_ratio_bound` on a sweep of `α` from 0 to
/// 10⁶ (step 10⁻³ up to 100), maximum 1.075201161… at `α ≈ 8.764`; above 10⁶ the ratio is
/// `1 + 2/α + O(α⁻²)`. The minimum, 1, is at `α = 0`.
pub const BLINN_PHONG_APPROX_MAX_RATIO: f64 = 1.075_21;

#[inline]
fn pi<T: Float>() -> T {
    T::from_f64(core::f64::consts::PI)
}

/// The Lambert normalisation `1/π`: `R/π` is the energy-conserving diffuse BRDF, with
/// directional albedo exactly `R` at every incidence.
///
/// Within half an ulp of `1/π`.
///
/// ```
/// let k = phong::normalized::lambert_normalization::<f64>();
/// assert!((k * core::f64::consts::PI - 1.0).abs() < 1e-15);
/// ```
#[inline]
#[must_use]
pub fn lambert_normalization<T: Float>() -> T {
    T::from_f64(core::f64::consts::FRAC_1_PI)
}

/// The normalised Lambert BRDF `R/π`, per channel. Finite, in `[0, 1/π]`.
///
/// ```
/// use phong::{normalized::lambert_brdf, Reflectance};
/// let f = lambert_brdf(Reflectance::new([1.0f32, 0.5, 0.0]).unwrap());
/// assert!((f.r * core::f32::consts::PI - 1.0).abs() < 1e-6 && f.b == 0.0);
/// ```
#[inline]
#[must_use]
pub fn lambert_brdf<T: Float>(rd: Reflectance<T>) -> Rgb<T> {
    rd.rgb() * lambert_normalization::<T>()
}

/// The Phong normalisation `(α + 2)/(2π)` (Lafortune & Willems 1994): with it the Phong BRDF
/// `f = (α + 2)/(2π) · max(0, v·r)^α` has albedo exactly 1 at normal incidence and below 1 at
/// oblique incidence (the lobe is cut by the horizon).
///
/// `α = 0` gives `1/π`; `α = T::MAX` gives `MAX/(2π)` (finite). Error: within 1.5 ulps (one
/// rounding each for `α + 2`, `π` and the division).
///
/// ```
/// use phong::{normalized::phong_normalization, Exponent};
/// let n = phong_normalization(Exponent::new(0.0f64).unwrap());
/// assert!((n - 1.0 / core::f64::consts::PI).abs() < 1e-16);
/// assert!(phong_normalization(Exponent::new(f32::MAX).unwrap()).is_finite());
/// ```
#[inline]
#[must_use]
pub fn phong_normalization<T: Float>(alpha: Exponent<T>) -> T {
    (alpha.get() + T::TWO) / (T::TWO * pi::<T>())
}

/// The exact Blinn-Phong normalisation `(α + 2)(α + 4) / (8π(2^(−α/2) + α))` (Giesen 2009):
/// with it the Blinn-Phong BRDF `f = N·max(0, n·h)^α` has albedo exactly 1 at normal incidence
/// and below 1 at oblique incidence.
///
/// Evaluated as `(α + 2)/(8π) · (α + 4)/(α + 2^(−α/2))`: the second factor lies in `[1, 4]`, so
/// nothing overflows for any finite `α` (the product `(α + 2)(α + 4)` would overflow `f32` for
/// `α > 1.8·10¹⁹`). `α = 0` gives `1/π`; `α = T::MAX` gives `MAX/(8π)`; for large `α` it
/// tends to `(α + 6)/(8π)`. Error: within 5 ulps (seven roundings of half an ulp, and 1 ulp of
/// `exp2`), checked against the unfactored formula in `f64`.
///
/// ```
/// use phong::{normalized::blinn_phong_normalization, Exponent};
/// let pi = core::f64::consts::PI;
/// // α = 2: (4·6)/(8π(1/2 + 2)) = 6/(5π).
/// let n = blinn_phong_normalization(Exponent::new(2.0f64).unwrap());
/// assert!((n - 6.0 / (5.0 * pi)).abs() < 1e-15);
/// assert!(blinn_phong_normalization(Exponent::new(f32::MAX).unwrap()).is_finite());
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_normalization<T: Float>(alpha: Exponent<T>) -> T {
    let a = alpha.get();
    let eight_pi = T::from_f64(8.0) * pi::<T>();
    let q = (a + T::from_f64(4.0)) / (a + (-(a * T::HALF)).exp2());
    (a + T::TWO) / eight_pi * q
}

/// The common approximation `(α + 8)/(8π)` of [`blinn_phong_normalization`]
/// (Akenine-Möller, Haines & Hoffman, *Real-Time Rendering*, 3rd ed., §7.6).
///
/// In real arithmetic never below the exact factor and at most
/// [`BLINN_PHONG_APPROX_MAX_RATIO`] (1.07521) times it; computed, it can fall below the
/// computed exact factor by their rounding (at most 6 ulps by the two bounds, 2 measured), only
/// where the true ratio is within `6.5ε` of 1 (`f32`: `α` below about `10⁻⁴` or above about
/// `10⁶`; `f64`: below `10⁻¹³` or above `10¹⁴`): the largest excess, 7.52 %, is at `α ≈ 8.76`; it is 1.8 % at `α = 100` and `≈ 2/α`
/// beyond. So a BRDF using it has albedo up to 1.0752 at normal incidence: it is cheaper, not
/// energy-conserving. `α = 0` gives `1/π`; `α = T::MAX` gives `MAX/(8π)`. Error against the
/// formula: within 1.5 ulps.
///
/// ```
/// use phong::normalized::{blinn_phong_normalization, blinn_phong_normalization_approx};
/// use phong::Exponent;
/// let a = Exponent::new(100.0f64).unwrap();
/// let ratio = blinn_phong_normalization_approx(a) / blinn_phong_normalization(a);
/// assert!(ratio > 1.0 && ratio < 1.02);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_normalization_approx<T: Float>(alpha: Exponent<T>) -> T {
    (alpha.get() + T::from_f64(8.0)) / (T::from_f64(8.0) * pi::<T>())
}

/// The normalised Phong BRDF `(α + 2)/(2π) · max(0, v·r)^α` (scalar; multiply by `Rs`), with
/// `r = reflect(l, n)`.
///
/// Reciprocal in `l` and `v`, `≥ 0` and finite for every input; at most
/// [`phong_normalization`]`(α)`. Degenerate input as [`phong_lobe`]; like the bare lobe, it
/// does not cut light below the surface. Preconditions: unit `n`, `l`, `v`.
///
/// ```
/// use phong::{normalized::phong_brdf, Exponent, Vec3};
/// let n = Vec3::new(0.0f64, 0.0, 1.0);
/// let f = phong_brdf(n, n, n, Exponent::new(10.0).unwrap());
/// assert!((f - 12.0 / (2.0 * core::f64::consts::PI)).abs() < 1e-14);
/// ```
#[inline]
#[must_use]
pub fn phong_brdf<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>, alpha: Exponent<T>) -> T {
    phong_normalization(alpha) * phong_lobe(n, l, v, alpha)
}

/// The normalised Blinn-Phong BRDF `N·max(0, n·h)^α` with the exact factor
/// [`blinn_phong_normalization`] and `h = halfway(l, v)` (scalar; multiply by `Rs`): the same
/// `(n, l, v, α)` shape as [`phong_brdf`].
///
/// `≥ 0` and finite for every input; at most the factor. Reciprocal in `l` and `v` (`h` is
/// symmetric). Degenerate input as [`blinn_phong_lobe`] (the zero `h` of `l = −v` gives 0);
/// like the bare lobe, it does not cut light below the surface. Preconditions: unit `n`, `l`,
/// `v`. Error: the factor's 5 ulps times the lobe's bound (see the precision tiers) plus the
/// halfway vector's rounding.
///
/// ```
/// use phong::{normalized::blinn_phong_brdf, Exponent, Vec3};
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let grazing = Vec3::new(1.0, 0.0, 0.0);
/// assert!(blinn_phong_brdf(n, grazing, grazing, Exponent::new(4.0).unwrap()) == 0.0);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_brdf<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>, alpha: Exponent<T>) -> T {
    blinn_phong_normalization(alpha) * blinn_phong_lobe(n, halfway(l, v), alpha)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{Tolerance, check};

    fn exact_f64(a: f64) -> f64 {
        // The unfactored formula, as written in the sources.
        (a + 2.0) * (a + 4.0) / (8.0 * core::f64::consts::PI * (libm::exp2(-a / 2.0) + a))
    }

    fn ex<T: Float>(a: T) -> Exponent<T> {
        Exponent::new(a).unwrap()
    }

    fn alphas() -> impl Iterator<Item = f64> {
        let mut v = [0.0; 64];
        for (i, x) in v.iter_mut().enumerate() {
            // 0, then 1e-6 .. ~1e19 in geometric steps.
            *x = if i == 0 {
                0.0
            } else {
                1e-6 * libm::pow(2.0, i as f64)
            };
        }
        v.into_iter()
            .chain(crate::edge::exponents::<f64>())
            .filter(|a| *a < 1e150)
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn alpha_zero_is_lambert() {
        let inv_pi = lambert_normalization::<f64>();
        for f in [
            phong_normalization(ex(0.0)),
            blinn_phong_normalization(ex(0.0)),
            blinn_phong_normalization_approx(ex(0.0)),
        ] {
            assert!(Tolerance::ulps(1).accepts(f, inv_pi), "{f}");
        }
        let inv_pi = lambert_normalization::<f32>();
        assert!(Tolerance::ulps(1).accepts(blinn_phong_normalization(ex(0.0f32)), inv_pi));
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn exact_matches_unfactored_formula() {
        // f64: factored vs unfactored, both in f64: ~7 roundings of ε/2 each side, plus exp2.
        // f32: against the f64 value rounded to f32: 5 ulps (see the doc).
        for a in alphas() {
            let r = exact_f64(a);
            check(blinn_phong_normalization(ex(a)), r, Tolerance::ulps(8))
                .unwrap_or_else(|e| panic!("f64 α = {a}: {e:?}"));
            if a < 1e30 {
                let a32 = a as f32;
                let r32 = exact_f64(f64::from(a32)) as f32;
                check(blinn_phong_normalization(ex(a32)), r32, Tolerance::ulps(5))
                    .unwrap_or_else(|e| panic!("f32 α = {a32}: {e:?}"));
            }
        }
        // A hand value: α = 2 gives 6/(5π).
        let six_fifths_pi = 6.0 / (5.0 * core::f64::consts::PI);
        assert!(Tolerance::ulps(4).accepts(blinn_phong_normalization(ex(2.0)), six_fifths_pi));
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn total_up_to_max() {
        fn each<T: Float>() {
            for a in crate::edge::exponents::<T>() {
                for f in [
                    phong_normalization(ex(a)),
                    blinn_phong_normalization(ex(a)),
                    blinn_phong_normalization_approx(ex(a)),
                ] {
                    assert!(f.is_finite() && f > T::ZERO, "α = {a}: {f}");
                }
            }
            // At MAX the exact and approximate factors agree with α/(8π) to rounding.
            let m = blinn_phong_normalization(ex(T::MAX));
            let approx = blinn_phong_normalization_approx(ex(T::MAX));
            assert!(Tolerance::ulps(4).accepts(m, approx), "{m} vs {approx}");
        }
        each::<f32>();
        each::<f64>();
        // The f32 product (α + 2)(α + 4) overflows here; the factored form does not.
        let a = 1e20f32;
        assert!(((a + 2.0) * (a + 4.0)).is_infinite());
        let expected = (exact_f64(1e20)) as f32;
        assert!(Tolerance::ulps(5).accepts(blinn_phong_normalization(ex(a)), expected));
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn approx_ratio_bound() {
        // Sweep α in f64; the ratio must lie in [1, BLINN_PHONG_APPROX_MAX_RATIO] and reach
        // within 1e-5 of the bound (so the bound is tight, not just safe).
        let mut max = (0.0f64, 0.0f64);
        let mut a = 0.0f64;
        while a <= 1e6 {
            let r = blinn_phong_normalization_approx(ex(a)) / blinn_phong_normalization(ex(a));
            assert!(r >= 1.0 - 4.0 * f64::EPSILON, "α = {a}: ratio {r}");
            assert!(r <= BLINN_PHONG_APPROX_MAX_RATIO, "α = {a}: ratio {r}");
            if r > max.0 {
                max = (r, a);
            }
            a += if a < 100.0 { 1e-3 } else { a * 1e-3 };
        }
        assert!(BLINN_PHONG_APPROX_MAX_RATIO - max.0 < 1e-5, "{max:?}");
        assert!((max.1 - 8.764).abs() < 0.01, "{max:?}");
        // Large α: 1 + 2/α to first order (from (α² + 8α)/(α² + 6α + 8)).
        for a in [1e4, 1e6, 1e8] {
            let r = blinn_phong_normalization_approx(ex(a)) / blinn_phong_normalization(ex(a));
            assert!(
                ((r - 1.0) * a / 2.0 - 1.0).abs() < 20.0 / a + 1e-6,
                "α = {a}: {r}"
            );
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn brdfs_peak_at_their_factor() {
        let n = Vec3::<f64>::Z;
        let a = ex(50.0);
        assert!(Tolerance::ulps(2).accepts(phong_brdf(n, n, n, a), phong_normalization(a)));
        assert!(
            Tolerance::ulps(2).accepts(blinn_phong_brdf(n, n, n, a), blinn_phong_normalization(a))
        );
        let rd = Reflectance::new([0.5f64, 0.25, 1.0]).unwrap();
        let f = lambert_brdf(rd);
        assert!(Tolerance::ulps(1).accepts(f.b, lambert_normalization::<f64>()));
    }
}
