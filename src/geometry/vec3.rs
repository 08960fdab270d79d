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
    /// glam's `normalize_or_zero`, with this crate's normalisation (each component within
    /// `3.5u` relative of the real direction, `u = ε/2`, at glam's cost where `|v|²` is an
    /// ordinary number; no overflow or underflow for any finite input). The zero vector makes
    /// every shading cosine 0, so a degenerate direction shades as no light.
    #[inline]
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or(Self::ZERO)
    }

    /// The distance `|self − o|` between two points: [`Vec3::length`] of the rounded
    /// difference, so within `2.5u` relative of `|fl(self − o)|` (`u = ε/2`) and, with the
    /// roundings of the difference (each component within `u` of its own, which moves the
    /// length by at most `u` relative), within `3.5u` relative of the real distance between
    /// the given points: at most 3.5 ulps of it (measured: 2.8u, `tests/geometry.rs`). `+∞` where the difference overflows (points near
    /// `±T::MAX` on opposite sides), NaN for a NaN component.
    #[inline]
    #[must_use]
    pub fn distance(self, o: Self) -> T {
        (self - o).length()
    }

    /// Linear interpolation `self + (o − self)·t` (glam's form): `self` at `t = 0`, exactly `o`
    /// at `t = 1` only where `o − self` and the sum round exactly; not clamped, so `t` outside
    /// `[0, 1]` extrapolates. Each component within 2 ulps of `M = |self| + |o − self|·|t|`
    /// (an ulp of `M`'s binade), for every `t`: the product and the sum round by at most half
    /// an ulp of `M` each, and the rounding of `o − self` (at most `u·|o − self|`, `u = ε/2`)
    /// is multiplied by `|t|`, which makes it up to `u·M`, nearly an ulp of `M` (outside
    /// `[0, 1]`, or where `|o − self|` sits just above a power of two that `M` is below).
    #[inline]
    #[must_use]
    pub fn lerp(self, o: Self, t: T) -> Self {
        self + (o - self) * t
    }

    /// The dot product `a·b = ax·bx + ay·by + az·bz`, evaluated left to right without FMA.
    ///
    /// Overflows to `±∞` (or NaN) for components beyond about `sqrt(T::MAX)`; shading terms clamp
    /// the result, so that never reaches an energy.
    #[inline(always)]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The cross product `a × b`.
    #[inline(always)]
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
    #[inline(always)]
    #[must_use]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    /// `|v|`, without overflow or underflow for any finite vector, within `2.5u` relative of
    /// the real length (`u = ε/2`; so within 2.5 ulps of it, an ulp of its binade; in the
    /// subnormal range within 1.75 of the smallest subnormal; measured: 2.1u in `f32`, 2.3u in
    /// `f64`, `tests/geometry.rs`): the one statement of this bound, which the functions built
    /// on it refer to. `+∞` only where the true length exceeds `T::MAX`
    /// (components above about `T::MAX/√3`). A NaN component gives NaN (also alongside an
    /// infinite one); otherwise an infinite component gives `+∞`.
    ///
    /// Method: where `v·v` is an ordinary number (in `[2⁸·T::MIN_POSITIVE/ε², T::MAX]`: every
    /// scene in metres or pixels) `√(v·v)`, glam's arithmetic: `v·v` within `3u` relative,
    /// halved by the correctly rounded root, plus the root's rounding. Elsewhere the same on
    /// `s·v`, `s` the power of two that brings the largest component into `[1, 4)` (exact), scaled back
    /// by `1/s` (exact but for a subnormal result); both give the same bits wherever the first
    /// applies, so the result does not depend on which ran.
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        let len2 = self.length_squared();
        if ordinary(len2) {
            len2.sqrt()
        } else {
            Self::length_scaled(self.x, self.y, self.z)
        }
    }

    /// [`Vec3::length`] of `(x, y, z)` where `v·v` is not [`ordinary`]: the scaled route. (The
    /// components as arguments: they travel in registers, so the hot path keeps no copy of the
    /// vector for the call.)
    #[inline(never)]
    #[cold]
    fn length_scaled(x: T, y: T, z: T) -> T {
        let v = Self::new(x, y, z);
        let m = v.max_abs();
        if m > T::ZERO && m.is_finite() {
            let (s, inv_s) = m.pow2_scale();
            // NaN components propagate.
            (v * s).length_squared().sqrt() * inv_s
        } else if x.is_nan() || y.is_nan() || z.is_nan() {
            T::NAN
        } else {
            m
        }
    }

    /// The largest absolute component, `max(|x|, |y|, |z|)`; NaN components are ignored unless
    /// all are NaN.
    #[inline(always)]
    #[must_use]
    pub fn max_abs(self) -> T {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The unit vector in the direction of `self`, for any finite non-zero input, including
    /// subnormal components and magnitudes up to `T::MAX`.
    ///
    /// Each component within `3.5u` relative of the real direction's (`u = ε/2`; so within 3.5
    /// ulps; measured: 2.9u in `f32`, 2.7u in `f64`, `tests/geometry.rs`; a component below `T::MIN_POSITIVE` within half the smallest subnormal more), the
    /// same at every magnitude (`2^k·v` gives the same bits wherever it is exact, but for a
    /// result component in the subnormal range, a component below `T::MIN_POSITIVE·|v|`,
    /// which the scaled route rounds twice and may move by one subnormal step). Method: where
    /// `v·v` is an ordinary number (in `[2⁸·T::MIN_POSITIVE/ε², T::MAX]`) `v/√(v·v)`, each
    /// component divided by the correctly rounded root (glam's arithmetic, with a division
    /// in place of its reciprocal and product, which saves a rounding): `v·v` within `3u`,
    /// halved by the root, plus the root's and the division's roundings. Elsewhere the same on
    /// `s·v`, `s` the power of two that brings the largest component into `[1, 4)` (exact),
    /// which gives the same bits wherever the first applies (but for a result component in the
    /// subnormal range, as said). A plain `v / sqrt(v·v)` gives 0
    /// for `(1e20, 0, 0)` and ∞ or NaN for `(1e-25, 0, 0)` in `f32`; this does not.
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
        let len2 = self.length_squared();
        if ordinary(len2) {
            return Ok(unit_and_length(self, len2).0);
        }
        if !self.is_finite() {
            return Err(Error::NonFiniteVector {
                field: "vector",
                vector: ErrorValue::of3(self),
            });
        }
        if self.max_abs() == T::ZERO {
            return Err(Error::ZeroVector {
                field: "vector",
                vector: ErrorValue::of3(self),
            });
        }
        Ok(self.unit_scaled())
    }

    /// [`Vec3::try_normalize`], or `fallback` where that fails (zero or non-finite input):
    /// the same operations, so bit-equal to it where it succeeds.
    #[inline]
    #[must_use]
    pub fn normalize_or(self, fallback: Self) -> Self {
        let len2 = self.length_squared();
        if ordinary(len2) {
            unit_and_length(self, len2).0
        } else {
            Self::normalize_or_scaled(self.x, self.y, self.z, fallback)
        }
    }

    /// [`Vec3::normalize_or`] of `(x, y, z)` where `v·v` is not [`ordinary`] (the components
    /// as arguments, as for [`Vec3::length_scaled`]).
    #[inline(never)]
    #[cold]
    fn normalize_or_scaled(x: T, y: T, z: T, fallback: Self) -> Self {
        let v = Self::new(x, y, z);
        // NaN components fail `is_finite`.
        if v.is_finite() & (v.max_abs() > T::ZERO) {
            v.unit_scaled()
        } else {
            fallback
        }
    }

    /// The unit vector of a finite non-zero `self` by the scaled route: `s·self` over its
    /// length, `s` from [`Float::pow2_scale`] of the largest magnitude (the largest scaled
    /// component in `[1, 4)`, `v·v` in `[1, 48)`: no overflow, no underflow that matters).
    #[inline(always)]
    fn unit_scaled(self) -> Self {
        let (s, _) = self.max_abs().pow2_scale();
        let u = self * s;
        unit_and_length(u, u.length_squared()).0
    }
}

