//! The model's physical invariants as named checks, shared by the crate's property tests, its
//! fuzz targets and the test kit, and offered to renderers that test their own shaders.
//!
//! Each check returns `Ok(())` or the [`Violation`] it found, with the invariant's name and the
//! two numbers that disagree. Comparisons go through [`tolerance`](crate::tolerance), the crate's
//! one float comparison; the caller chooses the tolerance from the float type and the size of
//! the inputs.

use crate::math::Float;
use crate::tolerance::{Tolerance, check};
use crate::{Rgb, Vec3};
use core::fmt;

/// An invariant that did not hold: which one, and the value found against the value required.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Violation {
    /// The invariant's name, e.g. `"energy is never negative"`.
    pub invariant: &'static str,
    /// The value found.
    pub found: f64,
    /// The value (or bound) it had to match.
    pub required: f64,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: found {}, required {}",
            self.invariant, self.found, self.required
        )
    }
}

impl core::error::Error for Violation {}

fn close<T: Float>(
    name: &'static str,
    found: T,
    required: T,
    tol: Tolerance,
) -> Result<(), Violation> {
    check(found, required, tol).map_err(|_| Violation {
        invariant: name,
        found: found.to_f64(),
        required: required.to_f64(),
    })
}

/// Energy is never negative, and finite: every channel is finite and `≥ 0` (NaN fails).
///
/// # Errors
/// The first channel that is negative, infinite or NaN.
///
/// ```
/// use phong::{invariants::energy_is_valid, Rgb};
/// assert!(energy_is_valid(Rgb::new(0.0f32, 1.0, 2.0)).is_ok());
/// assert!(energy_is_valid(Rgb::new(0.0f32, -1e-30, 0.0)).is_err());
/// assert!(energy_is_valid(Rgb::new(f32::NAN, 0.0, 0.0)).is_err());
/// ```
pub fn energy_is_valid<T: Float>(i: Rgb<T>) -> Result<(), Violation> {
    for c in i.to_array() {
        if !(c.is_finite() && c >= T::ZERO) {
            return Err(Violation {
                invariant: "energy is finite and never negative",
                found: c.to_f64(),
                required: 0.0,
            });
        }
    }
    Ok(())
}

/// Each channel is at most its bound (typically `R·L`, or the sum of a model's `R·L`),
/// allowing `tol` above it.
///
/// # Errors
/// The first channel above its bound beyond `tol`.
pub fn bounded_by<T: Float>(i: Rgb<T>, bound: Rgb<T>, tol: Tolerance) -> Result<(), Violation> {
    for (c, b) in i.to_array().into_iter().zip(bound.to_array()) {
        if c > b || c.is_nan() {
            close("each term is at most R·L", c, b, tol)?;
        }
    }
    Ok(())
}

/// The angle of incidence equals the angle of reflection, for the reflection `r` of `l` about
/// unit `n`: `n·r = n·l`, `|r| = |l|`, and `r` lies in the plane of `n` and `l`
/// (`(n × l)·r = 0`).
///
/// # Errors
/// The first of the three equalities that fails under `tol`.
pub fn reflection_law<T: Float>(
    n: Vec3<T>,
    l: Vec3<T>,
    r: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    close(
        "angle of incidence equals angle of reflection (n·r = n·l)",
        n.dot(r),
        n.dot(l),
        tol,
    )?;
    close(
        "reflection keeps length (|r| = |l|)",
        r.length(),
        l.length(),
        tol,
    )?;
    close(
        "r lies in the plane of n and l ((n × l)·r = 0)",
        n.cross(l).dot(r),
        T::ZERO,
        tol,
    )
}

/// The halfway vector bisects `l` and `v`: `h·l = h·v` and `|h| = 1` (the zero `h` of the
/// degenerate `l = −v` passes only the first).
///
/// # Errors
/// The first equality that fails under `tol`.
pub fn halfway_bisects<T: Float>(
    l: Vec3<T>,
    v: Vec3<T>,
    h: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    close("h bisects l and v (h·l = h·v)", h.dot(l), h.dot(v), tol)?;
    if h == Vec3::ZERO {
        return Ok(());
    }
    close("h is unit length", h.length(), T::ONE, tol)
}

