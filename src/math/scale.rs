//! Exact power-of-two scaling and a vectorisable reciprocal square root (private to the math
//! backend): the scale that brings a magnitude near 1 by a multiplication, in place of a
//! division by it, and `1/√x` by arithmetic the compiler can run in lanes (`libm`'s square root
//! is an inline `sqrtss`/`sqrtsd` on x86-64, which no loop around it can vectorise).
//!
//! For a positive finite `m` with biased exponent field `E`, `s = 2^(B − E)` (`B` the doubled
//! bias, 254 for `f32`, 2046 for `f64`) has `s·m ∈ [1, 2)`; the biased exponent of `s` is
//! clamped to `[1, 2B/2 − 1]` (`[1, 253]`, `[1, 2045]`) so that `s` and its inverse `1/s` are
//! both normal powers of two, which makes `s·m ∈ [2, 4)` for the largest binade and
//! `s·m ∈ [2^(−p+1), 1)` for a subnormal `m` (`p` the significand bits). Multiplying by `s`
//! or `1/s` is exact unless the product is subnormal. Integer operations only (a shift, a
//! subtraction, two selects), no branch, so loops over it vectorise.

/// `(s, 1/s)` for `m` as in the module docs; for `m` zero, infinite or NaN, some pair of
/// normal powers of two whose product is 1.
#[inline(always)]
pub(crate) fn pow2_scale_f32(m: f32) -> (f32, f32) {
    let e = (m.to_bits() >> 23) & 0xff;
    let b = 254u32.wrapping_sub(e) as i32;
    let b = if b < 1 { 1 } else { b };
    let b = if b > 253 { 253 } else { b };
    (
        f32::from_bits((b as u32) << 23),
        f32::from_bits(((254 - b) as u32) << 23),
    )
}

/// As [`pow2_scale_f32`], for `f64`.
#[inline(always)]
pub(crate) fn pow2_scale_f64(m: f64) -> (f64, f64) {
    let e = (m.to_bits() >> 52) & 0x7ff;
    let b = 2046u64.wrapping_sub(e) as i64;
    let b = if b < 1 { 1 } else { b };
    let b = if b > 2045 { 2045 } else { b };
    (
        f64::from_bits((b as u64) << 52),
        f64::from_bits(((2046 - b) as u64) << 52),
    )
}

/// The relative error bound of [`rsqrt_estimate_f32`] and [`rsqrt_estimate_f64`] against
/// `1/√x`, as [`Float::rsqrt_estimate`](crate::math::Float::rsqrt_estimate) states it (measured
/// below 0.0345 by the test).
#[cfg(test)]
pub(crate) const RSQRT_ESTIMATE_REL_ERROR: f64 = 0.035;

/// `1/√x` for a positive normal `f32` `x`, within 3.5 % (`RSQRT_ESTIMATE_REL_ERROR`): the estimate
/// [`mul_rsqrt_f32`] starts from (magic constant `0x5f3759df`).
#[inline(always)]
pub(crate) fn rsqrt_estimate_f32(x: f32) -> f32 {
    f32::from_bits(0x5f37_59dfu32.wrapping_sub(x.to_bits() >> 1))
}

/// As [`rsqrt_estimate_f32`], for `f64` (magic constant `0x5fe6eb50c7b537a9`).
#[inline(always)]
pub(crate) fn rsqrt_estimate_f64(x: f64) -> f64 {
    f64::from_bits(0x5fe6_eb50_c7b5_37a9u64.wrapping_sub(x.to_bits() >> 1))
}

/// `y/√x` for a positive normal `f32` `x`: `1/√x` by a bit-trick estimate (relative error
/// below `0.035`), two Newton steps in `f32` (`e → 1.5e²`: below `5·10⁻⁶` with the roundings)
/// and one in `f64` (below `4·10⁻¹¹`), multiplied by `y` in `f64` and rounded once: within
/// `0.5 + 2⁻¹⁰` ulps of the real `y/√x` (faithful), so `y/√(y²)` is `±1` exactly. Zero,
/// subnormal, negative, infinite and NaN `x` give unspecified values (callers select them
/// away). No square-root instruction and no division, so loops vectorise.
#[inline(always)]
pub(crate) fn mul_rsqrt_f32(y: f32, x: f32) -> f32 {
    let h = 0.5 * x;
    let mut r = rsqrt_estimate_f32(x);
    // `h·r` first: `r²` alone would underflow for `x` near `f32::MAX`.
    r = r * (1.5 - h * r * r);
    r = r * (1.5 - h * r * r);
    let (x, r) = (f64::from(x), f64::from(r));
    (f64::from(y) * (r * (1.5 - 0.5 * x * r * r))) as f32
}

