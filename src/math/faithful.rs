//! The faithful `f32` power kernels behind [`Faithful`](crate::precision::Faithful) (private to
//! the math backend): one evaluated in `f64`, one in `f32` arithmetic only, the same bound and
//! special values; [`F32_ONLY`] says which one a build uses (`f32`-only on targets whose `f64`
//! is software, and everywhere with the `phong_faithful_f32` cfg).
//!
//! **In `f64`** ([`pow01_f32_f64`], x86-64, AArch64, wasm32): `c^α = 2^(α·log2 c)` for an `f32`
//! cosine `c ∈ (0, 1]` and `α ≥ 0`, evaluated in `f64` and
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
//! No branches (value selects only), no tables, no FMA: the same bits on every target that
//! uses it, and slice loops vectorise with SSE2 (two `f64` lanes per register).
//!
//! **In `f32` only** ([`pow01_f32_ff`], the Cortex-M4F and other single-precision FPUs): the same
//! `c^α = e^(α·ln c)`, with every quantity that needs more than 24 bits carried as an
//! unevaluated sum `hi + lo` of two `f32` and formed by error-free transformations (Veltkamp's
//! split, Dekker's product, Knuth's and Dekker's two-sums; no FMA, so the bits are the same on
//! every target), and one final rounding:
//! - `ln c`: `c·2^23 = 2^e·m` by bit operations, `m ∈ [0.709, 1.418)` with `m = 1` in the middle
//!   of one of 128 intervals picked by `m`'s top bits; per interval a 12-bit `r ≈ 1/m` (`r = 1`
//!   on the one holding 1) and `−ln r` as a pair (`LOG_TABLE`, `python3
//!   tools/faithful_tables.py`). `u = r·m − 1 = (r·mh − 1) + r·ml` with `m`'s 12-bit halves: both
//!   parts exact, their sum a pair by two-sum, `|u| ≤ 0.0042`. `ln(1 + u) = u − u²/2 +
//!   u³(⅓ − u/4 + u²/5)`, `u²` exact by Dekker's square, the leading two terms by fast two-sum,
//!   the rest (below `2⁻²⁵`) in plain `f32`. Then `+ e·ln 2 − ln r` by two fast two-sums
//!   (`ln 2`'s high part has 16 bits, so `e·LN2_HI` is exact). Measured within 2⁻³⁸ relative for
//!   every `c ∈ [½, 1)` (the unit tests, against `f64`'s `ln`).
//! - `y = (α/ln 2)·ln c`: `α/ln 2` as a pair by one Dekker product (the same for every `c`, so
//!   hoisted out of slice loops), then a second Dekker product and the cross terms.
//! - `2^y`: `k = round(64·y)`, `f = y − k/64` (`|f| ≤ 2⁻⁷`, the subtraction exact), `2^(j/64)`
//!   as a pair from a 64-entry table (`EXP_TABLE`), `2^f − 1` by its Taylor cubic;
//!   `2^y·2^64 = h1 + l1` (exact scalings by `2^(n + 64)`, normal for every `n ≥ −160`) rounded
//!   once: directly where the result is normal, on the grid of `2^−149·2^64` (added to an
//!   anchor `2^−62` by fast two-sum, then removed) where it is subnormal, so a subnormal result
//!   is rounded once too.
//!
//! Budget, relative to `c^α` before the final rounding (for `|y| ≤ 150`, beyond which the
//! result rounds to 0): `ln c`'s 2⁻³⁸ times `|y|·ln 2` (3.8·10⁻¹⁰), the rounding of `f`
//! (1.6·10⁻¹⁰), the cubic's truncation and coefficients (0.5·10⁻¹⁰), the roundings of `2^f − 1`
//! and of the low part `l` (1.6·10⁻⁹): at most 2.2·10⁻⁹, 0.037 `f32` ulps, so within 0.537
//! ulps. Branch-free (value selects only); the table loads are gathers, so on x86 with SSE2
//! slice loops vectorise less well than the `f64` kernel, which is why that one stays there
//! (measured in `doc/embedded-wasm.md`, "The default tier's two kernels").

use super::Float;
use super::fast::{Kernel, one_minus_parts, one_minus_select};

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
fn pow01_f32_f64(c: f32, alpha: f32) -> f32 {
    let b = c.clamp01();
    // `log2 b ≤ 0` for `b ∈ (0, 1]` (`e ≤ −1`, or `e = 0` and `t ≤ 0`), so `y ≤ 0`.
    // The split in `f32` (four lanes to a register where `f64` has two): `b·2^23` is exact
    // and normal for every positive `b ≤ 1`, `e` and `t` are exact and widen exactly.
    // b = +0 needs no special input: its split gives finite garbage, masked below.
    let (e, t) = <f32 as Kernel>::decompose(b * <f32 as Kernel>::TO_NORMAL);
    let e = f64::from(e - <f32 as Kernel>::TO_NORMAL_EXPONENT);
    let r = exp2_to_f32(f64::from(alpha) * log2_parts(e, f64::from(t)));
    if b > 0.0 { r } else { 0.0 }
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

/// Whether the `f32` power is evaluated in `f32` arithmetic only ([`pow01_f32_ff`]): on targets
/// whose `f64` is software (32-bit Arm, RISC-V without `D`) and with the `phong_faithful_f32` cfg;
/// elsewhere in `f64` ([`pow01_f32_f64`]).
pub(crate) const F32_ONLY: bool = cfg!(any(
    phong_faithful_f32,
    target_arch = "arm",
    all(target_arch = "riscv32", not(target_feature = "d"))
));

/// `c^α` for the clamped cosine, by the kernel [`F32_ONLY`] selects (the same special values
/// and bound either way; the bits may differ between the two).
#[inline(always)]
pub(crate) fn pow01_f32(c: f32, alpha: f32) -> f32 {
    if F32_ONLY {
        pow01_f32_ff(c, alpha)
    } else {
        pow01_f32_f64(c, alpha)
    }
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
        if r < 1.0 { r } else { 1.0 }
    } else {
        0.0 // x ≥ 1 or NaN
    }
}

