//! Converting a Phong exponent to the Blinn-Phong exponent that gives about the same highlight,
//! and back.

use crate::math::Float;
use crate::Exponent;

/// The Blinn-Phong exponent `β = 4α` whose lobe `max(0, n·h)^β` matches the Phong lobe
/// `max(0, v·r)^α` near normal incidence; saturates at `T::MAX` (so `α > MAX/4` gives `MAX`).
///
/// Why 4: at normal incidence (`l = n`) the angle `θ_h` between `n` and `h` is exactly half the
/// angle `ψ` between `v` and `r`, and `ln cos x = −x²/2 − x⁴/12 − …`, so
/// `ln cos^β(ψ/2) = −βψ²/8 − …` equals `ln cos^α ψ = −αψ²/2 − …` to second order exactly when
/// `β = 4α`: the two lobes have the same curvature at the peak. Other matchings give slightly
/// different exponents: equal half-width at half-maximum needs `β ≈ 4α + 1` (4.82 at `α = 1`,
/// 40.9 at 10, 401 at 100), equal lobe integral at normal incidence needs `β ≈ 4α + 2`.
///
/// Measured (`cargo test --test conversion -- --nocapture`, table in the README): at normal
/// incidence the lobes' half-widths agree within 2.5 % for `α ≥ 10` and their integrals within
/// `1/(2α)` (5 % at `α = 10`, 0.05 % at 1000). Off normal incidence the match holds *in* the
/// plane of incidence (there `θ_h` is still exactly `ψ/2`) but not across it: moving `v` by `δ`
/// perpendicular to the plane moves `h` by about `δ/(2 cos θ)`, so the Blinn-Phong lobe is
/// narrower across the plane by a factor `≈ cos θ` (0.87 at 30°, 0.5 at 60°, 0.17 at 80°) and
/// its integral shrinks by about the same factor. The conversion is a normal-incidence rule;
/// at oblique light Blinn-Phong's highlight is a different, elongated shape that no exponent
/// reproduces.
///
/// ```
/// use phong::{phong_to_blinn_phong, blinn_phong_to_phong, Exponent};
/// let a = Exponent::new(25.0f32).unwrap();
/// assert_eq!(phong_to_blinn_phong(a).get(), 100.0);
/// assert_eq!(blinn_phong_to_phong(phong_to_blinn_phong(a)), a);
/// assert_eq!(phong_to_blinn_phong(Exponent::new(f32::MAX).unwrap()).get(), f32::MAX);
/// ```
#[inline]
#[must_use]
pub fn phong_to_blinn_phong<T: Float>(alpha: Exponent<T>) -> Exponent<T> {
    let beta = (T::from_f64(4.0) * alpha.get()).min(T::MAX);
    // Finite and ≥ 0 since alpha is, and the product is capped at MAX.
    Exponent::new(beta).unwrap_or(alpha)
}

/// The Phong exponent `α = β/4` matching a Blinn-Phong exponent `β` near normal incidence: the
/// inverse of [`phong_to_blinn_phong`] (exact, a power-of-two division, except that `β` below
/// `4·MIN_POSITIVE` loses bits to subnormal rounding). See [`phong_to_blinn_phong`] for the
/// measured error against incidence angle.
///
/// ```
/// use phong::{blinn_phong_to_phong, Exponent};
/// assert_eq!(blinn_phong_to_phong(Exponent::new(400.0f64).unwrap()).get(), 100.0);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_to_phong<T: Float>(beta: Exponent<T>) -> Exponent<T> {
    Exponent::new(beta.get() / T::from_f64(4.0)).unwrap_or(beta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_saturation() {
        fn each<T: Float>() {
            for a in crate::edge::exponents::<T>() {
                let a = Exponent::new(a).unwrap();
                let b = phong_to_blinn_phong(a);
                assert!(b.get().is_finite() && b.get() >= a.get());
                if a.get() <= T::MAX / T::from_f64(4.0) {
                    assert_eq!(b.get(), T::from_f64(4.0) * a.get());
                    assert_eq!(blinn_phong_to_phong(b), a);
                } else {
                    assert_eq!(b.get(), T::MAX);
                }
            }
        }
        each::<f32>();
        each::<f64>();
    }
}