/// `y/√x` for a positive normal `f32` `x` in `f32` arithmetic only: the estimate and two
/// Newton steps of [`mul_rsqrt_f32`], a third step as the correction `r + r·(½ − ½·x·r·r)`,
/// then `y·r` rounded: `r` within `1.64·2⁻²⁴` relative of `1/√x` (every `x` in `[1, 4)`
/// checked; the method is invariant under scaling `x` by `4^k`), so the result is within
/// `2.25` ulps of the real `y/√x` (`MUL_RSQRT_FAST_ULPS` in the tests). Not faithful: `y/√(y²)` is `±1`
/// only within 2 ulps (the `f64` step of [`mul_rsqrt_f32`] is what makes it exact). Zero,
/// subnormal, negative, infinite and NaN `x` give unspecified values. About a third of the
/// instructions of [`mul_rsqrt_f32`] on SSE2 (no conversions to `f64`).
#[inline(always)]
pub(crate) fn mul_rsqrt_fast_f32(y: f32, x: f32) -> f32 {
    let mut r = rsqrt_estimate_f32(x);
    // `x·r·r` halved afterwards (exactly): `x/2` is subnormal in the lowest binade.
    r = r * (1.5 - 0.5 * (x * r * r));
    r = r * (1.5 - 0.5 * (x * r * r));
    r = r + r * (0.5 - 0.5 * (x * r * r));
    y * r
}

/// The bound of [`mul_rsqrt_fast_f32`] in ulps of the result: `r`'s relative error
/// `1.64·2⁻²⁴` is at most `1.64` ulps of a result in `[2^e, 2^(e+1))` (whose ulp is
/// `2^(e−23)`), plus half an ulp for the rounding of the product: `2.14`, stated as `2.25`.
#[cfg(test)]
pub(crate) const MUL_RSQRT_FAST_ULPS: f64 = 2.25;