// ------------------------------------------------------------------ f32-only evaluation --

/// The reduced significand's offset: `m ∈ [from_bits(O_BITS), 2·that) ≈ [0.709, 1.418)`, chosen
/// so that `m = 1` lies in the middle (in bit terms) of the logarithm table's interval 74.
const O_BITS: u32 = 0x3F35_8000;
/// `1.5·2^23`: adding and subtracting it rounds an `f32` of magnitude below `2^22` to an integer.
const MAGIC32: f32 = 12_582_912.0;
/// `2^−62 = 2^(−126 + 64)`: the smallest normal `f32` scaled by `2^64`, the anchor that rounds
/// subnormal results once, on their own grid.
const ANCHOR: f32 = 2.168_404_3e-19;
/// `2^−64`.
const TWO_M64: f32 = 5.421_011e-20;
/// `α` is clamped to at most `2^40` before the products: above it every `c < 1` gives `y < −160`
/// (`|log2 c| ≥ 2^−24` for `c ≤ 1 − 2^−24`), so the result (0) is the same, and nothing
/// overflows; `c = 1` gives `ln c = 0` exactly, so 1.
const ALPHA_MAX: f32 = 1_099_511_627_776.0;

/// Veltkamp's split: `a = h + l` exactly, `h` with 12 significant bits, `l` with at most 12, so
/// the product of two halves is exact in `f32`.
#[inline(always)]
fn split(a: f32) -> (f32, f32) {
    let t = 4097.0 * a;
    let h = t - (t - a);
    (h, a - h)
}

