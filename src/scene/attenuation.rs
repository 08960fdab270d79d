//! Distance falloff for point and spot lights, chosen by type: [`NoFalloff`], [`InverseSquare`]
//! or OpenGL's constant/linear/quadratic [`Gl`]. A light's direct contribution is multiplied by
//! [`Attenuation::factor`] of its distance `d`; [`NoFalloff`] computes no distance and
//! multiplies nothing ([`Attenuation::NEEDS_DISTANCE`] is `false`), so a scene that does not
//! attenuate pays nothing.
//!
//! Every factor is total: in `[0, T::MAX]` for every `d`, NaN giving 0; a zero denominator
//! (the light's own position) gives `T::MAX`, which the zero `l` there turns into no light.

use crate::math::Float;
use crate::Error;
use crate::ErrorValue;
use core::fmt::Debug;

/// A falloff with distance: `factor(d)` scales a light's diffuse and specular parts at
/// distance `d ≥ 0` from it (ambient is not attenuated).
pub trait Attenuation<T: Float>: Copy + Debug + PartialEq + Send + Sync + 'static {
    /// Whether [`Attenuation::factor`] reads `d`; `false` means it is 1 and the distance is
    /// never computed.
    const NEEDS_DISTANCE: bool;

    /// The factor at distance `d`, in `[0, T::MAX]` for every input (NaN `d` gives 0).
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
/// Within 1 ulp of `1/d²` (two roundings) wherever that is a normal number; `d = 0` (or a
/// `d²` that underflows to 0) gives `T::MAX`, `d = ∞` or a `d²` that overflows gives 0, NaN
/// gives 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct InverseSquare;

impl<T: Float> Attenuation<T> for InverseSquare {
    const NEEDS_DISTANCE: bool = true;
    #[inline]
    fn factor(&self, d: T) -> T {
        limit(T::ONE / (d * d))
    }
}

/// OpenGL's fixed-function falloff `1/(k_c + k_l·d + k_q·d²)` (constant, linear, quadratic
/// coefficients, each finite and `≥ 0`, checked by [`Gl::new`]).
///
/// Evaluated as `1/(k_c + d·(k_l + k_q·d))`: every term is non-negative, so there is no
/// cancellation and the result is within 3 ulps of the formula (five roundings of at most half
/// an ulp each, relative) wherever it is a normal number. A zero denominator (all coefficients
/// 0, or `k_c = 0` at `d = 0`) gives `T::MAX`; NaN `d` gives 0. The default, `(1, 0, 0)`, is no
/// falloff (OpenGL's default).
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
    pub fn coefficients(&self) -> (T, T, T) {
        (self.constant, self.linear, self.quadratic)
    }
}

impl<T: Float> Attenuation<T> for Gl<T> {
    const NEEDS_DISTANCE: bool = true;
    #[inline]
    fn factor(&self, d: T) -> T {
        limit(T::ONE / (self.constant + d * (self.linear + self.quadratic * d)))
    }
}

/// `x` limited to `[0, T::MAX]`, NaN to 0 (selects, so loops vectorise).
#[inline]
fn limit<T: Float>(x: T) -> T {
    let x = if x >= T::ZERO { x } else { T::ZERO };
    if x <= T::MAX {
        x
    } else {
        T::MAX
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{check, Tolerance};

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
    fn gl_within_three_ulps() {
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
                    check(a.factor(d32), want as f32, Tolerance::ulps(3))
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
        assert!(Gl::new(-0.0f64, 0.0, 0.0)
            .unwrap()
            .coefficients()
            .0
            .is_sign_positive());
    }
}
