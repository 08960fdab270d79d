//! The crate's one float comparison, used by its own tests, its property tests, its fuzz
//! targets and the test kit, and offered to users who test against it.
//!
//! The order of checks follows `libm`'s test suite: NaN first (NaN matches only NaN), then
//! infinity (matches only the same infinity), then sign (strictly opposite signs fail unless the
//! absolute tolerance spans the gap), then the magnitude test: within `ulps` units in the last
//! place, **or** within `abs + rel·|expected|`. Every test is symmetric in the size of the error:
//! an answer too large fails exactly as one too small does.
//!
//! ## How this relates to `approx`
//! With the `approx` feature, [`Vec3`](crate::Vec3), [`Rgb`](crate::Rgb) and the value types
//! implement `approx`'s `AbsDiffEq`, `RelativeEq` and `UlpsEq`: use those (`assert_relative_eq!`,
//! `assert_ulps_eq!`) for what they express — an absolute epsilon, a relative error with an
//! absolute floor, or a ulp count with an absolute floor. This module keeps only what `approx`
//! cannot say, which the crate's error bounds need:
//! - **ulps _or_ absolute-plus-relative** in one acceptance (`approx` has ulps-or-absolute and
//!   relative-or-absolute, not both relative and ulps, and not `abs + rel·|e|` as a sum);
//! - an **expected** value: the relative part scales with `|expected|` only (an error bound's
//!   measure), where `approx`'s relative test scales with the larger of the two;
//! - the **reason** for a rejection ([`Mismatch`]: NaN, infinity, sign, or how far), which
//!   the fuzz targets and the test kit print;
//! - a ulp distance of any width that **counts across zero** ([`ulps_between`]); `approx`'s
//!   `ulps_eq` treats values of opposite sign as unequal unless within its absolute epsilon.

use crate::math::Float;

/// How close is close enough. Combine the parts with the builder methods; the default accepts
/// only an exact match (`ulps = 0`, `abs = rel = 0`).
///
/// ```
/// use phong::tolerance::Tolerance;
/// let t = Tolerance::ulps(4).or_abs(1e-6);
/// assert!(t.accepts(1.0f32, 1.0 + 2.0 * f32::EPSILON));
/// assert!(!t.accepts(0.5f32, 0.6));
/// assert!(!t.accepts(f32::NAN, 0.0) && t.accepts(f64::NAN, f64::NAN));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tolerance {
    /// Accept a result at most this many representable values away from the expected one.
    pub ulps: u64,
    /// Accept `|actual − expected| ≤ abs + rel·|expected|`.
    pub abs: f64,
    /// See [`Tolerance::abs`].
    pub rel: f64,
}

impl Tolerance {
    /// Only an exact match (`+0` and `−0` match each other).
    pub const EXACT: Self = Self {
        ulps: 0,
        abs: 0.0,
        rel: 0.0,
    };

    /// Within `n` ulps.
    #[must_use]
    pub const fn ulps(n: u64) -> Self {
        Self {
            ulps: n,
            abs: 0.0,
            rel: 0.0,
        }
    }

    /// Within `abs` absolute error.
    #[must_use]
    pub const fn abs(abs: f64) -> Self {
        Self {
            ulps: 0,
            abs,
            rel: 0.0,
        }
    }

    /// Within `rel·|expected|`.
    #[must_use]
    pub const fn rel(rel: f64) -> Self {
        Self {
            ulps: 0,
            abs: 0.0,
            rel,
        }
    }

    /// Also accept within `n` ulps.
    #[must_use]
    pub const fn or_ulps(mut self, n: u64) -> Self {
        self.ulps = n;
        self
    }

    /// Also accept within `abs` absolute error (added to the relative part).
    #[must_use]
    pub const fn or_abs(mut self, abs: f64) -> Self {
        self.abs = abs;
        self
    }

    /// Also accept within `rel·|expected|` (added to the absolute part).
    #[must_use]
    pub const fn or_rel(mut self, rel: f64) -> Self {
        self.rel = rel;
        self
    }

    /// Whether `actual` is close enough to `expected`; see [`check`].
    #[must_use]
    pub fn accepts<T: Float>(&self, actual: T, expected: T) -> bool {
        check(actual, expected, *self).is_ok()
    }
}

/// Why [`check`] rejected a value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mismatch {
    /// Exactly one of the two is NaN.
    Nan,
    /// At least one is infinite and they are not the same infinity.
    Infinity,
    /// The signs are strictly opposite and the absolute tolerance does not span the gap.
    Sign,
    /// Finite, same sign, but too far apart.
    Magnitude {
        /// `|actual − expected|`, in `f64`.
        abs_error: f64,
        /// Representable values between the two.
        ulps: u64,
    },
}

