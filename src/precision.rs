//! Precision tiers for the specular power `c^α`, chosen by type.
//!
//! A tier is a zero-sized marker implementing [`Pow`]; the specular terms take it as a type
//! parameter (`Phong<Exact>`, `BlinnPhong<Fast>`), so the choice costs nothing at run time and
//! only the chosen tier's code is linked.
//!
//! | tier | method | error bound (the `const` the tier's test checks) |
//! |---|---|---|
//! | [`Exact`] | `libm` `pow` | 1 ulp (libm) |
//! | [`Fast`] | branch-free `exp2`/`log2` polynomials | [`Fast::MAX_REL_ERROR_F32`], [`Fast::MAX_REL_ERROR_F64`] relative, flush below [`Fast::FLUSH_BELOW_F32`] |
//! | [`Integer<N>`] | repeated squaring, exponent `N` fixed by type | [`Integer::MAX_REL_ERROR_F32`] `= (N − 1)·2⁻²⁴` (first order) |
//! | [`SphericalGaussian`] | `exp(−α(1 − c))` | [`SphericalGaussian::max_abs_error`]`(α)` absolute |
//! | [`Schlick`] | `c/(α(1 − c) + c)` | [`Schlick::MAX_ABS_ERROR`] absolute, for `α ≥ 1` |
//! | [`NearMirror<P>`] | tier `P` on `1 − cos` computed without cancellation | `P`'s bound, against the exact cosine of the given directions |
//!
//! ## Large exponents and the cosine
//! Near the peak the lobe is `c^α = e^(α·ln c) ≈ e^(−α(1 − c))`: an absolute error `δ` in the
//! cosine becomes a relative error of about `α·δ` in the lobe. A cosine computed as a dot product
//! of unit `f32` vectors carries `δ` of a few `ε/2 ≈ 6e−8`, so at `α = 10⁴` the lobe is only good
//! to about `3e−4` relative whatever tier raises it. [`NearMirror<P>`] makes the lobes compute
//! `1 − c` directly (`1 − n·h = |n − h|²/2` for unit vectors, whose rounding is relative to the
//! small result) and raise `(1 − x)^α` without forming `1 − x`.
//!
//! ## Denormals
//! The fast tiers ([`Fast`], [`SphericalGaussian`], [`Schlick`], [`Integer`] and their
//! [`NearMirror`] forms) never return a subnormal and never compute with one after the input:
//! results below their flush threshold are `+0`. [`Exact`] is `libm` and does not flush.

use crate::math::Float;
use crate::Exponent;
use core::fmt::Debug;
use core::marker::PhantomData;

/// A way of evaluating the specular power `c^α` for a clamped cosine `c ∈ [0, 1]` and a
/// validated exponent `α ≥ 0`.
///
/// Every implementation returns a value in `[0, 1]` for `c ∈ [0, 1]`, returns exactly 0 for
/// `c = 0` whatever `α` (including `α = 0`: no `pow(0, 0) = 1` artefact), and returns 0 for a
/// NaN `c`. Callers clamp the cosine first (see [`Float::clamp01`]).
pub trait Pow: Copy + Default + Debug + PartialEq + Send + Sync + 'static {
    /// The method's name, as printed in tables.
    const NAME: &'static str;

    /// Whether the lobes ([`Phong`](crate::Phong), [`BlinnPhong`](crate::BlinnPhong)) evaluate
    /// this tier in the near-mirror form: `1 − cos` from the vectors' difference, then
    /// [`Pow::pow_one_minus`]. `true` only for [`NearMirror`].
    const NEAR_MIRROR: bool = false;

    /// `c^α` for `c ∈ [0, 1]`.
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T;

    /// `(1 − x)^α` for `x = 1 − c` given directly, `x ∈ [0, 1]`: `x ≤ 0` gives 1 (as `c = 1`),
    /// `x ≥ 1` and NaN give 0 (as `c = 0`). The default forms `c = 1 − x` (one rounding, so no
    /// gain over [`Pow::pow`]); the crate's tiers override it with a form that keeps the relative
    /// accuracy of a small `x`.
    #[inline]
    #[must_use]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        Self::pow((T::ONE - x).clamp01(), alpha)
    }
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

    /// `exp(α·ln_1p(−x))` (libm): no cancellation in `1 − x`; the product `α·ln_1p(−x)` is
    /// rounded once, so the relative error is about `(3 + |α·ln(1 − x)|)·ε` (a few ulps where the
    /// lobe is not small).
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        if x <= T::ZERO {
            T::ONE
        } else if x < T::ONE {
            (alpha.get() * (-x).ln_1p()).exp()
        } else {
            T::ZERO // x ≥ 1 or NaN
        }
    }
}

