//! Double-`f64` references (error-free transformations), for checks whose reference must not
//! share the crate's roundings: the length of a vector to about `2⁻¹⁰⁰` relative, and `c^α`,
//! `(1 − x)^α`, `exp` and `ln` in double-double arithmetic for the `f64` bounds.

use phong::Vec3;

/// `(hi, lo)` with `hi + lo = a + b` exactly (Knuth's TwoSum).
#[must_use]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// The real length of an `f64` vector as `(s, corr, scale)`: `(s + corr)/scale` is the length
/// to about `2⁻¹⁰⁰` relative, with `scale` the power of two that puts the largest component's
/// exponent at 0 (so `s` is in `[1, 4)`, and no square under- or overflows).
#[must_use]
pub fn length_dd(v: Vec3<f64>) -> (f64, f64, f64) {
    let m = v.x.abs().max(v.y.abs()).max(v.z.abs());
    let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let scale = f64::from(-e).exp2();
    let (mut hi, mut lo) = (0.0, 0.0);
    for c in v.to_array() {
        let c = c * scale;
        let p = c * c;
        let pe = c.mul_add(c, -p);
        let (s, e1) = two_sum(hi, p);
        hi = s;
        lo += e1 + pe;
    }
    let (hi, lo) = two_sum(hi, lo);
    let s = hi.sqrt();
    let p = s * s;
    let pe = s.mul_add(s, -p);
    let corr = ((hi - p) - pe + lo) / (2.0 * s);
    (s, corr, scale)
}

/// `(hi, lo)` with `hi + lo = a + b`, for `|a| ≥ |b|` (Dekker's FastTwoSum).
#[must_use]
pub fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// The sum of two double-doubles, to about `2⁻¹⁰⁶` relative.
#[must_use]
pub fn add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (s, e) = two_sum(a.0, b.0);
    fast_two_sum(s, e + a.1 + b.1)
}

/// The product of two double-doubles, to about `2⁻¹⁰⁶` relative (fused multiply-add).
#[must_use]
pub fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let p = a.0 * b.0;
    let e = a.0.mul_add(b.0, -p);
    fast_two_sum(p, e + a.0 * b.1 + a.1 * b.0)
}

const LN2: (f64, f64) = (core::f64::consts::LN_2, 2.319_046_813_846_299_6e-17);
/// exp of a double-double, to about 2⁻¹⁰⁰ relative (as a double-double, unscaled by 2^k:
/// returns (m, k) with exp = m·2^k).
#[must_use]
pub fn exp(z: (f64, f64)) -> ((f64, f64), i32) {
    let k = (z.0 / LN2.0).round();
    let r = add(z, mul((-k, 0.0), LN2));
    let s = (r.0 / 1024.0, r.1 / 1024.0);
    // expm1(s) by Taylor to s^9.
    let mut term = s;
    let mut e = s;
    for i in 2..=10 {
        term = mul(term, s);
        term = (term.0 / f64::from(i), term.1 / f64::from(i)); // not exact, ~1e-32 rel of a tiny term
        e = add(e, term);
    }
    for _ in 0..10 {
        e = add(add(e, e), mul(e, e));
    }
    (add((1.0, 0.0), e), k as i32)
}
/// `1/a` for a positive double-double, to about `2⁻¹⁰⁰` relative (one Newton step).
#[must_use]
pub fn recip(a: (f64, f64)) -> (f64, f64) {
    let q = 1.0 / a.0;
    let r = add((1.0, 0.0), mul((-q, 0.0), a)); // 1 − a·q, small
    add((q, 0.0), mul((q, 0.0), r))
}
/// ln of a positive double-double `a`, as a double-double: `y0 = ln(a.hi)` corrected by
/// one Newton step on `exp` (`t = a·e^(−y0) − 1`, `ln(1 + t) ≈ t − t²/2 + t³/3`).
#[must_use]
pub fn ln(a: (f64, f64)) -> (f64, f64) {
    let y0 = a.0.ln();
    let (m, k) = exp((-y0, 0.0));
    // e^(−y0) = m·2^k with |k| ≤ 1100: scale in two steps (each exact).
    let (s1, s2) = (f64::from(k / 2).exp2(), f64::from(k - k / 2).exp2());
    let em = (m.0 * s1 * s2, m.1 * s1 * s2);
    let am = mul(a, (m.0, m.1));
    let am = (am.0 * s1 * s2, am.1 * s1 * s2);
    let _ = em;
    let t = add(am, (-1.0, 0.0));
    let t = t.0 + t.1;
    let corr = t - t * t / 2.0 + t * t * t / 3.0;
    add((y0, 0.0), (corr, 0.0))
}
/// ln(1 − x) for f64 x in [0, 1), as a double-double.
#[must_use]
pub fn ln_1m(x: f64) -> (f64, f64) {
    ln(two_sum(1.0, -x))
}
/// c^α as a double-double, for f64 c in (0, 1].
#[must_use]
pub fn pow(c: f64, alpha: f64) -> (f64, f64) {
    if c <= 0.0 {
        return (0.0, 0.0);
    }
    if alpha == 0.0 {
        return (1.0, 0.0);
    }
    let y = mul(ln((c, 0.0)), (alpha, 0.0));
    from_log(y)
}
/// `e^y` as `(hi, lo)`; `lo` is 0 where the result is below `2⁻⁹⁶⁰` (scaling it would
/// underflow), where `hi` carries the one rounding.
#[must_use]
pub fn from_log(y: (f64, f64)) -> (f64, f64) {
    if y.0 < -800.0 || y.0.is_nan() {
        return (0.0, 0.0);
    }
    let (m, k) = exp(y);
    let (s1, s2) = (f64::from(k / 2).exp2(), f64::from(k - k / 2).exp2());
    if k > -900 {
        (m.0 * s1 * s2, m.1 * s1 * s2)
    } else {
        ((m.0 + m.1) * s1 * s2, 0.0)
    }
}
/// (1 − x)^α as a double-double (to about 2⁻¹⁰⁰ relative).
#[must_use]
pub fn pow_1m(x: f64, alpha: f64) -> (f64, f64) {
    if x <= 0.0 {
        return (1.0, 0.0);
    }
    if x >= 1.0 {
        return (0.0, 0.0);
    }
    if alpha == 0.0 {
        return (1.0, 0.0);
    }
    from_log(mul(ln_1m(x), (alpha, 0.0)))
}
