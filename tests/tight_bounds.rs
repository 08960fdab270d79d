//! Every documented bound at the inputs where rounding costs most, against a reference at
//! least twice as precise as the type (`f64` for `f32`, double-double for `f64`): `x = 1 − cos`
//! just above each power of two, squares and products that underflow or overflow, a point
//! light at, next to and far from the surface point, cones from hard-edged to wider than a
//! hemisphere, the smallest and largest exponent each tier accepts; and the regression cases
//! of claims that did not hold there.
//!
//! ```sh
//! cargo test --release --test tight_bounds -- --nocapture
//! ```
//! prints, per bound, the largest error found as a fraction of its allowance.
use phong::precision::*;
use phong::registry::{for_each_tier, TierVisitor};
use phong::{Exponent, Float};

mod dd {
    /// (hi, lo) = a + b exactly.
    pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
        let s = a + b;
        let bb = s - a;
        (s, (a - (s - bb)) + (b - bb))
    }
    pub fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
        let s = a + b;
        (s, b - (s - a))
    }
    pub fn add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let (s, e) = two_sum(a.0, b.0);
        fast_two_sum(s, e + a.1 + b.1)
    }
    pub fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let p = a.0 * b.0;
        let e = a.0.mul_add(b.0, -p);
        fast_two_sum(p, e + a.0 * b.1 + a.1 * b.0)
    }
    const LN2: (f64, f64) = (core::f64::consts::LN_2, 2.319_046_813_846_299_6e-17);
    /// exp of a double-double, to about 2⁻¹⁰⁰ relative (as a double-double, unscaled by 2^k:
    /// returns (m, k) with exp = m·2^k).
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
    /// ln of a positive double-double `a`, as a double-double: `y0 = ln(a.hi)` corrected by
    /// one Newton step on `exp` (`t = a·e^(−y0) − 1`, `ln(1 + t) ≈ t − t²/2 + t³/3`).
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
    pub fn ln_1m(x: f64) -> (f64, f64) {
        ln(two_sum(1.0, -x))
    }
    /// c^α as a double-double, for f64 c in (0, 1].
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
    fn from_log(y: (f64, f64)) -> (f64, f64) {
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
}

/// The `T` with bits `b`.
fn from_bits<T: Float>(b: u64) -> T {
    if T::BITS == 32 {
        T::from_f64(f64::from(f32::from_bits(b as u32)))
    } else {
        T::from_f64(f64::from_bits(b))
    }
}

/// `x = 1 − cos` where rounding costs most: just above (and below) each power of two from 2⁻¹
/// down to `2^−lowest`, a few steps and a few strides away, in type `T`.
fn tight_x<T: Float>(lowest: i32) -> Vec<T> {
    let mut v = Vec::new();
    for k in 1..=lowest {
        let p = T::from_f64(f64::from(-k).exp2());
        let bits = p.to_bits_u64();
        for j in 0..6u64 {
            v.push(from_bits::<T>(bits + j));
            v.push(from_bits::<T>(bits - j));
        }
        let stride = if T::BITS == 32 {
            97_001
        } else {
            97_001u64 << 29
        };
        for j in 1..24u64 {
            v.push(from_bits::<T>(bits + j * stride));
        }
    }
    v.retain(|x| *x > T::ZERO && *x < T::ONE);
    v
}

/// The exponents: 0 and the smallest positive value, the usual range, the bound's stated end
/// (10⁶) and beyond it up to `T::MAX`.
fn alphas<T: Float>() -> Vec<T> {
    let tiny = from_bits::<T>(1);
    let mut v = vec![T::ZERO, tiny, T::from_f64(0.3), T::ONE];
    for a in [
        2.0, 5.0, 8.0, 40.0, 100.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e9, 1e12, 1e20,
    ] {
        v.push(T::from_f64(a));
    }
    v.push(T::MAX);
    v
}

