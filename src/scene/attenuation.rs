//! Distance falloff for point and spot lights, chosen by type: [`NoFalloff`], [`InverseSquare`]
//! or OpenGL's constant/linear/quadratic [`Gl`]. A light's direct contribution is multiplied by
//! [`Attenuation::factor`] of its distance `d`; [`NoFalloff`] computes no distance and
//! multiplies nothing ([`Attenuation::NEEDS_DISTANCE`] is `false`), so a scene that does not
//! attenuate pays nothing.
//!
//! Every factor is total: in `[0, T::MAX]` for every `d`, NaN giving 0; a zero denominator
//! (the light's own position) gives `T::MAX`, which the zero `l` there turns into no light.
//! At `d = +∞` (what [`PointLight::incident_at`](crate::PointLight::incident_at) gives where
//! the offset exceeds `T::MAX`) every factor is its limit as `d → ∞`: 1 for [`NoFalloff`], 0 for
//! [`InverseSquare`] and for a [`Gl`] with a linear or quadratic term, `1/k_c` for a [`Gl`]
//! without (the default `(1, 0, 0)`: 1, no falloff; all zero: `T::MAX`), never `0·∞`.

use crate::Error;
use crate::ErrorValue;
use crate::math::Float;
use core::fmt::Debug;

/// A falloff with distance: `factor(d)` scales a light's diffuse and specular parts at
/// distance `d ≥ 0` from it (ambient is not attenuated).
pub trait Attenuation<T: Float>: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// Whether [`Attenuation::factor`] reads `d`; `false` means it is 1 and the distance is
    /// never computed.
    const NEEDS_DISTANCE: bool;

    /// The factor at distance `d`, in `[0, T::MAX]` for every input (NaN `d` gives 0). At
    /// `d = +∞` (what [`PointLight::incident_at`](crate::PointLight::incident_at) gives where
    /// the offset exceeds `T::MAX`) it is the limit as `d → ∞`: 1 for [`NoFalloff`], 0 for
    /// [`InverseSquare`] and for a [`Gl`] with a linear or quadratic term, `1/k_c` for a [`Gl`]
    /// without (the default `(1, 0, 0)`: 1; all zero: `T::MAX`), never `0·∞`.
    fn factor(&self, d: T) -> T;
}

/// No falloff: the factor is 1 at every distance, and no distance is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NoFalloff;

impl<T: Float> Attenuation<T> for NoFalloff {
    const NEEDS_DISTANCE: bool = false;
    #[inline]
    fn factor(&self, _: T) -> T {
        T::ONE
    }
}

/// The physical falloff of a point source, `1/d²` (so a light's intensity is its value at
/// distance 1).
///
/// At most one float from the correctly rounded `1/d²` (two roundings: within `1.5` ulps of
/// the real value) wherever that is a normal number, also where `d²` itself is subnormal
/// (`f32`: `d` below `2⁻⁶³`; `d` is then scaled by `2⁴⁰` first and the result by `2⁸⁰`, both
/// exact; `f64`: `2⁻⁵⁰⁰`, `2³⁰⁰`); `d = 0` (or a `d` so small that `1/d²` exceeds `T::MAX`)
/// gives `T::MAX`; `d = ∞`, or a `d²` that overflows (`1/d²` below the smallest normal),
/// gives 0; NaN gives 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct InverseSquare;

impl<T: Float> Attenuation<T> for InverseSquare {
    const NEEDS_DISTANCE: bool = true;
    #[inline]
    fn factor(&self, d: T) -> T {
        let (below, up, up2) = small_distance::<T>();
        let small = d < below;
        let ds = if small { d * up } else { d };
        let f = T::ONE / (ds * ds);
        limit(if small { f * up2 } else { f })
    }
}