/// Dekker's product of two split values: `(p, e)` with `p = fl(a·b)` and `p + e = a·b` exactly
/// (no overflow or underflow on the way).
#[inline(always)]
fn two_prod(a: f32, b: f32, (ah, al): (f32, f32), (bh, bl): (f32, f32)) -> (f32, f32) {
    let p = a * b;
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// Dekker's fast two-sum: `s + e = a + b` exactly, `s = fl(a + b)`, when `a`'s exponent is at
/// least `b`'s (or `a = 0`).
#[inline(always)]
fn fast_two_sum(a: f32, b: f32) -> (f32, f32) {
    let s = a + b;
    (s, b - (s - a))
}

/// Knuth's two-sum: `s + e = a + b` exactly, `s = fl(a + b)`, for any `a`, `b`.
#[inline(always)]
fn two_sum(a: f32, b: f32) -> (f32, f32) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `ln x` as `hi + lo` for `x = b·2^23` with `b ∈ (0, 1]` (so `x` is normal), within about
/// `2^−40` relative (see the module's budget).
#[inline(always)]
fn ln_pair(x: f32, e_bias: f32) -> (f32, f32) {
    let ix = x.to_bits().wrapping_add(0x3F80_0000 - O_BITS);
    let e = ((ix >> 23) as i32 - 127) as f32 - e_bias;
    let mant = ix & 0x007F_FFFF;
    let mbits = mant + O_BITS;
    let m = f32::from_bits(mbits);
    let mh = f32::from_bits(mbits & 0xFFFF_F000); // 12 significant bits
    let ml = m - mh; // exact, at most 12 bits
    let [r, th, tl] = LOG_TABLE[(mant >> 16) as usize];
    // u = r·m − 1 = (r·mh − 1) + r·ml: both parts exact (12-bit factors; Sterbenz).
    let (uh, ul) = two_sum(r * mh - 1.0, r * ml);
    // ln(1 + u) = u − u²/2 + u³·(1/3 − u/4 + u²/5) + O(u⁶), u² = p + pe exactly.
    let (sh, sl) = split(uh);
    let p = uh * uh;
    let pe = ((sh * sh - p) + 2.0 * (sh * sl)) + sl * sl;
    let (s1, e1) = fast_two_sum(uh, -0.5 * p);
    let cub = (p * uh) * (C3 + uh * (C4 + uh * C5));
    let rest = (e1 + (ul - uh * ul)) + (cub - 0.5 * pe);
    // + e·ln 2 − ln r.
    let (hh, hl) = fast_two_sum(e * LN2_HI, th); // e·LN2_HI exact (8 × 16 bits)
    let (lh, e2) = fast_two_sum(hh, s1);
    (lh, e2 + ((hl + (e * LN2_LO + tl)) + rest))
}

/// `2^(yh + yl)` for `yh ≤ 0`, rounded once to `f32` (subnormal results on their own grid); `yh`
/// below −160 gives `+0`.
#[inline(always)]
fn exp2_pair(yh: f32, yl: f32) -> f32 {
    let low = yh < -160.0;
    let yh = if low { -160.0 } else { yh };
    let yl = if low { 0.0 } else { yl };
    let z = yh * 64.0 + MAGIC32; // exact: |64·yh| ≤ 10240
    let kf = z - MAGIC32;
    let k = z.to_bits().wrapping_sub(MAGIC32.to_bits()) as i32;
    let f = (yh - kf * (1.0 / 64.0)) + yl; // the subtraction is exact
    let [eh, el] = EXP_TABLE[(k & 63) as usize];
    let sc = f32::from_bits(((k >> 6).wrapping_add(127 + 64) as u32) << 23); // 2^(n + 64)
    let p = f * (P1 + f * (P2 + f * P3)); // 2^f − 1
    let l = el + eh * p;
    // V·2^64 = h1 + l1 (exact scalings), rounded once: directly where the result is normal,
    // on the anchor's grid (2^−149·2^64) where it is subnormal.
    let h1 = eh * sc;
    let l1 = l * sc;
    let g = h1 + l1;
    let a = if g < ANCHOR { ANCHOR } else { 0.0 };
    let (s, e) = fast_two_sum(a, h1);
    ((s + (e + l1)) - a) * TWO_M64
}

/// `c^α` for the clamped cosine in `f32` arithmetic only (see [`pow01_f32`] for the special
/// values).
#[inline(always)]
fn pow01_f32_ff(c: f32, alpha: f32) -> f32 {
    let b = c.clamp01();
    let (lh, ll) = ln_pair(b * <f32 as Kernel>::TO_NORMAL, 23.0);
    let a = if alpha < ALPHA_MAX { alpha } else { ALPHA_MAX };
    // B = α/ln 2 as bh + bl.
    let (bh, be) = two_prod(a, INV_LN2_HI, split(a), (INV_LN2_HH, INV_LN2_HL));
    let bl = be + a * INV_LN2_LO;
    // y = B·ln c.
    let (yh, ye) = two_prod(bh, lh, split(bh), split(lh));
    let yl = ye + (bh * ll + bl * lh);
    let r = exp2_pair(yh, yl);
    if b > 0.0 { r } else { 0.0 }
}

const C3: f32 = 1.0 / 3.0;
const C4: f32 = -0.25;
const C5: f32 = 0.2;

/// `[r, -ln r (high), -ln r (low)]` per interval of the reduced significand.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const LOG_TABLE: [[f32; 3]; 128] = [
    [1.40673828125, -0.3412737548351288, 5.909998712638753e-09], // 0: m in [0.708984, 0.712891)
    [1.39892578125, -0.33570465445518494, 1.1465743021688013e-08], // 1: m in [0.712891, 0.716797)
    [1.39111328125, -0.33010435104370117, 2.705191182172939e-09], // 2: m in [0.716797, 0.720703)
    [1.3837890625, -0.3248254358768463, 1.7856189860054883e-09], // 3: m in [0.720703, 0.724609)
    [1.37646484375, -0.319518506526947, 1.5722328994272061e-09], // 4: m in [0.724609, 0.728516)
    [1.369140625, -0.3141832649707794, 2.9756970221228585e-09],  // 5: m in [0.728516, 0.732422)
    [1.36181640625, -0.30881941318511963, 1.1717029124724831e-08], // 6: m in [0.732422, 0.736328)
    [1.3544921875, -0.3034266233444214, 8.629043257712965e-09],  // 7: m in [0.736328, 0.740234)
    [1.34716796875, -0.2980045974254608, 9.367573383656236e-09], // 8: m in [0.740234, 0.744141)
    [1.34033203125, -0.2929173707962036, 3.0119711169618313e-09], // 9: m in [0.744141, 0.748047)
    [1.33349609375, -0.28780412673950195, -8.574804866157137e-09], // 10: m in [0.748047, 0.751953)
    [1.32666015625, -0.28266462683677673, 3.569827322635888e-09], // 11: m in [0.751953, 0.755859)
    [1.31982421875, -0.2774985730648041, 1.2947754868264383e-08], // 12: m in [0.755859, 0.759766)
    [1.31298828125, -0.2723056674003601, -2.7091060506023723e-09], // 13: m in [0.759766, 0.763672)
    [1.30615234375, -0.2670856714248657, -1.7458428036576379e-09], // 14: m in [0.763672, 0.767578)
    [1.29931640625, -0.26183828711509705, 2.2968063007056116e-09], // 15: m in [0.767578, 0.771484)
    [1.29296875, -0.25694093108177185, 1.8427143144705838e-10],  // 16: m in [0.771484, 0.775391)
    [1.28662109375, -0.252019464969635, -9.84642944956704e-09],  // 17: m in [0.775391, 0.779297)
    [1.27978515625, -0.2466922104358673, -6.728140711231845e-09], // 18: m in [0.779297, 0.783203)
    [1.2734375, -0.24171993136405945, -5.523085544467676e-09],   // 19: m in [0.783203, 0.787109)
    [1.26708984375, -0.23672281205654144, 2.6159507893197542e-09], // 20: m in [0.787109, 0.791016)
    [1.26123046875, -0.23208780586719513, -1.0692469132322913e-09], // 21: m in [0.791016, 0.794922)
    [1.2548828125, -0.22704219818115234, 6.451285283759489e-09], // 22: m in [0.794922, 0.798828)
    [1.2490234375, -0.2223619967699051, 7.905154864040753e-10],  // 23: m in [0.798828, 0.802734)
    [1.24267578125, -0.21726694703102112, 4.205796599876521e-09], // 24: m in [0.802734, 0.806641)
    [1.23681640625, -0.2125406712293625, 7.387085609877886e-09], // 25: m in [0.806641, 0.810547)
    [1.23095703125, -0.20779193937778473, -1.6507366584761485e-09], // 26: m in [0.810547, 0.814453)
    [1.22509765625, -0.20302055776119232, -2.4458315373010464e-09], // 27: m in [0.814453, 0.818359)
    [1.21923828125, -0.19822630286216736, -1.2582074271350052e-09], // 28: m in [0.818359, 0.822266)
    [1.21337890625, -0.19340895116329193, -1.2080387801205461e-09], // 29: m in [0.822266, 0.826172)
    [1.20751953125, -0.18856827914714813, -2.214869621042226e-09], // 30: m in [0.826172, 0.830078)
    [1.20166015625, -0.18370406329631805, -9.353393615185723e-10], // 31: m in [0.830078, 0.833984)
    [1.1962890625, -0.17922431230545044, -5.073923947662706e-09], // 32: m in [0.833984, 0.837891)
    [1.19091796875, -0.17472441494464874, 2.8881268487879197e-09], // 33: m in [0.837891, 0.841797)
    [1.18505859375, -0.16979221999645233, 4.2924935828025923e-10], // 34: m in [0.841797, 0.845703)
    [1.1796875, -0.16524957120418549, -1.6911216871307033e-09],  // 35: m in [0.845703, 0.849609)
    [1.17431640625, -0.160686194896698, -1.483765110776858e-09], // 36: m in [0.849609, 0.853516)
    [1.1689453125, -0.15610189735889435, -2.599625625876456e-09], // 37: m in [0.853516, 0.857422)
    [1.16357421875, -0.15149648487567902, -6.063664681477121e-09], // 38: m in [0.857422, 0.861328)
    [1.158203125, -0.14686977863311768, 4.674900022649808e-09],  // 39: m in [0.861328, 0.865234)
    [1.1533203125, -0.14264501631259918, 5.714690054503535e-09], // 40: m in [0.865234, 0.869141)
    [1.14794921875, -0.13797706365585327, 1.2751821820700115e-09], // 41: m in [0.869141, 0.873047)
    [1.14306640625, -0.1337144821882248, 8.567124232250478e-10], // 42: m in [0.873047, 0.876953)
    [1.1376953125, -0.1290045529603958, -7.4399522098644866e-09], // 43: m in [0.876953, 0.880859)
    [1.1328125, -0.12470348179340363, 3.2924463155836747e-09],   // 44: m in [0.880859, 0.884766)
    [1.1279296875, -0.12038381397724152, -3.3791993647724894e-09], // 45: m in [0.884766, 0.888672)
    [1.123046875, -0.11604541540145874, -3.5638392237302696e-10], // 46: m in [0.888672, 0.892578)
    [1.11767578125, -0.1112513318657875, -1.9273806994846154e-09], // 47: m in [0.892578, 0.896484)
    [1.11328125, -0.10731173306703568, -2.7220523612925263e-09], // 48: m in [0.896484, 0.900391)
    [1.1083984375, -0.10291612148284912, -2.8332007850906393e-09], // 49: m in [0.900391, 0.904297)
    [1.103515625, -0.09850110858678818, 2.479854988024499e-09],  // 50: m in [0.904297, 0.908203)
    [1.0986328125, -0.09406650811433792, -9.24729515183742e-10], // 51: m in [0.908203, 0.912109)
    [1.09423828125, -0.09005849063396454, 2.992435854665132e-09], // 52: m in [0.912109, 0.916016)
    [1.08935546875, -0.08558620512485504, -3.14827897085479e-09], // 53: m in [0.916016, 0.919922)
    [1.0849609375, -0.08154398202896118, -2.0112156384755053e-09], // 54: m in [0.919922, 0.923828)
    [1.080078125, -0.0770333781838417, 1.7010146624585332e-09],  // 55: m in [0.923828, 0.927734)
    [1.07568359375, -0.07295636087656021, 2.3361548806555277e-10], // 56: m in [0.927734, 0.931641)
    [1.0712890625, -0.06886265426874161, -4.0703554415877363e-10], // 57: m in [0.931641, 0.935547)
    [1.06689453125, -0.06475212424993515, 2.879642968522944e-09], // 58: m in [0.935547, 0.939453)
    [1.06201171875, -0.060164958238601685, 8.752156221980556e-10], // 59: m in [0.939453, 0.943359)
    [1.0576171875, -0.056018441915512085, 5.13974585114596e-10], // 60: m in [0.943359, 0.947266)
    [1.0537109375, -0.052318159490823746, -1.6785782486206102e-10], // 61: m in [0.947266, 0.951172)
    [1.04931640625, -0.04813890904188156, -1.4412304683020238e-09], // 62: m in [0.951172, 0.955078)
    [1.044921875, -0.04394212365150452, 1.795005699634089e-09],  // 63: m in [0.955078, 0.958984)
    [1.04052734375, -0.039727646857500076, 9.182813398567191e-10], // 64: m in [0.958984, 0.962891)
    [1.03662109375, -0.03596647456288338, -9.809743017896722e-10], // 65: m in [0.962891, 0.966797)
    [1.0322265625, -0.0317181795835495, -6.87235046648027e-10],  // 66: m in [0.966797, 0.970703)
    [1.0283203125, -0.02792670577764511, -7.568772830701676e-10], // 67: m in [0.970703, 0.974609)
    [1.02392578125, -0.023644044995307922, 2.527863751655701e-10], // 68: m in [0.974609, 0.978516)
    [1.02001953125, -0.0198217760771513, 6.79983902518444e-10],  // 69: m in [0.978516, 0.982422)
    [1.01611328125, -0.01598484069108963, 4.5685361049763173e-10], // 70: m in [0.982422, 0.986328)
    [1.01171875, -0.011650617234408855, 1.4433581066453094e-11], // 71: m in [0.986328, 0.990234)
    [1.0078125, -0.007782140281051397, -1.6100355770820585e-10], // 72: m in [0.990234, 0.994141)
    [1.00390625, -0.0038986403960734606, -1.9583862309602296e-11], // 73: m in [0.994141, 0.998047)
    [1.0, 0.0, 0.0],                                             // 74: m in [0.998047, 1.003906)
    [0.9921875, 0.007843177765607834, -3.0458194300031494e-10],  // 75: m in [1.003906, 1.011719)
    [0.984619140625, 0.015500372275710106, -4.297345257420204e-10], // 76: m in [1.011719, 1.019531)
    [0.97705078125, 0.023216651752591133, -1.769261404049871e-10], // 77: m in [1.019531, 1.027344)
    [0.9697265625, 0.030741142109036446, -5.547559633889421e-10], // 78: m in [1.027344, 1.035156)
    [0.96240234375, 0.038322679698467255, -6.91789070472737e-10], // 79: m in [1.035156, 1.042969)
    [0.955322265625, 0.04570654407143593, 4.3749531775105766e-10], // 80: m in [1.042969, 1.050781)
    [0.9482421875, 0.05314533784985542, -5.417272186392097e-10], // 81: m in [1.050781, 1.058594)
    [0.941162109375, 0.0606398805975914, 1.2432245510840545e-10], // 82: m in [1.058594, 1.066406)
    [0.934326171875, 0.06792967766523361, 3.6284077964410244e-09], // 83: m in [1.066406, 1.074219)
    [0.927490234375, 0.07527301460504532, -1.0733272048923936e-09], // 84: m in [1.074219, 1.082031)
    [0.9208984375, 0.08240552246570587, 5.002897540684614e-10],  // 85: m in [1.082031, 1.089844)
    [0.914306640625, 0.08958926796913147, 2.798892451139068e-09], // 86: m in [1.089844, 1.097656)
    [0.90771484375, 0.0968249961733818, 2.2645725294978547e-09], // 87: m in [1.097656, 1.105469)
    [0.9013671875, 0.10384257137775421, -2.8115326733413326e-10], // 88: m in [1.105469, 1.113281)
    [0.89501953125, 0.11090973764657974, 6.731136203974586e-10], // 89: m in [1.113281, 1.121094)
    [0.888916015625, 0.11775252223014832, -3.6862379815261193e-09], // 90: m in [1.121094, 1.128906)
    [0.8828125, 0.12464244663715363, -1.4298769945852996e-09],   // 91: m in [1.128906, 1.136719)
    [0.876708984375, 0.1315801739692688, -1.4760078714814995e-09], // 92: m in [1.136719, 1.144531)
    [0.870849609375, 0.13828597962856293, 1.731889298639544e-09], // 93: m in [1.144531, 1.152344)
    [0.86474609375, 0.14531934261322021, 5.763344468334708e-09], // 94: m in [1.152344, 1.160156)
    [0.859130859375, 0.15183402597904205, 3.4187164210663923e-09], // 95: m in [1.160156, 1.167969)
    [0.853271484375, 0.15867751836776733, -6.316334122402623e-09], // 96: m in [1.167969, 1.175781)
    [0.84765625, 0.16528008878231049, 2.1567925223564544e-09],   // 97: m in [1.175781, 1.183594)
    [0.842041015625, 0.1719265580177307, -4.235227724080914e-09], // 98: m in [1.183594, 1.191406)
    [0.836669921875, 0.17832563817501068, 6.669724328389748e-09], // 99: m in [1.191406, 1.199219)
    [0.8310546875, 0.18505968153476715, -4.508688089543966e-09], // 100: m in [1.199219, 1.207031)
    [0.825927734375, 0.19124799966812134, -1.7294861098804404e-09], // 101: m in [1.207031, 1.214844)
    [0.820556640625, 0.1977723389863968, 7.841260626917368e-12], // 102: m in [1.214844, 1.222656)
    [0.815185546875, 0.20433953404426575, -7.268576407426508e-09], // 103: m in [1.222656, 1.230469)
    [0.81005859375, 0.21064870059490204, -4.625948069048036e-09], // 104: m in [1.230469, 1.238281)
    [0.804931640625, 0.2169979214668274, 2.1807853300970237e-09], // 105: m in [1.238281, 1.246094)
    [0.800048828125, 0.2230825126171112, 5.4034177132678e-09],   // 106: m in [1.246094, 1.253906)
    [0.794921875, 0.22951143980026245, -2.0334965655788295e-10], // 107: m in [1.253906, 1.261719)
    [0.7900390625, 0.23567289113998413, -2.5990227747740846e-09], // 108: m in [1.261719, 1.269531)
    [0.78515625, 0.24187253415584564, 2.2646411412807765e-09],   // 109: m in [1.269531, 1.277344)
    [0.780517578125, 0.24779801070690155, 6.9526007173692506e-09], // 110: m in [1.277344, 1.285156)
    [0.77587890625, 0.25375881791114807, 1.711534358683764e-09], // 111: m in [1.285156, 1.292969)
    [0.77099609375, 0.2600719630718231, 8.831933406838743e-09],  // 112: m in [1.292969, 1.300781)
    [0.766357421875, 0.26610660552978516, 4.347604942722683e-09], // 113: m in [1.300781, 1.308594)
    [0.761962890625, 0.2718574106693268, 1.377923730672137e-08], // 114: m in [1.308594, 1.316406)
    [0.75732421875, 0.2779638171195984, 5.863260987837293e-09],  // 115: m in [1.316406, 1.324219)
    [0.7529296875, 0.2837834358215332, -3.785409763423786e-09],  // 116: m in [1.324219, 1.332031)
    [0.74853515625, 0.28963711857795715, -1.1290373080896643e-08], // 117: m in [1.332031, 1.339844)
    [0.744140625, 0.2955252528190613, -2.9062543482893943e-09],  // 118: m in [1.339844, 1.347656)
    [0.739990234375, 0.30111828446388245, 5.19765830375718e-09], // 119: m in [1.347656, 1.355469)
    [0.735595703125, 0.307074636220932, -8.631889869548104e-09], // 120: m in [1.355469, 1.363281)
    [0.7314453125, 0.3127328157424927, 6.33974073238619e-09],    // 121: m in [1.363281, 1.371094)
    [0.727294921875, 0.31842321157455444, 2.4315069957481228e-09], // 122: m in [1.371094, 1.378906)
    [0.72314453125, 0.32414618134498596, -9.453386518032403e-09], // 123: m in [1.378906, 1.386719)
    [0.718994140625, 0.3299020826816559, -1.2047999042863466e-08], // 124: m in [1.386719, 1.394531)
    [0.715087890625, 0.33534982800483704, -8.11322653504476e-09], // 125: m in [1.394531, 1.402344)
    [0.711181640625, 0.34082740545272827, 4.307180834217661e-09], // 126: m in [1.402344, 1.410156)
    [0.707275390625, 0.34633517265319824, -3.7032048538776507e-09], // 127: m in [1.410156, 1.417969)
];