/// The reference `(1 − x)^α` and `c^α` at least twice as precise as `T`: `f64` for `f32`,
/// double-double for `f64`.
fn reference_one_minus<T: Float>(x: T, a: f64) -> (f64, f64) {
    if T::BITS == 32 {
        let x = x.to_f64();
        (
            if x >= 1.0 {
                0.0
            } else if a == 0.0 {
                1.0
            } else {
                (a * (-x).ln_1p()).exp()
            },
            0.0,
        )
    } else {
        dd::pow_1m(x.to_f64(), a)
    }
}
fn reference_pow<T: Float>(c: T, a: f64) -> (f64, f64) {
    let c = c.to_f64();
    if c <= 0.0 {
        (0.0, 0.0)
    } else if T::BITS == 32 {
        (c.powf(a), 0.0)
    } else {
        dd::pow(c, a)
    }
}
/// `|got − (hi + lo)|` without rounding the reference first.
fn gap(got: f64, r: (f64, f64)) -> f64 {
    ((got - r.0) - r.1).abs()
}

/// The largest `|got − exact| / allowance` of tier `P` in `T`, for `pow` and `pow_one_minus`,
/// over the tight inputs at every exponent up to `max_alpha`.
fn worst<P: Pow, T: Float>(max_alpha: f64) -> (f64, f64, String) {
    let (mut wp, mut wo, mut at) = (0.0f64, 0.0f64, String::new());
    // The reference's own rounding where an f64 result is subnormal.
    let slack = if T::BITS == 32 { 0.0 } else { 5e-324 };
    // The reference's own relative error (double-double: below 1e-24 after the squarings of
    // its exp; f64 `powf`: 2⁻⁵² of a
    // result, far below any f32 bound).
    let ref_err = if T::BITS == 32 { 1e-15 } else { 1e-24 };
    let lowest = if T::BITS == 32 { 24 } else { 53 };
    let xs = tight_x::<T>(lowest);
    for a in alphas::<T>() {
        if a.to_f64() > max_alpha {
            continue;
        }
        let alpha = Exponent::new(a).unwrap();
        let power = P::effective_exponent(a.to_f64());
        let bp = P::bound::<T>(a.to_f64());
        let bo = P::bound_one_minus::<T>(a.to_f64());
        for &x in &xs {
            let got = P::pow_one_minus(x, alpha).to_f64();
            let e = reference_one_minus(x, power);
            let exact = e.0;
            let r = gap(got, e) / (bo.allowance(exact) + slack + ref_err * exact);
            if r > wo {
                wo = r;
                at = format!(
                    "pow_one_minus({:e}, {:e}) = {got:e}, exact {exact:e}",
                    x.to_f64(),
                    a.to_f64()
                );
            }
            let c = T::ONE - x; // pow at the cosines these x are the complements of
            let got = P::pow(c, alpha).to_f64();
            let e = reference_pow(c, power);
            let exact = e.0;
            let r = gap(got, e) / (bp.allowance(exact) + slack + ref_err * exact);
            if r > wp {
                wp = r;
                if r > 1.0 {
                    at = format!(
                        "pow({:e}, {:e}) = {got:e}, exact {exact:e}",
                        c.to_f64(),
                        a.to_f64()
                    );
                }
            }
        }
    }
    (wp, wo, at)
}

struct EveryTier(Vec<String>);
impl TierVisitor for EveryTier {
    fn visit<P: Pow>(&mut self) {
        check_tier::<P>(&mut self.0);
    }
}

fn check_tier<P: Pow>(out: &mut Vec<String>) {
    let (a, b, at) = worst::<P, f32>(f64::MAX);
    let (c, d, at64) = worst::<P, f64>(f64::MAX);
    for (r, what, at) in [
        (a, "f32 pow", &at),
        (b, "f32 pow_one_minus", &at),
        (c, "f64 pow", &at64),
        (d, "f64 pow_one_minus", &at64),
    ] {
        assert!(
            r <= 1.0,
            "{} {what}: {r} of its bound; {at}",
            core::any::type_name::<P>()
        );
    }
    out.push(format!(
        "{:58} f32: pow {a:.3}, one_minus {b:.3}; f64: pow {c:.3}, one_minus {d:.3}",
        core::any::type_name::<P>()
            .replace("phong::precision::", "")
            .replace("faithful::", "")
    ));
}