/// Two colours agree channel by channel under `tol`; `name` says which invariant that is
/// (Helmholtz reciprocity, `h` independent of `n`, two-sided equals clamped, …).
///
/// # Errors
/// The first channel that disagrees.
pub fn same_rgb<T: Float>(
    name: &'static str,
    a: Rgb<T>,
    b: Rgb<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    for (x, y) in a.to_array().into_iter().zip(b.to_array()) {
        close(name, x, y, tol)?;
    }
    Ok(())
}

/// Two vectors agree component by component under `tol`; `name` says which invariant that is
/// (e.g. reflecting twice gives back `l`: `reflect(reflect(l, n), n) = l`; or `h` computed with
/// two different normals: the halfway vector does not depend on `n`).
///
/// # Errors
/// The first component that disagrees.
pub fn same_vec3<T: Float>(
    name: &'static str,
    a: Vec3<T>,
    b: Vec3<T>,
    tol: Tolerance,
) -> Result<(), Violation> {
    for (x, y) in a.to_array().into_iter().zip(b.to_array()) {
        close(name, x, y, tol)?;
    }
    Ok(())
}

/// Channels are independent: after changing channel `changed` (0 = r, 1 = g, 2 = b) of one
/// colour input, every *other* channel of the output, `after`, is exactly what it was,
/// `before` (`+0` and `−0` count as equal; NaN as equal to NaN). The changed channel itself may
/// or may not change.
///
/// Every model in the crate is applied per channel, so this holds exactly, with no tolerance.
///
/// # Errors
/// The first other channel that changed.
///
/// ```
/// use phong::{invariants::channels_independent, Rgb};
/// assert!(channels_independent(Rgb::new(1.0f32, 2.0, 3.0), Rgb::new(9.0, 2.0, 3.0), 0).is_ok());
/// assert!(channels_independent(Rgb::new(1.0f32, 2.0, 3.0), Rgb::new(9.0, 2.5, 3.0), 0).is_err());
/// ```
pub fn channels_independent<T: Float>(
    before: Rgb<T>,
    after: Rgb<T>,
    changed: usize,
) -> Result<(), Violation> {
    let (b, a) = (before.to_array(), after.to_array());
    for k in (0..3).filter(|&k| k != changed) {
        close(
            "channels are independent (an unchanged channel changed)",
            a[k],
            b[k],
            Tolerance::EXACT,
        )?;
    }
    Ok(())
}

/// Specular does not increase with the exponent: the lobe at a larger exponent, `at_larger`,
/// is at most the lobe at a smaller one, `at_smaller` (allowing `tol`).
///
/// # Errors
/// If `at_larger` exceeds `at_smaller` beyond `tol`.
pub fn non_increasing_in_exponent<T: Float>(
    at_smaller: T,
    at_larger: T,
    tol: Tolerance,
) -> Result<(), Violation> {
    if at_larger <= at_smaller {
        Ok(())
    } else {
        close(
            "specular does not increase with the exponent",
            at_larger,
            at_smaller,
            tol,
        )
    }
}

/// No direct light from below the surface: where `n·l ≤ 0` (or NaN) the direct term `i`
/// (diffuse plus specular, without ambient) is exactly black. Where `n·l > 0` it passes.
///
/// # Errors
/// The first non-zero channel of `i` when `n·l ≤ 0`.
///
/// ```
/// use phong::{invariants::dark_below_surface, Rgb};
/// assert!(dark_below_surface(-0.5f32, Rgb::splat(0.0)).is_ok());
/// assert!(dark_below_surface(-0.5f32, Rgb::new(0.0, 1e-9, 0.0)).is_err());
/// assert!(dark_below_surface(0.5f32, Rgb::splat(1.0)).is_ok());
/// ```
pub fn dark_below_surface<T: Float>(n_dot_l: T, i: Rgb<T>) -> Result<(), Violation> {
    if n_dot_l > T::ZERO {
        return Ok(());
    }
    for c in i.to_array() {
        if c != T::ZERO {
            return Err(Violation {
                invariant: "no direct light from below the surface (n·l ≤ 0 gives 0)",
                found: c.to_f64(),
                required: 0.0,
            });
        }
    }
    Ok(())
}

