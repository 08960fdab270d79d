//! The faithful `f32` power kernel behind [`Faithful`](crate::precision::Faithful) (private to
//! the math backend).
//!
//! `c^α = 2^(α·log2 c)` for an `f32` cosine `c ∈ (0, 1]` and `α ≥ 0`, evaluated in `f64` and
//! rounded once to `f32`: the `f64` value is within 2.5·10⁻⁹ relative of the exact `c^α`
//! (0.042 `f32` ulps, see the budget below), so the one final rounding gives a result within
//! `0.5 + 0.042` ulps: the correctly rounded result except where the exact value lies within
//! 0.042 ulps of a rounding boundary.
//!
//! Method: `c` split by bit operations in `f32` (`c·2^23`, exact and normal for every positive
//! `c ≤ 1`, so subnormals need no test; four lanes to an SSE2 register) into `c = 2^e·(1 + t)`
//! with `1 + t ∈ [√½, √2)`, `e` and `t` exact and widened exactly to `f64`; `log2(1 + t) =
//! s·L(s²)` with `s = t/(2 + t)` (one division), `|s| ≤ 3 − 2√2`, `L` of degree 4; `y = α·log2
//! c`; `y = n + f` with `n` the nearest integer (the `1.5·2^52` rounding trick) and `2^f = 1 +
//! f·Q(f)` on `f ∈ [−½, ½]`, `Q` of degree 5; `2^n` built from its exponent bits. Polynomials
//! evaluated by Estrin's scheme (short dependency chains).
//!
//! `L` and `Q` are minimax fits of the relative error by Lawson's algorithm in 50-digit
//! `mpmath`, rounded to `f64` (`python3 tools/fit.py log64s 4` and `python3 tools/fit.py exp64
//! 6`). Error budget, relative to `c^α` before the final rounding: `L`'s fit error
//! (4.2·10⁻¹² relative in `log2 c`) times `|y|·ln 2` (at most 104 for the `|y| ≤ 150` whose
//! result does not round to 0: 4.4·10⁻¹⁰), `Q`'s fit error (2.0·10⁻⁹), and the `f64`
//! roundings (about `(|y| + 10)·2⁻⁵³`): at most 2.5·10⁻⁹ relative, 0.042 `f32` ulps.
//!
//! No branches (value selects only), no tables, no FMA: the same bits on every target, and
//! slice loops vectorise with SSE2 (two `f64` lanes per register).

use super::fast::{one_minus_parts, one_minus_select, Kernel};
use super::Float;

/// `y = α·log2 c` is clamped to at least `−Y_MIN`: `2^−160` still rounds to `+0` in `f32`
/// (below half the smallest subnormal, `2^−150`), and `2^n` stays a normal `f64`.
const Y_MIN: f64 = 160.0;

/// `log2(1 + t) = s·L(s²)`, `s = t/(2 + t)`, `s² ≤ (3 − 2√2)²`: `L(z) = Σ L64[k]·z^k`.
/// Fit error 4.2·10⁻¹² relative after rounding to `f64` (`python3 tools/fit.py log64s 4`).
/// Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const L64: [f64; 5] = [
    2.8853900817900926,  // 0x40071547652bee01
    0.9617966733333161,  // 0x3feec709d12bc832
    0.577083586680733,   // 0x3fe27777ff7b44a5
    0.41167261065342475, // 0x3fda58d813da95ec
    0.3407322047192488,  // 0x3fd5ce8e72fda442
];

/// `2^f = 1 + f·Q(f)` for `f ∈ [−½, ½]`: `Q(f) = Σ Q64[k]·f^k`. Fit error 2.0·10⁻⁹ relative
/// after rounding to `f64` (`python3 tools/fit.py exp64 6`). Bit patterns beside.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const Q64: [f64; 6] = [
    0.6931472028810532,     // 0x3fe62e430af6041a
    0.24022647910278289,    // 0x3fcebfbdc3b0995a
    0.05550332409476806,    // 0x3fac6aee839cd5aa
    0.009618437606627905,   // 0x3f83b2d4d7ac33e6
    0.001339890023884633,   // 0x3f55f3e7f54cf11d
    0.00015353341036460267, // 0x3f241fb9f3e55e46
];

/// `e + log2(1 + t)` for integer-valued `e` and `t ∈ [√½ − 1, √2 − 1]` (Estrin in `z = s²`).
#[inline(always)]
fn log2_parts(e: f64, t: f64) -> f64 {
    let s = t / (2.0 + t);
    let z = s * s;
    let z2 = z * z;
    let l = (L64[0] + L64[1] * z) + z2 * ((L64[2] + L64[3] * z) + z2 * L64[4]);
    e + s * l
}