/// `[2^(j/64) (high), (low)]`.
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
const EXP_TABLE: [[f32; 2]; 64] = [
    [1.0, 0.0],
    [1.0108892917633057, -5.7116054108519165e-09],
    [1.0218971967697144, -4.811559861650494e-08],
    [1.0330249071121216, -2.809089316713198e-08],
    [1.0442737340927124, 4.8334701574503924e-08],
    [1.055645227432251, -4.9071694263602694e-08],
    [1.0671404600143433, -5.9337519786595294e-08],
    [1.0787607431411743, 5.4615945543901034e-08],
    [1.0905077457427979, -1.3077539939843064e-08],
    [1.1023825407028198, 4.260501995645427e-08],
    [1.114386796951294, -5.435540018083884e-08],
    [1.1265215873718262, 3.12364143439936e-08],
    [1.1387885808944702, 5.386222312608879e-08],
    [1.1511892080307007, 2.1922282655850722e-08],
    [1.1637248992919922, -4.051441493402308e-08],
    [1.1763969659805298, 2.566975076945255e-08],
    [1.1892070770263672, 3.797635272917432e-08],
    [1.2021567821502686, -5.069756525699631e-08],
    [1.215247392654419, -3.267394887984665e-08],
    [1.228480577468872, -4.136200359994291e-08],
    [1.2418577671051025, 4.496838101886169e-08],
    [1.2553807497024536, 7.3222374830095305e-09],
    [1.2690509557724, 1.419333317542737e-09],
    [1.2828700542449951, -3.816621685359678e-08],
    [1.2968395948410034, -4.018999533172973e-08],
    [1.3109612464904785, -3.496571565619888e-08],
    [1.3252366781234741, -3.496373324196611e-08],
    [1.339667558670044, -3.4616739696957666e-08],
    [1.3542555570602417, -1.0123349269974824e-08],
    [1.3690024614334106, -3.845881835218279e-08],
    [1.3839099407196045, -5.875577357983275e-08],
    [1.398979663848877, 8.689434061182055e-09],
    [1.4142135381698608, 2.4203234971764687e-08],
    [1.4296133518218994, -1.3429929168751187e-08],
    [1.4451807737350464, 3.324199937537742e-08],
    [1.4609178304672241, -3.628657552212644e-08],
    [1.4768261909484863, -4.500898853621038e-08],
    [1.4929077625274658, -3.4236201429393986e-08],
    [1.5091644525527954, -2.4959373234878512e-08],
    [1.525598168373108, -1.7628568826921764e-08],
    [1.5422108173370361, 8.070904833346049e-09],
    [1.5590044260025024, -2.5764665068095383e-08],
    [1.5759809017181396, -5.661025426206834e-08],
    [1.5931421518325806, -4.903136785472384e-10],
    [1.610490322113037, 9.836217174097328e-09],
    [1.6280274391174316, -1.7260083140513416e-08],
    [1.6457555294036865, -5.124972091152813e-08],
    [1.6636766195297241, -3.9202987522912736e-08],
    [1.6817928552627563, -2.4755326677450284e-08],
    [1.7001063823699951, -2.8651472305796233e-08],
    [1.7186193466186523, -4.8496175963919086e-08],
    [1.73733389377594, -5.850223416814515e-08],
    [1.7562521696090698, -9.235770370707996e-09],
    [1.7753764390945435, 5.3431978841445016e-08],
    [1.7947090864181519, -1.141504490931311e-08],
    [1.8142521381378174, 3.736258236131107e-08],
    [1.8340080976486206, -1.1239277952768134e-08],
    [1.8539791107177734, 1.4365611811228973e-08],
    [1.8741676807403564, -4.663005626071026e-08],
    [1.8945759534835815, 2.8103384508426643e-08],
    [1.9152065515518188, 9.845328108326612e-09],
    [1.9360617399215698, 5.357072296874321e-08],
    [1.9571441411972046, -1.7021804410433106e-08],
    [1.9784560203552246, 6.032726318494497e-09],
];