/// The fast tier: `c^α = 2^(α·log2 c)` by the crate's own branch-free, vectorisable `log2` and
/// `exp2` polynomials.
///
/// Method: `c = 2^e·(1 + t)` with `1 + t ∈ [√½, √2)` split off by bit operations (subnormal `c`
/// scaled by `2^23` first, exactly); `log2(1 + t) = s·L(s²)` with `s = t/(2 + t)` and `L` of
/// degree 3; `y = α·log2 c`; `y = n + f` with `n` the nearest integer; `2^f = 1 + f·Q(f)` with
/// `Q` of degree 3; `2^n` built from its exponent bits (about 60 SSE2 instructions per 4 lanes). This is Cody and
/// Waite's argument reduction (W. J. Cody, W. Waite, *Software Manual for the Elementary
/// Functions*, 1980) with minimax polynomials for the *relative* error, fitted by Lawson's
/// algorithm in 50-digit arithmetic and rounded to the type (`f64`: `log2` in `s = t/(2 + t)`,
/// degree 6 in `s²`, `exp2` degree 10). No branches, no tables, no FMA: the same result on every
/// target, and slice loops vectorise with SSE2.
///
/// Bound: for `c ∈ [0, 1]` and `α ∈ [0, 10⁶]`, relative error at most
/// [`Fast::MAX_REL_ERROR_F32`] (`f32`) or [`Fast::MAX_REL_ERROR_F64`] (`f64`) wherever the exact
/// `c^α` is at least the flush threshold [`Fast::FLUSH_BELOW_F32`] (`2⁻³²`) or
/// [`Fast::FLUSH_BELOW_F64`] (`2⁻¹⁰²²`); below it the result is exactly `+0`, so the absolute
/// error is below the threshold there and no subnormal is ever produced. The error grows with
/// `|α·log2 c|` (each rounding of `y = α·log2 c` costs `|y|·2⁻²⁴·ln 2` relative); the `f32`
/// threshold `2⁻³²` (invisible in any 8-, 10- or 16-bit output) is what keeps a
/// single-precision evaluation within 1e−5 without double-word arithmetic (the error grows
/// about in proportion to `|y|`, so flushing only below `2⁻¹²⁶` would roughly quadruple it).
///
/// Special values: `c = 0` gives 0 for every `α` (including 0), `c = 1` gives 1, `α = 0` gives 1
/// for `c > 0`, NaN `c` gives 0 (the clamp). Larger `α` than `10⁶` give finite results in
/// `[0, 1]` with a bound that grows in proportion.
///
/// ```
/// use phong::precision::{Fast, Pow};
/// use phong::Exponent;
/// let c = 0.99f32;
/// let alpha = Exponent::new(100.0).unwrap();
/// let exact = 0.99f64.powf(100.0);
/// let fast = f64::from(Fast::pow(c, alpha));
/// assert!((fast - exact).abs() <= Fast::MAX_REL_ERROR_F32 * exact);
/// assert_eq!(Fast::pow(0.0f32, Exponent::new(0.0).unwrap()), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Fast;

