//! Each precision tier against an `f64` reference, over the domain its doc claims: every k-th
//! `f32` in `[0, 1]` times an exponent grid, every `f32` in `[1 − 2⁻¹⁰, 1]` (where large exponents
//! amplify error) for `α` up to `10⁴`, exponents aimed at the flush threshold, and the edge list.
//! Errors are checked in both directions through the crate's one tolerance helper. The bounds are
//! the tiers' public constants, the same ones their docs state.

use phong::edge;
use phong::precision::{Exact, Fast, Integer, NearMirror, Pow, SchlickPow, SphericalGaussian};
use phong::registry::{self, TierVisitor};
use phong::tolerance::{Tolerance, check};
use phong::{BlinnPhong, Exponent, Phong, Vec3, halfway};

/// The exponent grid of the sweeps (the documented range's landmarks plus a few in between and below 1).
const ALPHAS: [f64; 16] = [
    0.0, 0.25, 0.5, 1.0, 2.0, 5.0, 7.5, 10.0, 33.3, 100.0, 1000.0, 4321.0, 1e4, 1e5, 3.3e5, 1e6,
];

/// How much sparser the range checks' grid is in debug builds (`cargo test`) than in optimised
/// builds without debug assertions (`cargo test --release`, CI's .ci/steps/30-full.sh), where it runs in full: odd, so the
/// stride through the `f32` bits stays odd.
const SPARSER: usize = if cfg!(debug_assertions) { 7 } else { 1 };

/// The reference `c^α` in `f64`, with the crate's rule that `c = 0` gives 0 for every `α`.
fn reference_pow(c: f64, alpha: f64) -> f64 {
    if c > 0.0 { c.powf(alpha) } else { 0.0 }
}

fn exp_of(a: f64) -> Exponent<f32> {
    Exponent::new(a as f32).unwrap()
}

/// Every 8191st `f32` in `[0, 1]` (odd stride: every exponent, scattered mantissas), with 1.
fn strided_unit() -> Vec<f32> {
    let mut v: Vec<f32> = (0..=1.0f32.to_bits())
        .step_by(8191)
        .map(f32::from_bits)
        .collect();
    v.push(1.0);
    v
}

/// Every `f32` in `[1 − 2⁻¹⁰, 1]`: 16 385 values.
fn near_one() -> Vec<f32> {
    let lo = (1.0f32 - 1.0 / 1024.0).to_bits();
    (lo..=1.0f32.to_bits()).map(f32::from_bits).collect()
}

/// `(c, α)` pairs that put `α·log2 c` on a grid in `[−40, 0]`: the high-|y| end where the fast
/// tier's error is largest, on both sides of its flush threshold (`y = −32`).
fn aimed_pairs() -> Vec<(f32, f32)> {
    let mut out = Vec::new();
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for i in 0..60_000 {
        let c = f32::from_bits((next() % u64::from(1.0f32.to_bits())) as u32);
        if c <= 0.0 {
            continue;
        }
        let y = -40.0 * f64::from(i % 4001) / 4000.0;
        let a = (y / f64::from(c).log2()).min(1e6) as f32;
        out.push((c, a));
    }
    out
}

/// The `f32` fast-tier check: relative bound above the flush threshold, exactly 0 below it
/// (a band of the bound's width around the threshold may go either way).
struct FlushCheck {
    rel: f64,
    flush: f64,
    worst: f64,
}

impl FlushCheck {
    fn new(rel: f64, flush: f64) -> Self {
        Self {
            rel,
            flush,
            worst: 0.0,
        }
    }

    fn add(&mut self, got: f64, reference: f64, what: &dyn Fn() -> String) {
        if reference < self.flush * (1.0 - self.rel) {
            assert_eq!(got, 0.0, "not flushed: {}", what());
            return;
        }
        if got == 0.0 && reference < self.flush * (1.0 + self.rel) {
            return;
        }
        let r = check(got, reference, Tolerance::rel(self.rel));
        assert!(
            r.is_ok(),
            "{r:?}: got {got:e}, want {reference:e}: {}",
            what()
        );
        self.worst = self.worst.max((got - reference).abs() / reference);
    }
}