/// Every registered tier, and `Integer<N>` for other `N` (alone and in the near-mirror form),
/// within [`Pow::bound`] (`pow`) and [`Pow::bound_one_minus`] (`pow_one_minus`) at the tight
/// `x` and every exponent from 0 to `T::MAX`, in `f32` (against `f64`) and `f64` (against
/// double-double). The printed figures are the largest error as a fraction of the allowance.
#[test]
fn every_tier_within_its_bound_at_the_tight_inputs() {
    let mut out = EveryTier(Vec::new());
    for_each_tier(&mut out);
    let mut out = out.0;
    check_tier::<Integer<1>>(&mut out);
    check_tier::<Integer<2>>(&mut out);
    check_tier::<Integer<5>>(&mut out);
    check_tier::<Integer<100>>(&mut out);
    check_tier::<NearMirror<Integer<2>>>(&mut out);
    check_tier::<NearMirror<Integer<100>>>(&mut out);
    for line in out {
        println!("{line}");
    }
}

/// `Pow::bound` of a near-mirror tier is the bound of what it evaluates, `P::pow_one_minus`,
/// not `P`'s `pow` bound (1 ulp for `Exact`, where its `pow_one_minus` reaches tens of ulps).
#[test]
fn near_mirror_bound_is_the_bound_of_pow_one_minus() {
    for a in [1.0, 8.0, 1e4] {
        assert_eq!(
            NearMirror::<Exact>::bound::<f32>(a),
            Exact::bound_one_minus::<f32>(a)
        );
        assert_eq!(
            NearMirror::<Exact>::bound::<f64>(a),
            Exact::bound_one_minus::<f64>(a)
        );
        assert_eq!(
            NearMirror::<Integer<8>>::bound::<f32>(a).relative,
            Integer::<8>::MAX_REL_ERROR_ONE_MINUS_F32
        );
        assert_eq!(
            NearMirror::<Integer<8>>::bound::<f64>(a).relative,
            Integer::<8>::MAX_REL_ERROR_ONE_MINUS_F64
        );
        assert_eq!(
            NearMirror::<Fast>::bound::<f32>(a),
            Fast::bound_one_minus::<f32>(a)
        );
    }
    assert_eq!(
        NearMirror::<Exact>::FACTS.bound_f32,
        Exact::FACTS.one_minus_f32
    );
    assert_eq!(
        NearMirror::<Faithful>::FACTS.bound_f64,
        Exact::FACTS.one_minus_f64
    );
    // Exact's pow_one_minus in f32 at a lobe of e^-80: far more than its pow's 1 ulp, within
    // the stated (2 + 1.5·|ln lobe|)·ε.
    let eps = f64::from(f32::EPSILON);
    let mut worst = 0.0f64;
    for x in tight_x::<f32>(24) {
        let a = 80.0 / (-f64::from(x)).ln_1p().abs();
        if a > 3e38 {
            continue;
        }
        let a32 = a as f32;
        let want = reference_one_minus(x, f64::from(a32)).0;
        let got = f64::from(NearMirror::<Exact>::pow_one_minus(
            x,
            Exponent::new(a32).unwrap(),
        ));
        worst = worst.max((got - want).abs() / want / eps);
        assert!(NearMirror::<Exact>::bound::<f32>(f64::from(a32)).allows(want, got));
    }
    assert!(worst > 2.0, "{worst}: more than the pow bound of one ulp");
}

// ---------------------------------------------------------------------------------------------
// The near-mirror lobes: x = 1 − cos just above each power of two.
// ---------------------------------------------------------------------------------------------

use phong::{halfway, BlinnPhong, Phong, Vec3};
use phong_support::Rng;

fn v32(b: [u32; 3]) -> Vec3<f32> {
    Vec3::new(
        f32::from_bits(b[0]),
        f32::from_bits(b[1]),
        f32::from_bits(b[2]),
    )
}
fn w(a: Vec3<f32>) -> [f64; 3] {
    [f64::from(a.x), f64::from(a.y), f64::from(a.z)]
}
fn unit64(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
/// `1 − cos` of the angle between `a` and `b` as `|â − b̂|²/2` of the directions normalised in
/// `f64`: relative error a few `2⁻⁵³` of `x` (no cancellation), far below the `2⁻²⁴` under test.
fn one_minus_cos64(a: [f64; 3], b: [f64; 3]) -> f64 {
    let (a, b) = (unit64(a), unit64(b));
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 2.0
}
/// The exact mirror direction of `l` about `n` in `f64`.
fn mirror64(n: [f64; 3], l: [f64; 3]) -> [f64; 3] {
    let (n, l) = (unit64(n), unit64(l));
    let k = 2.0 * (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]);
    [k * n[0] - l[0], k * n[1] - l[1], k * n[2] - l[2]]
}
fn lobe64(x: f64, alpha: f64) -> f64 {
    if x >= 1.0 {
        0.0
    } else {
        (alpha * (-x).ln_1p()).exp()
    }
}

