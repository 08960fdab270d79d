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
use phong::registry::{TierVisitor, for_each_tier};
use phong::{Exponent, Float};

use phong_support::dd;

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

use phong::{BlinnPhong, Phong, Vec3, halfway};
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

/// Cases an independent check found over the bound: the documented `α·x·u/2` term was too small by two (the rounding of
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
    let err = (f64::from(got) - want).abs();
    let faithful = Faithful::MAX_ULPS_F32 * phong_support::ulps::f32_ulp_at(want);
    let new = faithful + want * 5.0 * x * u / (1.0 - x);
    assert!(err <= new, "{err:e} > {new:e}");
    // With the h of the crate's former `halfway` the lobe's exact value was 0.014779481326588,
    // 3.95e-9 from the result, over the former allowance (α·x·u/2: 3.43e-9) and within the
    // corrected one.
    let former = 0.014_779_481_326_588f64;
    let x_former = 1.0 - former.powf(0.2);
    let e_former = (f64::from(got) - former).abs();
    assert!(e_former > faithful + former * 5.0 * x_former * u / 2.0 / (1.0 - x_former));
    assert!(e_former <= NearMirror::<Faithful>::lobe_allowance(5.0, former));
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

// ---------------------------------------------------------------------------------------------
// Falloff: squares that underflow or overflow, five roundings, d = +∞.
// ---------------------------------------------------------------------------------------------

use phong::{Attenuation, Gl, InverseSquare, Light, NoFalloff, PointLight};

/// `1/(c + l·d + q·d²)` as the formula is written, in double-double (`None` if it is out of the
/// double-double range).
fn falloff_reference(c: f64, l: f64, q: f64, d: f64) -> Option<f64> {
    let d2 = dd::mul((d, 0.0), (d, 0.0));
    let den = dd::add(
        dd::add((c, 0.0), dd::mul((l, 0.0), (d, 0.0))),
        dd::mul((q, 0.0), d2),
    );
    if !(den.0.is_finite() && den.0 > 1e-300) {
        return None;
    }
    let r = dd::recip(den);
    Some(r.0 + r.1)
}

/// Distances where the squares and products under- or overflow, or round most: each power of
/// two over the type's range, a few floats either side, and strides between.
fn distances<T: Float>() -> Vec<T> {
    let (lo, hi) = if T::BITS == 32 {
        (-149, 127)
    } else {
        (-1074, 1023)
    };
    let mut v = vec![T::ZERO, T::MAX, T::INFINITY];
    for k in lo..=hi {
        let p = T::from_f64(f64::from(k).exp2());
        let b = p.to_bits_u64();
        for j in [
            0u64, 1, 2, 3, 0x1000, 0x3000, 0x5000, 0xc0a2, 0x3_1d82, 0x5_55555,
        ] {
            v.push(from_bits::<T>(b + j));
            if b > j {
                v.push(from_bits::<T>(b - j));
            }
        }
    }
    v.retain(|d| *d >= T::ZERO);
    v
}

fn falloff_worst<T: Float, A: Attenuation<T>>(
    a: &A,
    (c, l, q): (f64, f64, f64),
    bound_rel: f64,
    floats: Option<u64>,
) -> f64 {
    let mut worst = 0.0f64;
    for d in distances::<T>() {
        let got = a.factor(d);
        let want = if d.to_f64().is_infinite() {
            None
        } else {
            falloff_reference(c, l, q, d.to_f64())
        };
        let Some(want) = want else { continue };
        let min = if T::BITS == 32 {
            f64::from(f32::MIN_POSITIVE)
        } else {
            f64::MIN_POSITIVE
        };
        if !(want >= min && want <= T::MAX.to_f64()) {
            // Out of the normal range: 0 below it, T::MAX above.
            assert!(
                got.to_f64() <= 2.0 * min || want < min / 2.0 || got == T::MAX,
                "d {d:?}: {got:?} vs {want:e}"
            );
            continue;
        }
        let e = (got.to_f64() - want).abs() / want;
        assert!(
            e <= bound_rel,
            "({c}, {l}, {q}) at d = {:e} (bits {:x}): {got:?} vs {want:e}, {e:e}",
            d.to_f64(),
            d.to_bits_u64()
        );
        if let Some(n) = floats {
            let apart = phong::tolerance::ulps_between(got, T::from_f64(want));
            assert!(apart <= n, "d = {:e}: {apart} floats", d.to_f64());
        }
        worst = worst.max(e / bound_rel);
    }
    worst
}

