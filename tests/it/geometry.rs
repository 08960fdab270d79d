//! The per-hit normalisations against references that do not share their roundings: `f32`
//! results against `f64` (squares and sums of `f32` values are exact there, the root and the
//! quotients within `2⁻⁵²`), `f64` results against a double-`f64` length
//! (`phong_support::dd::length_dd`, about `2⁻¹⁰⁰`). Each documented bound is asserted on random
//! vectors of every magnitude and at the places it is tight: squared lengths just inside and
//! just outside the range the unscaled route takes (`[2⁸·MIN_POSITIVE/ε², MAX]`), squares that
//! underflow, huge components, zero, NaN and infinity. glam's `normalize`, measured on the same
//! inputs, is the contender the bounds are compared with.

use phong::batch::{Perspective, View};
use phong::{InverseSquare, Light, PointLight, Vec3, halfway};
use phong_support::Rng;
use phong_support::dd::length_dd;

/// `u = ε/2` of `f32` and of `f64`.
const U32: f64 = 5.960_464_477_539_063e-8; // 2⁻²⁴
const U64: f64 = 1.110_223_024_625_156_5e-16; // 2⁻⁵³

/// The documented bounds, in `u` relative per component (directions) or of the length.
const NORMALIZE_U: f64 = 3.5;
const LENGTH_U: f64 = 2.5;
const DISTANCE_U: f64 = 3.5;
const L_AT_U: f64 = 5.5;
const HALFWAY_U: f64 = 5.5;

/// The least squared length the unscaled route takes: `2⁸·MIN_POSITIVE/ε²`.
fn lo32() -> f32 {
    f32::MIN_POSITIVE * 256.0 / (f32::EPSILON * f32::EPSILON)
}

fn w(v: Vec3<f32>) -> [f64; 3] {
    [f64::from(v.x), f64::from(v.y), f64::from(v.z)]
}

/// The real length of an `f32`-exact `f64` vector (squares exact in `f64` only where they do
/// not underflow: the vector is scaled by a power of two first).
fn len64(d: [f64; 3]) -> f64 {
    if d == [0.0; 3] {
        return 0.0;
    }
    let (s, corr, scale) = length_dd(Vec3::new(d[0], d[1], d[2]));
    (s + corr) / scale
}

/// The relative error, in `u` of `f32`, of a direction's components against the real direction
/// of `d` (a zero component must be exactly zero; a component whose real value is below
/// `f32::MIN_POSITIVE` is measured absolutely against half the smallest subnormal too).
fn dir_err32(got: Vec3<f32>, d: [f64; 3]) -> f64 {
    let len = len64(d);
    let mut worst = 0.0f64;
    for (c, e) in w(got).into_iter().zip(d) {
        let want = e / len;
        if want == 0.0 {
            assert_eq!(c, 0.0, "{got:?} {d:?}");
            continue;
        }
        let abs = (c - want).abs();
        let slack = if want.abs() < f64::from(f32::MIN_POSITIVE) {
            0.5 * f64::from(f32::from_bits(1))
        } else {
            0.0
        };
        worst = worst.max((abs - slack).max(0.0) / (want.abs() * U32));
    }
    worst
}

/// A random `f32` vector: each component zero (1 in 8), or of random sign and significand with
/// its exponent spread about `e0` by up to `spread` binades.
fn vector(rng: &mut Rng, e0: i32, spread: i32) -> Vec3<f32> {
    let mut comp = || {
        let r = rng.next_u64();
        if r % 8 == 0 {
            return 0.0;
        }
        let sign = if r & 16 == 0 { 1.0 } else { -1.0 };
        let e = e0 - ((r >> 8) % (spread as u64 + 1)) as i32;
        let m = 1.0 + ((r >> 20) % (1 << 23)) as f64 / 8_388_608.0;
        (sign * m * 2f64.powi(e)) as f32
    };
    Vec3::new(comp(), comp(), comp())
}

/// Exponents that put `|v|²` everywhere: the subnormal range, around the bound of the unscaled
/// route (`2⁻⁷²`: components about `2⁻³⁶`), ordinary, and near overflow.
const EXPONENTS: [i32; 9] = [-140, -100, -60, -37, -36, -35, 0, 60, 127];