impl Fast {
    /// Maximum relative error of the `f32` evaluation where `c^α ≥ FLUSH_BELOW_F32`, for
    /// `c ∈ [0, 1]`, `α ∈ [0, 10⁶]`: measured 7.19e−6 over every `f32` in `(0, 1)` with
    /// exponents aimed at the whole range of `α·log2 c` (`examples/fast_sweep.rs --full`, 1.9e9
    /// points), rounded up; checked against an `f64` reference by `tests/precision.rs` and by
    /// the sweep in CI.
    pub const MAX_REL_ERROR_F32: f64 = 8.0e-6;
    /// Maximum relative error of the `f64` evaluation where `c^α ≥ FLUSH_BELOW_F64`, for
    /// `c ∈ [0, 1]`, `α ∈ [0, 10⁶]` (measured 2.3e−13 by `tests/precision.rs`; the error grows
    /// with `|α·log2 c|` up to 1022).
    pub const MAX_REL_ERROR_F64: f64 = 5.0e-13;
    /// `f32` results whose exact value is below `2⁻³²` are returned as `+0`.
    pub const FLUSH_BELOW_F32: f64 = 1.0 / 4_294_967_296.0;
    /// `f64` results whose exact value is below `2⁻¹⁰²²` (the smallest normal) are `+0`.
    pub const FLUSH_BELOW_F64: f64 = f64::MIN_POSITIVE;
}

impl Pow for Fast {
    const NAME: &'static str = "fast (exp2/log2 polynomial)";

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        c.fast_pow01(alpha.get())
    }

    /// `log2(1 − x)` from an exact reduction of `x` (never forming a rounded `1 − x`), then as
    /// [`Fast::pow`] with a one-degree-higher `exp2` polynomial (1.1e−7 instead of 2.8e−6: this
    /// form is chosen for accuracy at the peak). Within the same bound everywhere (measured
    /// 4.8e−6 by `examples/fast_sweep.rs`), and within 1e−6 near the peak (tested at `α = 10⁴`
    /// on near-mirror configurations).
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        x.fast_pow_one_minus(alpha.get())
    }
}

/// `γₖ = k·u/(1 − k·u)` for `k = N − 1` (0 for `N ≤ 1`), as a constant expression (float
/// arithmetic in a `const fn` needs Rust 1.82; the crate's MSRV is 1.81).
macro_rules! gamma {
    ($n:expr, $u:expr) => {{
        let k = $n.saturating_sub(1) as f64;
        k * $u / (1.0 - k * $u)
    }};
}

/// Small integer exponents by repeated squaring: `c^N`, with `N` fixed by the type (the
/// material's `α` is **ignored**; build it with [`Integer::exponent`] to keep the two equal).
///
/// Method: binary powering, at most `2·log2 N` multiplications, no transcendental function.
/// Bound: each product of `c^a` and `c^b` adds one rounding to the errors of its factors, so the
/// relative error of `c^N` is at most `(N − 1)·u/(1 − (N − 1)·u)` with `u = 2⁻²⁴` (`f32`) or
/// `2⁻⁵³` (`f64`): [`Integer::MAX_REL_ERROR_F32`], [`Integer::MAX_REL_ERROR_F64`] (Higham,
/// *Accuracy and Stability of Numerical Algorithms*, §3.1), for results at least the smallest
/// normal. A subnormal `c` and every intermediate below the smallest normal are flushed to `+0`,
/// so no subnormal is computed or returned; `c = 0` and NaN give 0, `N = 0` gives 1 for `c > 0`.
///
/// ```
/// use phong::precision::{Integer, Pow};
/// type P = Integer<8>;
/// assert_eq!(P::pow(0.5f32, P::exponent()), 1.0 / 256.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Integer<const N: u32>;

impl<const N: u32> Integer<N> {
    /// `(N − 1)·u/(1 − (N − 1)·u)`, `u = 2⁻²⁴`: the relative error bound in `f32` for results
    /// at least `f32::MIN_POSITIVE`.
    pub const MAX_REL_ERROR_F32: f64 = gamma!(N, 1.0 / 16_777_216.0);
    /// As [`Integer::MAX_REL_ERROR_F32`] with `u = 2⁻⁵³`, for `f64`.
    pub const MAX_REL_ERROR_F64: f64 = gamma!(N, 1.0 / 9_007_199_254_740_992.0);

