//! The faithful tier: `c^α` within [`Faithful::MAX_ULPS_F32`] ulps in `f32`, the crate's default.

use crate::Exponent;
use crate::math::Float;
use crate::precision::{Bound, Exact, Facts, Pow};

/// The faithful tier, the default of [`Phong`](crate::Phong) and
/// [`BlinnPhong`](crate::BlinnPhong): `f32` `c^α` within [`Faithful::MAX_ULPS_F32`] ulps of the
/// exact value (faithfully rounded: never more than one rounding step away, and the correctly
/// rounded result except where the exact value lies within 0.042 ulps of a rounding boundary),
/// branch-free, and in slice loops faster than `f32::powf` (1.2× with SSE2, 2.25× with AVX2,
/// measured on x86-64; figures in `doc/precision.md`).
///
/// Method (`f32`): `c^α = 2^(α·log2 c)` rounded once to `f32`, by one of two kernels with the
/// same bound and special values ([`Faithful::F32_ARITHMETIC`] says which a build uses):
/// - **in `f64`** (x86-64, AArch64, wasm32): `c` is split by bit operations (in `f32`, exactly)
///   into `2^e·(1 + t)`, `1 + t ∈ [√½, √2)`; `log2(1 + t) = s·L(s²)` with `s = t/(2 + t)` (one
///   division) and `L` of degree 4; `2^f` for `f ∈ [−½, ½]` as `1 + f·Q(f)`, `Q` of degree 5;
///   Estrin evaluation; `2^n` from its exponent bits. The polynomials are minimax fits of the
///   relative error (Lawson's algorithm in 50-digit `mpmath`, `tools/fit.py`), so the `f64`
///   value is within `2.5·10⁻⁹` relative of `c^α` wherever the result does not round to 0. No
///   tables: slice loops vectorise with SSE2.
/// - **in `f32` arithmetic only** (32-bit Arm such as the Cortex-M4F, RISC-V without `D`, and
///   every target with the `phong_faithful_f32` cfg): `ln c` and `α/ln 2·ln c` carried as pairs
///   of `f32` formed by error-free transformations (Veltkamp split, Dekker product, two-sums),
///   with a 128-entry table of reciprocals and logarithms and a 64-entry table of `2^(j/64)`;
///   the value before the one final rounding is within `2.2·10⁻⁹` relative of `c^α`, and a
///   subnormal result is rounded once, on its own grid. On the Cortex-M4F it executes 2.5
///   times [`Fast`](crate::precision::Fast)'s instructions per `c^α` (the `f64` kernel, in
///   software there, 42 times); on x86-64 about 1.5 times the `f64` kernel's.
///   [`Pow::pow_one_minus`] (the near-mirror form) is evaluated in `f64` by every build, in
///   software on such targets.
///
/// No branches, no FMA: each kernel gives the same bits on every target that uses it (the
/// `f64` one checked bit for bit against wasm32 by the `wasm/` harness); the two kernels may
/// differ from each other in the last bit where the exact value is near a rounding boundary.
/// The design and the measurements are in `doc/precision.md`, what each kernel costs on each
/// target in `doc/embedded-wasm.md`.
///
/// Measure of the bound: `|result − c^α| / ulp(c^α)`, the error of the `f32` result against
/// the real value, in units of the spacing of `f32` at the real value (`2^(k−23)` for
/// `c^α ∈ [2^k, 2^(k+1))`, `2^−149` below `2^−126`). It holds for every `f32` `c ∈ [0, 1]` and
/// every `α ∈ [0, 10⁶]`: checked exhaustively for each kernel over every `f32` `c ∈ (0, 1]`
/// for 14 exponents from 1 to 10⁶ (and `α = 0.3`) (`examples/faithful_sweep.rs`, run in CI
/// with and without the `phong_faithful_f32` cfg) against glibc's `f64` `pow` (within 1 `f64` ulp,
/// i.e. within `2⁻²⁹` `f32` ulps), on a sample by `tests/it/faithful.rs`, and the worst points
/// confirmed at 50 digits by `tools/faithful_check.py`. Above `α = 10⁶` the result stays finite
/// and in `[0, 1]` (up to `α = f32::MAX`) and the bound degrades slowly (`L`'s error times
/// `|α·log2 c| ≤ 150`, so it does not in fact grow for results that do not round to 0).
///
/// Subnormal results: computed like the others (the `f64` value is normal) and rounded once into
/// the subnormal range, so they are within the same bound in units of `2⁻¹⁴⁹`; exact results
/// below `2⁻¹⁵⁰` give `+0`. Monotonicity: a faithful result need not be monotone, and this one
/// may not be everywhere: what holds is that a step of one `f32` in `c` (or in `α`) never
/// reverses the result by more than one ulp (checked by `tests/it/faithful.rs` and the sweep); the
/// sweep found no reversal at all (`doc/precision.md`).
///
/// Special values: `c = 0` gives 0 for every `α` (including 0), NaN gives 0, `c = 1` gives 1,
/// `α = 0` gives 1 for `c > 0`, every result is in `[0, 1]`; huge `α` (up to `f32::MAX`) gives 0
/// for `c < 1` and 1 for `c = 1`, never NaN.
///
/// `f64`: `libm`'s `pow` (as [`Exact`](crate::precision::Exact)), measured within 1 ulp by the
/// crate's tests. A faithful `f64` evaluation by the same method would need double-`f64`
/// arithmetic for `log2` and `y = α·log2 c` (an `f64` `y` rounded once already costs
/// `|y|·2⁻⁵³·ln 2` relative, a tenth of an `f64` ulp at `|y| = 150`), several times this
/// kernel's cost; `f64` users are offline renderers to whom `libm` is fast enough.
///
/// ```
/// use phong::precision::{Faithful, Pow};
/// use phong::Exponent;
/// let alpha = Exponent::new(100.0).unwrap();
/// let c = 0.99f32;
/// let exact = f64::from(c).powf(100.0);
/// let got = Faithful::pow(c, alpha);
/// let ulp = f64::from(f32::EPSILON) * 0.25; // spacing of f32 in [0.25, 0.5)
/// assert!(exact > 0.25 && exact < 0.5);
/// assert!((f64::from(got) - exact).abs() <= Faithful::MAX_ULPS_F32 * ulp);
/// assert_eq!(Faithful::pow(0.0f32, Exponent::new(0.0).unwrap()), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Faithful;