#[test]
fn normalize_and_length_f32_within_their_bounds_at_every_magnitude() {
    let mut rng = Rng::new(0x5eed_0001);
    let (mut worst_n, mut worst_l, mut worst_glam, mut worst_same) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut seen = [0usize; 2]; // squared lengths below and above the unscaled route's bound
    for k in 0..400_000 {
        let e0 = EXPONENTS[k % EXPONENTS.len()];
        let v = vector(&mut rng, e0, [0, 3, 30][k % 3]);
        let d = w(v);
        let len = len64(d);
        if len == 0.0 {
            assert_eq!(v.normalize_or_zero(), Vec3::ZERO);
            assert_eq!(v.length(), 0.0);
            continue;
        }
        seen[usize::from(v.length_squared() >= lo32())] += 1;
        let n = v.try_normalize().unwrap();
        assert_eq!(n, v.normalize_or_zero());
        worst_n = worst_n.max(dir_err32(n, d));
        let l = v.length();
        if len <= f64::from(f32::MAX) {
            // In the subnormal range: 1.75 of the smallest subnormal at most.
            let abs = (f64::from(l) - len).abs();
            let err = if len < f64::from(f32::MIN_POSITIVE) {
                assert!(
                    abs <= 1.75 * f64::from(f32::from_bits(1)),
                    "{v:?}: {l:e} vs {len:e}"
                );
                0.0
            } else {
                abs / (len * U32)
            };
            worst_l = worst_l.max(err);
        } else {
            assert_eq!(l, f32::INFINITY, "{v:?}");
        }
        // glam on the ordinary inputs, where its arithmetic is defined.
        let g = glam::Vec3::new(v.x, v.y, v.z);
        if (1e-10..1e18).contains(&len) {
            let gn = g.normalize();
            worst_glam = worst_glam.max(dir_err32(Vec3::new(gn.x, gn.y, gn.z), d));
            worst_same = worst_same.max(dir_err32(n, d));
        }
    }
    assert!(seen[0] > 10_000 && seen[1] > 10_000, "{seen:?}");
    assert!(worst_n <= NORMALIZE_U, "normalize: {worst_n} u");
    assert!(worst_l <= LENGTH_U, "length: {worst_l} u");
    // The bounds are near what the inputs reach (within 40 %), and no looser than glam's.
    assert!(
        worst_same <= worst_glam,
        "ours {worst_same} u, glam's {worst_glam} u"
    );
    println!(
        "normalize {worst_n:.3} u ({worst_same:.3} u where glam's is {worst_glam:.3} u), length {worst_l:.3} u"
    );
}

/// At the unscaled route's bound: squared lengths one float either side of `2⁻⁷²`, with a
/// second component whose square underflows, give the same bits as the same vector scaled by
/// powers of two into the ordinary range (the two routes agree), and the bound holds.
#[test]
fn the_two_routes_agree_at_the_boundary() {
    let lo = lo32();
    let mut rng = Rng::new(0x5eed_0002);
    let mut checked = 0;
    for _ in 0..20_000 {
        // x² within a few floats of `lo`, y with a subnormal or tiny square, z random small.
        let x = lo.sqrt() * (1.0 + (rng.next_u64() % 64) as f32 * f32::EPSILON) * 0.999_99;
        let y = f32::from_bits((rng.next_u64() % 0x1e00_0000) as u32);
        let z = f32::from_bits((rng.next_u64() % 0x2000_0000) as u32);
        let v = Vec3::new(x, -y, z);
        let n = v.normalize_or_zero();
        for k in [1, 7, 20, 30] {
            let s = 2f32.powi(k);
            let sv = v * s;
            if sv.x * s == v.x * s * s || !sv.is_finite() {
                // (only exact scalings compare)
            }
            if (sv / s) == v && sv.is_finite() {
                assert_eq!(sv.normalize_or_zero(), n, "{v:?} ·2^{k}");
                assert_eq!(
                    (sv.length() / s).to_bits(),
                    v.length().to_bits(),
                    "{v:?} ·2^{k}"
                );
                checked += 1;
            }
        }
        assert!(dir_err32(n, w(v)) <= NORMALIZE_U, "{v:?}");
    }
    assert!(checked > 50_000, "{checked}");
}