/// The issue's reproducers: the documented `α·x·u/2` term was too small by two (the rounding of
/// an `x` just above `2⁻ᵏ` is `u·x`), and the 10⁻⁶ claim at `α = 10⁴` failed just above `2⁻⁹`.
#[test]
fn near_mirror_reproducers_within_the_corrected_bound() {
    let u = 1.0 / 16_777_216.0;
    // BlinnPhong<NearMirror<Faithful>>, α = 5, h = halfway(l, v).
    let n = v32([0x3e7db6ed, 0x3f5881e7, 0x3ef1f841]);
    let h = halfway(
        v32([0xbf57f483, 0x3f045f9a, 0xbe1469c9]),
        v32([0xbe9d8703, 0x3f70a93c, 0xbe1670e6]),
    );
    let got = BlinnPhong::<NearMirror<Faithful>>::lobe(n, h, Exponent::new(5.0).unwrap());
    assert_eq!(got.to_bits(), 0x3c72259f);
    let x = one_minus_cos64(w(n), w(h));
    let want = lobe64(x, 5.0);
    assert!((want - 0.014_779_481_326_588).abs() < 1e-15, "{want}");
    let err = (f64::from(got) - want).abs();
    let faithful = Faithful::MAX_ULPS_F32 * phong_support::ulps::f32_ulp_at(want);
    let old = faithful + want * 5.0 * x * u / 2.0 / (1.0 - x);
    let new = faithful + want * 5.0 * x * u / (1.0 - x);
    assert!(err > old, "the old allowance {old:e} held: {err:e}");
    assert!(err <= new, "{err:e} > {new:e}");
    assert!(err <= NearMirror::<Faithful>::lobe_allowance(5.0, want));
    // α = 10⁴, lobe ≈ 3.2e-9 (x ≈ 2⁻⁹): 1.10e-6 (Faithful) and 2.33e-6 (Fast) relative.
    let a = Exponent::new(1e4f32).unwrap();
    for (n, h, bits, tier_fast, worst) in [
        (
            [0x3f5fa149, 0x3e7dab00, 0xbed68333],
            [0x3f5e3e69, 0x3e49fa1c, 0xbee92fd6],
            0x315c566a,
            false,
            1.3e-6,
        ),
        (
            [0xbdb16c5c, 0x3f5e5202, 0x3ef9f145],
            [0xbe17746d, 0x3f5b6e14, 0x3efc9be5],
            0x315b199b,
            true,
            2.5e-6,
        ),
    ] {
        let (n, h) = (v32(n), v32(h));
        let got = if tier_fast {
            BlinnPhong::<NearMirror<Fast>>::lobe(n, h, a)
        } else {
            BlinnPhong::<NearMirror<Faithful>>::lobe(n, h, a)
        };
        assert_eq!(got.to_bits(), bits);
        let want = lobe64(one_minus_cos64(w(n), w(h)), 1e4);
        let rel = (f64::from(got) - want).abs() / want;
        assert!(rel > 1e-6 && rel <= worst, "{rel:e}");
        let allowed = if tier_fast {
            NearMirror::<Fast>::lobe_allowance(1e4, want)
        } else {
            NearMirror::<Faithful>::lobe_allowance(1e4, want)
        };
        assert!((f64::from(got) - want).abs() <= allowed);
    }
}

/// `P`'s bound for `(1 − x)^α` at `exact`, sharp: for `NearMirror<Faithful>` in `f32` its documented
/// [`Faithful::MAX_ULPS_F32`] (which holds for `pow_one_minus` too), else `P::bound_one_minus`.
fn own_allowance<P: Pow>(alpha: f64, exact: f64) -> f64 {
    if core::any::type_name::<P>() == core::any::type_name::<NearMirror<Faithful>>() {
        Faithful::MAX_ULPS_F32 * phong_support::ulps::f32_ulp_at(exact)
    } else {
        P::bound_one_minus::<f32>(alpha).allowance(exact)
    }
}