/// OpenGL's fixed-function falloff `1/(k_c + k_l·d + k_q·d²)` (constant, linear, quadratic
/// coefficients, each finite and `≥ 0`, checked by [`Gl::new`]).
///
/// Evaluated as `1/(k_c + d·(k_l + k_q·d))`: every term is non-negative, so there is no
/// cancellation and the result is within `γ₅ = 5u/(1 − 5u)` relative of the formula
/// (`u = ε/2`; five roundings of at most `u` each), i.e. within 5 ulps, wherever it is a
/// normal number (measured 3.89 ulps: `Gl::new(0x3eb9d44e, 0x40b1b4bf, 0x408a9171)` at
/// `d = 0x42f4d77b`). Where `k_l + k_q·d` overflows though the denominator does not (huge
/// coefficients, `d < 1`), it is evaluated with `k_l`, `k_q` scaled by `2⁻⁶⁴` (`f32`; `2⁻⁵¹²`
/// for `f64`) and `d·(…)` scaled back, exactly, so the same bound holds; where the denominator
/// itself exceeds `T::MAX` the result, below `1/T::MAX`, is 0. A zero denominator (all
/// coefficients 0, or `k_c = 0` at `d = 0`) gives `T::MAX`; NaN `d` gives 0; `d = +∞` gives the
/// limit (see [`Attenuation::factor`]): 0 with a distance term, else `1/k_c`. The default,
/// `(1, 0, 0)`, is no falloff (OpenGL's default), at every distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gl<T> {
    constant: T,
    linear: T,
    quadratic: T,
}

impl<T: Float> Default for Gl<T> {
    fn default() -> Self {
        Self {
            constant: T::ONE,
            linear: T::ZERO,
            quadratic: T::ZERO,
        }
    }
}

impl<T: Float> Gl<T> {
    /// Checks and builds the falloff `1/(k_c + k_l·d + k_q·d²)`. `−0` is stored as `+0`.
    /// For a `static` or `const`, checked at compile time: [`gl!`](crate::gl!).
    ///
    /// # Errors
    /// [`Error::InvalidAttenuation`] naming the first coefficient that is negative, infinite
    /// or NaN.
    ///
    /// ```
    /// use phong::{Attenuation, Gl};
    /// let a = Gl::new(1.0f64, 0.09, 0.032)?; // a common table entry for a 50-unit range
    /// assert!((a.factor(10.0) - 1.0 / (1.0 + 0.9 + 3.2)).abs() < 1e-15);
    /// assert!(Gl::new(1.0f32, -0.1, 0.0).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new(constant: T, linear: T, quadratic: T) -> Result<Self, Error> {
        for (value, field) in [
            (constant, "attenuation (constant)"),
            (linear, "attenuation (linear)"),
            (quadratic, "attenuation (quadratic)"),
        ] {
            if !(value >= T::ZERO && value.is_finite()) {
                return Err(Error::InvalidAttenuation {
                    field,
                    value: ErrorValue::of(value),
                });
            }
        }
        Ok(Self {
            constant: constant + T::ZERO,
            linear: linear + T::ZERO,
            quadratic: quadratic + T::ZERO,
        })
    }

    /// The coefficients `(k_c, k_l, k_q)`.
    #[inline]
    #[must_use]
    pub const fn coefficients(&self) -> (T, T, T) {
        (self.constant, self.linear, self.quadratic)
    }
}

impl<T> Gl<T> {
    /// For [`gl!`](crate::gl!), which has checked the coefficients at compile time. Not part
    /// of the API.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    pub const fn __checked_at_compile_time(constant: T, linear: T, quadratic: T) -> Self {
        Self {
            constant,
            linear,
            quadratic,
        }
    }
}

impl<T: Float> Attenuation<T> for Gl<T> {
    const NEEDS_DISTANCE: bool = true;
    #[inline]
    fn factor(&self, d: T) -> T {
        let (c, l, q) = (self.constant, self.linear, self.quadratic);
        // `k·d` with a zero coefficient is 0 even at `d = ∞` (no `0·∞`).
        let times = |k: T, d: T| if k == T::ZERO { T::ZERO } else { k * d };
        let inner = l + times(q, d);
        let (down, up) = if T::BITS == 32 {
            (
                T::from_f64(5.421_010_862_427_522e-20),
                T::from_f64(18_446_744_073_709_551_616.0),
            )
        } else {
            (
                T::from_f64(7.458_340_731_200_207e-155),
                T::from_f64(1.340_780_792_994_259_7e154),
            )
        };
        let scaled = l * down + times(q * down, d);
        let linear = if inner <= T::MAX {
            times(inner, d)
        } else {
            (d * scaled) * up
        };
        let f = limit(T::ONE / (c + linear));
        if d.is_nan() { T::ZERO } else { f }
    }
}