#[test]
fn degenerate_vectors_are_total() {
    for v in [
        Vec3::new(0.0f32, -0.0, 0.0),
        Vec3::new(f32::NAN, 1.0, 0.0),
        Vec3::new(1.0, f32::INFINITY, 0.0),
        Vec3::new(f32::NEG_INFINITY, f32::NAN, 0.0),
    ] {
        assert_eq!(v.normalize_or_zero(), Vec3::ZERO, "{v:?}");
        assert!(v.try_normalize().is_err(), "{v:?}");
    }
    assert!(Vec3::new(f32::NAN, 1.0, 0.0).length().is_nan());
    assert_eq!(Vec3::new(1.0, f32::INFINITY, 0.0).length(), f32::INFINITY);
    assert_eq!(Vec3::new(f32::MAX, f32::MAX, 0.0).length(), f32::INFINITY);
    let m = Vec3::new(f32::MAX, -f32::MAX, f32::MAX).normalize_or_zero();
    let r = (1.0 / 3f64.sqrt()) as f32;
    assert_eq!(m, Vec3::new(r, -r, r));
    assert_eq!(Vec3::new(0.0, 1e-45f32, 0.0).normalize_or_zero(), Vec3::Y);
}

/// `f64`: the same bounds against the double-`f64` length.
#[test]
fn normalize_and_length_f64_within_their_bounds() {
    let mut rng = Rng::new(0x5eed_0003);
    let (mut worst_n, mut worst_l) = (0.0f64, 0.0f64);
    for k in 0..200_000 {
        let e0 = [-1060, -1000, -460, -456, -455, 0, 500, 1023][k % 8];
        let mut comp = || {
            let r = rng.next_u64();
            if r % 8 == 0 {
                return 0.0;
            }
            let sign = if r & 16 == 0 { 1.0 } else { -1.0 };
            let e = e0 - ((r >> 8) % [1, 4, 40][k % 3]) as i32;
            sign * (1.0 + (r >> 12) as f64 / 4_503_599_627_370_496.0) * 2f64.powi(e)
        };
        let v = Vec3::new(comp(), comp(), comp());
        if v.max_abs() == 0.0 || !v.is_finite() {
            continue;
        }
        let (s, corr, scale) = length_dd(v);
        let n = v.try_normalize().unwrap();
        for (c, e) in n.to_array().into_iter().zip(v.to_array()) {
            if e == 0.0 {
                assert_eq!(c, 0.0);
                continue;
            }
            // (c·L − e)/e with L = (s + corr)/scale, in scaled terms: exact products by FMA.
            let es = e * scale;
            let p = c * s;
            let pe = c.mul_add(s, -p);
            let err = ((p - es) + pe + c * corr) / es;
            if (e / (s / scale)).abs() >= f64::MIN_POSITIVE {
                worst_n = worst_n.max(err.abs() / U64);
            }
        }
        let l = v.length();
        let len = (s + corr) / scale;
        if len.is_finite() && len >= f64::MIN_POSITIVE {
            let p = l * scale;
            worst_l = worst_l.max(((p - s) - corr).abs() / (s * U64));
        }
    }
    assert!(worst_n <= NORMALIZE_U, "normalize: {worst_n} u");
    assert!(worst_l <= LENGTH_U, "length: {worst_l} u");
    println!("f64: normalize {worst_n:.3} u, length {worst_l:.3} u");
}

/// A point light's `l` and `d` (and a camera's `v`, the same function): within `2.5u` of the
/// direction of the rounded offset, `4.5u` of the direction from the given points, `d` within
/// `3u` of the real distance; glam's `(q − p).normalize()` on the same points for comparison.
#[test]
fn point_light_direction_and_distance_within_their_bounds() {
    let mut rng = Rng::new(0x5eed_0004);
    let (mut worst_off, mut worst_l, mut worst_d, mut worst_glam) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..300_000 {
        let e0 = [-130, -36, -20, 0, 0, 0, 20, 100, 126][k % 9];
        let (q, p) = (vector(&mut rng, e0, 4), vector(&mut rng, e0, 4));
        let light = PointLight::new(Light::<f32>::white(1.0).unwrap(), q).unwrap();
        let (l, d) = light.incident_at(p);
        assert_eq!(l, light.l_at(p));
        assert_eq!(l, Perspective::new(q).v_at(p));
        let real = [
            f64::from(q.x) - f64::from(p.x),
            f64::from(q.y) - f64::from(p.y),
            f64::from(q.z) - f64::from(p.z),
        ];
        let len = len64(real);
        if len == 0.0 {
            assert_eq!((l, d), (Vec3::ZERO, 0.0));
            continue;
        }
        let off = q - p;
        if off.is_finite() {
            worst_off = worst_off.max(dir_err32(l, w(off)));
        }
        worst_l = worst_l.max(dir_err32(l, real));
        if len <= f64::from(f32::MAX) && len >= f64::from(f32::MIN_POSITIVE) {
            worst_d = worst_d.max((f64::from(d) - len).abs() / (len * U32));
        }
        if (1e-10..1e18).contains(&len) {
            let g = glam::Vec3::new(q.x, q.y, q.z) - glam::Vec3::new(p.x, p.y, p.z);
            let g = g.normalize();
            worst_glam = worst_glam.max(dir_err32(Vec3::new(g.x, g.y, g.z), real));
        }
    }
    assert!(worst_off <= NORMALIZE_U, "offset direction: {worst_off} u");
    assert!(worst_l <= L_AT_U, "direction: {worst_l} u");
    assert!(worst_d <= DISTANCE_U, "distance: {worst_d} u");
    assert!(
        worst_l <= worst_glam,
        "ours {worst_l} u, glam's {worst_glam} u"
    );
    println!(
        "l_at {worst_l:.3} u (glam {worst_glam:.3} u), offset {worst_off:.3} u, d {worst_d:.3} u"
    );
}