/// The largest error / allowance of the `f32` near-mirror lobes of tier `P` (Blinn-Phong from a
/// given `h`, and Phong from `l`, `v`) at configurations whose `x` lies at the middle between two
/// `f32` values just above `2⁻ᵏ`, `k = 1 … 24`, at `α = 10·2ᵏ` (a lobe near `e⁻¹⁰`) and
/// `α = 2ᵏ`.
fn near_mirror_worst<P: Pow>() -> f64 {
    let u = 1.0 / 16_777_216.0;
    let mut rng = Rng::new(0x5eed_0123_4567);
    let mut worst = 0.0f64;
    for k in 1..=24 {
        let p = f64::from(-k).exp2();
        let mut found = 0;
        let mut tries = 0;
        while found < 8 && tries < 20_000 {
            tries += 1;
            // n random, the second direction at 1 − cos = p·(1 + r·2⁻⁹).
            let n = unit64([
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ]);
            let t = unit64([
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ]);
            let dt = n[0] * t[0] + n[1] * t[1] + n[2] * t[2];
            let t = unit64([t[0] - dt * n[0], t[1] - dt * n[1], t[2] - dt * n[2]]);
            let x_aim = p * (1.0 + rng.unit() / 512.0);
            let th = (1.0 - x_aim).acos();
            let b = [
                n[0] * th.cos() + t[0] * th.sin(),
                n[1] * th.cos() + t[1] * th.sin(),
                n[2] * th.cos() + t[2] * th.sin(),
            ];
            let f = |a: [f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
            let (n32, b32) = (f(n), f(b));
            let x = one_minus_cos64(w(n32), w(b32));
            // Keep x just above 2^-k, near the middle of two f32 values.
            let ulp = p * 2.0 * u;
            let frac = ((x - p) / ulp).fract();
            if !(x >= p && x < p * (1.0 + 1.0 / 256.0) && (frac - 0.5).abs() < 0.1) {
                continue;
            }
            found += 1;
            for alpha in [10.0 / p, 1.0 / p] {
                let a32 = alpha as f32;
                let a = Exponent::new(a32).unwrap();
                let alpha = P::effective_exponent(f64::from(a32));
                let want = lobe64(x, alpha);
                let got = f64::from(BlinnPhong::<P>::lobe(n32, b32, a));
                let allowed = own_allowance::<P>(alpha, want)
                    + (NearMirror::<P>::lobe_allowance(alpha, want)
                        - P::bound_one_minus::<f32>(alpha).allowance(want));
                let r = (got - want).abs() / allowed;
                assert!(
                    r <= 1.0,
                    "{}: Blinn-Phong k = {k}, α = {alpha:e}: {got:e} vs {want:e} ({r})",
                    P::NAME
                );
                worst = worst.max(r);
                // Phong: l is the mirror of b about n, so that the mirror direction of l is b
                // and v = n: the same x, through the other function.
                let l = f(mirror64(w(n32), w(b32)));
                let xr = one_minus_cos64(w(n32), mirror64(w(n32), w(l)));
                let want = lobe64(xr, alpha);
                let got = f64::from(Phong::<P>::lobe(n32, l, n32, a));
                let allowed = own_allowance::<P>(alpha, want)
                    + (NearMirror::<P>::lobe_allowance(alpha, want)
                        - P::bound_one_minus::<f32>(alpha).allowance(want));
                let r = (got - want).abs() / allowed;
                assert!(
                    r <= 1.0,
                    "{}: Phong k = {k}, α = {alpha:e}: {got:e} vs {want:e} ({r})",
                    P::NAME
                );
                worst = worst.max(r);
            }
        }
        assert_eq!(found, 8, "k = {k}: configurations not found");
    }
    worst
}

#[test]
fn near_mirror_lobes_within_their_bound_just_above_powers_of_two() {
    let wf = near_mirror_worst::<NearMirror<Faithful>>();
    let we = near_mirror_worst::<NearMirror<Exact>>();
    let wq = near_mirror_worst::<NearMirror<Fast>>();
    println!("near-mirror lobes, error / allowance: Faithful {wf:.3}, Exact {we:.3}, Fast {wq:.3}");
}
