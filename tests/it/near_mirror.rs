//! The near-mirror lobes end to end, from the `f32` vectors the caller gives, against lobes
//! computed by mpmath at 40 digits (`tests/data/near_mirror.csv`, written by
//! `tools/near_mirror_data.py`): the Phong lobe `cos^α` of the angle between `v` and the exact
//! mirror direction of `l` about `n`, the Blinn-Phong lobe of the angle between `n` and the
//! exact bisector of `l` and `v`, at `α = 10⁴`. The reference shares none of the crate's
//! roundings (neither `reflect`'s nor `halfway`'s).

use phong::precision::{Exact, Faithful, Fast, NearMirror, Pow};
use phong::{BlinnPhong, Exponent, Incidence, Phong, Specular, Vec3};

struct Case {
    n: Vec3<f32>,
    l: Vec3<f32>,
    v: Vec3<f32>,
    phong: f64,
    blinn: f64,
}

fn cases() -> Vec<Case> {
    let text = include_str!("../data/near_mirror.csv");
    text.lines()
        .filter(|s| !s.starts_with('#'))
        .map(|line| {
            let w: Vec<&str> = line.split_whitespace().collect();
            let f = |i: usize| f32::from_bits(u32::from_str_radix(w[i], 16).unwrap());
            Case {
                n: Vec3::new(f(0), f(1), f(2)),
                l: Vec3::new(f(3), f(4), f(5)),
                v: Vec3::new(f(6), f(7), f(8)),
                phong: w[9].parse().unwrap(),
                blinn: w[10].parse().unwrap(),
            }
        })
        .collect()
}

/// (max relative error of the Phong lobe, of the Blinn-Phong lobe from (l, v)), where the
/// lobe is at least 1e-9 (the fast tier flushes below 2⁻³² ≈ 2.3e-10; some Blinn-Phong lobes
/// of these configurations are as small as 3e-12); below, the absolute error is checked to be
/// under 2⁻³².
fn errors<P: Pow>() -> (f64, f64) {
    let a = Exponent::new(1e4f32).unwrap();
    let (mut ep, mut eb) = (0.0f64, 0.0f64);
    for c in cases() {
        let p = f64::from(Phong::<P>::lobe(c.n, c.l, c.v, a));
        let inc = Incidence::new(c.l, c.v);
        let b = f64::from(BlinnPhong::<P>::lobe_at(&inc, c.n, a));
        for (got, want, e) in [(p, c.phong, &mut ep), (b, c.blinn, &mut eb)] {
            if want >= 1e-9 {
                *e = e.max((got - want).abs() / want);
            } else {
                assert!(
                    (got - want).abs() <= 2.33e-10,
                    "{}: {got:e} {want:e}",
                    P::NAME
                );
            }
        }
    }
    (ep, eb)
}

#[test]
fn near_mirror_lobes_within_their_figures_end_to_end() {
    assert_eq!(cases().len(), 400);
    // The documented figures on this domain (lobe ≥ 1e-9 at α = 10⁴, so α·x ≤ 20.7): the
    // rounding of x to f32 alone is up to α·x·u ≈ 1.24e-6 relative where x lies just above a
    // power of two (2⁻⁹ here; tests/it/tight_bounds.rs generates such x), plus the tier's own
    // error: 1.3e-6 for NearMirror<Faithful>, 2.5e-6 for NearMirror<Fast> and NearMirror<Exact>
    // (whose f32 libm `exp(α·ln_1p(−x))` adds about 1.5ε·|α·ln(1 − x)|).
    for (name, (ep, eb), bound) in [
        (
            "NearMirror<Faithful>",
            errors::<NearMirror<Faithful>>(),
            1.3e-6,
        ),
        ("NearMirror<Fast>", errors::<NearMirror<Fast>>(), 2.5e-6),
        ("NearMirror<Exact>", errors::<NearMirror<Exact>>(), 2.5e-6),
    ] {
        println!("{name}: Phong {ep:.3e}, Blinn-Phong {eb:.3e}");
        assert!(ep <= bound, "{name}: Phong lobe {ep:e}");
        assert!(eb <= bound, "{name}: Blinn-Phong lobe {eb:e}");
    }
}

