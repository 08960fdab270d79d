//! The crate's one math backend.
//!
//! Every transcendental or root the crate evaluates goes through the sealed [`Float`] trait
//! implemented here, on top of [`libm`]. No other module calls `libm` or an inherent float
//! method such as `f32::sqrt`; swapping or adding a backend is a change to this file only.
//!
//! The fast precision tiers' kernels (branch-free `exp2`/`log2` polynomials) live in the private
//! submodule `fast`, reached only through the trait's `fast_*` methods; the faithful tier's kernel
//! lives in the private submodule `faithful`, reached through the `faithful_*` methods.
//!
//! No FMA contraction is used: `a * b + c` is written as two roundings, so a result is the same
//! on x86-64, Cortex-M and wasm.

mod faithful;
/// Whether the faithful tier's `f32` kernel is the `f32`-only one (see `faithful`).
pub(crate) const FAITHFUL_F32_ONLY: bool = faithful::F32_ONLY;
mod fast;
mod scale;

pub(crate) use fast::{FLUSH_BELOW_F32, FLUSH_BELOW_F64};

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// The floating-point types the crate is generic over: `f32` and `f64`. Sealed.
///
/// `f32` is what embedded, wasm and GPU-side users run; `f64` is the reference and what offline
/// renderers use. The methods are the crate's math backend (on [`libm`]); they are public so that
/// generic user code can call them, but the trait cannot be implemented outside the crate.
pub trait Float:
    sealed::Sealed
    + Copy
    + Debug
    + Display
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    /// `0`.
    const ZERO: Self;
    /// `1`.
    const ONE: Self;
    /// `−1`.
    const NEG_ONE: Self;
    /// `2`.
    const TWO: Self;
    /// `0.5`.
    const HALF: Self;
    /// Machine epsilon: the distance from 1 to the next larger value.
    const EPSILON: Self;
    /// The smallest positive normal value.
    const MIN_POSITIVE: Self;
    /// The largest finite value.
    const MAX: Self;
    /// Positive infinity.
    const INFINITY: Self;
    /// A quiet NaN.
    const NAN: Self;
    /// Number of significand bits, including the implicit one (24 for `f32`, 53 for `f64`).
    const MANTISSA_DIGITS: u32;
    /// Width of the type in bits (32 or 64).
    const BITS: u32;

    /// Converts from `f64`, rounding to nearest.
    fn from_f64(x: f64) -> Self;
    /// Converts to `f64` (exact).
    fn to_f64(self) -> f64;
    /// The raw bits, widened to `u64`.
    fn to_bits_u64(self) -> u64;

    /// Square root (correctly rounded, IEEE 754).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `self^y`, within 1 ulp (libm).
    fn powf(self, y: Self) -> Self;
    /// `e^self`.
    fn exp(self) -> Self;
    /// `2^self`.
    fn exp2(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// Base-2 logarithm.
    fn log2(self) -> Self;
    /// `ln(1 + self)`, accurate for small `self`.
    fn ln_1p(self) -> Self;
    /// `e^self - 1`, accurate for small `self`.
    fn exp_m1(self) -> Self;
    /// Sine (radians).
    fn sin(self) -> Self;
    /// Cosine (radians).
    fn cos(self) -> Self;
    /// Arccosine, in `[0, π]`; NaN outside `[−1, 1]`.
    fn acos(self) -> Self;

    /// `log2(e)`.
    const LOG2_E: Self;
    /// The fast kernels' flush threshold: [`Float::fast_pow01`], [`Float::fast_pow_one_minus`]
    /// and [`Float::fast_exp2_nonpos`] return `+0` where the exact result is below it (`2^−32`
    /// for `f32`, `2^−1022` for `f64`), so they never produce a subnormal.
    const FAST_FLUSH_BELOW: Self;

    /// `self^alpha` for a cosine `self` clamped to `[0, 1]` (NaN gives 0) and `alpha ≥ 0`, by
    /// the crate's branch-free `exp2`/`log2` polynomials (see
    /// [`Fast`](crate::precision::Fast) for the method and its bound). `0` gives 0 for every
    /// `alpha` including 0; `1` gives 1; results below [`Float::FAST_FLUSH_BELOW`] give `+0`.
    fn fast_pow01(self, alpha: Self) -> Self;
    /// `(1 − self)^alpha` for `self = 1 − c` given directly, without the cancellation of
    /// forming `1 − self`; `self ≤ 0` gives 1, `self ≥ 1` and NaN give 0. Same bound and flush
    /// rule as [`Float::fast_pow01`].
    fn fast_pow_one_minus(self, alpha: Self) -> Self;
    /// `2^self` for `self ≤ 0` by the fast polynomial (positive `self` is treated as 0); `+0`
    /// below [`Float::FAST_FLUSH_BELOW`]; at most 1.
    fn fast_exp2_nonpos(self) -> Self;

    /// `self^alpha` for a cosine `self` clamped to `[0, 1]` (NaN gives 0) and a finite
    /// `alpha ≥ 0`, faithfully rounded: for `f32` one of the crate's two branch-free kernels,
    /// evaluated in `f64` or in `f32` arithmetic only
    /// ([`Faithful::F32_ARITHMETIC`](crate::precision::Faithful::F32_ARITHMETIC)), rounded
    /// once (within [`Faithful::MAX_ULPS_F32`](crate::precision::Faithful::MAX_ULPS_F32)
    /// ulps); for `f64` `libm`'s `pow`. `0` gives 0 for every `alpha` including 0, `1` gives 1,
    /// the result is in `[0, 1]`. See [`Faithful`](crate::precision::Faithful).
    fn faithful_pow01(self, alpha: Self) -> Self;
    /// `(1 − self)^alpha` for `self = 1 − c` given directly, without rounding `1 − self`;
    /// `self ≤ 0` gives 1, `self ≥ 1` and NaN give 0. `f32`: within the same ulps bound as
    /// [`Float::faithful_pow01`] against the exact `(1 − self)^alpha`; `f64`: `libm`'s
    /// `exp(alpha·ln_1p(−self))`.
    fn faithful_pow_one_minus(self, alpha: Self) -> Self;

    /// `(s, 1/s)`: a power of two `s` that brings a positive finite `self` to `s·self ∈ [1, 2)`
    /// (`[2, 4)` in the largest binade, `[2^(1 − MANTISSA_DIGITS), 1)` for a subnormal `self`),
    /// with `s` and `1/s` both normal, so multiplying by either is exact unless the product is
    /// subnormal. A scaling by multiplication where a division by `self` would round: the
    /// crate's robust normalisations use it. For zero, infinite or NaN `self`, some pair of
    /// normal powers of two with `s·(1/s) = 1`. Bit operations only, no branch.
    fn pow2_scale(self) -> (Self, Self);

    /// `self/√x` for a positive normal `x`, by arithmetic that vectorises (the crate's own
    /// normalisations use the correctly rounded [`Float::sqrt`] and a division instead, which
    /// cost fewer instructions and round less): `f32` by a
    /// bit-trick estimate of `1/√x` and Newton steps (two in `f32`, one in `f64`), multiplied in
    /// `f64` and rounded once (within `0.5 + 2⁻¹⁰` ulps); `f64` as `self/sqrt(x)` (`libm`,
    /// within 1 ulp). Zero, subnormal, negative, infinite or NaN `x` give unspecified values.
    fn mul_rsqrt(self, x: Self) -> Self;

    /// [`Float::mul_rsqrt`] without `f64` arithmetic (what the fast tier's per-pixel directions
    /// used before every tier took [`Float::sqrt`] and a division): `f32` without the step
    /// in `f64` (a third Newton step in `f32`, within 2.25 ulps instead of `0.5 + 2⁻¹⁰`, and
    /// `y/√(y²)` within 2 ulps of `±1` instead of exactly; about a third of the instructions on
    /// SSE2); `f64` the same as [`Float::mul_rsqrt`]. Zero, subnormal, negative, infinite or
    /// NaN `x` give unspecified values.
    fn mul_rsqrt_fast(self, x: Self) -> Self;

    /// A rough `1/√self` for a positive normal `self`: the bit-trick estimate the root
    /// normalisations start from (one integer shift and subtraction), within 3.5 % relative
    /// (measured below 3.45 % by the crate's tests: every `f32` in `[1, 4)`, over which the
    /// error repeats in every pair of binades, and samples of `f64`). For tests that only need
    /// a bound; zero, subnormal, negative, infinite or NaN `self` give unspecified values.
    fn rsqrt_estimate(self) -> Self;

    /// Whether the value is neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// Whether the value is NaN.
    fn is_nan(self) -> bool;

    /// The larger of the two; if one is NaN, the other.
    #[inline]
    #[must_use]
    fn max(self, other: Self) -> Self {
        if self >= other || other.is_nan() {
            self
        } else {
            other
        }
    }

    /// The smaller of the two; if one is NaN, the other.
    #[inline]
    #[must_use]
    fn min(self, other: Self) -> Self {
        if self <= other || other.is_nan() {
            self
        } else {
            other
        }
    }

    /// Clamps to `[0, 1]`; NaN gives 0, `+∞` gives 1, `−∞` gives 0.
    ///
    /// This is the crate's cosine clamp: every shading term passes its cosine through it, so a
    /// term is always finite, non-negative and at most its `R·L` bound.
    #[inline]
    #[must_use]
    fn clamp01(self) -> Self {
        // Written as selects so that it vectorises; `NaN > 0` is false, so NaN gives 0.
        let lo = if self > Self::ZERO { self } else { Self::ZERO };
        if lo < Self::ONE { lo } else { Self::ONE }
    }
}

