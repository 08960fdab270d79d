//! The faithful tier (`precision::Faithful`): a sampled version of the exhaustive sweep
//! (`examples/faithful_sweep.rs`, run in CI), its special values, subnormal results and
//! monotonicity. References: the platform's `f64` `pow` (within 1 `f64` ulp, `2⁻²⁹` `f32`
//! ulps) and `exp(α·ln_1p(−x))` in `f64`; exact powers of two where the result is exact.

use phong::Exponent;
use phong::precision::{Exact, Faithful, Pow};
use phong_support::ulps::f32_ulp_at;

fn ex(a: f32) -> Exponent<f32> {
    Exponent::new(a).unwrap()
}

const ALPHAS: [f32; 14] = [
    0.0,
    0.3,
    1.0,
    2.5,
    5.0,
    10.0,
    33.3,
    100.0,
    1000.0,
    2718.28,
    1e4,
    1e5,
    1e6,
    1e6 + 64.0,
];

/// Every 9973rd `f32` in `(0, 1]` and every `f32` in `[1 − 2⁻¹¹, 1]`.
fn sample() -> Vec<u32> {
    let one = 1.0f32.to_bits();
    let mut v: Vec<u32> = (1..=one).step_by(9_973).collect();
    v.extend((1.0f32 - 1.0 / 2048.0).to_bits()..=one);
    v
}

#[test]
fn pow_within_bound_on_a_sample() {
    let mut worst = 0.0f64;
    for &a in &ALPHAS {
        for &bits in &sample() {
            let c = f32::from_bits(bits);
            let exact = f64::from(c).powf(f64::from(a));
            let got = f64::from(Faithful::pow(c, ex(a)));
            let e = (got - exact).abs() / f32_ulp_at(exact);
            assert!(e <= Faithful::MAX_ULPS_F32, "c = {c:e}, a = {a}: {e} ulps");
            worst = worst.max(e);
        }
    }
    // The bound is not vacuous: some results are rounded (close to half an ulp off).
    assert!(worst > 0.45, "{worst}");
}

#[test]
fn pow_one_minus_within_bound_on_a_sample() {
    let one = 1.0f32.to_bits();
    let mut xs: Vec<u32> = (1..one).step_by(10_009).collect();
    xs.extend(1..4096); // the smallest x, subnormal ones included
    xs.extend((0..4096u32).map(|k| (1e-4f32).to_bits() + k));
    for &a in &ALPHAS {
        for &bits in &xs {
            let x = f32::from_bits(bits);
            let exact = (f64::from(a) * (-f64::from(x)).ln_1p()).exp();
            let got = f64::from(Faithful::pow_one_minus(x, ex(a)));
            let e = (got - exact).abs() / f32_ulp_at(exact);
            assert!(e <= Faithful::MAX_ULPS_F32, "x = {x:e}, a = {a}: {e} ulps");
        }
    }
}

#[test]
fn special_values() {
    for a in [0.0f32, 1e-30, 0.5, 1.0, 100.0, 1e6, 1e30, f32::MAX] {
        assert_eq!(Faithful::pow(0.0f32, ex(a)).to_bits(), 0, "0^{a}");
        assert_eq!(Faithful::pow(-0.0f32, ex(a)).to_bits(), 0);
        assert_eq!(Faithful::pow(-1.0f32, ex(a)).to_bits(), 0);
        assert_eq!(Faithful::pow(f32::NAN, ex(a)).to_bits(), 0);
        assert_eq!(Faithful::pow(1.0f32, ex(a)), 1.0, "1^{a}");
        assert_eq!(Faithful::pow(2.0f32, ex(a)), 1.0, "clamped to 1");
        assert_eq!(Faithful::pow(f32::INFINITY, ex(a)), 1.0);
        assert_eq!(Faithful::pow_one_minus(0.0f32, ex(a)), 1.0);
        assert_eq!(Faithful::pow_one_minus(-1.0f32, ex(a)), 1.0);
        assert_eq!(Faithful::pow_one_minus(1.0f32, ex(a)).to_bits(), 0);
        assert_eq!(Faithful::pow_one_minus(2.0f32, ex(a)).to_bits(), 0);
        assert_eq!(Faithful::pow_one_minus(f32::NAN, ex(a)).to_bits(), 0);
        for c in [
            f32::from_bits(1),
            1e-30,
            0.5,
            0.999,
            1.0 - f32::EPSILON / 2.0,
        ] {
            let r = Faithful::pow(c, ex(a));
            assert!((0.0..=1.0).contains(&r), "{c}^{a} = {r}");
            let r = Faithful::pow_one_minus(1.0 - c, ex(a));
            assert!((0.0..=1.0).contains(&r), "(1 - {c})^{a} = {r}");
        }
    }
    // α = 0 gives 1 for every c > 0, subnormal included; huge α gives the mirror limit.
    for c in [f32::from_bits(1), 1e-30, 0.5, 1.0 - f32::EPSILON / 2.0] {
        assert_eq!(Faithful::pow(c, ex(0.0)), 1.0);
        if 1.0 - c < 1.0 {
            assert_eq!(Faithful::pow_one_minus(1.0 - c, ex(0.0)), 1.0);
        }
        assert_eq!(Faithful::pow(c, ex(f32::MAX)).to_bits(), 0);
        assert_eq!(Faithful::pow(c, ex(1e30)).to_bits(), 0);
    }
    // (1 − 2^-149)^(1e30) = 1 − 1.4e-15 rounds to 1; (1 − 2^-25)^(1e30) to 0.
    assert_eq!(Faithful::pow_one_minus(f32::from_bits(1), ex(1e30)), 1.0);
    assert_eq!(
        Faithful::pow_one_minus(f32::EPSILON / 4.0, ex(1e30)).to_bits(),
        0
    );
    // f64: libm's pow, as Exact.
    for c in [1e-300f64, 0.25, 0.75, 0.999_999] {
        for a in [0.0f64, 1.0, 7.5, 1e4] {
            let a = Exponent::new(a).unwrap();
            assert_eq!(Faithful::pow(c, a), Exact::pow(c, a));
        }
    }
}

