//! Precision tiers for the specular power `c^α`, chosen by type.
//!
//! A tier is a zero-sized marker implementing [`Pow`]; the specular terms take it as a type
//! parameter (`Phong<Exact>`, `BlinnPhong<Fast>`), so the choice costs nothing at run time and
//! only the chosen tier's code is linked.
//!
//! | tier | method | error bound (the `const` the tier's test checks) |
//! |---|---|---|
//! | [`Faithful`] (default) | `f32`: branch-free `exp2`/`log2` in `f64`, one rounding; `f64`: `libm` | [`Faithful::MAX_ULPS_F32`] ulps of the `f32` result |
//! | [`Exact`] | `libm` `pow` | 1 ulp (libm) |
//! | [`Fast`] | branch-free `exp2`/`log2` polynomials | [`Fast::MAX_REL_ERROR_F32`], [`Fast::MAX_REL_ERROR_F64`] relative, flush below [`Fast::FLUSH_BELOW_F32`] |
//! | [`Integer<N>`] | repeated squaring, exponent `N` fixed by type | [`Integer::MAX_REL_ERROR_F32`] `= (N − 1)·2⁻²⁴` (first order) |
//! | [`SphericalGaussian`] | `exp(−α(1 − c))` | [`SphericalGaussian::max_abs_error`]`(α)` absolute |
//! | [`SchlickPow`] | `c/(α(1 − c) + c)` | [`SchlickPow::MAX_ABS_ERROR`] absolute, for `α ≥ 1` |
//! | [`NearMirror<P>`] | tier `P` on `1 − cos` computed without cancellation (`f32`: in `f64` from the given vectors) | [`Pow::bound`]: `P`'s [`Pow::pow_one_minus`] bound; the lobes add the rounding of `x`, `α·x·u/(1 − x)` relative (at most `u` absolute for `α ≥ 1`): [`NearMirror::lobe_allowance`] |
//!
//! ## Large exponents and the cosine
//! Near the peak the lobe is `c^α = e^(α·ln c) ≈ e^(−α(1 − c))`: an absolute error `δ` in the
//! cosine becomes a relative error of about `α·δ` in the lobe. A cosine computed as a dot product
//! of unit `f32` vectors carries `δ` of a few `ε/2 ≈ 6e−8`, so at `α = 10⁴` the lobe is only good
//! to about `3e−4` relative whatever tier raises it. [`NearMirror<P>`] makes the lobes compute
//! `1 − c` directly (`1 − n·h = |n − h|²/2` for unit vectors, whose rounding is relative to the
//! small result) and raise `(1 − x)^α` without forming `1 − x`.
//!
//! ## Monotonicity
//! `c^α` is non-decreasing in `c` and non-increasing in `α`; no tier is exactly so everywhere,
//! because each result carries its own rounding. Each tier is monotone up to its error: a
//! result can exceed one it should not exceed by [`Exact`]: one ulp; [`Fast`],
//! [`SphericalGaussian`] and `NearMirror<Fast>`: twice the fast kernels' relative bound
//! ([`Fast::MAX_REL_ERROR_F32`], [`Fast::MAX_REL_ERROR_F64`]) plus one ulp; [`SchlickPow`]: `4ε`
//! relative; [`Integer`]: exactly monotone in `c` (a chain of correctly rounded products).
//! Measured by `tests/campaign.rs` on adjacent inputs (one ulp apart in `c` or in `α`): at most
//! one ulp for every tier but Schlick's (two ulps), also next to `c = 1`.
//!
//! ## Denormals
//! The fast tiers ([`Fast`], [`SphericalGaussian`], [`SchlickPow`], [`Integer`] and their
//! [`NearMirror`] forms) never return a subnormal and never compute with one after the input:
//! results below their flush threshold are `+0`. [`Exact`] is `libm` and does not flush.
//! [`Faithful`] does not flush either: in `f32` a subnormal result is rounded once from its
//! normal `f64` value (within the same ulps bound, in units of `2⁻¹⁴⁹`), with no subnormal
//! arithmetic.

mod facts;

pub use facts::{Bound, Facts, MirrorLimit, Monotone, Reversal};

use crate::Exponent;
use crate::math::Float;

