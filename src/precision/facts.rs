//! What a precision tier guarantees, as data: the bound, the flush rule, monotonicity and the
//! limits, read by the tier's docs, the crate's tests, the fuzz targets and the harnesses.

/// An error bound of the form `|got − exact| ≤ (relative + per_ln·|ln exact|)·exact +
/// absolute`, against the real `c^α` of the given (clamped) cosine (or the real `(1 − x)^α` of
/// the given `x`, for [`Pow::pow_one_minus`](super::Pow::pow_one_minus)).
///
/// `relative` covers the method and its rounding where the result is representable; `per_ln`
/// the rounding of an exponent `y = α·ln c` that a method forms and exponentiates (each
/// rounding of `y` costs `|y|·u` relative, and `|y| = |ln exact|`; 0 for most tiers);
/// `absolute` covers the flush to `+0` below a threshold (or, for the approximations of the
/// lobe's shape, the whole error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// The relative part (dimensionless).
    pub relative: f64,
    /// The absolute part, in units of the result (the result lies in `[0, 1]`).
    pub absolute: f64,
    /// The relative part per unit of `|ln exact|` (dimensionless; 0 unless the method
    /// exponentiates a rounded `α·ln c`).
    pub per_ln: f64,
}

impl Bound {
    /// A purely relative bound plus an absolute allowance `absolute` (e.g. a flush threshold).
    #[must_use]
    pub const fn new(relative: f64, absolute: f64) -> Self {
        Self {
            relative,
            absolute,
            per_ln: 0.0,
        }
    }

    /// The same bound with `per_ln` relative per unit of `|ln exact|` added.
    ///
    /// ```
    /// use phong::precision::Bound;
    /// let b = Bound::new(3e-7, 0.0).with_per_ln(1.2e-7);
    /// let exact = (-50.0f64).exp(); // |ln exact| = 50: allows (3 + 60)·1e-7 relative
    /// assert!(b.allows(exact, exact * (1.0 + 6.2e-6)));
    /// assert!(!b.allows(exact, exact * (1.0 + 6.4e-6)));
    /// ```
    #[must_use]
    pub const fn with_per_ln(mut self, per_ln: f64) -> Self {
        self.per_ln = per_ln;
        self
    }

    /// The allowance `(relative + per_ln·|ln exact|)·|exact| + absolute` at `exact`.
    #[must_use]
    pub fn allowance(&self, exact: f64) -> f64 {
        use crate::Float;
        let e = Float::abs(exact);
        let log = if self.per_ln > 0.0 && e > 0.0 {
            self.per_ln * Float::abs(Float::ln(e))
        } else {
            0.0
        };
        (self.relative + log) * e + self.absolute
    }

    /// Whether `got` is within the bound of `exact` (both as `f64`). NaN `got` is never allowed.
    ///
    /// ```
    /// use phong::precision::Bound;
    /// let b = Bound::new(1e-6, 0.0);
    /// assert!(b.allows(1.0, 1.0 + 1e-6));
    /// assert!(!b.allows(1.0, 1.0 + 2e-6));
    /// assert!(!b.allows(1.0, f64::NAN));
    /// ```
    #[must_use]
    pub fn allows(&self, exact: f64, got: f64) -> bool {
        use crate::Float;
        Float::abs(got - exact) <= self.allowance(exact)
    }
}

/// How far a tier's result may step against monotonicity between two inputs: by at most
/// `floats` representable values, or by `relative_*` of the result (whichever is larger).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reversal {
    /// Representable values of the result type (0 with zero `relative_*`: exactly monotone).
    pub floats: u32,
    /// Relative to the result, for `f32`.
    pub relative_f32: f64,
    /// Relative to the result, for `f64`.
    pub relative_f64: f64,
}

impl Reversal {
    /// No reversal at all.
    pub const NONE: Self = Self::floats(0);

    /// At most `n` representable values.
    #[must_use]
    pub const fn floats(n: u32) -> Self {
        Self {
            floats: n,
            relative_f32: 0.0,
            relative_f64: 0.0,
        }
    }

    /// The allowance as a [`Tolerance`](crate::tolerance::Tolerance) for type `T`.
    #[must_use]
    pub fn tolerance<T: crate::Float>(self) -> crate::tolerance::Tolerance {
        let rel = if T::BITS == 32 {
            self.relative_f32
        } else {
            self.relative_f64
        };
        crate::tolerance::Tolerance::ulps(self.floats as u64).or_rel(rel)
    }
}

/// Monotonicity: `c^α` is non-decreasing in `c` and non-increasing in `α` up to these
/// reversals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Monotone {
    /// Anywhere in `c ∈ [0, 1]` and `α ≥ 0`, between any two inputs.
    pub anywhere: Reversal,
    /// For `c ∈ [1 − 2⁻¹⁰, 1]` (where the lobe's peak is), on the tests' grid of exponents
    /// (every `f32` cosine there against 363 exponents from 0 to `MAX`).
    pub near_one: Reversal,
}

/// What the `α → ∞` limit of a tier is, for `c < 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MirrorLimit {
    /// The tier reaches the mirror limit: `c^α = 0` for every `c < 1` once `α` is large enough
    /// (`α ≥ 10³⁰` in the tests).
    Reached,
    /// The tier only tends to it, as Schlick's rational's `1/(α(1 − c))` tail.
    RationalTail,
}

/// The facts of one tier, as `const`s its docs and the tests share ([`Pow::FACTS`](super::Pow::FACTS)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Facts {
    /// The bound for `f32` (for tiers whose bound depends on `α`, see
    /// [`Pow::bound`](super::Pow::bound)).
    pub bound_f32: Bound,
    /// The bound for `f64`.
    pub bound_f64: Bound,
    /// The bound of [`Pow::pow_one_minus`](super::Pow::pow_one_minus) for `f32`, against the
    /// exact `(1 − x)^α` of the given `x` (for tiers whose bound depends on `α`, see
    /// [`Pow::bound_one_minus`](super::Pow::bound_one_minus)).
    pub one_minus_f32: Bound,
    /// The bound of [`Pow::pow_one_minus`](super::Pow::pow_one_minus) for `f64`.
    pub one_minus_f64: Bound,
    /// `f32` results whose exact value is below this are `+0` (0: the tier does not flush).
    pub flush_below_f32: f64,
    /// `f64` results whose exact value is below this are `+0` (0: the tier does not flush).
    pub flush_below_f64: f64,
    /// Whether the tier can return a subnormal.
    pub subnormal_results: bool,
    /// Whether a subnormal cosine is treated as 0 (so `α = 0` gives 0 there, not 1).
    pub subnormal_cosines_are_zero: bool,
    /// Monotonicity, in representable values of the result.
    pub monotone: Monotone,
    /// The `α → ∞` limit.
    pub mirror_limit: MirrorLimit,
    /// Whether the tier raises to the material's exponent (`false` for
    /// [`Integer`](super::Integer), whose exponent is its type parameter).
    pub uses_exponent: bool,
}