#[test]
fn exact_powers_of_two_and_subnormal_results() {
    // 2^-k is exact for every k ≤ 149 (subnormal below 2^-126); 2^-150 is the tie between 0 and
    // the smallest subnormal and rounds to even (0); anything smaller gives 0.
    for k in 0..=149i32 {
        let want = if k <= 126 {
            f32::from_bits(((127 - k) as u32) << 23)
        } else {
            f32::from_bits(1 << (149 - k))
        };
        assert_eq!(Faithful::pow(0.5f32, ex(k as f32)), want, "k = {k}");
        assert_eq!(Faithful::pow_one_minus(0.5f32, ex(k as f32)), want);
    }
    assert_eq!(Faithful::pow(0.5f32, ex(150.0)).to_bits(), 0);
    assert_eq!(Faithful::pow(0.5f32, ex(151.0)).to_bits(), 0);
    // 0.25^74.75 = 2^-149.5: between 2^-150 and 2^-149, nearer 2^-149.
    assert_eq!(Faithful::pow(0.25f32, ex(74.75)).to_bits(), 1);
    // Subnormal results within the bound in units of 2^-149.
    for bits in (0x3f00_0000u32..0x3f80_0000).step_by(65_537) {
        let c = f32::from_bits(bits);
        let a = (-135.0 / f64::from(c).log2()) as f32; // results near 2^-135
        let exact = f64::from(c).powf(f64::from(a));
        let got = Faithful::pow(c, ex(a));
        assert!(got < f32::MIN_POSITIVE && got > 0.0);
        assert!((f64::from(got) - exact).abs() <= Faithful::MAX_ULPS_F32 * 2f64.powi(-149));
    }
}

/// A faithful result need not be monotone: what holds is that a step of one `f32` in `c` or in
/// `α` reverses the result by at most one ulp (a consequence of the bound: two results each
/// within 0.55 ulps of values in the right order differ in the wrong order by less than 1.1
/// ulps, i.e. by at most one `f32` step).
#[test]
fn monotone_up_to_one_ulp() {
    let mut rev = 0usize;
    for &a in &ALPHAS {
        let mut prev = 0.0f32;
        for bits in (1..=1.0f32.to_bits()).step_by(10_007) {
            let c = f32::from_bits(bits);
            let next = f32::from_bits(bits + 1).min(1.0);
            let (r, rn) = (Faithful::pow(c, ex(a)), Faithful::pow(next, ex(a)));
            assert!(
                rn >= r || f32::from_bits(r.to_bits() - 1) <= rn,
                "c = {c:e}, a = {a}"
            );
            rev += usize::from(rn < r);
            assert!(r >= prev || f32::from_bits(prev.to_bits() - 1) <= r);
            prev = r;
            let a_up = f32::from_bits(a.to_bits() + 1);
            let ru = Faithful::pow(c, ex(a_up));
            assert!(
                ru <= r || f32::from_bits(r.to_bits() + 1) >= ru,
                "c = {c:e}, a = {a}"
            );
        }
    }
    let _ = rev; // counted by the sweep (doc/precision.md); may be 0 on this sample
}
