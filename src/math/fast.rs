//! Branch-free polynomial kernels behind the fast precision tiers (private to the math backend).
//!
//! Pure `core`, no `unsafe`, no FMA: every `a * b + c` is two roundings, so results are the
//! same on every target. Hot paths use value selects only (no branches, no table lookups), so
//! loops over slices auto-vectorise with SSE2 on the default x86-64 target.
//!
//! Method: `b^α = 2^(α·log2 b)`. `log2 b` splits `b = 2^e·(1 + t)` with `1 + t ∈ [√½, √2)` by
//! bit manipulation (every `b ∈ (0, 1]` is scaled by `2^23` first, exactly, so subnormals need no
//! test), then `log2(1 + t) = s·L(s²)` with `s = t/(2 + t)`, `|s| ≤ 3 − 2√2`; `2^y` splits
//! `y = n + f` with `n` the nearest integer (the `1.5·2^23` rounding trick) and `2^f = 1 + f·Q(f)`
//! on `f ∈ [−½, ½]`, and builds `2^n` from its exponent bits. `L` and `Q` are minimax fits of the
//! *relative* error (Lawson's iteratively re-weighted least squares in 50-digit `mpmath`, rounded
//! to the target type; the script is `tools/fit.py`, modes `log32s 3`, `exp32 4` and `exp32 5`, `log64 6`,
//! `exp64 10`). The division form of the logarithm measured both cheaper and more accurate in
//! `f32` than a degree-8 polynomial in `t` (Horner or Estrin).
//!
//! Flush rule: where `α·log2 b < −FLUSH_Y` the result is exactly `+0` (no subnormal is ever
//! produced, none is ever multiplied). `FLUSH_Y` is one exponent per type (32 for `f32`, that of
//! the smallest normal, 1022, for `f64`), and the result threshold `2^−FLUSH_Y` is derived from
//! it (`FLUSH_BELOW_F32`, `FLUSH_BELOW_F64`, behind `Fast::FLUSH_BELOW_F32` and
//! `Float::FAST_FLUSH_BELOW`; their doctests and the tests below tie the docs to it).

// The kernels are written once, generic over the type (`Kernel`): the argument reductions, the
// flush, the selects and the masks are the same lines for `f32` and `f64`. What differs is in
// the two `impl Kernel` blocks, which read side by side: the constants, the bit-level split and
// `2^n`, and the polynomials (the `f64` logarithm's leading coefficient on its own; a second,
// higher-degree `f32` `2^f` for the near-mirror form).

use super::Float;

/// What the kernels need of a float type beyond [`Float`]: constants, bit operations and
/// polynomials. `p` below is the significand width (24, 53).
pub(crate) trait Kernel: Float {
    /// `2^y` is flushed to `+0` for `y < −FLUSH_Y`.
    const FLUSH_Y: Self;
    /// `1.5·2^(p − 1)`: adding and subtracting it rounds a value of magnitude `< 2^(p − 2)` to
    /// an integer (round to nearest even).
    const ROUND_TO_INTEGER: Self;
    /// `2^(p − 1)`: every positive value up to 1 times this is normal, and the product exact.
    const TO_NORMAL: Self;
    /// `p − 1`, the exponent of [`Kernel::TO_NORMAL`].
    const TO_NORMAL_EXPONENT: Self;
    /// `1 − √½`, rounded up: below it `1 − x` lies in `[√½, 1]`, the logarithm's middle range.
    const ONE_MINUS_SQRT_HALF: Self;

    /// `(e, t)` with `x = 2^e·(1 + t)`, `1 + t ∈ [√½, √2)`, for a positive normal `x`, by
    /// integer operations on the bits (`t` exact by Sterbenz). `x = 0` gives finite values,
    /// which the callers mask.
    fn decompose(x: Self) -> (Self, Self);
    /// `2^n` for `n = z − ROUND_TO_INTEGER` (an integer in the exponent's normal range), from
    /// `z`'s low bits.
    fn two_to(z: Self) -> Self;
    /// `e + log2(1 + t)` for integer-valued `e` and `t ∈ [√½ − 1, √2 − 1]`, with
    /// `s = t/(2 + t)`, `s² ≤ (3 − 2√2)²`.
    fn log2_parts(e: Self, t: Self) -> Self;
    /// `2^f` for `f ∈ [−½, ½]`.
    fn exp2_frac(f: Self) -> Self;
    /// `2^f` for `f ∈ [−½, ½]` where accuracy at the peak matters more than speed (the
    /// near-mirror form).
    fn exp2_frac_hi(f: Self) -> Self;
}