mod faithful;
use core::fmt::Debug;
use core::marker::PhantomData;
pub use faithful::Faithful;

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

    /// Whether the batch kernels compute this tier's per-pixel halfway vectors with the
    /// geometry, before their test for chunks whose lobe is dark, rather than after it: `true`
    /// only for [`Fast`], whose cheap `c^α` leaves little for that test to save. It orders the
    /// work and changes no bits: every tier normalises a point light's `l` and the halfway
    /// vector with the same arithmetic (the root and divisions of [`halfway`](crate::halfway)
    /// and [`PointLight::incident_at`](crate::PointLight::incident_at), and their bounds).
    const FAST_GEOMETRY: bool = false;

    /// Whether [`Pow::pow`] of a cosine of `+0` is `+0`, bit for bit, for every exponent
    /// (`α = 0` included), in `f32` and `f64`: then the per-hit sums
    /// ([`Shader::shade_lights`](crate::Shader::shade_lights)) skip the power where the lobe's
    /// clamped cosine is 0 (`v·r ≤ 0` or `n·h ≤ 0`), which gives the bits the power would. Each
    /// of the crate's tiers returns exactly `+0` there (checked against the tier's own
    /// `pow(+0, α)` at every edge exponent by the tiers' test); `false` by default, so a tier
    /// that does not state it is always evaluated.
    const ZERO_AT_ZERO: bool = false;

    /// `z` such that [`Pow::pow`]`(c, α)` in `f32` is `+0` (bits 0) wherever
    /// `α'·(1 − c) ≥ z` (`α'` the [effective exponent](Pow::effective_exponent), the product
    /// computed in `f32`), `∞` where the tier states none (the default). Then the per-hit sums
    /// ([`Shader::shade_lights`](crate::Shader::shade_lights)) leave the power out there, with
    /// the same bits. Derivation for the tiers whose result is within a relative bound of
    /// `c^α'`: `ln c ≤ c − 1`, so `c^α' ≤ e^(−α'(1 − c))`, which at `α'(1 − c) ≥ (k + 2)·ln 2`
    /// is at most `2^−(k+2)`, two binades below `2^−k`, under which every result of the tier
    /// is `+0` (its flush threshold, or half the smallest subnormal); `z` is that rounded up
    /// (the rounding of `1 − c` and of the product is far inside the margin). Checked by the
    /// tiers' test on cosines at and beyond `z` at exponents up to `10⁶`, and against
    /// `(k + 2)·ln 2`.
    const ZERO_BEYOND_F32: f64 = f64::INFINITY;
    /// [`Pow::ZERO_BEYOND_F32`] for `f64`.
    const ZERO_BEYOND_F64: f64 = f64::INFINITY;

    /// What the tier guarantees (bound, flush rule, monotonicity, limits): the one place the
    /// docs, the tests, the fuzz targets and the harnesses read it from.
    const FACTS: Facts;

    /// The error bound for type `T` at exponent `alpha` of what the lobes at this tier
    /// evaluate: [`Pow::pow`] (against the exact `c^α` of the given cosine), except for
    /// [`NearMirror<P>`], whose lobes evaluate [`Pow::pow_one_minus`] and whose bound is
    /// therefore `P`'s [`Pow::bound_one_minus`]. [`Pow::FACTS`]'s bound for `T`, or (for tiers
    /// whose bound depends on `α`) a tighter one at that `α`.
    #[must_use]
    fn bound<T: Float>(alpha: f64) -> Bound {
        let _ = alpha;
        if T::BITS == 32 {
            Self::FACTS.bound_f32
        } else {
            Self::FACTS.bound_f64
        }
    }

    /// The error bound of [`Pow::pow_one_minus`] for type `T` at exponent `alpha`, against the
    /// exact `(1 − x)^α` of the given `x`: [`Pow::FACTS`]'s `one_minus_f32` / `one_minus_f64`,
    /// or (for tiers whose bound depends on `α`) a tighter one at that `α`. For
    /// [`NearMirror<P>`] this is also [`Pow::bound`]: it is what its lobes evaluate.
    #[must_use]
    fn bound_one_minus<T: Float>(alpha: f64) -> Bound {
        let _ = alpha;
        if T::BITS == 32 {
            Self::FACTS.one_minus_f32
        } else {
            Self::FACTS.one_minus_f64
        }
    }

    /// The exponent the tier raises to when the material's is `alpha`: `alpha` itself, except
    /// for a tier whose exponent is fixed by its type ([`Integer<N>`]: `N`, whatever `alpha`;
    /// [`Facts::uses_exponent`] is `false` exactly for such tiers). A reference `c^α` to compare
    /// the tier against is taken at this exponent.
    ///
    /// ```
    /// use phong::precision::{Fast, Integer, Pow};
    /// assert_eq!(Fast::effective_exponent(100.0), 100.0);
    /// assert_eq!(Integer::<8>::effective_exponent(100.0), 8.0);
    /// ```
    #[must_use]
    fn effective_exponent(alpha: f64) -> f64 {
        alpha
    }

    /// `c^α` for `c ∈ [0, 1]`.
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T;

    /// `(1 − x)^α` for `x = 1 − c` given directly, `x ∈ [0, 1]`: `x ≤ 0` gives 1 (as `c = 1`),
    /// `x ≥ 1` and NaN give 0 (as `c = 0`). The default forms `c = 1 − x` (one rounding, so no
    /// gain over [`Pow::pow`], and `α·u` relative more error: a tier that keeps it states
    /// `FACTS.one_minus_*` accordingly); the crate's tiers override it with a form that keeps
    /// the relative accuracy of a small `x`, within [`Pow::bound_one_minus`].
    #[inline]
    #[must_use]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        Self::pow((T::ONE - x).clamp01(), alpha)
    }
}

/// `k` such that every result of tier `P` in `T` below `2^−k` is `+0`: the tier's flush
/// threshold, else half the smallest subnormal (`2^−150` for `f32`, `2^−1075` for `f64`).
pub(crate) fn zero_below_log2<P: Pow, T: Float>() -> f64 {
    let flush = if T::BITS == 32 {
        P::FACTS.flush_below_f32
    } else {
        P::FACTS.flush_below_f64
    };
    if flush > 0.0 {
        -Float::log2(flush)
    } else if T::BITS == 32 {
        150.0
    } else {
        1075.0
    }
}

/// The cosine below which tier `P` raises to exactly `+0` at exponent `alpha`, or 0 where there
/// is no such cosine worth testing (`α = 0`, a tier that never returns 0, the near-mirror form).
///
/// For every `c` in `[0, cut)`, `P::pow(c, alpha)` is `+0`: `cut` is at most
/// `2^(−(k + 1)/α')` (α' the effective exponent), where every result below `2^−k` is `+0` (`k`
/// from the tier's flush threshold, else the type's: a result below half the smallest
/// subnormal rounds to 0), so the exact `c^α'` there is below `2^−(k+1)`, a binade under the
/// threshold, far more than any tier's error; and `P::pow(cut, alpha)` itself is checked to be
/// `+0` (else 0 is returned). The batch kernels use it to leave out a chunk's lobe when every
/// pixel of the chunk is below it, bit-equal to evaluating it (a `+0` lobe adds `+0`). One
/// `exp2` and one `P::pow`: computed once per call, not per pixel.
#[must_use]
pub(crate) fn zero_cut<P: Pow, T: Float>(alpha: Exponent<T>) -> T {
    let a = P::effective_exponent(alpha.get().to_f64());
    if P::NEAR_MIRROR || a.is_nan() || a <= 0.0 {
        return T::ZERO;
    }
    let k = zero_below_log2::<P, T>();
    // Lowered by two ulps of `T`: more than the error of `exp2` and of the rounding to `T`.
    let t = T::from_f64(Float::exp2(-(k + 1.0) / a) * (1.0 - 2.0 * T::EPSILON.to_f64()));
    if t > T::ZERO && P::pow(t, alpha) == T::ZERO {
        t
    } else {
        T::ZERO
    }
}

