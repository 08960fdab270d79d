//! The halfway vector of Blinn-Phong.

use crate::Vec3;
use crate::math::Float;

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
/// by rounding. With `v` the zero vector (a camera at the surface point) `h` is `l`
/// renormalised, `l/|l|` with this bound, not `l` bit for bit.
///
/// Error: where `|l + v|² ≥ 2⁸·T::MIN_POSITIVE/ε²` (`2⁻⁷²` in `f32`; `|l + v| ≥ 2⁻³⁶`), each
/// component within `3.5u` relative (`u = ε/2`) of the exact direction of the rounded sum
/// `fl(l + v)` and within `5.5u` of the exact bisector of the given vectors (the sum rounds
/// each component by up to `u`, which turns the direction by up to `2u`); measured on unit
/// vectors: 3.4u, against 3.85u for glam's `(l + v).normalize()` on the same pairs
/// (`tests/it/geometry.rs`).
/// Method: glam's arithmetic, `s/√(s·s)` for `s = l + v`, the correctly rounded root and one
/// division per component (glam multiplies by the reciprocal: one rounding more). The same at
/// every precision tier, and the batch forms compute the same bits.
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

/// [`halfway`]; `fast` (a tier's [`Pow::FAST_GEOMETRY`](crate::precision::Pow::FAST_GEOMETRY))
/// is not read: every tier takes the same halfway vector (its root and divisions cost fewer
/// instructions than the fast tier's Newton steps did, and are more accurate).
#[inline(always)]
pub(crate) fn halfway_with<T: Float>(l: Vec3<T>, v: Vec3<T>, fast: bool) -> Vec3<T> {
    let _ = fast;
    let s = l + v;
    let len2 = s.length_squared();
    // A branch here (one unsigned comparison of the bits, as `ordinary`); the batches run
    // `halfway_part` with its selects, which gives the same bits.
    let (lo, hi) = (T::MIN_POSITIVE.to_bits_u64(), T::MAX.to_bits_u64());
    if len2.to_bits_u64().wrapping_sub(lo) <= hi - lo {
        let len = len2.sqrt();
        s.map(|c| c / len)
    } else {
        Vec3::ZERO
    }
}

/// A component of [`halfway_with`] from the same component `c` of `l + v`, `len2 = |l + v|²`
/// and `len = √len2` (the batches compute the roots of a chunk apart).
#[inline(always)]
pub(crate) fn halfway_part<T: Float>(c: T, len2: T, len: T) -> T {
    // Selects, not branches, so batch loops vectorise; NaN compares false.
    let ok = (len2 >= T::MIN_POSITIVE) & (len2 <= T::MAX);
    if ok { c / len } else { T::ZERO }
}

/// The least cut [`halfway_cosine_bound`] is made for (see there).
pub(crate) const MAY_REACH_MIN_CUT: f64 = 1.0 / 1_073_741_824.0; // 2⁻³⁰