/// `Float` for one type, from its `libm` functions and the crate's kernels, each argument named
/// (in this order), so that a swapped pair cannot compile silently.
macro_rules! impl_float {
    (
        type: $t:ty,
        sqrt: $sqrt:path,
        abs: $fabs:path,
        pow: $pow:path,
        exp: $exp:path,
        exp2: $exp2:path,
        ln: $ln:path,
        log2: $log2:path,
        ln_1p: $ln1p:path,
        exp_m1: $expm1:path,
        sin: $sin:path,
        cos: $cos:path,
        acos: $acos:path,
        log2_e: $log2e:expr,
        fast_flush_below: $flush:expr,
        fast_pow01: $fpow:path,
        fast_pow_one_minus: $fpom:path,
        fast_exp2_nonpos: $fexp2:path,
        faithful_pow01: $faithpow:path,
        faithful_pow_one_minus: $faithpom:path,
        pow2_scale: $p2s:path,
        mul_rsqrt: $mulrsqrt:path,
        mul_rsqrt_fast: $mulrsqrtfast:path,
        rsqrt_estimate: $rsqrtest:path $(,)?
    ) => {
        impl Float for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const NEG_ONE: Self = -1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const EPSILON: Self = <$t>::EPSILON;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const MAX: Self = <$t>::MAX;
            const INFINITY: Self = <$t>::INFINITY;
            const NAN: Self = <$t>::NAN;
            const MANTISSA_DIGITS: u32 = <$t>::MANTISSA_DIGITS;
            const BITS: u32 = (core::mem::size_of::<$t>() * 8) as u32;
            const LOG2_E: Self = $log2e;
            const FAST_FLUSH_BELOW: Self = $flush;

            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn to_bits_u64(self) -> u64 {
                u64::from(self.to_bits())
            }
            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline]
            fn abs(self) -> Self {
                $fabs(self)
            }
            #[inline]
            fn powf(self, y: Self) -> Self {
                $pow(self, y)
            }
            #[inline]
            fn exp(self) -> Self {
                $exp(self)
            }
            #[inline]
            fn exp2(self) -> Self {
                $exp2(self)
            }
            #[inline]
            fn ln(self) -> Self {
                $ln(self)
            }
            #[inline]
            fn log2(self) -> Self {
                $log2(self)
            }
            #[inline]
            fn ln_1p(self) -> Self {
                $ln1p(self)
            }
            #[inline]
            fn exp_m1(self) -> Self {
                $expm1(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline]
            fn acos(self) -> Self {
                $acos(self)
            }
            #[inline]
            fn fast_pow01(self, alpha: Self) -> Self {
                $fpow(self, alpha)
            }
            #[inline]
            fn fast_pow_one_minus(self, alpha: Self) -> Self {
                $fpom(self, alpha)
            }
            #[inline]
            fn fast_exp2_nonpos(self) -> Self {
                $fexp2(self)
            }
            #[inline]
            fn faithful_pow01(self, alpha: Self) -> Self {
                $faithpow(self, alpha)
            }
            #[inline]
            fn faithful_pow_one_minus(self, alpha: Self) -> Self {
                $faithpom(self, alpha)
            }
            #[inline]
            fn pow2_scale(self) -> (Self, Self) {
                $p2s(self)
            }
            #[inline]
            fn mul_rsqrt(self, x: Self) -> Self {
                $mulrsqrt(self, x)
            }
            #[inline]
            fn mul_rsqrt_fast(self, x: Self) -> Self {
                $mulrsqrtfast(self, x)
            }
            #[inline]
            fn rsqrt_estimate(self) -> Self {
                $rsqrtest(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
        }
    };
}

impl_float! {
    type: f32,
    sqrt: libm::sqrtf,
    abs: libm::fabsf,
    pow: libm::powf,
    exp: libm::expf,
    exp2: libm::exp2f,
    ln: libm::logf,
    log2: libm::log2f,
    ln_1p: libm::log1pf,
    exp_m1: libm::expm1f,
    sin: libm::sinf,
    cos: libm::cosf,
    acos: libm::acosf,
    log2_e: core::f32::consts::LOG2_E,
    fast_flush_below: fast::FLUSH_BELOW_F32,
    fast_pow01: fast::pow01::<f32>,
    fast_pow_one_minus: fast::pow_one_minus::<f32>,
    fast_exp2_nonpos: fast::exp2_nonpos::<f32>,
    faithful_pow01: faithful::pow01_f32,
    faithful_pow_one_minus: faithful::pow_one_minus_f32,
    pow2_scale: scale::pow2_scale_f32,
    mul_rsqrt: scale::mul_rsqrt_f32,
    mul_rsqrt_fast: scale::mul_rsqrt_fast_f32,
    rsqrt_estimate: scale::rsqrt_estimate_f32,
}

impl_float! {
    type: f64,
    sqrt: libm::sqrt,
    abs: libm::fabs,
    pow: libm::pow,
    exp: libm::exp,
    exp2: libm::exp2,
    ln: libm::log,
    log2: libm::log2,
    ln_1p: libm::log1p,
    exp_m1: libm::expm1,
    sin: libm::sin,
    cos: libm::cos,
    acos: libm::acos,
    log2_e: core::f64::consts::LOG2_E,
    fast_flush_below: fast::FLUSH_BELOW_F64,
    fast_pow01: fast::pow01::<f64>,
    fast_pow_one_minus: fast::pow_one_minus::<f64>,
    fast_exp2_nonpos: fast::exp2_nonpos::<f64>,
    faithful_pow01: faithful::pow01_f64,
    faithful_pow_one_minus: faithful::pow_one_minus_f64,
    pow2_scale: scale::pow2_scale_f64,
    mul_rsqrt: scale::mul_rsqrt_f64,
    mul_rsqrt_fast: scale::mul_rsqrt_f64,
    rsqrt_estimate: scale::rsqrt_estimate_f64,
}

/// The unit tests' sweeps draw from this xorshift64 generator: each call steps the state
/// from `seed` and returns it.
#[cfg(test)]
pub(crate) fn xorshift(seed: u64) -> impl FnMut() -> u64 {
    let mut s = seed;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    }
}