    /// The exponent `N` as a validated [`Exponent`], for the material.
    #[must_use]
    pub fn exponent<T: Float>() -> Exponent<T> {
        Exponent::new(T::from_f64(f64::from(N))).unwrap_or_default()
    }
}

impl<const N: u32> Pow for Integer<N> {
    const NAME: &'static str = "integer (repeated squaring)";

    #[inline]
    fn pow<T: Float>(c: T, _alpha: Exponent<T>) -> T {
        let flush = |x: T| if x >= T::MIN_POSITIVE { x } else { T::ZERO };
        let c = c.clamp01();
        let mut result = T::ONE;
        let mut base = flush(c);
        let mut n = N;
        while n > 0 {
            if n & 1 == 1 {
                result = flush(result * base);
            }
            n >>= 1;
            if n > 0 {
                base = flush(base * base);
            }
        }
        if c > T::ZERO {
            result
        } else {
            T::ZERO
        }
    }
}

/// The spherical-Gaussian tier: `c^α ≈ exp(−α(1 − c))`, evaluated as `2^(α·(c − 1)·log2 e)`
/// with [`Fast`]'s `exp2` polynomial (no logarithm).
///
/// Method: the usual spherical-Gaussian fit of a power-cosine lobe (`ln c ≈ c − 1` near the
/// peak; e.g. Wang et al., "All-Frequency Rendering of Dynamic, Spatially-Varying Reflectance",
/// SIGGRAPH Asia 2009). It always overestimates: `e^(c − 1) ≥ c` (up to the `exp2` polynomial's
/// 2.8e−6 relative). Bound:
/// [`SphericalGaussian::max_abs_error`]. `c = 0` and NaN give 0 (not `e^−α`), `c = 1` gives 1;
/// results below `2⁻³²` (`f32`) are `+0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct SphericalGaussian;

impl SphericalGaussian {
    /// Allowance for the `f32` evaluation (argument rounding, the `exp2` polynomial's 2.8e−6
    /// relative, the `2⁻³²` flush) added to the method's error in [`Self::max_abs_error`].
    pub const EVAL_ABS_ERROR: f64 = 4.0e-6;

    /// The maximum absolute error against `c^α` over `c ∈ [0, 1]`, for `α ≥ 0`:
    /// `e^(−α)` for `α ≤ 1` (the supremum is approached as `c → 0⁺`) and `e^(−1)/α` for `α ≥ 1`
    /// (`α·sup` falls from `e^−1` at `α = 1` towards `2e^−2 ≈ 0.271` as `α → ∞`, the maximum
    /// of `e^(−s)·s²/2` at `s = α(1 − c) = 2`), plus [`Self::EVAL_ABS_ERROR`].
    ///
    /// ```
    /// use phong::precision::SphericalGaussian;
    /// assert!(SphericalGaussian::max_abs_error(1000.0) < 4e-4);
    /// ```
    #[must_use]
    pub fn max_abs_error(alpha: f64) -> f64 {
        let method = if alpha <= 1.0 {
            (-alpha).exp()
        } else {
            (-1.0f64).exp() / alpha
        };
        method + Self::EVAL_ABS_ERROR
    }
}

impl Pow for SphericalGaussian {
    const NAME: &'static str = "spherical Gaussian exp(-a(1-c))";

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        let c = c.clamp01();
        let r = (alpha.get() * (c - T::ONE) * T::LOG2_E).fast_exp2_nonpos();
        if c > T::ZERO {
            r
        } else {
            T::ZERO
        }
    }

    /// `exp(−α·x)` directly: no cancellation at all.
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        let r = (-(alpha.get() * x) * T::LOG2_E).fast_exp2_nonpos();
        let r = if x < T::ONE { r } else { T::ZERO }; // NaN gives 0
        if x > T::ZERO {
            r
        } else if x <= T::ZERO {
            T::ONE
        } else {
            T::ZERO
        }
    }
}