/// Whether [`Pow::pow`]`(c, alpha)` is known to be `+0` for the clamped cosine `c` without
/// evaluating it: `c = +0` at a tier with [`Pow::ZERO_AT_ZERO`], or `α'·(1 − c)` at least the
/// tier's [`Pow::ZERO_BEYOND_F32`] / [`Pow::ZERO_BEYOND_F64`]. A few instructions against the
/// power's dozens; the per-hit sums leave the power out where it is `true`.
#[inline(always)]
#[must_use]
pub(crate) fn pow_is_zero<P: Pow, T: Float>(c: T, alpha: Exponent<T>) -> bool {
    let z = if T::BITS == 32 {
        P::ZERO_BEYOND_F32
    } else {
        P::ZERO_BEYOND_F64
    };
    let a = if P::FACTS.uses_exponent {
        alpha.get()
    } else {
        T::from_f64(P::effective_exponent(0.0))
    };
    // `a ≥ z` first: `1 − c ≤ 1`, so below it the product never reaches `z`, and the test
    // of the exponent alone is the same for every light of a call.
    let z = T::from_f64(z);
    (P::ZERO_AT_ZERO && c <= T::ZERO) || (z < T::INFINITY && a >= z && (T::ONE - c) * a >= z)
}

/// The exact tier: `libm`'s `pow`, within 1 ulp of the correctly rounded `c^α` (measured in the
/// crate's reference tests against an `f64` evaluation for `f32`).
///
/// `c = 0` or NaN gives 0; `α = 0` gives 1 for `c > 0`. Results below the smallest subnormal
/// round to 0; results in the subnormal range are returned as such (this tier does not flush).
/// Not exactly monotone: two results each within 1 ulp can reverse by one ulp between adjacent
/// inputs (`f32`: `c = 0x0da24260 → 0x0da24261` at `α = 0x3cc821d7` steps the result down
/// from `0x3e3d67f8` to `0x3e3d67f7`), so it is monotone up to one ulp.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Exact;

impl Pow for Exact {
    const NAME: &'static str = "exact (libm pow)";
    const ZERO_AT_ZERO: bool = true;
    /// `2^−152` (`f32`) and `2^−1077` (`f64`): below the smallest subnormal's half.
    const ZERO_BEYOND_F32: f64 = 106.0;
    const ZERO_BEYOND_F64: f64 = 747.0;
    const FACTS: Facts = Facts {
        // 1 ulp of the result is at most 2⁻²³ (2⁻⁵²) of it; below the smallest normal, one
        // subnormal step.
        bound_f32: Bound::new(1.0 / 8_388_608.0, 1.401_298_464_324_817e-45),
        bound_f64: Bound::new(1.0 / 4_503_599_627_370_496.0, 5e-324),
        // `exp(α·ln_1p(−x))`: `ln_1p` within 1 ulp (relative `ε`) and the product's rounding
        // (`ε/2`) cost `1.5ε·|y|` relative, `y = α·ln(1 − x) = ln` of the result; `exp`'s 1 ulp
        // and the second-order terms are within `2ε`; one subnormal step below the smallest
        // normal.
        one_minus_f32: Bound::new(2.0 / 8_388_608.0, 1.401_298_464_324_817e-45)
            .with_per_ln(1.5 / 8_388_608.0),
        one_minus_f64: Bound::new(2.0 / 4_503_599_627_370_496.0, 5e-324)
            .with_per_ln(1.5 / 4_503_599_627_370_496.0),
        flush_below_f32: 0.0,
        flush_below_f64: 0.0,
        subnormal_results: true,
        subnormal_cosines_are_zero: false,
        monotone: Monotone {
            anywhere: Reversal::floats(1),
            near_one: Reversal::NONE,
        },
        mirror_limit: MirrorLimit::Reached,
        uses_exponent: true,
    };

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        if c > T::ZERO {
            c.powf(alpha.get())
        } else {
            T::ZERO
        }
    }

    /// `exp(α·ln_1p(−x))` (libm): no cancellation in `1 − x`. The exponent `y = α·ln_1p(−x)`
    /// carries `ln_1p`'s 1 ulp and the product's rounding, which `exp` turns into a relative
    /// error of `1.5ε·|y|`, with `|y| = |ln result|`: the bound is
    /// `(2 + 1.5·|ln result|)·ε` relative (`ε = T::EPSILON`; `FACTS.one_minus_f32`,
    /// `one_minus_f64`), a few ulps where the lobe is not small, 133 `f32` ulps relative at the
    /// smallest normal result. Loose by about half: `libm`'s `ln_1p` and `exp` are well inside
    /// their 1-ulp worst case, and the largest error measured per unit of `|y|` is `0.84ε`
    /// (`tests/it/tight_bounds.rs`).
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
/// [`Fast::FLUSH_BELOW_F64`] (`2⁻¹⁰²²`) by a relative margin of the bound, `FLUSH·(1 + MAX_REL)`;
/// where it is below `FLUSH·(1 − MAX_REL)` the result is exactly `+0`; in between, where the
/// computed `α·log2 c` decides, it is either. So the absolute error is below the threshold
/// where the result is flushed, and no subnormal is ever produced. The error grows with
/// `|α·log2 c|` (each rounding of `y = α·log2 c` costs `|y|·2⁻²⁴·ln 2` relative); the `f32`
/// threshold `2⁻³²` (invisible in any 8-, 10- or 16-bit output) is what keeps a
/// single-precision evaluation within 1e−5 without double-word arithmetic (the error grows
/// about in proportion to `|y|`, so flushing only below `2⁻¹²⁶` would roughly quadruple it).
///
/// Special values: `c = 0` gives 0 for every `α` (including 0), `c = 1` gives 1, `α = 0` gives 1
/// for `c > 0`, NaN `c` gives 0 (the clamp). Larger `α` than `10⁶` give finite results in
/// `[0, 1]` within the same bound: where a result is kept, `|y| = |α·log2 c|` is at most the
/// flush exponent (32, or 1022 for `f64`) whatever `α`, and the error grows with `|y|`, not
/// `α` (checked up to `α = T::MAX` at the tight inputs of `tests/it/tight_bounds.rs`). Monotone up to twice the relative bound
/// (each result is within it of the monotone `c^α`); one-ulp reversals between adjacent
/// exponents occur, also next to `c = 1` (`c = 0x3f7fdeff`, `α = 0x43fcc000 → 0x43fcc001`).
///
/// The geometry (a point light's `l`, the halfway vector) is every tier's; only the order of
/// the batches' work differs ([`Pow::FAST_GEOMETRY`]).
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
    /// points), rounded up; checked against an `f64` reference by `tests/it/precision.rs` and by
    /// the sweep in CI.
    pub const MAX_REL_ERROR_F32: f64 = 8.0e-6;
    /// Maximum relative error of the `f64` evaluation where `c^α ≥ FLUSH_BELOW_F64`, for
    /// `c ∈ [0, 1]`, `α ∈ [0, 10⁶]` (measured 2.3e−13 by `tests/it/precision.rs`; the error grows
    /// with `|α·log2 c|` up to 1022).
    pub const MAX_REL_ERROR_F64: f64 = 5.0e-13;
    /// `f32` results whose exact value is below `2⁻³²` are returned as `+0` (the kernels'
    /// one definition, `Float::FAST_FLUSH_BELOW` for `f32`).
    ///
    /// ```
    /// use phong::precision::{Fast, Pow};
    /// use phong::{Exponent, Float};
    /// assert_eq!(Fast::FLUSH_BELOW_F32, 2f64.powi(-32));
    /// assert_eq!(Fast::FLUSH_BELOW_F32, f64::from(<f32 as Float>::FAST_FLUSH_BELOW));
    /// // 0.5^31 is kept, 0.5^33 flushed.
    /// assert_eq!(Fast::pow(0.5f32, Exponent::new(31.0).unwrap()), 2f32.powi(-31));
    /// assert_eq!(Fast::pow(0.5f32, Exponent::new(33.0).unwrap()), 0.0);
    /// ```
    pub const FLUSH_BELOW_F32: f64 = crate::math::FLUSH_BELOW_F32 as f64;
    /// `f64` results whose exact value is below `2⁻¹⁰²²` (the smallest normal) are `+0`.
    ///
    /// ```
    /// use phong::precision::{Fast, Pow};
    /// use phong::{Exponent, Float};
    /// assert_eq!(Fast::FLUSH_BELOW_F64, 2f64.powi(-1022));
    /// assert_eq!(Fast::FLUSH_BELOW_F64, <f64 as Float>::FAST_FLUSH_BELOW);
    /// assert!(Fast::pow(0.5f64, Exponent::new(1021.0).unwrap()) > 0.0);
    /// assert_eq!(Fast::pow(0.5f64, Exponent::new(1023.0).unwrap()), 0.0);
    /// ```
    pub const FLUSH_BELOW_F64: f64 = crate::math::FLUSH_BELOW_F64;
}

