//! Precision tiers for the specular power `c^α`, chosen by type.
//!
//! A tier is a zero-sized marker implementing [`Pow`]; the specular terms take it as a type
//! parameter (`Phong<Exact>`, `BlinnPhong<Exact>`), so the choice costs nothing at run time and
//! only the chosen tier's code is linked.

use crate::math::Float;
use crate::Exponent;
use core::fmt::Debug;

/// A way of evaluating the specular power `c^α` for a clamped cosine `c ∈ [0, 1]` and a
/// validated exponent `α ≥ 0`.
///
/// Every implementation returns a value in `[0, 1]` for `c ∈ [0, 1]`, returns exactly 0 for
/// `c = 0` whatever `α` (including `α = 0`: no `pow(0, 0) = 1` artefact), and returns 0 for a
/// NaN `c`. Callers clamp the cosine first (see [`Float::clamp01`]).
pub trait Pow: Copy + Default + Debug + PartialEq + Send + Sync + 'static {
    /// The method's name, as printed in tables.
    const NAME: &'static str;

    /// `c^α` for `c ∈ [0, 1]`.
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T;
}

/// The exact tier: `libm`'s `pow`, within 1 ulp of the correctly rounded `c^α` (measured in the
/// crate's reference tests against an `f64` evaluation for `f32`).
///
/// `c = 0` or NaN gives 0; `α = 0` gives 1 for `c > 0`. Results below the smallest subnormal
/// round to 0; results in the subnormal range are returned as such (this tier does not flush).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Exact;

impl Pow for Exact {
    const NAME: &'static str = "exact (libm pow)";

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        if c > T::ZERO {
            c.powf(alpha.get())
        } else {
            T::ZERO
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_edge_values() {
        let a = |x: f32| Exponent::new(x).unwrap();
        assert_eq!(Exact::pow(0.0f32, a(0.0)), 0.0);
        assert_eq!(Exact::pow(0.0f32, a(10.0)), 0.0);
        assert_eq!(Exact::pow(f32::NAN, a(1.0)), 0.0);
        assert_eq!(Exact::pow(1e-30f32, a(0.0)), 1.0);
        assert_eq!(Exact::pow(1.0f32, a(f32::MAX)), 1.0);
        assert_eq!(Exact::pow(0.5f32, a(2.0)), 0.25);
        assert_eq!(Exact::pow(0.5f32, a(10000.0)), 0.0);
    }
}