/// `Σ c[k]·x^k` by Horner's rule (`N − 1` multiplications and additions, each rounded).
#[inline(always)]
fn horner<T: Float, const N: usize>(c: &[T; N], x: T) -> T {
    let mut acc = c[N - 1];
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        acc = acc * x + c[i];
    }
    acc
}

/// `log2 x` for `x ∈ [0, 1]`, normal or subnormal (`x = 0` gives a finite value, which the
/// callers mask).
#[inline(always)]
fn log2_unit<T: Kernel>(x: T) -> T {
    // `x·2^(p−1)` is normal and exact for every positive `x ≤ 1`, so one multiply replaces a
    // subnormal test; the exponent is corrected here.
    let (e, t) = T::decompose(x * T::TO_NORMAL);
    T::log2_parts(e - T::TO_NORMAL_EXPONENT, t)
}

/// `(e, t)` with `1 − x = 2^e·(1 + t)`, from `x` without forming a rounded `1 − x`: `t = −x`
/// for `x ≤ 1 − √½`; `e = −1, t = 1 − 2x` (exact: `2x ∈ [½, 1]`) up to `x = ½`; the exact
/// `1 − x` above (Sterbenz). Also the faithful kernel's reduction, in `f64`.
#[inline(always)]
pub(crate) fn one_minus_parts<T: Kernel>(x: T) -> (T, T) {
    let small = x <= T::ONE_MINUS_SQRT_HALF;
    let mid = x <= T::HALF;
    let b = T::ONE - x; // exact for x ∈ [½, 1]
    let bc = if b > T::ZERO { b } else { T::ONE };
    let (ec, tc) = T::decompose(bc);
    let e = if small {
        T::ZERO
    } else if mid {
        T::NEG_ONE
    } else {
        ec
    };
    let t = if small {
        -x
    } else if mid {
        T::ONE - T::TWO * x // exact: 2x ∈ [½, 1]
    } else {
        tc
    };
    (e, t)
}

/// The special values of `(1 − x)^α` over a result `r` computed for `x ∈ (0, 1)`: `x ≤ 0`
/// gives 1, `x ≥ 1` and NaN give 0, for every `α`. Also the faithful kernel's.
#[inline(always)]
pub(crate) fn one_minus_select<T: Float, R: Float>(x: T, r: R) -> R {
    let r = if x < T::ONE { r } else { R::ZERO }; // NaN < 1 is false: NaN gives 0
    if x > T::ZERO {
        r
    } else if x <= T::ZERO {
        R::ONE
    } else {
        R::ZERO
    }
}

/// `2^y` for `y ≤ 0` (not checked: the callers' `y = α·log2 b` is never positive, and `n = 0`
/// then has `f ≤ 0`, so the result is at most 1); `+0` for `y < −FLUSH_Y` and `y = −∞`.
/// `exp2_frac` is the polynomial `2^f` on `[−½, ½]`.
#[inline(always)]
fn exp2_core<T: Kernel>(y: T, exp2_frac: impl Fn(T) -> T) -> T {
    let flush = y < -T::FLUSH_Y;
    let yc = if flush { -T::FLUSH_Y } else { y };
    let z = yc + T::ROUND_TO_INTEGER;
    let n = z - T::ROUND_TO_INTEGER;
    let f = yc - n; // exact
    let r = exp2_frac(f) * T::two_to(z);
    if flush { T::ZERO } else { r }
}

/// `2^y` for `y ≤ 0` (positive `y` and NaN are treated as 0); `+0` for `y < −FLUSH_Y` (and for
/// `y = −∞`); at most 1.
#[inline(always)]
pub(crate) fn exp2_nonpos<T: Kernel>(y: T) -> T {
    exp2_core(if y < T::ZERO { y } else { T::ZERO }, T::exp2_frac)
}

/// `c^α` for the clamped cosine: `c` is clamped to `[0, 1]` first (NaN gives 0); `c = 0` gives 0
/// for every `α` (including 0), `c = 1` gives 1, `α = 0` gives 1 for `c > 0`.
#[inline(always)]
pub(crate) fn pow01<T: Kernel>(c: T, alpha: T) -> T {
    let b = c.clamp01();
    let r = exp2_core(alpha * log2_unit(b), T::exp2_frac);
    if b > T::ZERO { r } else { T::ZERO }
}

