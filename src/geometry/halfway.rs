//! The halfway vector of Blinn-Phong.

use crate::math::Float;
use crate::Vec3;

/// The halfway vector `h = (l + v)/|l + v|`, the unit bisector of `l` and `v`.
///
/// `h` does not depend on the normal: for a directional light and a fixed viewer it is computed
/// once per light and serves every pixel ([`Shader::prepare`](crate::Shader::prepare) does so).
///
/// Preconditions: `l` and `v` unit length (not checked). Degenerate input: where `l + v`
/// vanishes (`l = −v`, the light exactly opposite the viewer), `|l + v|²` underflows below
/// `T::MIN_POSITIVE` or overflows beyond `T::MAX` (non-unit input only), or any component is
/// infinite or NaN, the result is the zero vector, so `n·h = 0` and the Blinn-Phong lobe is 0
/// for every exponent; nearly opposite `l` and `v` give a unit `h` whose direction is dominated
/// by rounding. Error: each component within 3 ulps of the exact bisector of the given
/// vectors, `h·l = h·v` to within a few ulps. Each
/// component is divided by the length by [`Float::mul_rsqrt`] (for `f32` no square-root
/// instruction and one rounding), so loops that compute `h` per pixel vectorise.
///
/// ```
/// use phong::{halfway, Vec3};
/// let h = halfway(Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// assert!((h.x - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
/// assert_eq!(halfway(Vec3::<f32>::X, -Vec3::X), Vec3::ZERO);
/// ```
#[inline]
#[must_use]
pub fn halfway<T: Float>(l: Vec3<T>, v: Vec3<T>) -> Vec3<T> {
    halfway_with(l, v, false)
}

/// [`halfway`], normalised by [`Float::mul_rsqrt_fast`] where `fast` (a constant at every
/// call): each component within 4 ulps of the exact bisector of the given vectors; the same
/// degenerate cases give the zero vector.
#[inline(always)]
pub(crate) fn halfway_with<T: Float>(l: Vec3<T>, v: Vec3<T>, fast: bool) -> Vec3<T> {
    let s = l + v;
    let len2 = s.length_squared();
    // Selects, not branches, so batch loops vectorise; NaN compares false.
    let ok = len2 >= T::MIN_POSITIVE && len2 <= T::MAX;
    s.map(|c| {
        if !ok {
            T::ZERO
        } else if fast {
            c.mul_rsqrt_fast(len2)
        } else {
            c.mul_rsqrt(len2)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`halfway_with`] against the exact bisector of the given (rounded) unit vectors, from
    /// `f64` (exact sums of `f32`, root and quotients within `2⁻⁵²`): random pairs whose sum is
    /// not shorter than `10⁻³`, each component within `3` (faithful root) or `4` (fast root)
    /// ulps of the exact component.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn halfway_within_its_bounds() {
        let mut bits = crate::math::xorshift(0x94d0_49bb_1331_11eb);
        let mut next = move || (bits() >> 11) as f64 / 9_007_199_254_740_992.0 * 2.0 - 1.0;
        let mut unit = move || loop {
            let w = [next(), next(), next()];
            let n = libm::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            if n > 0.1 && n <= 1.0 {
                break Vec3::new((w[0] / n) as f32, (w[1] / n) as f32, (w[2] / n) as f32);
            }
        };
        let mut worst = [0.0f64; 2];
        for _ in 0..300_000 {
            let (l, v) = (unit(), unit());
            let sum = [
                f64::from(l.x) + f64::from(v.x),
                f64::from(l.y) + f64::from(v.y),
                f64::from(l.z) + f64::from(v.z),
            ];
            let len = libm::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
            if len < 1e-3 {
                continue;
            }
            for (k, fast) in [false, true].into_iter().enumerate() {
                let h = halfway_with(l, v, fast);
                for (c, e) in [h.x, h.y, h.z].into_iter().zip(sum) {
                    let want = e / len;
                    let ulp = crate::math::f32_ulp_at(want);
                    worst[k] = worst[k].max((f64::from(c) - want).abs() / ulp);
                }
            }
        }
        assert!(worst[0] <= 3.0 && worst[1] <= 4.0, "{worst:?}");
    }

    #[test]
    fn equal_inputs_give_themselves() {
        let n = Vec3::new(0.0f64, 0.6, 0.8);
        assert_eq!(halfway(n, n), n);
    }

    #[test]
    fn opposite_and_nan_give_zero() {
        let l = Vec3::new(0.0f32, 0.6, 0.8);
        assert_eq!(halfway(l, -l), Vec3::ZERO);
        assert_eq!(halfway(Vec3::new(f32::NAN, 0.0, 1.0), Vec3::Z), Vec3::ZERO);
        assert_eq!(
            halfway(Vec3::new(f32::INFINITY, 0.0, 1.0), Vec3::Z),
            Vec3::ZERO
        );
    }
}