/// An upper bound of the lobe cosine `clamp01(n·h)`, `h = halfway_with(l, v, fast)` (either
/// `fast`), without normalising `s = l + v`, for a test against a cut `c₀ ∈ [2⁻³⁰, 1]`
/// ([`MAY_REACH_MIN_CUT`]): where the bound is below `c₀` so is the cosine. NaN where an input
/// is (to be read as "may reach"). A point-light batch chunk where in every pixel `n·l ≤ 0` or
/// the bound is below the lobe's cut is dark without its halfway vectors.
///
/// Method: `s` and `len2 = |s|²` as [`halfway_with`] computes them, `r` the rough `1/√len2`
/// of [`Float::rsqrt_estimate`] (within `δ = 3.5 %`), `A = |nₓsₓ| + |n_y s_y| + |n_z s_z|`,
/// `N = |nₓ| + |n_y| + |n_z|`; the bound is `(n·s + A/16)·r + N·T::MIN_POSITIVE`, or `−∞` where
/// `len2` is outside `[T::MIN_POSITIVE, T::MAX]` (`h` is the zero vector there, so the cosine
/// is 0).
///
/// Why a cosine `c` (before the clamp) of at least `c₀` gives a bound of at least `c₀`. With
/// `ρ = 1/√len2` and `P = ρ·A`: each `hᵢ` is `sᵢ·ρ` within `4.5u` relative (2.25 ulps;
/// `u = ε/2`) and the rounded dot product is within `γ₃ ≈ 3u` of `Σ|nᵢhᵢ|`, so `c ≤ ρ·(n·s) +
/// 13.3u·P` (the rounding of `n·s` itself included). Since `|n·s| ≤ A` and `ρ ≤ r/(1 − δ)`,
/// `ρ·(n·s) ≤ r·(n·s) + 0.037·r·A` whatever the sign of `n·s`, and `13.3u·P` is below
/// `10⁻⁶·r·A`; so `c ≤ (n·s + 0.038·A)·r`, which the bound's `A/16` exceeds by more than its
/// own roundings. A subnormal `hᵢ` errs by up to 2.25 of its ulps (`2u·T::MIN_POSITIVE`)
/// absolute, times `|nᵢ|`: `N·T::MIN_POSITIVE` covers that, however large `n`. The other
/// underflows (subnormal products) err absolutely by at most `3u·T::MIN_POSITIVE·(1 + ρ)`
/// together (`ρ ≤ 2⁶³` in `f32`), far below the margin wherever `c ≥ c₀ ≥ 2⁻³⁰` (then
/// `r·A ≥ 2⁻³²`, unless `N` is so large that its term alone exceeds them). So `c ≥ c₀` gives
/// a bound of at least `c₀`, also once rounded (rounding is monotone, `c₀` a float).
/// Overflow: `A ≥ |n·s|` term by term after rounding, so where `n·s` overflows `A` does too
/// and the bound is NaN or `+∞`; a negative bound that overflows has `|n·s| > A/16` and so a
/// negative cosine. Selects only: loops over it vectorise.
#[inline(always)]
pub(crate) fn halfway_cosine_bound<T: Float>(l: Vec3<T>, v: Vec3<T>, n: Vec3<T>) -> T {
    let s = l + v;
    let len2 = s.length_squared();
    let ok = (len2 >= T::MIN_POSITIVE) & (len2 <= T::MAX);
    let r = len2.rsqrt_estimate();
    let (a, b, c) = (n.x * s.x, n.y * s.y, n.z * s.z);
    let sum = a.abs() + b.abs() + c.abs();
    let bound = ((a + b + c) + sum * T::from_f64(0.0625)) * r
        + (n.x.abs() + n.y.abs() + n.z.abs()) * T::MIN_POSITIVE;
    if ok { bound } else { -T::INFINITY }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`halfway_with`] against the exact bisector of the given (rounded) unit vectors, from
    /// `f64` (exact sums of `f32`, root and quotients within `2⁻⁵²`): random pairs whose sum is
    /// not shorter than `10⁻³`, each component within `5.5` ulps of the exact component (the
    /// documented `5.5u` relative; `tests/it/geometry.rs` measures it in `u`), with either `fast`
    /// (not read: the same bits).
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
        assert!(
            worst[0] <= 5.5 && worst[1] <= 5.5 && worst[0] == worst[1],
            "{worst:?}"
        );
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

    /// [`halfway_cosine_bound`] is never below a lobe cosine `clamp01(n·h)` of at least
    /// [`MAY_REACH_MIN_CUT`] (taken as the cut itself, the hardest case), for either root:
    /// random `l`, `v` (unit, of any length, nearly opposite, with subnormal components of
    /// `l + v`) and normals of every magnitude, in `f32` and `f64`; and it is below a cut of
    /// `½` wherever a unit normal's cosine is below `¼`, so the test can fail both ways.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn halfway_cosine_bound_is_never_below_the_cosine() {
        use crate::geometry::vec3::narrow;
        fn check<T: Float + core::fmt::Debug>(seed: u64) -> [usize; 3] {
            let mut next = crate::math::xorshift(seed);
            let mut unit = move || (next() >> 11) as f64 / 9_007_199_254_740_992.0 * 2.0 - 1.0;
            let mut counts = [0usize; 3];
            let min_cut = T::from_f64(MAY_REACH_MIN_CUT);
            for k in 0..300_000u32 {
                let mut dir = || {
                    let w = Vec3::new(unit(), unit(), unit());
                    w * (1.0 / libm::sqrt(w.dot(w)))
                };
                let (l, mut v, n) = (dir(), dir(), dir());
                // Nearly opposite: `v` is `−l` plus a small part, so `l + v` is short and
                // may have subnormal components.
                if k % 4 == 1 {
                    let e = libm::exp2(-150.0 * (unit() * 0.5 + 0.5));
                    v = -l + v * e;
                }
                let mut grow = || libm::exp2(libm::floor(-20.0 + 40.0 * (unit() * 0.5 + 0.5)));
                let (l, v) = if k % 4 == 2 {
                    (l * grow(), v * grow())
                } else {
                    (l, v)
                };
                let (l, v): (Vec3<T>, Vec3<T>) = (narrow(l), narrow(v));
                let n: Vec3<T> = narrow(n);
                // Normals of every magnitude (f32: subnormal to huge).
                let n = if k % 3 == 0 {
                    n
                } else {
                    n * T::from_f64(libm::exp2(libm::floor(
                        -140.0 + 240.0 * (unit() * 0.5 + 0.5),
                    )))
                };
                let bound = halfway_cosine_bound(l, v, n);
                for fast in [false, true] {
                    let c = n.dot(halfway_with(l, v, fast)).clamp01();
                    if c >= min_cut {
                        counts[0] += 1;
                        counts[1] += usize::from(bound.to_f64() < c.to_f64() * 1.1);
                        assert!(
                            bound >= c || bound.is_nan(),
                            "{l:?} {v:?} {n:?} {fast}: cosine {c:?}, bound {bound:?}"
                        );
                    }
                    if k % 3 == 0 && k % 4 != 1 && k % 4 != 2 && c < T::from_f64(0.25) {
                        counts[2] += 1;
                        assert!(
                            bound < T::HALF,
                            "{l:?} {v:?} {n:?}: cosine {c:?}, bound {bound:?}"
                        );
                    }
                }
            }
            counts
        }
        for counts in [
            check::<f32>(0x94d0_49bb_1331_11eb),
            check::<f64>(0xbf58_476d_1ce4_e5b9),
        ] {
            // Cosines checked, of them those with the bound within 10 % above (the margin's
            // size: the estimate of the root alone errs by up to 3.5 %), unit cases found
            // below the cut.
            assert!(
                counts[0] > 100_000 && counts[1] > 1_000 && counts[2] > 20_000,
                "{counts:?}"
            );
        }
        // NaN gives NaN ("may reach"); the zero `h` of `l = −v` gives −∞.
        let l = Vec3::new(0.0f32, 0.6, 0.8);
        assert!(halfway_cosine_bound(l, l, Vec3::new(f32::NAN, 0.0, 1.0)).is_nan());
        assert_eq!(halfway_cosine_bound(l, -l, Vec3::Z), f32::NEG_INFINITY);
        // A huge normal along a component of `h` a few subnormal steps long, which its
        // rounding changes by up to half a step (tens of percent of it): covered by the
        // `N·MIN_POSITIVE` term only.
        fn tiny<T: Float + core::fmt::Debug>() -> usize {
            let step = T::MIN_POSITIVE * T::EPSILON;
            let mut checked = 0;
            for k in 1..8 {
                for z in [1.2, 1.4, 1.7, 1.9] {
                    let (l, v) = (
                        Vec3::new(step * T::from_f64(f64::from(k)), T::ZERO, T::from_f64(z)),
                        Vec3::ZERO,
                    );
                    for e in 0..40 {
                        let n = Vec3::new(
                            T::MAX * T::from_f64(libm::exp2(-f64::from(e))),
                            T::ZERO,
                            T::ZERO,
                        );
                        for fast in [false, true] {
                            let c = n.dot(halfway_with(l, v, fast)).clamp01();
                            if c >= T::from_f64(MAY_REACH_MIN_CUT) && c < T::ONE {
                                checked += 1;
                                assert!(halfway_cosine_bound(l, v, n) >= c, "{l:?} {n:?} {c:?}");
                            }
                        }
                    }
                }
            }
            checked
        }
        // (In f64 such a cosine stays below the least cut: `T::MAX` times a subnormal step is
        // 2⁻⁵⁰; checked all the same.)
        assert!(tiny::<f32>() > 100);
        tiny::<f64>();
    }
}
