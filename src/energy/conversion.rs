//! Converting a Phong exponent to the Blinn-Phong exponent that gives about the same highlight,
//! and back.

use crate::Exponent;
use crate::math::Float;

/// The Blinn-Phong exponent `β = 4α` whose lobe `max(0, n·h)^β` matches the Phong lobe
/// `max(0, v·r)^α` near normal incidence; saturates at `T::MAX` (so `α > MAX/4` gives `MAX`).
///
/// Why 4: at normal incidence (`l = n`) the angle `θ_h` between `n` and `h` is exactly half the
/// angle `ψ` between `v` and `r`, and `ln cos x = −x²/2 − x⁴/12 − …`, so
/// `ln cos^β(ψ/2) = −βψ²/8 − …` equals `ln cos^α ψ = −αψ²/2 − …` to second order exactly when
/// `β = 4α`: the two lobes have the same curvature at the peak. Other matchings give slightly
/// larger exponents (solved numerically): equal half-width at half-maximum needs
/// `β ≈ 4α + ln 2` (4.82 at `α = 1`, 40.71 at 10, 400.69 at 100), equal lobe integral
/// `∫ lobe·(n·v) dω` at normal incidence needs `β ≈ 4α + 2` (4.81 at 1, 41.81 at 10, 401.98 at
/// 100). The difference is below 1 % of `β` for `α ≥ 50`, so this function keeps the simple,
/// exactly invertible `4α`.
///
/// Measured error against incidence angle (`cargo test --release --test it conversion:: --
/// --nocapture`; table in the README), ratios Blinn-Phong at `4α` / Phong at `α`:
///
/// | α | ratio | 0° | 30° | 60° | 80° |
/// |---:|---|---:|---:|---:|---:|
/// | 10 | half-width in the plane of incidence | 1.009 | 1.009 | 1.009 | 1.009 |
/// | 10 | half-width across the plane | 1.009 | 0.873 | 0.507 | 0.177 |
/// | 10 | lobe integral | 1.039 | 0.915 | 0.594 | 0.339 |
/// | 1000 | half-width in the plane | 1.000 | 1.000 | 1.000 | 1.000 |
/// | 1000 | half-width across the plane | 1.000 | 0.866 | 0.500 | 0.174 |
/// | 1000 | lobe integral | 1.000 | 0.867 | 0.501 | 0.177 |
///
/// At normal incidence the lobes agree: half-widths within 9.2 % at `α = 1`, 0.9 % at 10,
/// 0.09 % at 100; integrals within `≈ 1/(2α)`. Off normal incidence the match still holds *in*
/// the plane of incidence (there the angle of `h` from `n` is exactly half the angle of `v`
/// from `r`, at every incidence) but not across it: moving `v` by `δ` perpendicular to the
/// plane moves `h` by about `δ/(2 cos θ)`, so the Blinn-Phong lobe is narrower across the plane
/// by a factor that tends to `cos θ` (0.87 at 30°, 0.5 at 60°, 0.17 at 80°), and its integral
/// shrinks by the same factor. The conversion is a normal-incidence rule; at oblique light
/// Blinn-Phong's highlight is an elongated shape that no single exponent reproduces.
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
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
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