/// `(1 − x)^α` for `x = 1 − c` given directly (e.g. `|n − h|²/2`), without forming `1 − x`
/// where that would round ([`one_minus_parts`]), with [`Kernel::exp2_frac_hi`]. `x ≤ 0` gives 1,
/// `x ≥ 1` and NaN give 0, for every `α`.
#[inline(always)]
pub(crate) fn pow_one_minus<T: Kernel>(x: T, alpha: T) -> T {
    let (e, t) = one_minus_parts(x);
    let r = exp2_core(alpha * T::log2_parts(e, t), T::exp2_frac_hi);
    one_minus_select(x, r)
}

// ------------------------------------------------------------------------------------ f32 --

/// The one `f32` flush exponent: results below `2^−32 ≈ 2.3e−10` are `+0`.
const FLUSH_EXPONENT_F32: u32 = 32;
/// The `f32` flush threshold as a result, `2^−32`: the one definition behind
/// `Float::FAST_FLUSH_BELOW` and `Fast::FLUSH_BELOW_F32` (tests tie them to it and to the docs).
pub(crate) const FLUSH_BELOW_F32: f32 = 1.0 / (1u64 << FLUSH_EXPONENT_F32) as f32;
/// The bits of `√½` rounded to `f32`.
const SQRT_HALF_BITS32: u32 = 0x3f35_04f3;

/// `log2(1 + t) = s·L(s²)`, `s = t/(2 + t)`, `s² ≤ (3 − 2√2)²`: `L(z) = Σ L32[k]·z^k`;
/// approximation error 1.3e−8 relative (`python3 tools/fit.py log32s 3`). Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const L32: [f32; 4] = [
    2.885390043258667,   // 0x4038aa3b
    0.9617988467216492,  // 0x3f763873
    0.5767142176628113,  // 0x3f13a38b
    0.43173983693122864, // 0x3edd0d01
];
/// `2^f = 1 + f·Q(f)` for `f ∈ [−½, ½]`: `Q(f) = Σ Q32[k]·f^k`; approximation error 2.8e−6
/// relative (`python3 tools/fit.py exp32 4`; one degree less than [`Q32_HI`]: about 10 %
/// faster, within `Fast`'s bound). Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const Q32: [f32; 4] = [
    0.6931241750717163,   // 0x3f317096
    0.24024099111557007,  // 0x3e7601bc
    0.05590658262372017,  // 0x3d64fe4d
    0.009582838043570518, // 0x3c1d0156
];
/// `2^f = 1 + f·Q(f)` for `f ∈ [−½, ½]`, one degree more; approximation error 1.1e−7
/// relative (`python3 tools/fit.py exp32 5`). Used by the near-mirror form `(1 − x)^α`, which
/// is chosen for accuracy at the peak. Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const Q32_HI: [f32; 5] = [
    0.6931470036506653,    // 0x3f317215
    0.24022242426872253,   // 0x3e75fcde
    0.05550733953714371,   // 0x3d635baa
    0.009671534411609173,  // 0x3c1e755b
    0.0013264692388474941, // 0x3aaddcec
];

impl Kernel for f32 {
    const FLUSH_Y: Self = FLUSH_EXPONENT_F32 as f32;
    const ROUND_TO_INTEGER: Self = 12_582_912.0; // 1.5·2^23
    const TO_NORMAL: Self = 8_388_608.0; // 2^23
    const TO_NORMAL_EXPONENT: Self = 23.0;
    const ONE_MINUS_SQRT_HALF: Self = 0.292_893_23; // 0.292_893_22 rounded up

    #[inline(always)]
    fn decompose(x: f32) -> (f32, f32) {
        let ix = x.to_bits().wrapping_add(0x3F80_0000 - SQRT_HALF_BITS32);
        let e = ((ix >> 23) as i32 - 127) as f32; // SSE2 converts i32 → f32 directly
        let t = f32::from_bits((ix & 0x007F_FFFF) + SQRT_HALF_BITS32) - 1.0;
        (e, t)
    }

    #[inline(always)]
    fn two_to(z: f32) -> f32 {
        f32::from_bits(z.to_bits().wrapping_add(127) << 23)
    }