/// `y/√x` for `f64`: `libm`'s correctly rounded square root, then a division (within 1 ulp).
#[inline(always)]
pub(crate) fn mul_rsqrt_f64(y: f64, x: f64) -> f64 {
    y / libm::sqrt(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`rsqrt_estimate_f32`] within [`RSQRT_ESTIMATE_REL_ERROR`] of `1/√x` (from `f64`'s
    /// correctly rounded root) for every `f32` in `[1, 4)` (the estimate's relative error
    /// repeats in every pair of binades: halving the exponent field is exact there) and the
    /// ends of the normal range; [`rsqrt_estimate_f64`] on `2²⁰` samples over every binade.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn rsqrt_estimates_within_their_bound() {
        let rel = |r: f64, x: f64| (r * libm::sqrt(x) - 1.0).abs();
        let mut worst = 0.0f64;
        let (lo, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        for b in lo..hi {
            let x = f32::from_bits(b);
            worst = worst.max(rel(f64::from(rsqrt_estimate_f32(x)), f64::from(x)));
        }
        for x in [f32::MIN_POSITIVE, f32::MAX, 1e-30, 1e30] {
            worst = worst.max(rel(f64::from(rsqrt_estimate_f32(x)), f64::from(x)));
        }
        let mut next = crate::math::xorshift(0x853c_49e6_748f_ea9b);
        for _ in 0..1 << 20 {
            // A random normal f64: exponent field in [1, 2046], random significand.
            let bits = next();
            let e = 1 + (bits >> 52) % 2046;
            let x = f64::from_bits((e << 52) | (bits & ((1 << 52) - 1)));
            worst = worst.max(rel(rsqrt_estimate_f64(x), x));
        }
        assert!(worst < 0.0345 && worst > 0.03, "{worst}");
        assert!(worst < RSQRT_ESTIMATE_REL_ERROR);
    }

    /// Against `1/√x` in `f64` from the correctly rounded square root (within `2⁻⁵²`): within
    /// half an ulp plus the method's margin over every normal binade, 4096 samples per binade.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn mul_rsqrt_is_faithful_over_every_binade() {
        let mut worst = 0.0f64;
        for e in 0..=254u32 {
            for k in 0..4096u32 {
                if e == 0 {
                    continue; // subnormal: outside the domain
                }
                let bits = (e << 23) | (k * 2047);
                let x = f32::from_bits(bits);
                let got = f64::from(mul_rsqrt_f32(1.0, x));
                let want = 1.0 / libm::sqrt(f64::from(x));
                let ulp = f64::from(f32::EPSILON) * libm::exp2(libm::floor(libm::log2(want)));
                worst = worst.max((got - want).abs() / ulp);
            }
        }
        assert!(worst <= 0.5 + 1.0 / 1024.0, "{worst}");
        // `y/√(y²)` is exactly 1 wherever `y²` is normal.
        for y in [1.0f32, 1.25, 3.0, 4.0 - 1.0 / 4_194_304.0, 1e-18, 1e18] {
            assert_eq!(mul_rsqrt_f32(y, y * y), 1.0, "{y}");
            assert_eq!(mul_rsqrt_f32(y * y, y * y), y, "{y}");
        }
    }

    /// The fast variant: `r = mul_rsqrt_fast_f32(1, x)` within `1.64·2⁻²⁴` relative of the real
    /// `1/√x` (from the correctly rounded `f64` root) for every `f32` in `[1, 4)` (both parities
    /// of the exponent), and the same relative error for samples of every other normal binade
    /// (the method is invariant under `x → 4^k·x`); `y/√x` within [`MUL_RSQRT_FAST_ULPS`] ulps
    /// for random `y` and `x` over the whole normal range.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn mul_rsqrt_fast_within_its_bound() {
        let rel =
            |x: f32| (f64::from(mul_rsqrt_fast_f32(1.0, x)) * libm::sqrt(f64::from(x)) - 1.0).abs();
        let limit = 1.64 / 16_777_216.0;
        let mut worst = 0.0f64;
        for b in 1.0f32.to_bits()..4.0f32.to_bits() {
            worst = worst.max(rel(f32::from_bits(b)));
        }
        assert!(worst <= limit, "{}", worst * 16_777_216.0);
        for e in 1..=254u32 {
            for k in 0..2048u32 {
                let x = f32::from_bits((e << 23) | (k * 4093));
                assert!(rel(x) <= limit, "{x:e}");
            }
        }
        let mut next = crate::math::xorshift(0x2545_f491_4f6c_dd1d);
        let mut worst = 0.0f64;
        for _ in 0..1_000_000 {
            let s = next();
            let y = f32::from_bits((s as u32) & 0x7fff_ffff);
            let x = f32::from_bits(((s >> 32) as u32) & 0x7fff_ffff);
            if !y.is_normal() || !x.is_normal() {
                continue;
            }
            let want = f64::from(y) / libm::sqrt(f64::from(x));
            let got = mul_rsqrt_fast_f32(y, x);
            if !got.is_normal() || want >= f64::from(f32::MAX) {
                continue; // over- or underflow of the quotient: outside the claim
            }
            let ulp = f64::from(f32::EPSILON) * libm::exp2(libm::floor(libm::log2(want)));
            worst = worst.max((f64::from(got) - want).abs() / ulp);
        }
        assert!(worst <= MUL_RSQRT_FAST_ULPS, "{worst}");
    }

    /// Every binade: `s·m` in the documented range, `s·(1/s) = 1`, both normal powers of two.
    #[test]
    fn scale_brings_every_binade_near_one() {
        let mut m = f32::from_bits(1);
        while m.is_finite() {
            let (s, inv) = pow2_scale_f32(m);
            assert!(s.is_normal() && inv.is_normal(), "{m:e}");
            assert_eq!(s * inv, 1.0);
            assert_eq!(s.to_bits() & 0x007f_ffff, 0);
            let u = f64::from(m) * f64::from(s);
            let lo = if m.is_normal() {
                1.0
            } else {
                1.0 / 8_388_608.0
            }; // 2⁻²³ (exact; Miri perturbs powi)
            assert!(u >= lo && u < 4.0, "{m:e}: {u}");
            if m.is_normal() && m < f32::from_bits(254 << 23) {
                assert!(u < 2.0, "{m:e}: {u}");
            }
            // Exact: the product scaled back is m.
            assert_eq!(m * s * inv, m);
            m *= 1.7;
        }
        let mut m = f64::from_bits(1);
        while m.is_finite() {
            let (s, inv) = pow2_scale_f64(m);
            assert!(s.is_normal() && inv.is_normal(), "{m:e}");
            assert_eq!(s * inv, 1.0);
            let u = m * s;
            let lo = if m.is_normal() { 1.0 } else { f64::EPSILON }; // 2⁻⁵²
            assert!(u >= lo && u < 4.0, "{m:e}: {u}");
            assert_eq!(m * s * inv, m);
            m *= 1.9;
        }
        for x in [0.0f32, f32::INFINITY, f32::NAN] {
            let (s, inv) = pow2_scale_f32(x);
            assert_eq!(s * inv, 1.0);
        }
    }
}