/// The bound of [`Vec3::lerp`] in ulps of `|self| + |o − self|·|t|`.
#[cfg(test)]
pub(crate) const LERP_ULPS: f64 = 2.0;

/// Whether a squared length `len2 = v·v` (as [`Vec3::length_squared`] rounds it) is
/// *ordinary*: in `[2⁸·T::MIN_POSITIVE/ε², T::MAX]` (`[2⁻⁷², MAX]` for `f32`, `[2⁻⁹¹⁰, MAX]`
/// for `f64`). One comparison (of the bits; NaN fails it): the cheap range check of the per-hit
/// normalisations, which send only extreme magnitudes (overflow, underflow, zero, non-finite)
/// to the scaled route.
///
/// Why the scaled route gives the same bits there. No square overflowed. The largest square is
/// at least `len2/3`, so a square that underflowed (below `T::MIN_POSITIVE`, rounded to the
/// subnormal grid instead of to `p` bits) is less than half an ulp of any partial sum it is
/// added to that holds the largest square or a square of at least `2^(p+1)·T::MIN_POSITIVE`
/// (`2⁻¹⁰¹` in `f32`), with and without the scaling (relatively below `2⁻ᵖ⁻¹`), and vanishes
/// from it; a partial sum without either is below half an ulp of the largest square (the bound
/// `2⁸·T::MIN_POSITIVE/ε²` makes it so) and vanishes in turn. Every other square and sum is
/// normal in both, so it scales exactly; the root of `4ᵏ·x` is `2ᵏ·√x` exactly and the
/// quotients are the same real numbers, except where a scaled component is subnormal (below
/// `T::MIN_POSITIVE` times the largest): the scaled route has rounded it once already, so
/// that quotient, a result in the subnormal range, may differ by one subnormal step.
#[inline(always)]
pub(crate) fn ordinary<T: Float>(len2: T) -> bool {
    let lo = T::MIN_POSITIVE * T::from_f64(256.0) / (T::EPSILON * T::EPSILON);
    // One unsigned comparison of the bits (positive floats order as their bits; a NaN's or a
    // negative number's bits lie above `T::MAX`'s): one instruction fewer than two
    // comparisons of floats on x86-64.
    let (lo, max) = (lo.to_bits_u64(), T::MAX.to_bits_u64());
    len2.to_bits_u64().wrapping_sub(lo) <= max - lo
}