impl Pow for Fast {
    const NAME: &'static str = "fast (exp2/log2 polynomial)";
    const ZERO_AT_ZERO: bool = true;
    /// Two binades below the flush thresholds `2⁻³²` and `2⁻¹⁰²²`.
    const ZERO_BEYOND_F32: f64 = 24.0;
    const ZERO_BEYOND_F64: f64 = 710.0;
    const FAST_GEOMETRY: bool = true;
    const FACTS: Facts = Facts {
        bound_f32: Bound::new(Fast::MAX_REL_ERROR_F32, Fast::FLUSH_BELOW_F32),
        bound_f64: Bound::new(Fast::MAX_REL_ERROR_F64, Fast::FLUSH_BELOW_F64),
        one_minus_f32: Bound::new(Fast::MAX_REL_ERROR_F32, Fast::FLUSH_BELOW_F32),
        one_minus_f64: Bound::new(Fast::MAX_REL_ERROR_F64, Fast::FLUSH_BELOW_F64),
        flush_below_f32: Fast::FLUSH_BELOW_F32,
        flush_below_f64: Fast::FLUSH_BELOW_F64,
        subnormal_results: false,
        subnormal_cosines_are_zero: false,
        monotone: Monotone {
            anywhere: Reversal {
                floats: 1,
                relative_f32: 2.0 * Fast::MAX_REL_ERROR_F32,
                relative_f64: 2.0 * Fast::MAX_REL_ERROR_F64,
            },
            near_one: Reversal::floats(1),
        },
        mirror_limit: MirrorLimit::Reached,
        uses_exponent: true,
    };

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        c.fast_pow01(alpha.get())
    }

    /// `log2(1 − x)` from an exact reduction of `x` (never forming a rounded `1 − x`), then as
    /// [`Fast::pow`] with a one-degree-higher `exp2` polynomial (1.1e−7 instead of 2.8e−6: this
    /// form is chosen for accuracy at the peak). Within the same bound everywhere (measured
    /// 4.8e−6 by `examples/fast_sweep.rs`), and within `1.2·10⁻⁶` near the peak (the rounding of
    /// `y = α·log2(1 − x)`, `|y|·u·ln 2` for `|y| ≤ 30`; tested at `α = 10⁴`
    /// on near-mirror configurations).
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        x.fast_pow_one_minus(alpha.get())
    }
}

/// `γₖ = k·u/(1 − k·u)` for `k = n − 1` (0 for `n ≤ 1`).
const fn gamma(n: u32, u: f64) -> f64 {
    let k = n.saturating_sub(1) as f64;
    k * u / (1.0 - k * u)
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
    pub const MAX_REL_ERROR_F32: f64 = gamma(N, 1.0 / 16_777_216.0);
    /// As [`Integer::MAX_REL_ERROR_F32`] with `u = 2⁻⁵³`, for `f64`.
    pub const MAX_REL_ERROR_F64: f64 = gamma(N, 1.0 / 9_007_199_254_740_992.0);

    /// `N·u/(1 − N·u)`, `u = 2⁻²⁴`: the relative error bound of [`Pow::pow_one_minus`] in `f32`
    /// against the exact `(1 − x)^N` for results at least `f32::MIN_POSITIVE` (one rounding more
    /// than [`Integer::MAX_REL_ERROR_F32`]: `(1 − x)` itself is generally not representable, so
    /// even `N = 1` is only correctly rounded).
    pub const MAX_REL_ERROR_ONE_MINUS_F32: f64 = gamma(N + 1, 1.0 / 16_777_216.0);
    /// As [`Integer::MAX_REL_ERROR_ONE_MINUS_F32`] with `u = 2⁻⁵³`, for `f64`.
    pub const MAX_REL_ERROR_ONE_MINUS_F64: f64 = gamma(N + 1, 1.0 / 9_007_199_254_740_992.0);

    /// The exponent `N` as a validated [`Exponent`], for the material.
    #[must_use]
    pub fn exponent<T: Float>() -> Exponent<T> {
        Exponent::new(T::from_f64(f64::from(N))).unwrap_or_default()
    }
}

