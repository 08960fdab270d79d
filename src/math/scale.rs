//! Exact power-of-two scaling (private to the math backend): the scale that brings a magnitude
//! near 1 by a multiplication, in place of a division by it.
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

#[cfg(test)]
mod tests {
    use super::*;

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
            let lo = if m.is_normal() { 1.0 } else { 2f64.powi(-23) };
            assert!(u >= lo && u < 4.0, "{m:e}: {u}");
            if m.is_normal() && m < 2f32.powi(127) {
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
            let lo = if m.is_normal() { 1.0 } else { 2f64.powi(-52) };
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