/// `(d/√len2, √len2)` for `len2 = d·d` (as [`Vec3::length_squared`] rounds it): the root by the
/// math backend (correctly rounded: `libm`'s `sqrtf`/`sqrt`, one `sqrtss`/`sqrtsd` on x86-64),
/// each component divided by it. For an [`ordinary`] `len2`, each component within `3.5u`
/// relative (`u = ε/2`) of the real direction of `d`, the root within `2.5u` of `|d|`: glam's
/// arithmetic (its `normalize` is `d·(1/√len2)`, one rounding more). Where `len2` is zero,
/// infinite or NaN the results are too (callers select them away).
#[inline(always)]
pub(crate) fn unit_and_length<T: Float>(d: Vec3<T>, len2: T) -> (Vec3<T>, T) {
    let len = len2.sqrt();
    (d.map(|c| c / len), len)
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

    /// [`Vec3::lerp`] within [`LERP_ULPS`] ulps of `M = |self| + |o − self|·|t|` against the
    /// exact `f64` value (`f32` products and sums are exact there but for one rounding each,
    /// far below the `f32` ulp), for random operands and `t` in `[0, 1]` and in `[−4, 4]`; and
    /// more than 1.5 (the old claim) for `t` outside `[0, 1]`.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn lerp_within_its_bound() {
        let mut next = crate::math::xorshift(0x6a09_e667_f3bc_c908);
        let mut unit = move || (next() >> 11) as f64 / 9_007_199_254_740_992.0;
        let mut worst = [0.0f64; 2];
        for k in 0..400_000 {
            let a = ((unit() - 0.5) * libm::exp2(libm::floor(unit() * 8.0))) as f32;
            let b = ((unit() - 0.5) * libm::exp2(libm::floor(unit() * 8.0))) as f32;
            let t = if k % 2 == 0 {
                unit()
            } else {
                (unit() - 0.5) * 8.0
            } as f32;
            let got = f64::from(Vec3::splat(a).lerp(Vec3::splat(b), t).x);
            let (a, b, t) = (f64::from(a), f64::from(b), f64::from(t));
            let m = a.abs() + (b - a).abs() * t.abs();
            if m == 0.0 {
                continue;
            }
            let err = (got - (a + (b - a) * t)).abs() / crate::math::f32_ulp_at(m);
            worst[k % 2] = worst[k % 2].max(err);
        }
        assert!(worst[0] <= LERP_ULPS && worst[1] <= LERP_ULPS, "{worst:?}");
        assert!(worst[1] > 1.5, "{worst:?}");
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
