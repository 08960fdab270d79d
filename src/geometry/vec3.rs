//! Direction and position vectors.

use crate::geometry::triple::triple;
use crate::math::Float;
use crate::{Error, ErrorValue};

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
    /// All ones, `(1, 1, 1)`.
    pub const ONE: Self = Self::splat(T::ONE);
    /// The negative x axis.
    pub const NEG_X: Self = Self::new(T::NEG_ONE, T::ZERO, T::ZERO);
    /// The negative y axis.
    pub const NEG_Y: Self = Self::new(T::ZERO, T::NEG_ONE, T::ZERO);
    /// The negative z axis.
    pub const NEG_Z: Self = Self::new(T::ZERO, T::ZERO, T::NEG_ONE);

    /// [`Vec3::try_normalize`], or the zero vector where that fails (zero or non-finite input):
    /// glam's `normalize_or_zero`, with this crate's robust normalisation (7 ulps per
    /// component, no overflow or underflow for any finite input). The zero vector makes every
    /// shading cosine 0, so a degenerate direction shades as no light.
    #[inline]
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or(Self::ZERO)
    }

    /// The distance `|self − o|` between two points, with [`Vec3::length`] (2 ulps, no
    /// intermediate overflow or underflow of the squares); `+∞` where the difference overflows
    /// (points near `±T::MAX` on opposite sides), NaN for a NaN component.
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> T {
        (self - o).length()
    }

    /// Linear interpolation `self + (o − self)·t` (glam's form): `self` at `t = 0`, exactly `o`
    /// at `t = 1` only where `o − self` and the sum round exactly; not clamped, so `t` outside
    /// `[0, 1]` extrapolates. Each component within 1.5 ulps of `|self| + |o − self|·|t|`
    /// (three roundings of half an ulp).
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: T) -> Self {
        self + (o - self) * t
    }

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
    /// the largest magnitude first. Within 4.5 ulps of the real length (`4.5u` relative by the
    /// operation count; an ulp of the real value's binade, the smallest subnormal in the
    /// subnormal range), and within 2 floats of the correctly rounded length (measured by
    /// `tests/it/campaign.rs`: at most 2.8 ulps against the real value); `+∞` only where the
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
    /// 7 ulps; `tests/it/reference.rs` measures at most 3 ulps in `f32` against the correctly
    /// rounded result.
    /// A plain `v / sqrt(v·v)` gives 0 for `(1e20, 0, 0)` and ∞ or NaN for `(1e-25, 0, 0)` in
    /// `f32`; this does not.
    ///
    /// # Errors
    /// [`Error::ZeroVector`] for `(±0, ±0, ±0)`; [`Error::NonFiniteVector`] if any component is
    /// infinite or NaN; either with the field `"vector"` and the components.
    ///
    /// ```
    /// use phong::{Error, Vec3};
    /// let tiny = Vec3::new(1e-40f32, 0.0, 0.0).try_normalize().unwrap();
    /// assert_eq!(tiny, Vec3::X);
    /// let huge = Vec3::new(3e38f32, 3e38, 0.0).try_normalize().unwrap();
    /// assert!((huge.x - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
    /// assert!(matches!(Vec3::<f32>::ZERO.try_normalize(), Err(Error::ZeroVector { .. })));
    /// ```
    #[inline]
    pub fn try_normalize(self) -> Result<Self, Error> {
        if !self.is_finite() {
            return Err(Error::NonFiniteVector {
                field: "vector",
                vector: ErrorValue::of3(self),
            });
        }
        let m = self.max_abs();
        if m == T::ZERO {
            return Err(Error::ZeroVector {
                field: "vector",
                vector: ErrorValue::of3(self),
            });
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

/// `u` in `f64`, exactly (the unit tests' references).
#[cfg(test)]
pub(crate) fn wide<T: Float>(u: Vec3<T>) -> Vec3<f64> {
    Vec3::new(u.x.to_f64(), u.y.to_f64(), u.z.to_f64())
}

/// `u` rounded to `T` component by component (the unit tests' inputs).
#[cfg(test)]
pub(crate) fn narrow<T: Float>(u: Vec3<f64>) -> Vec3<T> {
    Vec3::new(T::from_f64(u.x), T::from_f64(u.y), T::from_f64(u.z))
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
        assert!(matches!(
            Vec3::new(0.0f64, -0.0, 0.0).try_normalize(),
            Err(Error::ZeroVector { .. })
        ));
        assert!(matches!(
            Vec3::new(f64::NAN, 1.0, 0.0).try_normalize(),
            Err(Error::NonFiniteVector { .. })
        ));
        assert!(matches!(
            Vec3::new(1.0, f32::INFINITY, 0.0).try_normalize(),
            Err(Error::NonFiniteVector { .. })
        ));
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

#[cfg(test)]
mod glam_like_tests {
    use super::*;

    #[test]
    fn constants() {
        assert_eq!(Vec3::<f32>::ONE.to_array(), [1.0; 3]);
        assert_eq!(Vec3::<f64>::NEG_X, -Vec3::X);
        assert_eq!(Vec3::<f64>::NEG_Y, -Vec3::Y);
        assert_eq!(Vec3::<f32>::NEG_Z, -Vec3::Z);
    }

    #[test]
    fn normalize_or_zero_and_distance() {
        assert_eq!(Vec3::<f32>::ZERO.normalize_or_zero(), Vec3::ZERO);
        assert_eq!(
            Vec3::new(f32::NAN, 1.0, 0.0).normalize_or_zero(),
            Vec3::ZERO
        );
        assert_eq!(Vec3::new(0.0f32, 0.0, 1e-40).normalize_or_zero(), Vec3::Z);
        // 3-4-5 is exact: 2 ulps of 5 in either direction.
        let d = Vec3::new(1.0f32, 1.0, 1.0).distance(Vec3::new(4.0, 5.0, 1.0));
        assert!((d - 5.0).abs() <= 2.0 * 5.0 * f32::EPSILON, "{d}");
        // Against an f64 reference on a point pair with no exact answer.
        let (a, b) = (Vec3::new(0.3f32, -1.7, 2.2), Vec3::new(-4.1f32, 0.9, 0.05));
        let r = [(0.3f64, -4.1f64), (-1.7, 0.9), (2.2, 0.05)]
            .iter()
            .map(|&(p, q)| {
                let (p, q) = (f64::from(p as f32), f64::from(q as f32));
                (p - q) * (p - q)
            })
            .sum::<f64>()
            .sqrt();
        let got = f64::from(a.distance(b));
        assert!(
            (got - r).abs() <= 3.0 * r * f64::from(f32::EPSILON),
            "{got} vs {r}"
        );
        assert_eq!(
            Vec3::new(-3e38f32, 0.0, 0.0).distance(Vec3::new(3e38, 0.0, 0.0)),
            f32::INFINITY
        );
    }

    #[test]
    fn lerp_ends_and_midpoint() {
        let (a, b) = (Vec3::new(1.0f64, -2.0, 4.0), Vec3::new(3.0, 2.0, -4.0));
        assert_eq!(a.lerp(b, 0.0), a);
        assert_eq!(a.lerp(b, 1.0), b);
        assert_eq!(a.lerp(b, 0.5), Vec3::new(2.0, 0.0, 0.0));
        assert_eq!(a.lerp(b, 2.0), Vec3::new(5.0, 6.0, -12.0));
    }
}