#[test]
fn fast_f32_relative_bound() {
    let mut c = FlushCheck::new(Fast::MAX_REL_ERROR_F32, Fast::FLUSH_BELOW_F32);
    let mut run = |b: f32, a: f32| {
        let got = f64::from(Fast::pow(b, Exponent::new(a).unwrap()));
        let reference = reference_pow(f64::from(b), f64::from(a));
        c.add(got, reference, &|| format!("Fast::pow({b:e}, {a:e})"));
    };
    for &a in &ALPHAS {
        for &b in &strided_unit() {
            run(b, a as f32);
        }
        if a <= 1e4 {
            for &b in &near_one() {
                run(b, a as f32);
            }
        }
    }
    for (b, a) in aimed_pairs() {
        run(b, a);
    }
    eprintln!(
        "Fast f32: max relative error {:.3e} (bound {:e})",
        c.worst,
        Fast::MAX_REL_ERROR_F32
    );
}

#[test]
fn fast_f64_relative_bound() {
    let mut c = FlushCheck::new(Fast::MAX_REL_ERROR_F64, Fast::FLUSH_BELOW_F64);
    for &a in &ALPHAS {
        let mut bases: Vec<f64> = strided_unit().into_iter().map(f64::from).collect();
        bases.extend(near_one().into_iter().map(f64::from).step_by(7));
        bases.extend((0..20_000).map(|i| 1.0 - f64::from(i) * 1e-12));
        for b in bases {
            let got = Fast::pow(b, Exponent::new(a).unwrap());
            c.add(got, reference_pow(b, a), &|| {
                format!("Fast::pow({b:e}, {a:e}) f64")
            });
        }
    }
    eprintln!(
        "Fast f64: max relative error {:.3e} (bound {:e})",
        c.worst,
        Fast::MAX_REL_ERROR_F64
    );
}

fn integer_bound<const N: u32>() {
    let alpha = Integer::<N>::exponent::<f32>();
    let mut bases = strided_unit();
    bases.extend(near_one());
    for b in bases {
        let got = f64::from(Integer::<N>::pow(b, alpha));
        let reference = reference_pow(f64::from(b), f64::from(N));
        if reference < f64::from(f32::MIN_POSITIVE) {
            // Flushed (or a rounding away from the threshold): never a subnormal.
            assert!(got == 0.0 || got >= f64::from(f32::MIN_POSITIVE));
            continue;
        }
        let r = check(
            got,
            reference,
            Tolerance::rel(Integer::<N>::MAX_REL_ERROR_F32),
        );
        assert!(r.is_ok(), "Integer<{N}>({b:e}): {r:?}");
    }
}

#[test]
fn integer_relative_bound() {
    integer_bound::<0>();
    integer_bound::<1>();
    integer_bound::<2>();
    integer_bound::<3>();
    integer_bound::<5>();
    integer_bound::<8>();
    integer_bound::<16>();
    integer_bound::<31>();
    integer_bound::<64>();
    integer_bound::<128>();
}

#[test]
fn spherical_gaussian_absolute_bound() {
    let mut bases = strided_unit();
    bases.extend(near_one());
    for &a in &ALPHAS {
        let tol = Tolerance::abs(SphericalGaussian::max_abs_error(a));
        for &b in &bases {
            let got = f64::from(SphericalGaussian::pow(b, exp_of(a)));
            let reference = reference_pow(f64::from(b), a);
            let r = check(got, reference, tol);
            assert!(r.is_ok(), "SG({b:e}, {a}): {r:?}");
        }
    }
    // The bound is attained (it is a supremum, not a loose cap): near s = α(1 − c) = 2.
    let a = 1e4f64;
    let c = (1.0 - 2.0 / a) as f32;
    let err = f64::from(SphericalGaussian::pow(c, exp_of(a))) - f64::from(c).powf(a);
    assert!(err > 0.7 * (SphericalGaussian::max_abs_error(a) - SphericalGaussian::EVAL_ABS_ERROR));
}