/// Angle in equals angle out, for a lobe: its value at the mirror direction `r` of `l` is at
/// least its value at any other viewer (`at_mirror ≥ elsewhere`, allowing `tol`).
///
/// # Errors
/// If `elsewhere` exceeds `at_mirror` beyond `tol`, or either is NaN.
pub fn peaks_at_mirror<T: Float>(
    at_mirror: T,
    elsewhere: T,
    tol: Tolerance,
) -> Result<(), Violation> {
    if elsewhere <= at_mirror {
        Ok(())
    } else {
        close(
            "the lobe peaks at the mirror direction (angle in equals angle out)",
            elsewhere,
            at_mirror,
            tol,
        )
    }
}

/// Energy conservation: a directional albedo `ρ(l) = ∫ f(l, v)(n·v) dω_v` (e.g. from
/// [`albedo::directional_albedo`](crate::albedo::directional_albedo)) is at most `bound`
/// (1 for a reflectance of 1), allowing `tol` for the quadrature's error.
///
/// # Errors
/// If `albedo` exceeds `bound` beyond `tol`, or is NaN or negative.
///
/// ```
/// use phong::{invariants::albedo_at_most, tolerance::Tolerance};
/// let t = Tolerance::abs(1e-10);
/// assert!(albedo_at_most(1.0 + 1e-12, 1.0, t).is_ok());
/// assert!(albedo_at_most(1.02, 1.0, t).is_err());
/// assert!(albedo_at_most(-0.1, 1.0, t).is_err());
/// ```
pub fn albedo_at_most(albedo: f64, bound: f64, tol: Tolerance) -> Result<(), Violation> {
    const NAME: &str = "energy is conserved (directional albedo at most its bound)";
    if albedo >= 0.0 && albedo <= bound {
        Ok(())
    } else if albedo >= 0.0 {
        close(NAME, albedo, bound, tol)
    } else {
        Err(Violation {
            invariant: NAME,
            found: albedo,
            required: 0.0,
        })
    }
}

/// A clamped cosine or a specular lobe lies in `[0, 1]` and is not NaN, for every input.
///
/// # Errors
/// If `c` is NaN, negative or above 1.
///
/// ```
/// use phong::invariants::in_unit_interval;
/// assert!(in_unit_interval(1.0f32).is_ok() && in_unit_interval(-0.0f64).is_ok());
/// assert!(in_unit_interval(f32::NAN).is_err() && in_unit_interval(1.0f64 + 1e-15).is_err());
/// ```
pub fn in_unit_interval<T: Float>(c: T) -> Result<(), Violation> {
    if c >= T::ZERO && c <= T::ONE {
        Ok(())
    } else {
        Err(Violation {
            invariant: "clamped cosine or lobe is in [0, 1]",
            found: c.to_f64(),
            required: if c > T::ONE { 1.0 } else { 0.0 },
        })
    }
}

/// A direction is unit length: `|u| = 1` under `tol` (for robust normalisation, 2 ulps).
///
/// # Errors
/// If `|u|` differs from 1 beyond `tol` (NaN fails).
pub fn is_unit<T: Float>(u: Vec3<T>, tol: Tolerance) -> Result<(), Violation> {
    close("direction is unit length", u.length(), T::ONE, tol)
}

/// The bound a full model's result must respect for one light: `Ra·La + Rd·Ld + Rs·Ls` per
/// channel, evaluated in `f64` (so it does not overflow for `f32`; for `f64` it may be `+∞`,
/// which bounds anything). Use with [`bounded_by`] and a tolerance of a few ε relative.
#[must_use]
pub fn model_bound<T: Float>(m: &crate::Material<T>, light: &crate::Light<T>) -> [f64; 3] {
    let prod = |r: Rgb<T>, l: Rgb<T>, k: usize| r.to_array()[k].to_f64() * l.to_array()[k].to_f64();
    core::array::from_fn(|k| {
        prod(m.ambient.rgb(), light.ambient.rgb(), k)
            + prod(m.diffuse.rgb(), light.diffuse.rgb(), k)
            + prod(m.specular.rgb(), light.specular.rgb(), k)
    })
}