#[allow(clippy::excessive_precision)]
const LN2_HI: f32 = 0.693145751953125; // 16 bits, 0x3f317200
#[allow(clippy::excessive_precision)]
const LN2_LO: f32 = 1.428606765330187e-06; // 0x35bfbe8e
#[allow(clippy::excessive_precision)]
const INV_LN2_HI: f32 = 1.4426950216293335; // 0x3fb8aa3b
#[allow(clippy::excessive_precision)]
const INV_LN2_LO: f32 = 1.925963033500011e-08; // 0x32a57060
#[allow(clippy::excessive_precision)]
const P1: f32 = 0.6931471824645996; // ln2^1/1!, 0x3f317218
#[allow(clippy::excessive_precision)]
const P2: f32 = 0.24022650718688965; // ln2^2/2!, 0x3e75fdf0
#[allow(clippy::excessive_precision)]
const P3: f32 = 0.05550410971045494; // ln2^3/3!, 0x3d635847
/// [`INV_LN2_HI`] split (Veltkamp).
const INV_LN2_HH: f32 = 1.442_871_1;
const INV_LN2_HL: f32 = -0.000_176_072_12;

#[cfg(test)]
mod tests {
    use super::*;
    use phong_support::ulps::f32_ulp_at;

    /// `x` has at most `n` significant bits.
    fn bits_at_most(x: f32, n: u32) -> bool {
        x == 0.0 || x.to_bits().trailing_zeros() >= 23 - (n - 1)
    }