/// Checks `actual` against `expected` under `tol`: NaN, infinity and sign first, then ulps or
/// absolute-plus-relative error.
///
/// # Errors
/// The first [`Mismatch`] found.
///
/// ```
/// use phong::tolerance::{check, Mismatch, Tolerance};
/// assert_eq!(check(-1e-3f32, 1e-3, Tolerance::rel(0.5)), Err(Mismatch::Sign));
/// assert!(check(-1e-9f32, 1e-9, Tolerance::abs(1e-6)).is_ok());
/// ```
pub fn check<T: Float>(actual: T, expected: T, tol: Tolerance) -> Result<(), Mismatch> {
    match (actual.is_nan(), expected.is_nan()) {
        (true, true) => return Ok(()),
        (true, false) | (false, true) => return Err(Mismatch::Nan),
        _ => {}
    }
    if !actual.is_finite() || !expected.is_finite() {
        return if actual == expected {
            Ok(())
        } else {
            Err(Mismatch::Infinity)
        };
    }
    let (a, e) = (actual.to_f64(), expected.to_f64());
    let abs_error = (a - e).abs();
    // Compared one by one, not as `a·e < 0`: that product underflows to `−0` for tiny values
    // (`−1e-200·1e-200` in `f64`) and would skip the test.
    let opposite = (a < 0.0 && e > 0.0) || (a > 0.0 && e < 0.0);
    if opposite && abs_error > tol.abs {
        return Err(Mismatch::Sign);
    }
    let ulps = ulps_between(actual, expected);
    if ulps <= tol.ulps || abs_error <= tol.abs + tol.rel * e.abs() {
        Ok(())
    } else {
        Err(Mismatch::Magnitude { abs_error, ulps })
    }
}

/// The number of representable values of `T` between `a` and `b` (0 if equal, `+0` and `−0`
/// equal; `u64::MAX` if either is NaN). Counts across zero.
///
/// ```
/// use phong::tolerance::ulps_between;
/// assert_eq!(ulps_between(1.0f32, 1.0 + f32::EPSILON), 1);
/// assert_eq!(ulps_between(-0.0f64, 0.0), 0);
/// assert_eq!(ulps_between(f32::from_bits(1), -f32::from_bits(1)), 2);
/// ```
#[must_use]
pub fn ulps_between<T: Float>(a: T, b: T) -> u64 {
    if a.is_nan() || b.is_nan() {
        return u64::MAX;
    }
    let key = |x: T| -> i128 {
        let bits = x.to_bits_u64();
        let sign = 1u64 << (T::BITS - 1);
        let magnitude = i128::from(bits & (sign - 1));
        if bits & sign != 0 {
            -magnitude
        } else {
            magnitude
        }
    };
    let d = (key(a) - key(b)).unsigned_abs();
    u64::try_from(d).unwrap_or(u64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_in_direction_of_error() {
        let t = Tolerance::abs(0.1);
        assert!(t.accepts(1.09f64, 1.0) && t.accepts(0.91f64, 1.0));
        assert!(!t.accepts(1.11f64, 1.0) && !t.accepts(0.89f64, 1.0));
        let t = Tolerance::ulps(1);
        let one = 1.0f32;
        let below = f32::from_bits(one.to_bits() - 1);
        let above = f32::from_bits(one.to_bits() + 1);
        assert!(t.accepts(below, one) && t.accepts(above, one));
        assert!(!t.accepts(f32::from_bits(one.to_bits() + 2), one));
        assert!(!t.accepts(f32::from_bits(one.to_bits() - 2), one));
    }

    #[test]
    fn special_values_first() {
        let loose = Tolerance::abs(f64::MAX);
        assert_eq!(check(f32::NAN, 1.0, loose), Err(Mismatch::Nan));
        assert_eq!(check(1.0, f32::NAN, loose), Err(Mismatch::Nan));
        assert_eq!(
            check(f32::INFINITY, f32::MAX, loose),
            Err(Mismatch::Infinity)
        );
        assert_eq!(
            check(f32::NEG_INFINITY, f32::INFINITY, loose),
            Err(Mismatch::Infinity)
        );
        assert!(check(f32::INFINITY, f32::INFINITY, Tolerance::EXACT).is_ok());
        assert_eq!(
            check(-1.0f64, 1.0, Tolerance::rel(10.0)),
            Err(Mismatch::Sign)
        );
        assert!(check(0.0f64, -0.0, Tolerance::EXACT).is_ok());
    }

    #[test]
    fn ulps_count_across_zero_and_widths() {
        assert_eq!(ulps_between(0.0f64, f64::from_bits(3)), 3);
        assert_eq!(ulps_between(-f64::from_bits(3), f64::from_bits(3)), 6);
        assert_eq!(ulps_between(f32::MAX, f32::INFINITY), 1);
        assert_eq!(ulps_between(1.0f32, f32::NAN), u64::MAX);
        assert_eq!(ulps_between(2.0f64, 1.0), 1 << 52);
    }
}