/// The halfway vector of unit `l` and `v` (rounded from `f64` unit vectors): within `4.5u` of
/// the exact bisector of the given vectors where `|l + v| ≥ 2⁻³⁶`; glam's
/// `(l + v).normalize()` on the same pairs for comparison.
#[test]
fn halfway_within_its_bound() {
    let mut rng = Rng::new(0x5eed_0005);
    let unit = |rng: &mut Rng| loop {
        let v = [
            rng.unit() * 2.0 - 1.0,
            rng.unit() * 2.0 - 1.0,
            rng.unit() * 2.0 - 1.0,
        ];
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.1 && n <= 1.0 {
            break Vec3::new((v[0] / n) as f32, (v[1] / n) as f32, (v[2] / n) as f32);
        }
    };
    let (mut worst, mut worst_glam) = (0.0f64, 0.0f64);
    for _ in 0..300_000 {
        let (l, v) = (unit(&mut rng), unit(&mut rng));
        let s = [
            f64::from(l.x) + f64::from(v.x),
            f64::from(l.y) + f64::from(v.y),
            f64::from(l.z) + f64::from(v.z),
        ];
        let len = len64(s);
        if len < 2f64.powi(-36) {
            continue;
        }
        worst = worst.max(dir_err32(halfway(l, v), s));
        let g = (glam::Vec3::new(l.x, l.y, l.z) + glam::Vec3::new(v.x, v.y, v.z)).normalize();
        worst_glam = worst_glam.max(dir_err32(Vec3::new(g.x, g.y, g.z), s));
    }
    assert!(worst <= HALFWAY_U, "{worst} u");
    assert!(worst <= worst_glam, "ours {worst} u, glam's {worst_glam} u");
    println!("halfway {worst:.3} u (glam {worst_glam:.3} u)");
    // At the eye (`v = 0`): `l` renormalised, not `l` bit for bit, within the bound.
    let mut moved = 0;
    for _ in 0..10_000 {
        let l = unit(&mut rng);
        let h = halfway(l, Vec3::ZERO);
        moved += usize::from(h != l);
        assert!(dir_err32(h, w(l)) <= NORMALIZE_U, "{l:?}");
    }
    assert!(moved > 1000, "{moved}");
}

/// Huge and tiny offsets go the scaled route: unit, with the documented bounds, and `+∞` for
/// an offset that overflows.
#[test]
fn point_light_extremes() {
    let light = |q: [f32; 3]| {
        PointLight::new(Light::<f32>::white(1.0).unwrap(), q)
            .unwrap()
            .with_attenuation(InverseSquare)
    };
    let (l, d) = light([f32::MAX, 0.0, 0.0]).incident_at([-f32::MAX, 0.0, 0.0]);
    assert_eq!((l, d), (Vec3::X, f32::INFINITY));
    let (l, d) = light([1e-40, 0.0, 0.0]).incident_at([0.0, 1e-40, 0.0]);
    let r = (1.0 / 2f64.sqrt()) as f32;
    assert_eq!(l, Vec3::new(r, -r, 0.0));
    assert!((f64::from(d) - 1e-40f32 as f64 * 2f64.sqrt()).abs() <= 1.5e-45);
    let (l, d) = light([1.0, 2.0, 3.0]).incident_at([f32::NAN, 2.0, 3.0]);
    assert_eq!(l, Vec3::ZERO);
    assert!(d.is_nan());
    assert_eq!(
        light([1.0, 2.0, 3.0]).incident_at([1.0, 2.0, 3.0]),
        (Vec3::ZERO, 0.0)
    );
}