/// `2^y` for `y ≤ 0`, rounded once to `f32` (so subnormal results are rounded correctly from the
/// `f64` value, and anything below `2^−150` gives `+0`); at most 1.
#[inline(always)]
fn exp2_to_f32(y: f64) -> f32 {
    // No upper clamp: every caller's `y` is at most 0 where its result is used (see `pow01_f32`
    // and `pow_one_minus_f32`), and then so is `f` for `n = 0` (`p = 1 + f·q ≤ 1`, `q > 0`) or
    // `2^n ≤ ½`: the result is at most 1 without a select.
    let yc = if y > -Y_MIN { y } else { -Y_MIN }; // also catches −∞
    let z = yc + f64::ROUND_TO_INTEGER;
    let n = z - f64::ROUND_TO_INTEGER;
    let f = yc - n; // exact
    let f2 = f * f;
    let f4 = f2 * f2;
    let q = (Q64[0] + Q64[1] * f) + f2 * (Q64[2] + Q64[3] * f) + f4 * (Q64[4] + Q64[5] * f);
    let p = 1.0 + f * q;
    (p * f64::two_to(z)) as f32
}

/// `c^α` for the clamped cosine: `c` is clamped to `[0, 1]` first (NaN gives 0); `c = 0` gives
/// 0 for every `α` (including 0), `c = 1` gives 1, `α = 0` gives 1 for `c > 0`. `α` finite and
/// non-negative (an [`Exponent`](crate::Exponent)); every finite `α` up to `f32::MAX` gives a
/// finite result in `[0, 1]`.
#[inline(always)]
pub(crate) fn pow01_f32(c: f32, alpha: f32) -> f32 {
    let b = c.clamp01();
    // `log2 b ≤ 0` for `b ∈ (0, 1]` (`e ≤ −1`, or `e = 0` and `t ≤ 0`), so `y ≤ 0`.
    // The split in `f32` (four lanes to a register where `f64` has two): `b·2^23` is exact
    // and normal for every positive `b ≤ 1`, `e` and `t` are exact and widen exactly.
    // b = +0 needs no special input: its split gives finite garbage, masked below.
    let (e, t) = <f32 as Kernel>::decompose(b * <f32 as Kernel>::TO_NORMAL);
    let e = f64::from(e - <f32 as Kernel>::TO_NORMAL_EXPONENT);
    let r = exp2_to_f32(f64::from(alpha) * log2_parts(e, f64::from(t)));
    if b > 0.0 {
        r
    } else {
        0.0
    }
}

/// `(1 − x)^α` for `x = 1 − c` given directly, without rounding `1 − x`: `log2(1 − x)` from an
/// exact reduction (`t = −x` for `x ≤ 1 − √½`, `e = −1, t = 1 − 2x` up to `x = ½`, the exact
/// `1 − x` above, the fast kernels' `one_minus_parts`), all in `f64`. Same bound as [`pow01_f32`] against the exact `(1 − x)^α`.
/// `x ≤ 0` gives 1, `x ≥ 1` and NaN give 0, for every `α`.
#[inline(always)]
pub(crate) fn pow_one_minus_f32(x: f32, alpha: f32) -> f32 {
    // The fast kernels' reduction, in f32: every part is exact (`−x`; `1 − 2x` for
    // `2x ∈ [½, 1]`; `1 − x` for `x ∈ [½, 1]`, at least 2^−24, so normal), and widens exactly.
    // `log2(1 − x) ≤ 0` for `x ∈ [0, 1)`, so `y ≤ 0` wherever `one_minus_select` keeps `r`.
    let (e, t) = one_minus_parts(x);
    let r = exp2_to_f32(f64::from(alpha) * log2_parts(f64::from(e), f64::from(t)));
    one_minus_select(x, r)
}

/// The `f64` form of the faithful tier: `libm`'s `pow` (see
/// [`Faithful`](crate::precision::Faithful) for why), with the tier's special values.
#[inline(always)]
pub(crate) fn pow01_f64(c: f64, alpha: f64) -> f64 {
    if c > 0.0 {
        libm::pow(if c < 1.0 { c } else { 1.0 }, alpha)
    } else {
        0.0
    }
}

/// `(1 − x)^α` as `exp(α·ln_1p(−x))` (`libm`), `f64`.
#[inline(always)]
pub(crate) fn pow_one_minus_f64(x: f64, alpha: f64) -> f64 {
    if x <= 0.0 {
        1.0
    } else if x < 1.0 {
        let r = libm::exp(alpha * libm::log1p(-x));
        if r < 1.0 {
            r
        } else {
            1.0
        }
    } else {
        0.0 // x ≥ 1 or NaN
    }
}
