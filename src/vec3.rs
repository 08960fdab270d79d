//! Direction and position vectors.

use crate::math::Float;
use crate::triple::triple;
use crate::Error;

/// A 3-vector: a direction (`n`, `l`, `v`, `r`, `h`) or a position.
///
/// Directions point away from the surface point. Functions that need unit length say so; they
/// do not renormalise on the hot path. [`Vec3::try_normalize`] is the robust normalisation.
///
/// ```
/// use phong::Vec3;
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let l: Vec3<f32> = [0.6, 0.0, 0.8].into();
/// assert!((n.dot(l) - 0.8).abs() < 1e-7);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::AnyBitPattern))]
#[repr(C)]
pub struct Vec3<T> {
    /// The x component.
    pub x: T,
    /// The y component.
    pub y: T,
    /// The z component.
    pub z: T,
}

triple!(Vec3 { x, y, z }, "vector");

impl<T: Float> Vec3<T> {
    /// The zero vector.
    pub const ZERO: Self = Self::splat(T::ZERO);
    /// The unit x axis.
    pub const X: Self = Self::new(T::ONE, T::ZERO, T::ZERO);
    /// The unit y axis.
    pub const Y: Self = Self::new(T::ZERO, T::ONE, T::ZERO);
    /// The unit z axis.
    pub const Z: Self = Self::new(T::ZERO, T::ZERO, T::ONE);

    /// The dot product `a·b = ax·bx + ay·by + az·bz`, evaluated left to right without FMA.
    ///
    /// Overflows to `±∞` (or NaN) for components beyond about `sqrt(T::MAX)`; shading terms clamp
    /// the result, so that never reaches an energy.
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The cross product `a × b`.
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// `|v|²`. Overflows to `∞` for components beyond about `sqrt(T::MAX)` and underflows to 0
    /// below about `sqrt(T::MIN_POSITIVE)`; use [`Vec3::length`] for a result that does neither.
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// `|v|`, without overflow or underflow for any finite vector: the components are scaled by
    /// the largest magnitude first. Within 2 ulps of the true length (in the subnormal range an
    /// ulp is the smallest subnormal, so that is an absolute bound there); `+∞` only where the
    /// true length exceeds `T::MAX` (components above about `T::MAX/√3`). A NaN component
    /// gives NaN (also alongside an infinite one); otherwise an infinite component gives `+∞`.
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        let m = self.max_abs();
        if m > T::ZERO && m.is_finite() {
            // Division keeps a subnormal `m` from overflowing `1/m`; NaN components propagate.
            m * self.map(|c| c / m).length_squared().sqrt()
        } else if self.x.is_nan() || self.y.is_nan() || self.z.is_nan() {
            T::NAN
        } else {
            m
        }
    }

    /// The largest absolute component, `max(|x|, |y|, |z|)`; NaN components are ignored unless
    /// all are NaN.
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The unit vector in the direction of `self`, for any finite non-zero input, including
    /// subnormal components and magnitudes up to `T::MAX`.
    ///
    /// The components are first divided by the largest magnitude (exact for that component), so
    /// the sum of squares lies in `[1, 3]` and can neither overflow nor underflow; each component
    /// of the result is then within `6.5u` relative of the true direction's (`u = ε/2`: the
    /// division, the sum of squares, the square root, the reciprocal and the product), so within
    /// 7 ulps; `tests/reference.rs` measures at most 3 ulps in `f32` against the correctly
    /// rounded result.
    /// A plain `v / sqrt(v·v)` gives 0 for `(1e20, 0, 0)` and ∞ or NaN for `(1e-25, 0, 0)` in
    /// `f32`; this does not.
    ///
    /// # Errors
    /// [`Error::ZeroVector`] for `(±0, ±0, ±0)`; [`Error::NonFiniteVector`] if any component is
    /// infinite or NaN.
    ///
    /// ```
    /// use phong::{Error, Vec3};
    /// let tiny = Vec3::new(1e-40f32, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(tiny, Vec3::X);
    /// let huge = Vec3::new(3e38f32, 3e38, 0.0).try_normalize().unwrap();
    /// assert!((huge.x - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
    /// assert_eq!(Vec3::<f32>::ZERO.try_normalize(), Err(Error::ZeroVector));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFiniteVector);
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroVector);
        }
        // Division (not multiplication by 1/m) keeps subnormal `m` from overflowing `1/m`.
        let u = self.map(|c| c / m);
        Ok(u * (T::ONE / u.length_squared().sqrt()))
    }

    /// [`Vec3::try_normalize`], or `fallback` where that fails (zero or non-finite input).
    ///
    /// The same operations as [`Vec3::try_normalize`], so bit-equal to it where it succeeds, but
    /// written with selects instead of early returns so that loops over it (point lights in the
    /// [`batch`](crate::batch) entry points) can vectorise.
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        let m = self.max_abs();
        // `&` (not `&&`): evaluate both, no branch. NaN components fail `is_finite`.
        let ok = self.is_finite() & (m > T::ZERO);
        let u = self.map(|c| c / m);
        let unit = u * (T::ONE / u.length_squared().sqrt());
        unit.zip_map(fallback, |a, b| if ok { a } else { b })
    }
}