impl<const N: u32> Pow for Integer<N> {
    const NAME: &'static str = "integer (repeated squaring)";
    const ZERO_AT_ZERO: bool = true;
    /// Two binades below the flush threshold, the smallest normal.
    const ZERO_BEYOND_F32: f64 = 89.0;
    const ZERO_BEYOND_F64: f64 = 710.0;
    const FACTS: Facts = Facts {
        bound_f32: Bound::new(Self::MAX_REL_ERROR_F32, MIN_POSITIVE_F32),
        bound_f64: Bound::new(Self::MAX_REL_ERROR_F64, f64::MIN_POSITIVE),
        one_minus_f32: Bound::new(Self::MAX_REL_ERROR_ONE_MINUS_F32, MIN_POSITIVE_F32),
        one_minus_f64: Bound::new(Self::MAX_REL_ERROR_ONE_MINUS_F64, f64::MIN_POSITIVE),
        flush_below_f32: MIN_POSITIVE_F32,
        flush_below_f64: f64::MIN_POSITIVE,
        subnormal_results: false,
        subnormal_cosines_are_zero: true,
        // Each product and each flush is monotone in its operands.
        monotone: Monotone {
            anywhere: Reversal::NONE,
            near_one: Reversal::NONE,
        },
        mirror_limit: MirrorLimit::Reached,
        uses_exponent: false,
    };

    /// `N`: the material's exponent is ignored.
    fn effective_exponent(_alpha: f64) -> f64 {
        f64::from(N)
    }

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
        if c > T::ZERO { result } else { T::ZERO }
    }

    /// `(1 − x)^N` with `1 − x` as the exact sum `hi + lo` (`hi = 1 − x` rounded, `lo =
    /// (1 − hi) − x` exact by Fast2Sum), `hi^N` by repeated squaring and the first-order
    /// correction `N·lo·hi^(N−1)` added last: within [`Integer::MAX_REL_ERROR_ONE_MINUS_F32`]
    /// (`f32`) or [`Integer::MAX_REL_ERROR_ONE_MINUS_F64`] (`f64`) of the exact `(1 − x)^N` for
    /// results at least the smallest normal (`N = 1` gives the correctly rounded `1 − x`; the
    /// dropped second-order term is below `(N·u)²`). `x ≤ 0` gives 1, `x ≥ 1` and NaN give 0;
    /// results below the smallest normal give `+0`.
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        let xc = if x > T::ZERO { x } else { T::ZERO }; // NaN gives 0 here, masked below
        let xc = if xc < T::ONE { xc } else { T::ONE };
        let hi = T::ONE - xc;
        let lo = (T::ONE - hi) - xc; // exact (Fast2Sum, |1| ≥ |x|)
        let p = Self::pow(hi, alpha);
        let n = T::from_f64(f64::from(N));
        let hi_safe = if hi > T::ZERO { hi } else { T::ONE };
        let corr = n * lo * (p / hi_safe);
        let r = p + corr;
        let r = if r >= T::MIN_POSITIVE { r } else { T::ZERO };
        let r = if r < T::ONE { r } else { T::ONE };
        if x <= T::ZERO {
            T::ONE
        } else if x < T::ONE {
            r
        } else {
            T::ZERO // x ≥ 1 or NaN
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
/// results below `2⁻³²` (`f32`) are `+0`. Monotone up to twice [`Fast`]'s relative bound (its
/// `exp2` is [`Fast`]'s): one-ulp reversals occur between adjacent exponents.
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
    const ZERO_AT_ZERO: bool = true;
    const FACTS: Facts = Facts {
        // The largest of `max_abs_error` (at α = 1); `bound` gives the one at each α.
        bound_f32: Bound::new(0.0, 0.367_879_441_171_442_33 + Self::EVAL_ABS_ERROR),
        bound_f64: Bound::new(0.0, 0.367_879_441_171_442_33 + Self::EVAL_ABS_ERROR),
        // `exp(−α·x)` is the same approximation of `(1 − x)^α` as of `c^α`, with fewer roundings.
        one_minus_f32: Bound::new(0.0, 0.367_879_441_171_442_33 + Self::EVAL_ABS_ERROR),
        one_minus_f64: Bound::new(0.0, 0.367_879_441_171_442_33 + Self::EVAL_ABS_ERROR),
        // The rest is `Fast`'s, whose `exp2` this tier is: its flush, its monotonicity up to
        // twice its relative bound, the mirror limit.
        ..Fast::FACTS
    };

    fn bound<T: Float>(alpha: f64) -> Bound {
        Bound::new(0.0, Self::max_abs_error(alpha))
    }

    fn bound_one_minus<T: Float>(alpha: f64) -> Bound {
        Self::bound::<T>(alpha)
    }

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        let c = c.clamp01();
        let r = (alpha.get() * (c - T::ONE) * T::LOG2_E).fast_exp2_nonpos();
        if c > T::ZERO { r } else { T::ZERO }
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
/// [`SchlickPow::MAX_ABS_ERROR`] absolute (exact at `α = 1`); below `α = 1` the rational is a poor
/// model (the error tends to 1 as `α → 0`). Cosines and results below the smallest normal are
/// flushed to `+0`; `c = 0` and NaN give 0, `c = 1` and `α = 0` give 1. Non-decreasing in `c`
/// and non-increasing in `α` up to `4ε` relative (each result carries four roundings of the
/// rational): two-ulp reversals occur, e.g. `f32` `c = 0x3d93d393 → 0x3d93d394` at
/// `α = 0x3c264a2c` steps the result down from `0x3f6274b9` to `0x3f6274b7`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct SchlickPow;

impl SchlickPow {
    /// The maximum absolute error against `c^α` over `c ∈ [0, 1]`, `α ≥ 1`: the error grows with
    /// `α` towards `sup_x (1/(1 + x) − e^(−x)) = 0.203632…` (at `x = 2.51286…`, the root of
    /// `eˣ = (1 + x)²`), rounded up with the `f32` evaluation's rounding.
    pub const MAX_ABS_ERROR: f64 = 0.2037;
}

impl Pow for SchlickPow {
    const NAME: &'static str = "Schlick c/(a(1-c)+c)";
    const ZERO_AT_ZERO: bool = true;
    const FACTS: Facts = Facts {
        bound_f32: Bound::new(0.0, Self::MAX_ABS_ERROR),
        bound_f64: Bound::new(0.0, Self::MAX_ABS_ERROR),
        one_minus_f32: Bound::new(0.0, Self::MAX_ABS_ERROR),
        one_minus_f64: Bound::new(0.0, Self::MAX_ABS_ERROR),
        flush_below_f32: MIN_POSITIVE_F32,
        flush_below_f64: f64::MIN_POSITIVE,
        subnormal_results: false,
        subnormal_cosines_are_zero: true,
        monotone: Monotone {
            anywhere: Reversal {
                floats: 0,
                relative_f32: 4.0 * f32::EPSILON as f64,
                relative_f64: 4.0 * f64::EPSILON,
            },
            near_one: Reversal::NONE,
        },
        mirror_limit: MirrorLimit::RationalTail,
        uses_exponent: true,
    };

    /// [`SchlickPow::MAX_ABS_ERROR`] for `α ≥ 1`; below, the rational is a poor model and only
    /// the trivial bound 1 holds.
    fn bound<T: Float>(alpha: f64) -> Bound {
        Bound::new(
            0.0,
            if alpha >= 1.0 {
                Self::MAX_ABS_ERROR
            } else {
                1.0
            },
        )
    }

    fn bound_one_minus<T: Float>(alpha: f64) -> Bound {
        Self::bound::<T>(alpha)
    }

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        let c = c.clamp01();
        let c = if c >= T::MIN_POSITIVE { c } else { T::ZERO };
        let d = alpha.get() * (T::ONE - c) + c;
        let r = c / if c > T::ZERO { d } else { T::ONE };
        if r >= T::MIN_POSITIVE { r } else { T::ZERO }
    }

    /// `(1 − x)/(α·x + 1 − x)`: `α·x` keeps the accuracy of a small `x`.
    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        let x = if x < T::ZERO { T::ZERO } else { x }; // NaN stays NaN
        let c = T::ONE - x;
        let c = if c >= T::MIN_POSITIVE { c } else { T::ZERO }; // also NaN
        let d = alpha.get() * x + c;
        let r = c / if c > T::ZERO { d } else { T::ONE };
        if r >= T::MIN_POSITIVE { r } else { T::ZERO }
    }
}

