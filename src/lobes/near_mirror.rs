//! `x = 1 − cos` for the near-mirror lobes ([`NearMirror`](crate::precision::NearMirror)),
//! from the vectors the caller gives.
//!
//! `f32`: computed in `f64` from the exact widened inputs, with the exact mirror direction
//! `2(n·l)/(n·n)·n − l` or the exact bisector `l/|l| + v/|v|` and the cosine normalised by the
//! lengths, so neither the `f32` rounding of `reflect` / `halfway` nor the vectors' deviation
//! from unit length enters: `x` is within about `10⁻¹⁶` absolute of the exact `1 − cos` of the
//! given directions, then rounded once to `f32` (relative `2⁻²⁴`). The lengths' reciprocals
//! (square roots) are second-order series about 1, exact to `f64` rounding for vectors within
//! `10⁻⁵` of unit length (the precondition; any `f32` rounding of a unit vector is within
//! `2·10⁻⁷`); far from unit length the result stays finite and the lobe in `[0, 1]`. `f64`: `|a − b|²/2` of the
//! crate's `f64` `reflect` / `halfway` (exact identities for unit vectors; no wider type).
//!
//! Every function returns 1 (a lobe of 0) where the cosine is not positive or is NaN.

use crate::math::Float;
use crate::{Vec3, halfway, reflect};

#[inline(always)]
fn wide<T: Float>(a: Vec3<T>) -> [f64; 3] {
    [a.x.to_f64(), a.y.to_f64(), a.z.to_f64()]
}

#[inline(always)]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `1/√p` for `p = 1 + δ` near 1: `1 − δ/2 + 3δ²/8` (error below `δ³·5/16`, under `10⁻¹⁹` for
/// the `|δ| ≤ 10⁻⁶` of products of `f32`-rounded unit vectors' squared lengths). No square root
/// and no division, so the `f32` lobes stay cheap and vectorise.
#[inline(always)]
fn inv_sqrt_near_one(p: f64) -> f64 {
    let d = p - 1.0;
    1.0 - 0.5 * d + 0.375 * (d * d)
}

/// `1/p` for `p = 1 + δ` near 1: `1 − δ + δ²` (error below `δ³`).
#[inline(always)]
fn inv_near_one(p: f64) -> f64 {
    let d = p - 1.0;
    1.0 - d + d * d
}

/// `1 − a·b/(|a||b|)` in `f64` for near-unit `a`, `b`; 1 where `a·b ≤ 0` or NaN.
#[inline(always)]
fn one_minus_cos64(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = dot(a, b);
    let x = 1.0 - d * inv_sqrt_near_one(dot(a, a) * dot(b, b));
    if d > 0.0 { x } else { 1.0 }
}

/// `1 − cos` of the angle between `a` and `b`, for the Blinn-Phong lobe from a given `h`.
#[inline(always)]
pub(crate) fn one_minus_cos<T: Float>(a: Vec3<T>, b: Vec3<T>) -> T {
    if T::BITS == 32 {
        T::from_f64(one_minus_cos64(wide(a), wide(b)))
    } else {
        let x = (a - b).length_squared() * T::HALF;
        if a.dot(b) > T::ZERO { x } else { T::ONE }
    }
}

/// `1 − cos` of the angle between `v` and the mirror direction of `l` about `n` (Phong).
#[inline(always)]
pub(crate) fn one_minus_cos_mirror<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> T {
    if T::BITS == 32 {
        let (n, l) = (wide(n), wide(l));
        let k = 2.0 * dot(n, l) * inv_near_one(dot(n, n));
        let r = [k * n[0] - l[0], k * n[1] - l[1], k * n[2] - l[2]];
        T::from_f64(one_minus_cos64(wide(v), r))
    } else {
        let r = reflect(l, n);
        let x = (v - r).length_squared() * T::HALF;
        if v.dot(r) > T::ZERO { x } else { T::ONE }
    }
}

/// `1 − cos` of the angle between `n` and the bisector of `l` and `v` (Blinn-Phong from the
/// light and view directions).
#[inline(always)]
pub(crate) fn one_minus_cos_bisector<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) -> T {
    if T::BITS == 32 {
        let (l, v) = (wide(l), wide(v));
        let (il, iv) = (inv_sqrt_near_one(dot(l, l)), inv_sqrt_near_one(dot(v, v)));
        let h = [
            l[0] * il + v[0] * iv,
            l[1] * il + v[1] * iv,
            l[2] * il + v[2] * iv,
        ];
        // |h| = 2cos(θ/2) is not near 1: normalised by a true square root and division.
        let ih = 1.0 / dot(h, h).sqrt();
        let h = [h[0] * ih, h[1] * ih, h[2] * ih];
        // For l = −v, h = 0 and ih = +∞: the components are NaN and one_minus_cos64 gives 1.
        T::from_f64(one_minus_cos64(wide(n), h))
    } else {
        one_minus_cos(n, halfway(l, v))
    }
}