fn gamma(k: f64, u: f64) -> f64 {
    k * u / (1.0 - k * u)
}

/// `InverseSquare` within one float of the correctly rounded `1/d²` (so within `γ₂`) over the
/// whole range, also where `d²` is subnormal; `Gl` within `γ₅` for ordinary, huge and zero
/// coefficients, also where `k_l + k_q·d` overflows.
fn falloff_checks<T: Float>() -> Vec<(String, f64)> {
    let u = T::EPSILON.to_f64() / 2.0;
    let mut out = vec![(
        "InverseSquare".to_string(),
        falloff_worst::<T, _>(&InverseSquare, (0.0, 0.0, 1.0), gamma(2.0, u), Some(1)),
    )];
    let max = T::MAX.to_f64();
    let f = |x: f64| T::from_f64(x).to_f64();
    for (c, l, q) in [
        (1.0, 0.09, 0.032),
        (0.0, 0.0, 1.0),
        (0.5, 2.0, 0.0),
        (1.0, 0.0, 0.0),
        (f(0.363), f(5.553), f(4.330)),
        (f(0.436), max, max),
        (0.0, max, max),
        (max, max, max),
        (1e-30, 1e-30, 1e-30),
        (0.0, 1.0, 1e-45),
    ] {
        let (c, l, q) = (f(c), f(l), f(q));
        let a = Gl::new(T::from_f64(c), T::from_f64(l), T::from_f64(q)).unwrap();
        out.push((
            format!("Gl({c:e}, {l:e}, {q:e})"),
            falloff_worst::<T, _>(&a, (c, l, q), gamma(5.0, u), None),
        ));
    }
    out
}

#[test]
fn falloff_within_its_bound_where_squares_underflow_and_overflow() {
    for (name, w) in falloff_checks::<f32>() {
        println!("f32 {name}: {w:.3} of γ");
    }
    for (name, w) in falloff_checks::<f64>() {
        println!("f64 {name}: {w:.3} of γ");
    }
}