/// `(below, up, up²)`: a distance below `below` has a subnormal square, so
/// [`InverseSquare`] scales it by `up` first (`f32`: `2⁻⁶⁰`, `2⁴⁰`, `2⁸⁰`; `f64`: `2⁻⁵⁰⁰`,
/// `2³⁰⁰`, `2⁶⁰⁰`), every product exact.
#[inline(always)]
fn small_distance<T: Float>() -> (T, T, T) {
    if T::BITS == 32 {
        (
            T::from_f64(8.673_617_379_884_035e-19),
            T::from_f64(1_099_511_627_776.0),
            T::from_f64(1.208_925_819_614_629_2e24),
        )
    } else {
        (
            T::from_f64(3.054_936_363_499_605e-151),
            T::from_f64(2.037_035_976_334_486e90),
            T::from_f64(4.149_515_568_880_993e180),
        )
    }
}

/// `x` limited to `[0, T::MAX]`, NaN to 0 (selects, so loops vectorise).
#[inline]
fn limit<T: Float>(x: T) -> T {
    let x = if x >= T::ZERO { x } else { T::ZERO };
    if x <= T::MAX { x } else { T::MAX }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{Tolerance, check};

    fn distances() -> impl Iterator<Item = f64> {
        (0..200).map(|i| libm::pow(1.25, f64::from(i) - 100.0))
    }

    #[test]
    fn inverse_square_within_one_ulp() {
        for d in distances() {
            let d32 = d as f32;
            // f64 reference from the same f32 input: exact enough (2·53 bits ≫ 24).
            let want = 1.0 / (f64::from(d32) * f64::from(d32));
            if want < f64::from(f32::MAX) && want > f64::from(f32::MIN_POSITIVE) {
                check(InverseSquare.factor(d32), want as f32, Tolerance::ulps(1))
                    .unwrap_or_else(|e| panic!("d = {d32}: {e:?}"));
            }
        }
        assert_eq!(Attenuation::<f32>::factor(&InverseSquare, 0.0), f32::MAX);
        assert_eq!(
            Attenuation::<f32>::factor(&InverseSquare, f32::INFINITY),
            0.0
        );
        assert_eq!(Attenuation::<f32>::factor(&InverseSquare, 1e30), 0.0);
        assert_eq!(Attenuation::<f64>::factor(&InverseSquare, f64::NAN), 0.0);
        assert_eq!(Attenuation::<f64>::factor(&NoFalloff, f64::NAN), 1.0);
    }

    #[test]
    fn gl_within_five_ulps() {
        let coefficients = [
            (1.0, 0.09, 0.032),
            (0.0, 0.0, 1.0),
            (0.5, 2.0, 0.0),
            (1.0, 0.0, 0.0),
        ];
        for (c, l, q) in coefficients {
            let a = Gl::new(c as f32, l as f32, q as f32).unwrap();
            let (c, l, q) = (
                f64::from(c as f32),
                f64::from(l as f32),
                f64::from(q as f32),
            );
            for d in distances() {
                let d32 = d as f32;
                let x = f64::from(d32);
                // The formula as written (not the crate's Horner form), in f64.
                let want = 1.0 / (c + l * x + q * x * x);
                if want < f64::from(f32::MAX) && want > f64::from(f32::MIN_POSITIVE) {
                    check(a.factor(d32), want as f32, Tolerance::ulps(5))
                        .unwrap_or_else(|e| panic!("{c} {l} {q}, d = {d32}: {e:?}"));
                }
            }
        }
        let zero = Gl::new(0.0f64, 0.0, 0.0).unwrap();
        assert_eq!(zero.factor(3.0), f64::MAX);
        assert_eq!(Gl::<f64>::default().factor(1e300), 1.0);
        assert_eq!(Gl::new(0.0f32, 1.0, 0.0).unwrap().factor(f32::NAN), 0.0);
    }

    #[test]
    fn gl_validation() {
        assert_eq!(
            Gl::new(1.0f32, 0.0, -1.0),
            Err(Error::InvalidAttenuation {
                field: "attenuation (quadratic)",
                value: crate::ErrorValue::F32(-1.0)
            })
        );
        assert!(matches!(
            Gl::new(f64::NAN, 0.0, 0.0),
            Err(Error::InvalidAttenuation {
                field: "attenuation (constant)",
                ..
            })
        ));
        assert!(Gl::new(1.0f64, f64::INFINITY, 0.0).is_err());
        assert!(
            Gl::new(-0.0f64, 0.0, 0.0)
                .unwrap()
                .coefficients()
                .0
                .is_sign_positive()
        );
    }
}