/// Tier `P` in the near-mirror form: the lobes compute `x = 1 − cos` without cancellation
/// (`1 − n·h = |n − h|²/2`, `1 − v·r = |v − r|²/2`, exact identities for unit vectors) and
/// evaluate `(1 − x)^α` with [`Pow::pow_one_minus`] (for [`Exact`]: `exp(α·ln_1p(−x))`; for
/// [`Fast`]: `log2(1 − x)` by an exact reduction), e.g. `BlinnPhong<NearMirror<Fast>>`.
///
/// Why: a rounded cosine near 1 is off by up to a few `ε/2` in absolute terms, which `α`
/// amplifies (`3e−4` relative at `α = 10⁴` in `f32`). For `f32` vectors the lobes compute
/// `x = 1 − cos` in `f64` from the vectors the caller gives (the exact mirror direction of `l`
/// about `n` for Phong, the exact bisector of `l` and `v` for Blinn-Phong in a
/// [`Shader`](crate::Shader), the cosine normalised by the lengths), so neither the rounding of
/// `reflect` / `halfway` nor the vectors' deviation from unit length is amplified; `x` is then
/// rounded once to `f32`. For `f64` vectors `x = |v − r|²/2` or `|n − h|²/2`.
///
/// Bound, against the exact `cos^α = (1 − x)^α` of the angle between the given directions
/// ([`NearMirror::lobe_allowance`]), with `u = 2⁻²⁴` (`f32`): `P`'s own bound for
/// `(1 − x)^α` ([`Pow::bound_one_minus`], which is this tier's [`Pow::bound`]: relative, plus
/// `per_ln·|ln lobe|` for `libm`'s form, absolute below a flush threshold), plus the rounding of
/// `x` to `f32`. That rounding is relative `u` of `x` (half an ulp of an `x` just above a power
/// of two is `u·x`, not `u·x/2`) and changes the lobe by at most `α·x·u·cos^(α−1)`: relative
/// `α·x·u/(1 − x)`, absolute at most `u` for `α ≥ 1` (since `α·x·cos^(α−1) ≤ 1`) and `u^α`
/// below (Hölder), which is what holds where the lobe is small (where `cos` is near 0 no
/// formula keeps a relative bound: the rounding of `x` is relative to 1, not to `cos`). `x`
/// itself, computed in `f64`, is within `2⁻⁵⁰` absolute of the exact `1 − cos` before that
/// rounding, which adds `α·2⁻⁵⁰/(1 − x)` relative: only huge exponents see it. Where the lobe
/// is at least `10⁻⁹` at `α = 10⁴` (`α·x ≤ 20.7`) the rounding of `x` alone is up to
/// `1.24·10⁻⁶`: tested end to end from `f32` unit vectors against mpmath lobes
/// (`tests/it/near_mirror.rs`), within `1.3·10⁻⁶` relative for `NearMirror<Faithful>` and
/// `2.5·10⁻⁶` for `NearMirror<Fast>` and `NearMirror<Exact>` (measured 1.10e−6 and 2.33e−6 at
/// `x` just above `2⁻⁹`), and at the tight inputs of `tests/it/tight_bounds.rs`. Costs a few more
/// operations than the dot product (in `f32`: about 30 `f64` operations, no square root or
/// division); where `cos ≤ 0` (including the zero `h` of `l = −v`) the lobe is 0 as for the
/// other tiers. `f64`: `x = |v − r|²/2` of the crate's `reflect` / `halfway` (`|n − h|²/2` of
/// a given `h`), no rounding of `x` to a narrower type; the bound is `P`'s
/// [`Pow::bound_one_minus`] plus the lobe's change `exact·expm1(α·Δx/(1 − x))` where `x` moves
/// by `Δx = 4ε·x` from a given `h` (the subtractions, squares and sum, and the vectors'
/// deviation from unit length, all relative to `x`) and by `Δx = 2ε·√(2x) + 4ε·x` through
/// `reflect` or `halfway` (their roundings, about `1.5ε` per vector, enter through the
/// difference `|v − r| = √(2x)`), `ε = 2⁻⁵²`. `tests/it/near_mirror_f64.rs` checks it against
/// double-double lobes at `x` just above each `2⁻ᵏ`, `k = 1 … 50`, exponents `10⁻³` to `MAX`:
/// reached 0.40 (given `h`), 0.30 (`reflect`) and 0.28 (`halfway`); loose because it adds the
/// worst case of every rounding, which random directions do not align.
///
/// Huge exponents: the other tiers see a rounded cosine, which is 1 or at most `1 − ε/2`, so at
/// `α = 1e30` or `MAX` their lobes are the mirror limit 0 or 1. This form gives `(1 − x)^α` for
/// its `x`, which is within about `10⁻¹⁶` absolute of the exact `1 − cos` (`f32`, computed in
/// `f64`) or `ε·x` relative (`f64`): where `α·10⁻¹⁶` is large the result is `(1 − x)^α` of that
/// `x`, in `[0, 1]` and never NaN, but no longer the exact lobe (`f32`, `α = MAX`, `n = v = z`,
/// `l = (0, 1e-19, 1)`: `x` rounds to 0 and the lobe is 1, the mirror limit; the exact value is
/// `e^(−1.7) ≈ 0.18`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NearMirror<P = Exact>(PhantomData<P>);