/// Falloff cases an independent check found over their documented bounds.
#[test]
fn falloff_reproducers() {
    // d² subnormal: was 4 floats off (0x7f7fc010 against 3.399503031525e38).
    for (bits, want_bits) in [
        (0x1f801000u32, None),
        (0x1f803000, None),
        (0x1f805000, None),
        (0x1f80c0a2, Some(0x7f7d0436u32)),
    ] {
        let d = f32::from_bits(bits);
        let got = InverseSquare.factor(d);
        let want = (1.0 / (f64::from(d) * f64::from(d))) as f32; // d² exact in f64
        assert!(
            phong::tolerance::ulps_between(got, want) <= 1,
            "{bits:x}: {:x} vs {:x}",
            got.to_bits(),
            want.to_bits()
        );
        if let Some(w) = want_bits {
            assert_eq!(want.to_bits(), w);
        }
    }
    // Gl at an ordinary input: 3.89 ulps, over the old "3 ulps", within γ₅.
    let g = |c: u32, l: u32, q: u32| {
        Gl::new(f32::from_bits(c), f32::from_bits(l), f32::from_bits(q)).unwrap()
    };
    let a = g(0x3eb9d44e, 0x40b1b4bf, 0x408a9171);
    let d = f32::from_bits(0x42f4d77b);
    let got = a.factor(d);
    let (c, l, q) = a.coefficients();
    let want = falloff_reference(f64::from(c), f64::from(l), f64::from(q), f64::from(d)).unwrap();
    assert_eq!(want as f32, f32::from_bits(0x377fd6e1));
    let ulps = (f64::from(got) - want).abs() / phong_support::ulps::f32_ulp_at(want);
    assert!(ulps > 3.0 && ulps <= 5.0, "{ulps}");
    // Gl overflow inside Horner: k_l + k_q·d overflows, the denominator is 1.31e33.
    let a = g(0x3edf48c8, 0x7f7fffff, 0x7f7fffff);
    let d = f32::from_bits(0x36811d82);
    let (c, l, q) = a.coefficients();
    let want = falloff_reference(f64::from(c), f64::from(l), f64::from(q), f64::from(d)).unwrap();
    assert!((want - 7.637e-34).abs() < 1e-36, "{want:e}");
    let got = f64::from(a.factor(d));
    assert!(
        (got - want).abs() <= gamma(5.0, f64::from(f32::EPSILON) / 2.0) * want,
        "{got:e} vs {want:e}"
    );
    // d = +∞: every factor is its limit, in attenuation.rs and light.rs alike.
    assert_eq!(Gl::<f32>::default().factor(f32::INFINITY), 1.0);
    assert_eq!(
        Gl::new(0.0f32, 0.0, 0.0).unwrap().factor(f32::INFINITY),
        f32::MAX
    );
    assert_eq!(
        Gl::new(2.0f64, 0.0, 0.0).unwrap().factor(f64::INFINITY),
        0.5
    );
    assert_eq!(
        Gl::new(1.0f32, 1e-45, 0.0).unwrap().factor(f32::INFINITY),
        0.0
    );
    assert_eq!(
        Gl::new(1.0f32, 0.0, 1e-45).unwrap().factor(f32::INFINITY),
        0.0
    );
    assert_eq!(InverseSquare.factor(f64::INFINITY), 0.0);
    assert_eq!(Attenuation::<f32>::factor(&NoFalloff, f32::INFINITY), 1.0);
    assert_eq!(Gl::<f32>::default().factor(f32::NAN), 0.0);
    assert_eq!(Gl::new(0.0f32, 0.0, 0.0).unwrap().factor(f32::NAN), 0.0);
    // Through a point light whose offset overflows (d = +∞).
    let far = PointLight::new(Light::<f32>::default(), [f32::MAX, 0.0, 0.0]).unwrap();
    let (l, d) = far.incident_at([-f32::MAX, 0.0, 0.0]);
    assert_eq!(d, f32::INFINITY);
    assert_eq!(l, Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(far.with_attenuation(Gl::default()).attenuation_at(d), 1.0);
    assert_eq!(far.with_attenuation(InverseSquare).attenuation_at(d), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Spot cones: hard-edged to wider than a hemisphere, and the zero l.
// ---------------------------------------------------------------------------------------------

use phong::Spot;

fn smoothstep64(c: f64, ci: f64, co: f64) -> f64 {
    let w = ci - co;
    let t = if w > 0.0 {
        ((c - co) / w).clamp(0.0, 1.0)
    } else if c >= ci {
        1.0
    } else {
        0.0
    };
    t * t * (3.0 - 2.0 * t)
}

/// The cone factor against the smoothstep, in `f64` (double-double for `f64`: the cosine of `l`
/// and the axis by exact products), of the exact cosine of the given `l` and the spot's axis,
/// with the exact cosines of the angles; within the documented `(3.5 + 6/w)·ε`. Returns the
/// largest error as a fraction of the bound.
fn cone_worst<T: Float>() -> f64 {
    let eps = T::EPSILON.to_f64();
    let u = eps / 2.0;
    let pi = T::from_f64(core::f64::consts::PI);
    let mut rng = Rng::new(0xc0de_5eed);
    let mut worst = 0.0f64;
    let bulb = PointLight::new(Light::<T>::default(), [T::ZERO, T::ZERO, T::ONE]).unwrap();
    let angles: Vec<(T, T)> = {
        let f = T::from_f64;
        let mut v = vec![
            (T::ZERO, T::ZERO),
            (f(0.3), f(0.3)),
            (f(0.3), f(0.3) + T::EPSILON),
            (f(0.3), f(0.31)),
            (f(0.2), f(0.4)),
            (f(0.0), f(1.5)),
            (f(1.0), f(1.6)),
            (f(0.2), f(2.0)),
            (f(2.0), f(2.0)),
            (f(0.0), pi),
            (pi, pi),
            (
                f(core::f64::consts::FRAC_PI_2) - T::EPSILON,
                f(core::f64::consts::FRAC_PI_2) + T::EPSILON,
            ),
        ];
        for _ in 0..40 {
            let a = rng.range(0.0, core::f64::consts::PI);
            let b = rng.range(0.0, core::f64::consts::PI);
            v.push((f(a.min(b)), f(a.max(b)).min(pi)));
        }
        v
    };
    for (inner, outer) in angles {
        let axis = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        ];
        let spot = Spot::new(
            bulb,
            [
                T::from_f64(axis[0]),
                T::from_f64(axis[1]),
                T::from_f64(axis[2]),
            ],
            inner,
            outer,
        )
        .unwrap();
        let a = spot.axis();
        let (ci, co) = (inner.to_f64().cos(), outer.to_f64().cos());
        let w = ci - co;
        let bound = (3.5 + 6.0 / w) * eps;
        for i in 0..400 {
            // Directions at cosines spread over [−1, 1] and packed near both edges.
            let target = match i % 4 {
                0 => rng.range(-1.0, 1.0),
                1 => co + rng.range(-1.0, 1.0) * (w + 1e-6) * 0.1,
                2 => ci + rng.range(-1.0, 1.0) * (w + 1e-6) * 0.1,
                _ => ci + rng.range(-1.0, 1.0) * 64.0 * u,
            }
            .clamp(-1.0, 1.0);
            let aw = [a.x.to_f64(), a.y.to_f64(), a.z.to_f64()];
            let t = unit64([
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            ]);
            let dt = aw[0] * t[0] + aw[1] * t[1] + aw[2] * t[2];
            let t = unit64([t[0] - dt * aw[0], t[1] - dt * aw[1], t[2] - dt * aw[2]]);
            let s = (1.0 - target * target).max(0.0).sqrt();
            // l points from the surface point to the light: −l·axis = target.
            let l = [
                -(aw[0] * target) + t[0] * s,
                -(aw[1] * target) + t[1] * s,
                -(aw[2] * target) + t[2] * s,
            ];
            let l = Vec3::new(T::from_f64(l[0]), T::from_f64(l[1]), T::from_f64(l[2]));
            let lw = [l.x.to_f64(), l.y.to_f64(), l.z.to_f64()];
            // The exact cosine of the given vectors (both unit to within rounding; normalised).
            let (lu, au) = (unit64(lw), unit64(aw));
            let c = -(lu[0] * au[0] + lu[1] * au[1] + lu[2] * au[2]);
            let got = spot.cone(l).to_f64();
            assert!((0.0..=1.0).contains(&got));
            if w <= 0.0 {
                if (c - ci).abs() > 4.0 * u {
                    assert_eq!(got, smoothstep64(c, ci, co), "hard edge {inner:?}: c {c}");
                }
                continue;
            }
            let want = smoothstep64(c, ci, co);
            let e = (got - want).abs();
            assert!(
                e <= bound,
                "cone ({inner:?}, {outer:?}) at c = {c}: {got} vs {want} ({e:e} > {bound:e})"
            );
            worst = worst.max(e / bound);
        }
    }
    worst
}

#[test]
fn spot_cone_within_its_bound_from_hard_edges_to_wider_than_a_hemisphere() {
    let (w32, w64) = (cone_worst::<f32>(), cone_worst::<f64>());
    println!("Spot::cone: f32 {w32:.3}, f64 {w64:.3} of the bound");
}

/// The zero `l` (the surface point at the spot's position) gives 0 whatever the cone; the
/// angles' rule is each type's own `PI`.
#[test]
fn spot_cone_of_the_zero_l_and_the_rule_for_pi() {
    let bulb = PointLight::new(Light::<f32>::default(), [1.0, 2.0, 3.0]).unwrap();
    for (inner, outer) in [
        (0.0, f32::from_bits(0x40490fd0)),
        (0.2, 2.0),
        (0.2, 1.6),
        (2.0, 2.0),
        (0.0, core::f32::consts::PI),
        (core::f32::consts::PI, core::f32::consts::PI),
    ] {
        let spot = Spot::new(bulb, [0.0, 0.0, -1.0], inner, outer).unwrap();
        assert_eq!(spot.cone(Vec3::ZERO), 0.0, "({inner}, {outer})");
        assert_eq!(spot.factor_at([1.0, 2.0, 3.0]), 0.0);
        let inv = Spot::new(
            bulb.with_attenuation(InverseSquare),
            [0.0, 0.0, -1.0],
            inner,
            outer,
        )
        .unwrap();
        assert_eq!(inv.factor_at([1.0, 2.0, 3.0]), 0.0, "not T::MAX");
        assert!(spot.cone(Vec3::new(f32::NAN, 0.0, 1.0)) == 0.0);
    }
    let bulb64 = PointLight::new(Light::<f64>::default(), [1.0, 2.0, 3.0]).unwrap();
    for (inner, outer) in [(0.2, 2.0), (0.2, 1.6), (2.0, 2.0)] {
        let spot = Spot::new(bulb64, [0.0, 0.0, -1.0], inner, outer).unwrap();
        assert_eq!(spot.cone(Vec3::ZERO), 0.0);
    }
    // Each type's PI is accepted; the f32 PI widened to f64 lies above f64's π.
    assert!(Spot::new(bulb, [0.0, 0.0, -1.0], 0.0, core::f32::consts::PI).is_ok());
    assert!(Spot::new(bulb64, [0.0, 0.0, -1.0], 0.0, core::f64::consts::PI).is_ok());
    assert!(
        Spot::new(
            bulb64,
            [0.0, 0.0, -1.0],
            0.0,
            f64::from(core::f32::consts::PI)
        )
        .is_err()
    );
    assert!(Spot::new(bulb, [0.0, 0.0, -1.0], 0.0, f32::from_bits(0x40490fdc)).is_err());
}

// ---------------------------------------------------------------------------------------------
// The composed model: ambient + direct against shade, α = 0 with Integer<N>, radiance's maximum.
// ---------------------------------------------------------------------------------------------

use phong::{Clamped, Intensity, Material, Shader, Specular};

fn rgb32(b: [u32; 3]) -> [f32; 3] {
    [
        f32::from_bits(b[0]),
        f32::from_bits(b[1]),
        f32::from_bits(b[2]),
    ]
}

fn apart<S: Specular<Params<f32> = Exponent<f32>>>(
    m: &Material<f32>,
    light: &Light<f32>,
    n: Vec3<f32>,
    l: Vec3<f32>,
    v: Vec3<f32>,
) -> u64 {
    type M<S> = Shader<Clamped, S>;
    let inc = M::<S>::prepare(l, v);
    let whole = M::<S>::shade(m, light, &inc, n);
    let parts = M::<S>::ambient(m, light.ambient) + M::<S>::direct(m, light, &inc, n);
    let mut worst = 0;
    for (a, b) in whole.to_array().into_iter().zip(parts.to_array()) {
        worst = worst.max(phong::tolerance::ulps_between(a, b));
    }
    worst
}

/// `Shader::ambient + Shader::direct` against `Shader::shade`: documented to agree to one
/// rounding, 2 floats apart in these cases; now documented (and held) to two floats.
#[test]
fn ambient_plus_direct_within_two_floats_of_shade() {
    let m = Material::new(
        rgb32([0x3ecd6fed, 0x3e3e0387, 0x3ef44051]),
        rgb32([0x3ebcb09b, 0x3df5865e, 0x3f203bf6]),
        rgb32([0x3f1825e1, 0x3f3f3e58, 0x3f35a57d]),
        5.0,
    )
    .unwrap();
    let light = Light::new(
        rgb32([0x3f4b225d, 0x3e22ce5b, 0x3f3c5405]),
        rgb32([0x3f1f273b, 0x3f0e2355, 0x3edf4db8]),
        rgb32([0x3f4a6834, 0x3f549b15, 0x3ee962a1]),
    )
    .unwrap();
    let (n, l, v) = (
        v32([0x3e30fc43, 0xbf7857e0, 0xbe2e88be]),
        v32([0x3e46f0d1, 0xbf5b7a7d, 0x3ef40ffa]),
        v32([0x3d8e2cd3, 0xbf2a8a37, 0xbf3e1873]),
    );
    let first = apart::<Phong>(&m, &light, n, l, v).max(apart::<BlinnPhong>(&m, &light, n, l, v));
    let m = Material::new(
        rgb32([0x3f000000, 0x3f400000, 0x3f400000]),
        rgb32([0x3f000000, 0x3f800000, 0x34000000]),
        rgb32([0x3f400000, 0x3f6c704d, 0x3f400000]),
        10.0,
    )
    .unwrap();
    let light = Light::new(
        [f32::from_bits(0x33800000); 3],
        [f32::from_bits(0x3f6207ad); 3],
        [1.0; 3],
    )
    .unwrap();
    let (l, v) = (
        v32([0x3f64ac5e, 0xbde5985a, 0x3edee5da]),
        v32([0xbe5b8209, 0x3f30d34c, 0x3f30cc1f]),
    );
    let second = apart::<BlinnPhong>(&m, &light, Vec3::Z, l, v);
    // Both were 2 floats apart with the former `halfway`; at most two now.
    assert!(first <= 2 && second <= 2, "{first} {second}");
    // A sweep: never more than two floats.
    let mut rng = Rng::new(77);
    let mut worst = 0;
    let unit = |rng: &mut Rng| {
        let a = unit64([
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(0.05, 1.0),
        ]);
        Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
    };
    for _ in 0..20_000 {
        let r = |rng: &mut Rng| [rng.unit() as f32, rng.unit() as f32, rng.unit() as f32];
        let m = Material::new(
            r(&mut rng),
            r(&mut rng),
            r(&mut rng),
            (rng.unit() * 50.0) as f32,
        )
        .unwrap();
        let light = Light::new(r(&mut rng), r(&mut rng), r(&mut rng)).unwrap();
        let (l, v) = (unit(&mut rng), unit(&mut rng));
        worst = worst
            .max(apart::<BlinnPhong>(&m, &light, Vec3::Z, l, v))
            .max(apart::<Phong>(&m, &light, Vec3::Z, l, v));
    }
    assert!(worst <= 2, "{worst}");
}

/// `α = 0` gives `Rs·Ls` at every tier that raises to the material's exponent; `Integer<N>`
/// raises to `N` whatever `α` (its `Facts::uses_exponent` is false), as the docs now say.
#[test]
fn alpha_zero_and_integer_n() {
    let m = Material::new([0.0; 3], [0.0; 3], [1.0; 3], 0.0f32).unwrap();
    let light = Light::new([0.0; 3], [0.0; 3], [1.0; 3]).unwrap();
    let (l, v) = (Vec3::new(0.6f32, 0.0, 0.8), Vec3::new(0.0, 0.0, 1.0));
    type Int = Shader<Clamped, BlinnPhong<Integer<8>>>;
    type Plain = Shader<Clamped, BlinnPhong<Faithful>>;
    let plain = Plain::shade(&m, &light, &Plain::prepare(l, v), Vec3::Z).r;
    assert_eq!(plain, 1.0);
    let int = Int::shade(&m, &light, &Int::prepare(l, v), Vec3::Z).r;
    let c = f64::from(Vec3::Z.dot(halfway(l, v)));
    assert!((f64::from(int) - c.powi(8)).abs() < 1e-6, "{int}");
    const { assert!(!Integer::<8>::FACTS.uses_exponent && Faithful::FACTS.uses_exponent) };
}

/// `Shader::radiance` at most `(Rd/π + Rs·N(α))·E·(1 + 8u) + (E + 1)·η` per channel, also where
/// `Rs`, `E` or the result is subnormal.
fn radiance_worst<S: Specular<Params<f32> = Exponent<f32>>>() -> f64 {
    type M<S> = Shader<Clamped, S>;
    let u = f64::from(f32::EPSILON) / 2.0;
    let eta = f64::from(f32::from_bits(1));
    let mut rng = Rng::new(0xabc);
    let mut worst = 0.0f64;
    let es = [
        f32::from_bits(1),
        f32::from_bits(7),
        1e-38,
        1e-20,
        1.0,
        1e20,
        1e30,
        3e38,
    ];
    let rs = [f32::from_bits(1), f32::from_bits(6), 1e-40, 1e-38, 0.5, 1.0];
    for i in 0..6000 {
        let e = es[i % es.len()];
        let r = rs[(i / es.len()) % rs.len()];
        let rd = if i % 3 == 0 {
            0.0
        } else {
            (rng.unit() as f32) * (1.0 - r)
        };
        let alpha = [0.0f32, 1.0, 6.0, 100.0, 1e4][i % 5];
        let m = Material::new([0.0; 3], [rd; 3], [r; 3], alpha).unwrap();
        let (l, v) = if i % 2 == 0 {
            (Vec3::Z, Vec3::Z)
        } else {
            let a = unit64([rng.range(-0.3, 0.3), rng.range(-0.3, 0.3), 1.0]);
            let b = unit64([-a[0], -a[1], a[2]]);
            (
                Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32),
                Vec3::new(b[0] as f32, b[1] as f32, b[2] as f32),
            )
        };
        let got = M::<S>::radiance(
            &m,
            Intensity::new([e; 3]).unwrap(),
            &M::<S>::prepare(l, v),
            Vec3::Z,
        )
        .r;
        let nrm = f64::from(S::normalization::<f32>(Exponent::new(alpha).unwrap()));
        let max = (f64::from(rd) / core::f64::consts::PI + f64::from(r) * nrm) * f64::from(e);
        let bound = max * (1.0 + 8.0 * u) + (f64::from(e) + 1.0) * eta;
        assert!(
            f64::from(got) <= bound,
            "{}: Rd {rd:e}, Rs {r:e}, α {alpha}, E {e:e}: {got:e} > {bound:e} (max {max:e})",
            core::any::type_name::<S>()
        );
        if max > 1e-30 && f64::from(got) > max {
            worst = worst.max((f64::from(got) - max) / (bound - max));
        }
    }
    worst
}

#[test]
fn radiance_within_its_maximum_also_where_subnormal() {
    // The reproducers: Rs = 1, α = 6, E = 2⁻¹⁴⁹ gives 2⁻¹⁴⁹ (above the formula's 7.28e-46);
    // Rs = 6·2⁻¹⁴⁹, α = 1, E = 1e30: 1.047× the formula.
    type M = Shader<Clamped, BlinnPhong>;
    let tiny = f32::from_bits(1);
    let m = Material::new([0.0; 3], [0.0; 3], [1.0; 3], 6.0).unwrap();
    let got = M::radiance(
        &m,
        Intensity::new([tiny; 3]).unwrap(),
        &M::prepare(Vec3::Z, Vec3::Z),
        Vec3::Z,
    )
    .r;
    assert_eq!(got, tiny);
    let (wp, wb) = (radiance_worst::<Phong>(), radiance_worst::<BlinnPhong>());
    println!(
        "radiance above the formula's maximum, as a fraction of the allowance: Phong {wp:.3}, Blinn-Phong {wb:.3}"
    );
}

// ---------------------------------------------------------------------------------------------
// The test kit catches a wrong-sign reflection and a swapped l/v in every assertion that takes
// a model, and its report names the property and the input.
// ---------------------------------------------------------------------------------------------

#[cfg(feature = "proptest")]
mod kit_catches {
    use phong::albedo::{Frame, GaussLegendre};
    use phong::normalized::{lambert_brdf, phong_brdf, phong_normalization};
    use phong::tolerance::Tolerance;
    use phong::{Float, Light, Material, Rgb, Vec3, kit, phong, reflect};

    /// The panic message of `f`, which must panic.
    fn message(f: impl FnOnce() + std::panic::UnwindSafe) -> String {
        let payload = std::panic::catch_unwind(f).expect_err("the broken model passed");
        payload
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap()
    }

    /// Phong with the reflection of the wrong sign: the mirror of `−l`, which is `−r`.
    fn wrong_sign(
        m: &Material<f32>,
        light: &Light<f32>,
        n: Vec3<f32>,
        l: Vec3<f32>,
        v: Vec3<f32>,
    ) -> Rgb<f32> {
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            return Rgb::BLACK;
        }
        let lobe = v.dot(reflect(-l, n)).clamp01().powf(m.lobe.get());
        m.diffuse.rgb() * light.diffuse.rgb() * n_dot_l.min(1.0)
            + m.specular.rgb() * light.specular.rgb() * lobe
    }

    /// The crate's Phong with `l` and `v` swapped.
    fn swapped(
        m: &Material<f32>,
        light: &Light<f32>,
        n: Vec3<f32>,
        l: Vec3<f32>,
        v: Vec3<f32>,
    ) -> Rgb<f32> {
        phong(m, light, n, v, l)
    }

    fn tol() -> Tolerance {
        Tolerance::rel(4.0 * f64::from(f32::EPSILON))
    }

    #[test]
    fn assert_shader_catches_both() {
        kit::assert_shader(phong::<f32>, tol());
        let m = message(|| kit::assert_shader(wrong_sign, tol()));
        assert!(m.contains("mirror") && m.contains("at case"), "{m}");
        let m = message(|| kit::assert_shader(swapped, tol()));
        assert!(m.contains("below") && m.contains("at case"), "{m}");
    }

    #[test]
    fn assert_matches_catches_both() {
        let t = |c: &kit::Case<f32>| {
            let peak = c.material.diffuse.rgb() * c.light.diffuse.rgb()
                + c.material.specular.rgb() * c.light.specular.rgb();
            kit::lobe_tolerance(c, f64::from(peak.r.max(peak.g).max(peak.b)))
        };
        let m = message(|| kit::assert_matches(wrong_sign, phong::<f32>, t));
        assert!(
            m.contains("matches the reference shader") && m.contains("at case"),
            "{m}"
        );
        let m = message(|| kit::assert_matches(swapped, phong::<f32>, t));
        assert!(
            m.contains("matches the reference shader") && m.contains("at case"),
            "{m}"
        );
    }

    /// The normalised Phong BRDF with the wrong-sign reflection.
    fn wrong_sign_brdf(m: &Material<f64>, n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>) -> Rgb<f64> {
        let lobe = v.dot(reflect(-l, n)).clamp01().powf(m.lobe.get());
        lambert_brdf(m.diffuse) + m.specular.rgb() * (phong_normalization(m.lobe) * lobe)
    }
    /// A BRDF with the `n·l` of the rendering equation folded in, evaluated with `l` and `v`
    /// swapped: `f·(n·v)`.
    fn swapped_cosine_brdf(
        m: &Material<f64>,
        n: Vec3<f64>,
        l: Vec3<f64>,
        v: Vec3<f64>,
    ) -> Rgb<f64> {
        (lambert_brdf(m.diffuse) + m.specular.rgb() * phong_brdf(n, v, l, m.lobe))
            * n.dot(v).clamp01()
    }
    fn brdf_tol(c: &kit::Case<f64>) -> Tolerance {
        kit::lobe_tolerance(
            c,
            phong_normalization(c.material.lobe) + 1.0 / core::f64::consts::PI,
        )
    }

    #[test]
    fn assert_brdf_catches_both() {
        let m = message(|| kit::assert_brdf(wrong_sign_brdf, brdf_tol));
        assert!(m.contains("mirror") && m.contains("at case"), "{m}");
        let m = message(|| kit::assert_brdf(swapped_cosine_brdf, brdf_tol));
        assert!(m.contains("reciprocity") && m.contains("at case"), "{m}");
        // Swapping l and v in a reciprocal BRDF is the same function: it passes, rightly.
        kit::assert_brdf(
            |m: &Material<f64>, n, l, v| {
                lambert_brdf(m.diffuse) + m.specular.rgb() * phong_brdf(n, v, l, m.lobe)
            },
            brdf_tol,
        );
    }

    #[test]
    fn assert_energy_catches_both() {
        let gl = GaussLegendre::<24>::new();
        let frame = |a| Frame::Mirror { exponent: a };
        let t = Tolerance::abs(1e-9);
        let m = message(|| kit::assert_energy(&gl, frame, wrong_sign_brdf, 1000.0, t));
        assert!(m.contains("mirror") && m.contains("at case"), "{m}");
        let m = message(|| kit::assert_energy(&gl, frame, swapped_cosine_brdf, 1000.0, t));
        assert!(m.contains("reciprocity") && m.contains("at case"), "{m}");
    }

    /// A negative lobe's report says it is a wrong model, not a rounding.
    #[test]
    fn a_negative_lobe_is_not_called_a_rounding() {
        let negative =
            |m: &Material<f32>, light: &Light<f32>, n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>| {
                let r = phong(m, light, n, l, v);
                r - Rgb::splat(1e-7) * m.specular.rgb()
            };
        let m = message(|| kit::assert_shader(negative, tol()));
        assert!(
            !m.contains("not a wrong model") && m.contains("is a wrong model"),
            "{m}"
        );
    }
}
