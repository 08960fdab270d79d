//! Errors in ulps at the real value: the measure of
//! [`Faithful::MAX_ULPS_F32`](phong::precision::Faithful::MAX_ULPS_F32), shared by its test
//! (`tests/it/faithful.rs`), its exhaustive sweep (`examples/faithful_sweep.rs`) and the speed
//! against accuracy table (`pictures/src/bin/tradeoff.rs`).

/// The spacing of `f32` at the real value `v ≥ 0`: `2^(k − 23)` for `v ∈ [2^k, 2^(k+1))`,
/// `2⁻¹⁴⁹` below `2⁻¹²⁶` (the smallest normal `f32`).
///
/// ```
/// use phong_support::ulps::f32_ulp_at;
/// assert_eq!(f32_ulp_at(1.0), f64::from(f32::EPSILON));
/// assert_eq!(f32_ulp_at(0.75), f64::from(f32::EPSILON) / 2.0);
/// assert_eq!(f32_ulp_at(1e-40), f64::from(f32::from_bits(1)));
/// ```
#[must_use]
pub fn f32_ulp_at(v: f64) -> f64 {
    let k = if v < f64::from(f32::MIN_POSITIVE) {
        -126
    } else {
        ((v.to_bits() >> 52) & 0x7ff) as i32 - 1023
    };
    // 2^(k − 23), a normal f64 for every k the f32 range gives (−126 ≤ k ≤ 127).
    f64::from_bits(((k - 23 + 1023) as u64) << 52)
}