impl<P: Pow> NearMirror<P> {
    /// The `f32` near-mirror lobes' (`Phong<NearMirror<P>>`, `BlinnPhong<NearMirror<P>>`)
    /// absolute error bound where the exact lobe of the given directions is `exact` at exponent
    /// `alpha` (the effective exponent, [`Pow::effective_exponent`]): `P`'s
    /// [`Pow::bound_one_minus`] allowance at `exact` plus the rounding of `x = 1 − cos` (see
    /// [`NearMirror`]), `min(exact·expm1(α·(u·x + 2⁻⁵⁰)/(1 − x)), cap)` with `u = 2⁻²⁴`,
    /// `x = 1 − exact^(1/α)` and `cap = u + α·2⁻⁵⁰` for `α ≥ 1`, `(u + 2⁻⁵⁰)^α` below.
    ///
    /// ```
    /// use phong::precision::{Exact, NearMirror, Pow};
    /// // α = 10⁴, a lobe of 3.2e-9 (x ≈ 2⁻⁹): the rounding of x allows about 1.2e-6 of it,
    /// // on top of Exact's own (2 + 1.5·|ln lobe|)·ε.
    /// let (alpha, lobe) = (1e4, 3.2e-9);
    /// let own = Exact::bound_one_minus::<f32>(alpha).allowance(lobe);
    /// let x_part = NearMirror::<Exact>::lobe_allowance(alpha, lobe) - own;
    /// assert!(x_part > 1.1e-6 * lobe && x_part < 1.3e-6 * lobe);
    /// ```
    #[must_use]
    pub fn lobe_allowance(alpha: f64, exact: f64) -> f64 {
        const U: f64 = 1.0 / 16_777_216.0;
        const X_ERROR: f64 = 1.0 / 1_125_899_906_842_624.0; // 2⁻⁵⁰
        let own = P::bound_one_minus::<f32>(alpha).allowance(exact);
        let cap = if alpha >= 1.0 {
            U + alpha * X_ERROR
        } else {
            Float::powf(U + X_ERROR, alpha)
        };
        let x_part = if exact > 0.0 && alpha > 0.0 {
            let x = -Float::exp_m1(Float::ln(exact) / alpha);
            let rel = Float::exp_m1(alpha * (U * x + X_ERROR) / (1.0 - x));
            let r = exact * rel;
            if r < cap { r } else { cap }
        } else {
            cap
        };
        own + x_part
    }
}

impl<P: Pow> Pow for NearMirror<P> {
    const NAME: &'static str = "near-mirror";
    const NEAR_MIRROR: bool = true;
    /// `P`'s: [`Pow::pow`] is `P`'s own (the lobes raise [`Pow::pow_one_minus`] instead).
    const ZERO_AT_ZERO: bool = P::ZERO_AT_ZERO;
    const ZERO_BEYOND_F32: f64 = P::ZERO_BEYOND_F32;
    const ZERO_BEYOND_F64: f64 = P::ZERO_BEYOND_F64;
    /// `P`'s facts, with the bound of what this form evaluates: `P`'s
    /// [`Pow::pow_one_minus`] bound (which also holds for [`Pow::pow`], `P`'s own).
    const FACTS: Facts = Facts {
        bound_f32: P::FACTS.one_minus_f32,
        bound_f64: P::FACTS.one_minus_f64,
        ..P::FACTS
    };

    /// `P`'s [`Pow::bound_one_minus`]: the lobes at this tier evaluate `P::pow_one_minus`.
    fn bound<T: Float>(alpha: f64) -> Bound {
        P::bound_one_minus::<T>(alpha)
    }

    fn bound_one_minus<T: Float>(alpha: f64) -> Bound {
        P::bound_one_minus::<T>(alpha)
    }

    fn effective_exponent(alpha: f64) -> f64 {
        P::effective_exponent(alpha)
    }

    #[inline]
    fn pow<T: Float>(c: T, alpha: Exponent<T>) -> T {
        P::pow(c, alpha)
    }

    #[inline]
    fn pow_one_minus<T: Float>(x: T, alpha: Exponent<T>) -> T {
        P::pow_one_minus(x, alpha)
    }
}