    /// `s·L(s²)`, Horner in `z = s²`.
    #[inline(always)]
    fn log2_parts(e: f32, t: f32) -> f32 {
        let s = t / (2.0 + t);
        let z = s * s;
        e + s * horner(&L32, z)
    }

    /// [`Q32`], Estrin.
    #[inline(always)]
    fn exp2_frac(f: f32) -> f32 {
        let f2 = f * f;
        let q = (Q32[0] + Q32[1] * f) + f2 * (Q32[2] + Q32[3] * f);
        1.0 + f * q
    }

    /// [`Q32_HI`], Estrin.
    #[inline(always)]
    fn exp2_frac_hi(f: f32) -> f32 {
        let f2 = f * f;
        let q = (Q32_HI[0] + Q32_HI[1] * f) + f2 * ((Q32_HI[2] + Q32_HI[3] * f) + f2 * Q32_HI[4]);
        1.0 + f * q
    }
}

// ------------------------------------------------------------------------------------ f64 --

/// The one `f64` flush exponent: 1022, that of the smallest normal (`f64::MIN_EXP` is −1021).
const FLUSH_EXPONENT_F64: u32 = (1 - f64::MIN_EXP) as u32;
/// The `f64` flush threshold as a result, `2^−1022` (the smallest normal `f64`).
pub(crate) const FLUSH_BELOW_F64: f64 = f64::MIN_POSITIVE;
/// The bits of `√½` rounded to `f64`.
const SQRT_HALF_BITS64: u64 = 0x3fe6_a09e_667f_3bcd;
/// `2^52`.
const TWO52: f64 = 4_503_599_627_370_496.0;

/// `log2(1 + t) = s·(A0 + z·R(z))`, `s = t/(2 + t)`, `z = s² ≤ (3 − 2√2)²`:
/// `R(z) = Σ R64[k]·z^k`; approximation error 1.9e−16 relative (`python3 tools/fit.py log64 6`,
/// which prints `A0` first). The leading coefficient is split off (`s·A0` rounded on its own),
/// which the `f64` accuracy needs. Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const A0: f64 = 2.8853900817779268; // 0x40071547652b82fe
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const R64: [f64; 6] = [
    0.9617966939248779,  // 0x3feec709dc39dd5e
    0.5770780170951987,  // 0x3fe2776c515542d3
    0.41219841982578803, // 0x3fda61757b275639
    0.3206153772281144,  // 0x3fd484f65bf2866c
    0.26147176593052374, // 0x3fd0bbf412dfef11
    0.24262844737042372, // 0x3fcf0e72ef448252
];
/// `2^f = 1 + f·Q(f)` for `f ∈ [−½, ½]`: `Q(f) = Σ Q64[k]·f^k`; approximation error 2.3e−16
/// relative (`python3 tools/fit.py exp64 10`; already at the `f64` rounding, so the
/// near-mirror form uses it too). Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const Q64: [f64; 10] = [
    0.6931471805599492,     // 0x3fe62e42fefa3a12
    0.24022650695909098,    // 0x3fcebfbdff82c430
    0.055504108664481175,   // 0x3fac6b08d703e11e
    0.009618129107983743,   // 0x3f83b2ab6fbd6e74
    0.0013333558225909461,  // 0x3f55d87fe9b9b377
    0.000154035299937721,   // 0x3f24309126bd2d88
    1.5252659361134735e-05, // 0x3eeffcb58a4e6e56
    1.3215653710088098e-06, // 0x3eb62c147e06bc87
    1.0208336301602484e-07, // 0x3e7b671d83a3c327
    7.038177680277152e-09,  // 0x3e3e3a8ee60d5e0d
];

impl Kernel for f64 {
    const FLUSH_Y: Self = FLUSH_EXPONENT_F64 as f64;
    const ROUND_TO_INTEGER: Self = 6_755_399_441_055_744.0; // 1.5·2^52
    const TO_NORMAL: Self = TWO52;
    const TO_NORMAL_EXPONENT: Self = 52.0;
    const ONE_MINUS_SQRT_HALF: Self = 0.292_893_218_813_452_5; // rounded up