#[test]
fn the_dot_product_form_misses_it() {
    // The same configurations through the plain cosine: the reference is sharp enough to see
    // the rounding of the dot product amplified by α.
    let (ep, eb) = errors::<Faithful>();
    assert!(ep > 1e-5 && eb > 1e-5, "{ep:e} {eb:e}");
}

/// `Integer<N>` overrides `pow_one_minus` (so `NearMirror<Integer<N>>` keeps the accuracy of a
/// small `x`): within `Integer::MAX_REL_ERROR_ONE_MINUS_F32` of the exact
/// `(1 − x)^N`; for `N = 1` that is the correctly rounded `1 − x`.
#[test]
fn integer_pow_one_minus_within_its_bound() {
    use phong::precision::Integer;
    fn check<const N: u32>() {
        let a = Integer::<N>::exponent::<f32>();
        let bound = Integer::<N>::MAX_REL_ERROR_ONE_MINUS_F32;
        let mut xs: Vec<u32> = (1..1.0f32.to_bits()).step_by(100_003).collect();
        xs.extend((0..20_000u32).map(|k| 1e-7f32.to_bits() + k * 37));
        for &bits in &xs {
            let x = f32::from_bits(bits);
            let want = (1.0 - f64::from(x)).powi(N as i32); // 1 − x is exact in f64 here
            if want < f64::from(f32::MIN_POSITIVE) {
                continue;
            }
            let got = f64::from(NearMirror::<Integer<N>>::pow_one_minus(x, a));
            assert!(
                (got - want).abs() <= bound * want,
                "N = {N}, x = {x:e}: {got:e} vs {want:e}"
            );
        }
        assert_eq!(Integer::<N>::pow_one_minus(0.0f32, a), 1.0);
        assert_eq!(Integer::<N>::pow_one_minus(1.0f32, a).to_bits(), 0);
        assert_eq!(Integer::<N>::pow_one_minus(f32::NAN, a).to_bits(), 0);
    }
    check::<1>();
    check::<2>();
    check::<5>();
    check::<8>();
    check::<100>();
    // N = 1: exactly the correctly rounded 1 − x (the default form would also be; the bound
    // of the plain Integer<1> tier, 0, does not apply to an input 1 − x that is not an f32).
    let x = 1e-9f32;
    let got = Integer::<1>::pow_one_minus(x, Integer::<1>::exponent());
    assert_eq!(got, (1.0 - f64::from(x)) as f32);
}

/// Where the lobe is small (cosine near 0) the near-mirror bound is absolute: `P`'s relative
/// bound plus `u` (`u = 2⁻²⁴`) for `α ≥ 1` (the rounding of `x` near 1 is up to `u·x`). Reference: the exact cosine of the given `f32`
/// vectors in `f64` (error about 1e−16, far below `u/2`).
#[test]
fn near_mirror_small_lobes_within_the_absolute_bound() {
    let u = 1.0 / 16_777_216.0;
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut rnd = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        Vec3::new((v[0] / n) as f32, (v[1] / n) as f32, (v[2] / n) as f32)
    };
    let w = |v: Vec3<f32>| [f64::from(v.x), f64::from(v.y), f64::from(v.z)];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut worst_rel = 0.0f64;
    for alpha in [1.0f32, 2.0, 10.0] {
        let a = Exponent::new(alpha).unwrap();
        for _ in 0..20_000 {
            let n = unit([rnd(), rnd(), rnd()]);
            let h = unit([rnd(), rnd(), rnd()]);
            let (nw, hw) = (w(n), w(h));
            let c = dot(nw, hw) / (dot(nw, nw) * dot(hw, hw)).sqrt();
            if !(c > 0.0 && c < 0.05) {
                continue;
            }
            let want = c.powf(f64::from(alpha));
            let got = f64::from(BlinnPhong::<NearMirror<Faithful>>::lobe(n, h, a));
            let rel = Faithful::MAX_ULPS_F32 * 2.0 * u; // 0.55 ulp, relative, upper bound
            assert!(
                (got - want).abs() <= rel * want + u,
                "alpha {alpha}, cos {c:e}: {got:e} vs {want:e}"
            );
            worst_rel = worst_rel.max((got - want).abs() / want);
        }
    }
    // A relative statement would not hold here: the rounding of x is relative to 1, not to cos.
    assert!(worst_rel > 1e-6, "{worst_rel:e}");
}