/// The spacing of `f32` values at the magnitude of `x` (`ε·2^⌊log2 |x|⌋`, not below the
/// smallest subnormal, `2⁻¹⁴⁹`): the unit the unit tests measure `f32` results against an
/// `f64` reference in.
#[cfg(test)]
pub(crate) fn f32_ulp_at(x: f64) -> f64 {
    (f64::from(f32::EPSILON) * libm::exp2(libm::floor(libm::log2(x.abs())))).max(libm::exp2(-149.0))
}

#[cfg(test)]
mod tests {
    use super::Float;

    #[test]
    fn clamp01_policy() {
        assert_eq!(f32::NAN.clamp01(), 0.0);
        assert_eq!(f32::INFINITY.clamp01(), 1.0);
        assert_eq!(f32::NEG_INFINITY.clamp01(), 0.0);
        assert_eq!((-0.0f32).clamp01().to_bits(), 0.0f32.to_bits());
        assert_eq!(0.25f64.clamp01(), 0.25);
        assert_eq!(1.5f64.clamp01(), 1.0);
    }

    #[test]
    fn max_min_ignore_nan() {
        assert_eq!(Float::max(f32::NAN, 2.0), 2.0);
        assert_eq!(Float::max(2.0f32, f32::NAN), 2.0);
        assert_eq!(Float::min(f64::NAN, -1.0), -1.0);
        assert_eq!(Float::min(3.0f64, 1.0), 1.0);
    }
}