impl Faithful {
    /// Maximum error of the `f32` result, in ulps of `f32` at the real value `c^α` (see the
    /// type's docs for the measure), for `c ∈ [0, 1]`, `α ∈ [0, 10⁶]`, both for [`Pow::pow`] and
    /// for [`Pow::pow_one_minus`] (against the exact `(1 − x)^α`). Measured 0.5361 by the
    /// exhaustive sweep (`examples/faithful_sweep.rs`, 2.5·10⁹ points against the reference;
    /// see `doc/precision.md`); the error budget of the method is 0.542. The `f32`-only kernel:
    /// measured 0.5188 by the same sweep, budget 0.537.
    pub const MAX_ULPS_F32: f64 = 0.55;

    /// Whether this build evaluates the `f32` power in `f32` arithmetic only (`true` on 32-bit
    /// Arm, on RISC-V without `D`, and with the `phong_faithful_f32` cfg) or in `f64` (`false`).
    /// The bound and the special values are the same either way.
    pub const F32_ARITHMETIC: bool = crate::math::FAITHFUL_F32_ONLY;
}

impl Pow for Faithful {
    const ZERO_AT_ZERO: bool = true;
    /// As [`Exact`]'s: no flush, results below `2⁻¹⁵⁰` round to `+0` (`f64`: `libm`).
    const ZERO_BEYOND_F32: f64 = Exact::ZERO_BEYOND_F32;
    const ZERO_BEYOND_F64: f64 = Exact::ZERO_BEYOND_F64;
    const NAME: &'static str = if Faithful::F32_ARITHMETIC {
        "faithful (double-f32 log/exp, one rounding)"
    } else {
        "faithful (f64 exp2/log2, one rounding)"
    };
    const FACTS: Facts = Facts {
        // 0.55 ulp of the result is at most 0.55·2⁻²³ of it; in the subnormal range 0.55 of
        // 2⁻¹⁴⁹.
        bound_f32: Bound::new(
            Faithful::MAX_ULPS_F32 / 8_388_608.0,
            Faithful::MAX_ULPS_F32 * 1.401_298_464_324_817e-45,
        ),
        // The near-mirror form in f32 has the same bound: `log2(1 − x)` comes from an exact
        // reduction of `x`, then the same `exp2`/`log2` kernels and the one rounding (the
        // exhaustive sweep's sample of `x`, `examples/faithful_sweep.rs`, and
        // `tests/it/faithful.rs` check it at 0.55 ulp). In f64 it is libm's `exp(α·ln_1p(−x))`,
        // `Exact`'s bound.
        one_minus_f32: Bound::new(
            Faithful::MAX_ULPS_F32 / 8_388_608.0,
            Faithful::MAX_ULPS_F32 * 1.401_298_464_324_817e-45,
        ),
        // The rest is `Exact`'s: in f64 this tier is libm's pow; in f32, like libm, it neither
        // flushes nor zeroes subnormal cosines, reverses by at most one ulp (none near 1: the
        // sweep found none anywhere) and reaches the mirror limit.
        ..Exact::FACTS
    };

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        c.faithful_pow01(alpha.get())
    }

    /// `(1 − x)^α` with `log2(1 − x)` from an exact reduction of `x` in `f64`, then as
    /// [`Faithful::pow`]: within [`Faithful::MAX_ULPS_F32`] ulps of the exact `(1 − x)^α` for
    /// the given `x` (`f32`); `f64`: `exp(α·ln_1p(−x))` (`libm`).
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        x.faithful_pow_one_minus(alpha.get())
    }
}