#[test]
fn schlick_absolute_bound() {
    let mut bases = strided_unit();
    bases.extend(near_one());
    let mut worst = 0.0f64;
    for &a in ALPHAS.iter().filter(|&&a| a >= 1.0) {
        for &b in &bases {
            let got = f64::from(SchlickPow::pow(b, exp_of(a)));
            let reference = reference_pow(f64::from(b), a);
            let r = check(got, reference, Tolerance::abs(SchlickPow::MAX_ABS_ERROR));
            assert!(r.is_ok(), "SchlickPow({b:e}, {a}): {r:?}");
            worst = worst.max((got - reference).abs());
        }
    }
    // The limit 0.2036 is approached at large α: the bound is not loose.
    assert!(worst > 0.2, "{worst}");
}

/// Every tier on `c ∈ [0, 1]` and the edge list: finite, in `[0, 1]`, never subnormal (except
/// [`Exact`], which is libm and documented not to flush), 0 at `c = 0` for every `α`.
fn range_checks<P: Pow>() {
    let may_be_subnormal = P::FACTS.subnormal_results;
    let mut alphas: Vec<f32> = ALPHAS.iter().map(|&a| a as f32).collect();
    alphas.extend(edge::exponents::<f32>());
    let mut bases: Vec<f32> = strided_unit().into_iter().step_by(SPARSER).collect();
    // The edge list's values in [0, 1] (the domain of `Pow`), NaN included (it gives 0).
    bases.extend(edge::scalars::<f32>().filter(|&x| x.is_nan() || (0.0..=1.0).contains(&x)));
    bases.extend(near_one().into_iter().step_by(97));
    for &a in &alphas {
        let alpha = Exponent::new(a).unwrap();
        assert_eq!(P::pow(0.0f32, alpha), 0.0, "{} at c = 0, α = {a}", P::NAME);
        assert_eq!(P::pow(-0.0f32, alpha), 0.0);
        assert_eq!(P::pow(f32::NAN, alpha), 0.0, "{}: NaN gives 0", P::NAME);
        assert_eq!(P::pow_one_minus(1.0f32, alpha), 0.0);
        assert_eq!(P::pow_one_minus(f32::NAN, alpha), 0.0);
        for &b in &bases {
            for r in [P::pow(b, alpha), P::pow_one_minus(b, alpha)] {
                assert!(
                    r.is_finite() && (0.0..=1.0).contains(&r),
                    "{}({b:e}, {a:e}) = {r:e}",
                    P::NAME
                );
                assert!(
                    may_be_subnormal || r == 0.0 || r >= f32::MIN_POSITIVE,
                    "{}({b:e}, {a:e}) = {r:e} is subnormal",
                    P::NAME
                );
            }
        }
    }
}

struct RangeChecks;
impl TierVisitor for RangeChecks {
    fn visit<P: Pow>(&mut self) {
        range_checks::<P>();
    }
}

#[test]
fn every_tier_stays_in_range_and_never_subnormal() {
    registry::for_each_tier(&mut RangeChecks);
    range_checks::<Integer<5>>();
    // 0.5^10000 and friends: flushed, exactly +0.
    let a = Exponent::new(1e4f32).unwrap();
    assert_eq!(Fast::pow(0.5f32, a).to_bits(), 0);
    assert_eq!(SphericalGaussian::pow(0.5f32, a).to_bits(), 0);
    assert_eq!(Integer::<10000>::pow(0.5f32, a).to_bits(), 0);
}