/// Schlick's rational tier: `c^α ≈ c/(α − αc + c)`, evaluated as `c/(α(1 − c) + c)`.
///
/// Method: C. Schlick, "A Fast Alternative to Phong's Specular Model", *Graphics Gems IV*
/// (1994), pp. 385–387. One division, no transcendental function. Bound for `α ≥ 1`:
/// [`Schlick::MAX_ABS_ERROR`] absolute (exact at `α = 1`); below `α = 1` the rational is a poor
/// model (the error tends to 1 as `α → 0`). Cosines and results below the smallest normal are
/// flushed to `+0`; `c = 0` and NaN give 0, `c = 1` and `α = 0` give 1. Non-decreasing in `c`
/// and non-increasing in `α` up to one ulp of rounding (exactly so next to `c = 1`; the fuzzer
/// found a one-ulp reversal for a subnormal `α` near the smallest normal `c`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Schlick;

impl Schlick {
    /// The maximum absolute error against `c^α` over `c ∈ [0, 1]`, `α ≥ 1`: the error grows with
    /// `α` towards `sup_x (1/(1 + x) − e^(−x)) = 0.203632…` (at `x = 2.51286…`, the root of
    /// `eˣ = (1 + x)²`), rounded up with the `f32` evaluation's rounding.
    pub const MAX_ABS_ERROR: f64 = 0.2037;
}

impl Pow for Schlick {
    const NAME: &'static str = "Schlick c/(a(1-c)+c)";

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        let c = c.clamp01();
        let c = if c >= T::MIN_POSITIVE { c } else { T::ZERO };
        let d = alpha.get() * (T::ONE - c) + c;
        let r = c / if c > T::ZERO { d } else { T::ONE };
        if r >= T::MIN_POSITIVE {
            r
        } else {
            T::ZERO
        }
    }

    /// `(1 − x)/(α·x + 1 − x)`: `α·x` keeps the accuracy of a small `x`.
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        let x = if x < T::ZERO { T::ZERO } else { x }; // NaN stays NaN
        let c = T::ONE - x;
        let c = if c >= T::MIN_POSITIVE { c } else { T::ZERO }; // also NaN
        let d = alpha.get() * x + c;
        let r = c / if c > T::ZERO { d } else { T::ONE };
        if r >= T::MIN_POSITIVE {
            r
        } else {
            T::ZERO
        }
    }
}

/// Tier `P` in the near-mirror form: the lobes compute `x = 1 − cos` without cancellation
/// (`1 − n·h = |n − h|²/2`, `1 − v·r = |v − r|²/2`, exact identities for unit vectors) and
/// evaluate `(1 − x)^α` with [`Pow::pow_one_minus`] (for [`Exact`]: `exp(α·ln_1p(−x))`; for
/// [`Fast`]: `log2(1 − x)` by an exact reduction), e.g. `BlinnPhong<NearMirror<Fast>>`.
///
/// Why: a rounded cosine near 1 is off by up to a few `ε/2` in absolute terms, which `α`
/// amplifies (`3e−4` relative at `α = 10⁴` in `f32`); `|n − h|²/2` is accurate relative to the
/// small `1 − cos` itself. Bound: `P`'s bound against the exact `cos^α` of the angle between the
/// given directions, plus about `α·(1 − cos)·4ε` from the vectors' own rounding (under
/// `1e−6` relative at `α = 10⁴` in `f32` for `1 − cos ≤ 10⁻⁴`, tested). Costs a few more
/// operations than the dot product; where `cos ≤ 0` (including the zero `h` of `l = −v`) the
/// lobe is 0 as for the other tiers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NearMirror<P = Exact>(PhantomData<P>);

impl<P: Pow> Pow for NearMirror<P> {
    const NAME: &'static str = "near-mirror";
    const NEAR_MIRROR: bool = true;

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        P::pow(c, alpha)
    }

    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        P::pow_one_minus(x, alpha)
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