    #[inline(always)]
    fn decompose(x: f64) -> (f64, f64) {
        let ix = x
            .to_bits()
            .wrapping_add(0x3FF0_0000_0000_0000 - SQRT_HALF_BITS64);
        // The `2^52` trick, not `as f64`: SSE2 has no `i64 → f64` conversion.
        let e = f64::from_bits((ix >> 52) | 0x4330_0000_0000_0000) - (TWO52 + 1023.0);
        let t = f64::from_bits((ix & 0x000F_FFFF_FFFF_FFFF) + SQRT_HALF_BITS64) - 1.0;
        (e, t)
    }

    #[inline(always)]
    fn two_to(z: f64) -> f64 {
        f64::from_bits(z.to_bits().wrapping_add(1023) << 52)
    }

    /// `s·A0 + s·(z·R(z))`, Horner in `z = s²`, the leading term rounded on its own.
    #[inline(always)]
    fn log2_parts(e: f64, t: f64) -> f64 {
        let s = t / (2.0 + t);
        let z = s * s;
        e + (s * A0 + s * (z * horner(&R64, z)))
    }

    /// [`Q64`], Horner.
    #[inline(always)]
    fn exp2_frac(f: f64) -> f64 {
        1.0 + f * horner(&Q64, f)
    }

    /// [`Q64`] too: it is already at the `f64` rounding.
    #[inline(always)]
    fn exp2_frac_hi(f: f64) -> f64 {
        Self::exp2_frac(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flush threshold is defined once: the result threshold is `2^−FLUSH_Y` exactly, and
    /// the kernels flush on the right side of it.
    #[test]
    fn flush_threshold_is_one_definition() {
        assert_eq!(FLUSH_BELOW_F32, libm::exp2f(-f32::FLUSH_Y));
        assert_eq!(FLUSH_BELOW_F64, libm::exp2(-f64::FLUSH_Y));
        assert_eq!(
            crate::precision::Fast::FLUSH_BELOW_F32,
            f64::from(FLUSH_BELOW_F32)
        );
        assert_eq!(crate::precision::Fast::FLUSH_BELOW_F64, FLUSH_BELOW_F64);
        // 2^(−32 + δ) is kept, 2^(−32 − δ) flushed (δ well above the polynomial's error).
        let keep = exp2_nonpos(-f32::FLUSH_Y + 0.01);
        assert!(keep > FLUSH_BELOW_F32, "{keep:e}");
        assert_eq!(exp2_nonpos(-f32::FLUSH_Y - 0.01), 0.0);
        assert!(exp2_nonpos(-f64::FLUSH_Y + 0.01) >= f64::MIN_POSITIVE);
        assert_eq!(exp2_nonpos(-f64::FLUSH_Y - 0.01), 0.0);
    }

    /// The constants the trait gives each type are what their docs say (powers of two from
    /// integer shifts, not `powi`, whose result Miri perturbs).
    #[test]
    fn kernel_constants() {
        let (two23, two52) = ((1u32 << 23) as f32, (1u64 << 52) as f64);
        assert_eq!(f32::ROUND_TO_INTEGER, 1.5 * two23);
        assert_eq!(f64::ROUND_TO_INTEGER, 1.5 * two52);
        assert_eq!(f32::TO_NORMAL, two23);
        assert_eq!(f64::TO_NORMAL, two52);
        assert_eq!(f32::TO_NORMAL_EXPONENT, (f32::MANTISSA_DIGITS - 1) as f32);
        assert_eq!(f64::TO_NORMAL_EXPONENT, f64::from(f64::MANTISSA_DIGITS - 1));
        assert_eq!(
            f32::from_bits(SQRT_HALF_BITS32),
            core::f32::consts::FRAC_1_SQRT_2
        );
        assert_eq!(
            f64::from_bits(SQRT_HALF_BITS64),
            core::f64::consts::FRAC_1_SQRT_2
        );
        // 1 − √½ rounded up: at or above the real value, the next value down below it.
        #[allow(clippy::excessive_precision)]
        let exact = 0.292_893_218_813_452_475_599_155_637_895_150_960_714_f64;
        let below32 = f32::from_bits(f32::ONE_MINUS_SQRT_HALF.to_bits() - 1);
        assert!(f64::from(below32) < exact && exact < f64::from(f32::ONE_MINUS_SQRT_HALF));
        let below64 = f64::from_bits(f64::ONE_MINUS_SQRT_HALF.to_bits() - 1);
        assert!(below64 < exact && exact <= f64::ONE_MINUS_SQRT_HALF);
    }
}