/// Every registered tier within its own stated bound ([`Pow::bound`], from `Pow::FACTS`) on a
/// stride through `(0, 1]` and the grid next to 1, in `f32` against `f64`'s `powf` (glibc, whose
/// error is a few `f64` ulps: 2⁻²⁹ of an `f32` ulp) and in `f64` against the same `f64`
/// evaluation where the bound is far above `f64`'s rounding.
fn within_bound<P: Pow>() {
    let bases: Vec<f32> = strided_unit()
        .into_iter()
        .step_by(7)
        .chain(near_one().into_iter().step_by(211))
        .collect();
    for a in ALPHAS {
        let a32 = a as f32;
        let alpha = Exponent::new(a32).unwrap();
        let power = P::effective_exponent(f64::from(a32));
        let bound = P::bound::<f32>(f64::from(a32));
        for &b in &bases {
            let exact = if b > 0.0 {
                f64::from(b).powf(power)
            } else {
                0.0
            }; // the 0^0 = 0 rule
            let got = f64::from(P::pow(b, alpha));
            assert!(
                bound.allows(exact, got),
                "{}: {b:e}^{a:e} = {got:e}, exact {exact:e}, bound {bound:?}",
                P::NAME
            );
        }
    }
}

struct WithinBound;
impl TierVisitor for WithinBound {
    fn visit<P: Pow>(&mut self) {
        within_bound::<P>();
    }
}

#[test]
fn every_tier_within_its_stated_bound() {
    registry::for_each_tier(&mut WithinBound);
}

#[test]
fn pow_one_minus_matches_pow_of_exact_complement() {
    // For x whose complement 1 − x is exact in f32, the two entry points agree within the bound.
    for &a in &ALPHAS {
        let alpha = exp_of(a);
        for &c in near_one().iter().step_by(31) {
            let x = 1.0 - c; // exact (Sterbenz)
            let reference = f64::from(c).powf(a);
            if reference < Fast::FLUSH_BELOW_F32 * 2.0 {
                continue;
            }
            let got = f64::from(Fast::pow_one_minus(x, alpha));
            assert!(Tolerance::rel(Fast::MAX_REL_ERROR_F32).accepts(got, reference));
            // Exact's form rounds α·ln_1p(−x) once: (3 + |α·ln c|)·ε relative.
            let got = f64::from(Exact::pow_one_minus(x, alpha));
            let eps = f64::from(f32::EPSILON);
            let tol = (3.0 + (a * f64::from(c).ln()).abs()) * eps;
            assert!(
                Tolerance::rel(tol).accepts(got, reference),
                "{got} {reference}"
            );
        }
    }
}