    /// The logarithm table: 12-bit `r` (so `r·mh` and `r·ml` are exact), `r = 1` on the interval
    /// holding 1, `−ln r` to 2⁻⁴⁸ against `f64`'s `ln` (within 2⁻⁵³ relative of it), and
    /// `|r·m − 1| ≤ 0.0042` over each interval.
    #[test]
    fn log_table() {
        for (i, &[r, th, tl]) in LOG_TABLE.iter().enumerate() {
            assert!(bits_at_most(r, 12), "{i}: {r}");
            let t = -libm::log(f64::from(r));
            assert!(
                (f64::from(th) + f64::from(tl) - t).abs() <= 2f64.powi(-48),
                "{i}"
            );
            let lo = f64::from(f32::from_bits(O_BITS + ((i as u32) << 16)));
            let hi = f64::from(f32::from_bits(O_BITS + ((i as u32 + 1) << 16)));
            for m in [lo, hi] {
                assert!((f64::from(r) * m - 1.0).abs() <= 0.0042, "{i}: {m}");
            }
            assert_eq!(lo <= 1.0 && 1.0 < hi, r == 1.0, "{i}");
        }
        assert_eq!(LOG_TABLE[74], [1.0, 0.0, 0.0]);
    }

    /// `2^(j/64)` to 2⁻⁴⁸ relative against `f64`'s `exp2`.
    #[test]
    fn exp_table() {
        for (j, &[h, l]) in EXP_TABLE.iter().enumerate() {
            let want = libm::exp2(j as f64 / 64.0);
            assert!(((f64::from(h) + f64::from(l)) / want - 1.0).abs() <= 2f64.powi(-48));
        }
    }

