//! The rounding-error models behind the tests' tolerances (round to nearest, no FMA), after
//! N. J. Higham, *Accuracy and Stability of Numerical Algorithms* (2002), §3.1.

use phong::Float;

/// The unit roundoff `u = ε/2` of `T` (`2⁻²⁴` for `f32`, `2⁻⁵³` for `f64`).
#[must_use]
pub fn unit_roundoff<T: Float>() -> f64 {
    T::EPSILON.to_f64() / 2.0
}

/// Higham's `γ_k = k·u/(1 − k·u)` for a unit roundoff `u`: the relative error bound of `k`
/// successive roundings.
#[must_use]
pub fn gamma(k: f64, u: f64) -> f64 {
    k * u / (1.0 - k * u)
}

/// The smallest subnormal of `T`: the absolute rounding unit where a result underflows.
#[must_use]
pub fn tiny<T: Float>() -> f64 {
    (T::MIN_POSITIVE * T::EPSILON).to_f64()
}

/// A bound on `|x^α − y^α|` for cosines `x, y ∈ [lo, hi] ⊆ [0, 1]` at most `dc` apart (the
/// error of a lobe whose cosine is off by `dc`): by the mean value theorem `α·hi^(α−1)·dc` for
/// `α ≥ 1`; for `α < 1` the Hölder bound `dc^α`, or `α·lo^(α−1)·dc` where `lo > 0` and that is
/// smaller; never more than 1.
#[must_use]
pub fn pow_spread(alpha: f64, lo: f64, hi: f64, dc: f64) -> f64 {
    let b = if alpha >= 1.0 {
        alpha * Float::powf(hi, alpha - 1.0) * dc
    } else {
        let holder = Float::powf(dc, alpha);
        if lo > 0.0 {
            holder.min(alpha * Float::powf(lo, alpha - 1.0) * dc)
        } else {
            holder
        }
    };
    b.min(1.0)
}