/// Near-mirror configurations in `f32`: unit `l`, `v` placed symmetrically about a direction
/// `m` a small angle from `n`, `h = halfway(l, v)` in `f32`. The reference is the `f64` power of
/// the cosine of the angle between the *same* `f32` vectors (normalised in `f64`).
fn near_mirror_configs() -> Vec<(Vec3<f32>, Vec3<f32>, Vec3<f32>)> {
    let mut out = Vec::new();
    for i in 0..4000u32 {
        let fi = f64::from(i);
        // Normal in a general direction (all three components non-trivial).
        let (th, ph) = (
            0.3 + 0.7 * (fi * 0.618).fract(),
            std::f64::consts::TAU * (fi * 0.414).fract(),
        );
        let n64 = [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()];
        // 1 − cos(angle(n, m)) from 0 to 1e-4, log-spread.
        let x = if i % 10 == 0 {
            0.0
        } else {
            1e-4 * 10f64.powf(-6.0 * (fi * 0.7548).fract())
        };
        let ang = (1.0 - x).acos();
        // Tangent directions to n.
        let t1 = normalize([-n64[1], n64[0], 0.0]);
        let t2 = cross(n64, t1);
        let psi = std::f64::consts::TAU * (fi * 0.2357).fract();
        let w = add(scale(t1, psi.cos()), scale(t2, psi.sin()));
        let m = add(scale(n64, ang.cos()), scale(w, ang.sin()));
        // l and v at ±40° from m in a plane containing m.
        let u = normalize(cross(m, w));
        let (s, c) = (0.7f64.sin(), 0.7f64.cos());
        let l = add(scale(m, c), scale(u, s));
        let v = add(scale(m, c), scale(u, -s));
        let f = |a: [f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
        out.push((f(n64), f(l), f(v)));
    }
    out
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn normalize(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    scale(a, 1.0 / l)
}
fn to64(v: Vec3<f32>) -> [f64; 3] {
    normalize([f64::from(v.x), f64::from(v.y), f64::from(v.z)])
}
/// `cos^α` of the angle between two `f32` vectors, in `f64` without cancellation.
/// `cos^α` of the angle between the given `a` and `b` (normalised by their lengths), in `f64`:
/// `1 − cos` is within about 1e−16 absolute, far below what `α = 10⁴` amplifies to 1e−6.
fn reference_lobe(a: Vec3<f32>, b: Vec3<f32>, alpha: f64) -> f64 {
    reference_lobe64(to64(a), to64(b), alpha)
}

fn reference_lobe64(a: [f64; 3], b: [f64; 3], alpha: f64) -> f64 {
    let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    let x = 1.0 - dot(a, b) / (dot(a, a) * dot(b, b)).sqrt();
    (alpha * (-x).ln_1p()).exp()
}

/// The exact mirror direction of `l` about `n`, `2(n·l)/(n·n)·n − l`, in `f64` (not the
/// crate's rounded `reflect`).
fn mirror64(l: Vec3<f32>, n: Vec3<f32>) -> [f64; 3] {
    let (l, n) = (to64(l), to64(n));
    let k =
        2.0 * (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    [k * n[0] - l[0], k * n[1] - l[1], k * n[2] - l[2]]
}

#[test]
fn near_mirror_at_alpha_1e4_within_1e6() {
    const BOUND: f64 = 1e-6;
    let alpha = Exponent::new(1e4f32).unwrap();
    let (mut worst_naive, mut worst_exact, mut worst_fast) = (0.0f64, 0.0f64, 0.0f64);
    for (n, l, v) in near_mirror_configs() {
        let h = halfway(l, v);
        let reference = reference_lobe(n, h, 1e4);
        let rel = |got: f32| (f64::from(got) - reference).abs() / reference;
        let exact = BlinnPhong::<NearMirror<Exact>>::lobe(n, h, alpha);
        let fast = BlinnPhong::<NearMirror<Fast>>::lobe(n, h, alpha);
        for (name, got) in [("Exact", exact), ("Fast", fast)] {
            let r = check(f64::from(got), reference, Tolerance::rel(BOUND));
            assert!(r.is_ok(), "NearMirror<{name}>: {r:?}, n {n:?} h {h:?}");
        }
        worst_exact = worst_exact.max(rel(exact));
        worst_fast = worst_fast.max(rel(fast));
        worst_naive = worst_naive.max(rel(BlinnPhong::<Exact>::lobe(n, h, alpha)));

        // Phong: v against the exact mirror direction of l (the lobe does not use the rounded
        // `reflect`), with l placed so that the mirror is near v.
        let reference = reference_lobe64(to64(v), mirror64(l, n), 1e4);
        let got = Phong::<NearMirror<Fast>>::lobe(n, l, v, alpha);
        let c = check(f64::from(got), reference, Tolerance::rel(BOUND));
        assert!(
            c.is_ok() || reference < 1e-30,
            "Phong NearMirror<Fast>: {c:?}"
        );
    }
    eprintln!(
        "alpha = 1e4, near mirror: naive {worst_naive:.2e}, NearMirror<Exact> {worst_exact:.2e}, NearMirror<Fast> {worst_fast:.2e}"
    );
    // The test can tell the difference: the naive dot product misses the bound by far.
    assert!(worst_naive > 10.0 * BOUND, "{worst_naive}");
}