/// `f32::MIN_POSITIVE` as `f64`.
const MIN_POSITIVE_F32: f64 = 1.175_494_350_822_287_5e-38;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::{TierVisitor, for_each_tier};

    /// `zero_cut`: below it every tier's `c^α` is `+0` (at the cut's predecessor and at 4096
    /// cosines spread geometrically over `(0, cut)`), and it is not needlessly low: for the
    /// tiers that reach 0, at least `2^(−(k + 2)/α')`, one binade under the threshold it aims
    /// for (`k` as in its docs).
    fn cut_holds<P: Pow, T: Float>() {
        for a in [1.0, 5.0, 10.0, 40.0, 100.0, 1e3, 1e4, 1e6, 1e10, 1e30] {
            let alpha = Exponent::new(T::from_f64(a)).unwrap();
            let cut = zero_cut::<P, T>(alpha);
            if cut == T::ZERO {
                continue;
            }
            assert!(cut < T::ONE, "{} at {a}", P::NAME);
            let below = T::from_f64(cut.to_f64() * (1.0 - T::EPSILON.to_f64()));
            assert_eq!(P::pow(below, alpha).to_bits_u64(), 0, "{} at {a}", P::NAME);
            for i in 1..4096 {
                let c = T::from_f64(cut.to_f64() * Float::exp2(-(i as f64) / 64.0));
                assert_eq!(
                    P::pow(c, alpha).to_bits_u64(),
                    0,
                    "{} at {a}, c {c:?}",
                    P::NAME
                );
            }
            let k = zero_below_log2::<P, T>();
            let a = P::effective_exponent(a);
            // Less the cut's own lowering by two ulps (and one of rounding).
            let slack = 1.0 + 4.0 * T::EPSILON.to_f64();
            assert!(
                cut.to_f64() * slack >= Float::exp2(-(k + 2.0) / a),
                "{} at {a}",
                P::NAME
            );
        }
    }

    struct CutHolds;
    impl TierVisitor for CutHolds {
        fn visit<P: Pow>(&mut self) {
            cut_holds::<P, f32>();
            cut_holds::<P, f64>();
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn zero_cut_is_below_every_nonzero_result() {
        for_each_tier(&mut CutHolds);
    }

    /// `Pow::ZERO_AT_ZERO` is what the tier computes: a tier that states it gives `+0` (bits
    /// 0) for a cosine of `+0` at every edge exponent, `f32` and `f64`; and every tier of the
    /// registry states it (the per-hit sums skip the power at a zero cosine for each).
    #[test]
    fn zero_at_zero_is_the_tiers_own_value() {
        struct Check(usize);
        impl TierVisitor for Check {
            fn visit<P: Pow>(&mut self) {
                fn each<P: Pow, T: Float>() {
                    for a in crate::edge::exponents::<T>() {
                        let alpha = Exponent::saturating(a);
                        let r = P::pow(T::ZERO, alpha);
                        assert_eq!(r.to_bits_u64(), 0, "{} at α = {a:?}: {r:?}", P::NAME);
                    }
                }
                assert!(P::ZERO_AT_ZERO, "{} does not state ZERO_AT_ZERO", P::NAME);
                each::<P, f32>();
                each::<P, f64>();
                self.0 += 1;
            }
        }
        let mut c = Check(0);
        for_each_tier(&mut c);
        assert!(c.0 >= 7, "{}", c.0);
    }

    /// `Pow::ZERO_BEYOND_*`: at least `(k + 2)·ln 2` (`k` of [`zero_below_log2`]), and
    /// wherever [`pow_is_zero`] says so the tier's own `pow` is `+0`: at the largest cosines it
    /// accepts (found by bisection on the floats, and the 64 floats below), at 256 cosines
    /// spread below them, and at `c = 0`, for exponents from just above `z` to `10⁶`, `f32`
    /// and `f64`; and it accepts something wherever `z` is finite.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn zero_beyond_is_the_tiers_own_value() {
        struct Check(usize);
        impl TierVisitor for Check {
            fn visit<P: Pow>(&mut self) {
                fn each<P: Pow, T: Float>() -> usize {
                    let from_bits = |b: u64| -> T {
                        if T::BITS == 32 {
                            T::from_f64(f64::from(f32::from_bits(b as u32)))
                        } else {
                            T::from_f64(f64::from_bits(b))
                        }
                    };
                    let z = if T::BITS == 32 {
                        P::ZERO_BEYOND_F32
                    } else {
                        P::ZERO_BEYOND_F64
                    };
                    if z == f64::INFINITY {
                        return 0;
                    }
                    let k = zero_below_log2::<P, T>();
                    assert!(
                        z >= (k + 2.0) * core::f64::consts::LN_2,
                        "{} {z} {k}",
                        P::NAME
                    );
                    let mut hits = 0;
                    for a in [1.001, 1.1, 2.0, 5.0, 30.0, 1e3, 1e4] {
                        let alpha = Exponent::saturating(T::from_f64(z * a).min(T::from_f64(1e6)));
                        // The largest c it accepts: bisection on the bits of c in [0, 1].
                        let (mut lo, mut hi) = (0u64, T::ONE.to_bits_u64());
                        if !pow_is_zero::<P, T>(T::ZERO, alpha) {
                            continue;
                        }
                        while hi - lo > 1 {
                            let mid = lo + (hi - lo) / 2;
                            if pow_is_zero::<P, T>(from_bits(mid), alpha) {
                                lo = mid
                            } else {
                                hi = mid
                            }
                        }
                        let top = lo;
                        let cs = (0..64)
                            .map(|d| top.saturating_sub(d))
                            .chain((0..256).map(|j| top / 256 * j));
                        for bits in cs {
                            let c = from_bits(bits);
                            if pow_is_zero::<P, T>(c, alpha) {
                                let r = P::pow(c, alpha);
                                assert_eq!(
                                    r.to_bits_u64(),
                                    0,
                                    "{} c = {c:?} α = {alpha:?}: {r:?}",
                                    P::NAME
                                );
                                hits += 1;
                            }
                        }
                    }
                    assert!(hits > 1000, "{} {hits}", P::NAME);
                    hits
                }
                self.0 += each::<P, f32>() + each::<P, f64>();
            }
        }
        let mut c = Check(0);
        for_each_tier(&mut c);
        assert!(c.0 > 10_000, "{}", c.0);
    }

    /// The tiers the batch kernels skip dark chunks for have a cut at the usual exponents, and
    /// the others none (the near-mirror form, which does not raise a cosine).
    #[test]
    fn zero_cut_where_expected() {
        let a = Exponent::new(100.0f32).unwrap();
        assert!(zero_cut::<Faithful, f32>(a) > 0.35);
        assert!(zero_cut::<Fast, f32>(a) > 0.79);
        assert!(zero_cut::<Exact, f32>(a) > 0.35);
        assert_eq!(zero_cut::<NearMirror<Faithful>, f32>(a), 0.0);
        assert_eq!(zero_cut::<Faithful, f32>(Exponent::new(0.0).unwrap()), 0.0);
    }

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