    /// The constants are what their docs say.
    #[test]
    fn constants() {
        let two = |k: i32| libm::ldexp(1.0, k); // exact (`powi` is not, under Miri)
        assert_eq!(f64::from(ANCHOR), two(-62));
        assert_eq!(f64::from(TWO_M64), two(-64));
        assert_eq!(f64::from(ALPHA_MAX), two(40));
        assert_eq!(MAGIC32, 1.5 * 8_388_608.0);
        assert!(bits_at_most(LN2_HI, 16));
        let ln2 = core::f64::consts::LN_2;
        assert!((f64::from(LN2_HI) + f64::from(LN2_LO) - ln2).abs() <= two(-40));
        let inv = core::f64::consts::LOG2_E;
        assert!((f64::from(INV_LN2_HI) + f64::from(INV_LN2_LO) - inv).abs() <= two(-47));
        assert_eq!(split(INV_LN2_HI), (INV_LN2_HH, INV_LN2_HL));
        assert!(bits_at_most(INV_LN2_HH, 12) && bits_at_most(INV_LN2_HL, 12));
        assert_eq!(f32::from_bits(O_BITS + (74 << 16) + 0x8000), 1.0);
    }

    /// `ln c` as a pair: within 2⁻³⁸ relative of `f64`'s `ln` (itself within 2⁻⁵³) for every
    /// `f32` `c ∈ [½, 1)` (every table interval, both sides of 1, and the reduction's
    /// exponents 0 and −1; every 5th in debug builds), and on a sample of smaller and subnormal
    /// `c`.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn ln_pair_relative_error() {
        let step = if cfg!(debug_assertions) { 5 } else { 1 };
        let mut worst = 0.0f64;
        let mut check = |c: f32| {
            let (h, l) = ln_pair(c * 8_388_608.0, 23.0);
            let want = libm::log(f64::from(c));
            let e = ((f64::from(h) + f64::from(l)) / want - 1.0).abs();
            assert!(e <= 2f64.powi(-38), "c = {c:e}: {e:e}");
            worst = worst.max(e);
        };
        for bits in (0.5f32.to_bits()..1.0f32.to_bits()).step_by(step) {
            check(f32::from_bits(bits));
        }
        for bits in (1..0.5f32.to_bits()).step_by(4099) {
            check(f32::from_bits(bits));
        }
        assert!(worst > 2f64.powi(-50), "{worst:e}"); // not vacuous
        let (h, l) = ln_pair(8_388_608.0, 23.0);
        assert_eq!((h, l), (0.0, 0.0)); // ln 1 = 0 exactly
    }

    /// The `f32`-only kernel, whichever kernel the target uses: within the tier's bound
    /// against `f64`'s `pow` on a sample (the exhaustive check is `examples/faithful_sweep.rs`
    /// with the `phong_faithful_f32` cfg), exact powers of two, subnormal results rounded once,
    /// and the special values.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn f32_kernel() {
        let bound = crate::precision::Faithful::MAX_ULPS_F32;
        let alphas = [0.3f32, 1.0, 2.5, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6];
        let step = if cfg!(debug_assertions) { 40_009 } else { 997 };
        let mut worst = 0.0f64;
        for &a in &alphas {
            let near_one = (1.0f32 - 1.0 / 4096.0).to_bits()..=1.0f32.to_bits();
            let sample = (1..1.0f32.to_bits())
                .step_by(step)
                .chain(near_one.step_by(7));
            for bits in sample {
                let c = f32::from_bits(bits);
                let exact = libm::pow(f64::from(c), f64::from(a));
                let got = f64::from(pow01_f32_ff(c, a));
                let e = if exact < 2f64.powi(-151) {
                    got * 1e300
                } else {
                    (got - exact).abs() / f32_ulp_at(exact)
                };
                assert!(e <= bound, "c = {c:e}, a = {a}: {e} ulps");
                worst = worst.max(e);
            }
        }
        assert!(worst > 0.45, "{worst}");
        for k in 0..=149i32 {
            let want = if k <= 126 {
                f32::from_bits(((127 - k) as u32) << 23)
            } else {
                f32::from_bits(1 << (149 - k))
            };
            assert_eq!(pow01_f32_ff(0.5, k as f32), want, "2^-{k}");
        }
        assert_eq!(pow01_f32_ff(0.5, 150.0).to_bits(), 0);
        assert_eq!(pow01_f32_ff(0.25, 74.75).to_bits(), 1);
        for a in [0.0f32, 1e-30, 1.0, 1e6, 1e30, f32::MAX] {
            assert_eq!(pow01_f32_ff(0.0, a).to_bits(), 0);
            assert_eq!(pow01_f32_ff(-1.0, a).to_bits(), 0);
            assert_eq!(pow01_f32_ff(f32::NAN, a).to_bits(), 0);
            assert_eq!(pow01_f32_ff(1.0, a), 1.0);
            assert_eq!(pow01_f32_ff(f32::INFINITY, a), 1.0);
            for c in [
                f32::from_bits(1),
                1e-30,
                0.5,
                0.999,
                1.0 - f32::EPSILON / 2.0,
            ] {
                let r = pow01_f32_ff(c, a);
                assert!((0.0..=1.0).contains(&r), "{c}^{a} = {r}");
                if a == 0.0 {
                    assert_eq!(r, 1.0);
                }
                if a >= 1e30 {
                    assert_eq!(r.to_bits(), 0);
                }
            }
        }
    }
}