impl<T: Float> core::ops::Sub for Vec3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        self.zip_map(o, |p, q| p - q)
    }
}

impl<T: Float> core::ops::Neg for Vec3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        self.map(|p| -p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_extreme_magnitudes_f32() {
        for &s in &[
            1e-45f32,
            1e-40,
            1e-38,
            1e-25,
            1.0,
            1e20,
            1e30,
            3e38,
            f32::MAX,
        ] {
            let u = Vec3::new(s, s, s).try_normalize().unwrap();
            let want = 1.0 / 3f64.sqrt();
            for c in u.to_array() {
                assert!(
                    (f64::from(c) - want).abs() < 2.0 * f64::from(f32::EPSILON),
                    "{s}: {u:?}"
                );
            }
            let u = Vec3::new(-s, 0.0, 0.0).try_normalize().unwrap();
            assert_eq!(u, -Vec3::X);
        }
    }

    #[test]
    fn normalize_reports_degenerate() {
        assert_eq!(
            Vec3::new(0.0f64, -0.0, 0.0).try_normalize(),
            Err(Error::ZeroVector)
        );
        assert_eq!(
            Vec3::new(f64::NAN, 1.0, 0.0).try_normalize(),
            Err(Error::NonFiniteVector)
        );
        assert_eq!(
            Vec3::new(1.0, f32::INFINITY, 0.0).try_normalize(),
            Err(Error::NonFiniteVector)
        );
        assert_eq!(Vec3::new(f32::NAN, 0.0, 0.0).normalize_or(Vec3::Z), Vec3::Z);
    }

    #[test]
    fn normalize_or_matches_try_normalize() {
        fn check<T: Float>() {
            let fallback = Vec3::new(T::HALF, T::ZERO, T::ONE);
            for v in crate::edge::vectors::<T>() {
                let want = v.try_normalize().unwrap_or(fallback);
                let got = v.normalize_or(fallback);
                let bits = |u: Vec3<T>| u.to_array().map(Float::to_bits_u64);
                assert_eq!(bits(got), bits(want), "{v:?}");
            }
        }
        check::<f32>();
        check::<f64>();
    }

    #[test]
    fn length_extremes() {
        assert_eq!(Vec3::new(3e38f32, 0.0, 0.0).length(), 3e38);
        assert_eq!(Vec3::new(0.0, 4e-45f32, 0.0).length(), 4e-45);
        assert!((Vec3::new(3.0f32, 4.0, 0.0).length() - 5.0).abs() <= 5.0 * f32::EPSILON);
        assert_eq!(Vec3::new(f32::INFINITY, 0.0, 0.0).length(), f32::INFINITY);
        assert!(Vec3::new(f32::NAN, 0.0, 0.0).length().is_nan());
        assert_eq!(Vec3::<f64>::ZERO.length(), 0.0);
    }

    #[test]
    fn cross_is_orthogonal_right_handed() {
        assert_eq!(Vec3::<f64>::X.cross(Vec3::Y), Vec3::Z);
        assert_eq!(Vec3::<f64>::Y.cross(Vec3::X), -Vec3::Z);
    }
}
