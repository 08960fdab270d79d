//! Double-`f64` references (error-free transformations), for checks whose reference must not
//! share the crate's roundings: the length of a vector to about `2⁻¹⁰⁰` relative.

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