/// [`bounded_by`] against an `f64` bound such as [`model_bound`]'s, with relative tolerance
/// `rel` (the rounding of the sum of three products: `4ε` of `T` is enough) and an absolute
/// allowance of four of `T`'s smallest subnormals (in the subnormal range each of the five
/// roundings of `Ra·La + Rd·Ld·c + Rs·Ls·c^α` may add up to half of one).
///
/// # Errors
/// The first channel above `bound·(1 + rel) + 4·T::MIN_POSITIVE·T::EPSILON`.
pub fn bounded_by_f64<T: Float>(i: Rgb<T>, bound: [f64; 3], rel: f64) -> Result<(), Violation> {
    let tiny = (T::MIN_POSITIVE * T::EPSILON).to_f64();
    for (c, b) in i.to_array().into_iter().zip(bound) {
        let c = c.to_f64();
        if c.is_nan() || c > b * (1.0 + rel) + 4.0 * tiny {
            return Err(Violation {
                invariant: "each term is at most R·L",
                found: c,
                required: b,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{halfway, reflect};

    #[test]
    fn checks_catch_what_they_name() {
        let t = Tolerance::abs(1e-6);
        let n = Vec3::<f64>::Z;
        let l = Vec3::new(0.6, 0.0, 0.8);
        assert!(reflection_law(n, l, reflect(l, n), t).is_ok());
        // The GLSL mistake: passing l where the incident direction is expected.
        let wrong = l - n * (2.0 * n.dot(l));
        assert!(reflection_law(n, l, wrong, t).is_err());
        let v = Vec3::new(0.0, 0.6, 0.8);
        assert!(halfway_bisects(l, v, halfway(l, v), t).is_ok());
        assert!(
            halfway_bisects(l, v, (l + v) * 0.5, t).is_err(),
            "unnormalised h"
        );
        assert!(bounded_by(Rgb::splat(1.0 + 1e-9), Rgb::splat(1.0), t).is_ok());
        assert!(bounded_by(Rgb::new(0.5, 1.1, 0.0), Rgb::splat(1.0), t).is_err());
        assert!(same_vec3("involution", l, reflect(reflect(l, n), n), t).is_ok());
        assert!(same_vec3("involution", l, reflect(l, n), t).is_err());
        assert!(channels_independent(Rgb::splat(1.0), Rgb::new(1.0, 1.0, 0.0), 2).is_ok());
        assert!(channels_independent(Rgb::splat(1.0), Rgb::new(1.0, 1.0, 0.0), 1).is_err());
        assert!(non_increasing_in_exponent(0.5, 0.4, Tolerance::EXACT).is_ok());
        assert!(non_increasing_in_exponent(0.5, 0.6, Tolerance::EXACT).is_err());
        let e = same_rgb("reciprocity", Rgb::splat(1.0), Rgb::new(1.0, 2.0, 1.0), t).unwrap_err();
        assert_eq!(
            (e.invariant, e.found, e.required),
            ("reciprocity", 1.0, 2.0)
        );
        assert!(same_vec3("h", Vec3::X, Vec3::X * (1.0 + 1e-9), t).is_ok());
        assert!(same_vec3("h", Vec3::<f64>::X, Vec3::Y, t).is_err());
        assert!(peaks_at_mirror(1.0, 0.5, Tolerance::EXACT).is_ok());
        assert!(peaks_at_mirror(0.5, 1.0, Tolerance::EXACT).is_err());
        assert!(peaks_at_mirror(f64::NAN, 0.5, Tolerance::EXACT).is_err());
        assert!(dark_below_surface(0.0, Rgb::splat(0.0)).is_ok());
        assert!(dark_below_surface(f64::NAN, Rgb::splat(1.0)).is_err());
        assert!(albedo_at_most(f64::NAN, 1.0, t).is_err());
    }
}
