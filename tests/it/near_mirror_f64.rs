//! The `f64` near-mirror lobes within their documented bound (`NearMirror`'s docs: `P`'s own
//! bound for `(1 − x)^α` plus the lobe's change `exact·expm1(α·Δx/(1 − x))` where the `f64`
//! computation moves `x` by `Δx = 4ε·x` from a given `h`, by `2ε·√(2x) + 4ε·x` through the
//! crate's `reflect` or `halfway`, `ε = 2⁻⁵²`): `BlinnPhong<NearMirror<P>>::lobe` from a given
//! `h`, `Phong<NearMirror<P>>::lobe` and `Shader<NoDiffuse, BlinnPhong<NearMirror<P>>>::shade`
//! from `l` and `v`, where that bound is tight: `x = 1 − cos` just above each power of two from
//! `2⁻¹` to `2⁻⁵⁰`, at exponents from `10⁻³` to `f64::MAX` (among them `2ᵏ`, `10·2ᵏ` and
//! `500·2ᵏ` for `x ≈ 2⁻ᵏ`: lobes near `e⁻¹`, `e⁻¹⁰` and `e⁻⁵⁰⁰`).
//!
//! The reference does not share the crate's roundings: `x` from the given `f64` vectors,
//! normalised and (for Phong) mirrored in double-double arithmetic, and `(1 − x)^α` in
//! double-double (`phong_support::dd`'s `exp`, a series for `ln(1 − x)` at small `x`), to about
//! `2⁻⁷⁰` relative of `x`, far below the `2⁻⁵²` under test.
//!
//! ```sh
//! cargo test --all-features --test it near_mirror_f64 -- --nocapture
//! ```
//! prints the largest error as a fraction of the allowance per tier and lobe.

use phong::precision::Pow;
use phong::registry::{TierVisitor, for_each_tier};
use phong::{BlinnPhong, Exponent, Light, Material, NoDiffuse, Phong, Shader, Vec3};
use phong_support::Rng;
use phong_support::dd;

type D = (f64, f64);

const EPS: f64 = f64::EPSILON;

fn neg(a: D) -> D {
    (-a.0, -a.1)
}
fn sub(a: D, b: D) -> D {
    dd::add(a, neg(b))
}
fn dot(a: [D; 3], b: [D; 3]) -> D {
    dd::add(
        dd::add(dd::mul(a[0], b[0]), dd::mul(a[1], b[1])),
        dd::mul(a[2], b[2]),
    )
}
fn exact(v: [f64; 3]) -> [D; 3] {
    v.map(|c| (c, 0.0))
}

/// `v/|v|` in double-double for a vector within a few `ε` of unit length: `1/√(1 + a)` by its
/// series to `a³` (`|a| < 10⁻¹⁵`, so the first term left out is below `10⁻⁶⁰`).
fn normalise(v: [f64; 3]) -> [D; 3] {
    let e = exact(v);
    let a = sub(dot(e, e), (1.0, 0.0));
    let a2 = dd::mul(a, a);
    let a3 = dd::mul(a2, a);
    let inv = dd::add(
        dd::add((1.0, 0.0), dd::mul(a, (-0.5, 0.0))),
        dd::add(dd::mul(a2, (0.375, 0.0)), dd::mul(a3, (-0.3125, 0.0))),
    );
    e.map(|c| dd::mul(c, inv))
}

/// `1 − cos` of the angle between two unit double-double vectors, as `|a − b|²/2`: no
/// cancellation, so relative to `x` (not to 1).
fn one_minus_cos(a: [D; 3], b: [D; 3]) -> D {
    let d = [sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2])];
    let s = dot(d, d);
    (s.0 / 2.0, s.1 / 2.0)
}

/// The exact mirror direction of unit `l` about unit `n`: `2(n·l)n − l`.
fn mirror(n: [D; 3], l: [D; 3]) -> [D; 3] {
    let k = dot(n, l);
    let k = (2.0 * k.0, 2.0 * k.1);
    [0, 1, 2].map(|i| sub(dd::mul(k, n[i]), l[i]))
}

/// `a/d` in double-double for a small integer `d`: the remainder of the high part is exact
/// (fused multiply-add).
fn div(a: D, d: f64) -> D {
    let q = a.0 / d;
    let rem = (-q).mul_add(d, a.0);
    dd::fast_two_sum(q, (rem + a.1) / d)
}

/// `ln(1 − x)` in double-double: the series `−Σ xⁱ/i` below `2⁻⁸` (to the term under `2⁻¹¹⁰`
/// of `x`), else `ln` of the double-double `1 − x`.
fn ln_one_minus(x: D) -> D {
    if x.0 >= 1.0 / 256.0 {
        return dd::ln(sub((1.0, 0.0), x));
    }
    let mut sum = neg(x);
    let mut p = x;
    for i in 2..=16 {
        p = dd::mul(p, x);
        let t = div(p, f64::from(i));
        sum = sub(sum, t);
        if t.0.abs() < x.0 * 1e-34 {
            break;
        }
    }
    sum
}

/// `(1 − x)^α` as `(hi, lo)`; `lo` is 0 where the result is below `2⁻⁹⁰⁰` (scaling it would
/// underflow), where `hi` carries one rounding (the checks allow the smallest subnormal for it).
fn lobe(x: D, alpha: f64) -> D {
    let y = dd::mul(ln_one_minus(x), (alpha, 0.0));
    if y.0 < -760.0 || y.0.is_nan() {
        return (0.0, 0.0);
    }
    let (m, k) = dd::exp(y);
    let (s1, s2) = (f64::from(k / 2).exp2(), f64::from(k - k / 2).exp2());
    if k > -900 {
        (m.0 * s1 * s2, m.1 * s1 * s2)
    } else {
        ((m.0 + m.1) * s1 * s2, 0.0)
    }
}

/// How the lobe gets its `x`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Path {
    /// `BlinnPhong::lobe(n, h)`: `|n − h|²/2` of the given vectors.
    GivenH,
    /// `Phong::lobe(n, l, v)`: `|v − r|²/2` with the crate's `reflect`.
    Reflect,
    /// `Shader<_, BlinnPhong<P>>` from `l` and `v`: `|n − h|²/2` with the crate's `halfway`.
    Halfway,
}

/// The documented bound: `P`'s own for `(1 − x)^α` plus the lobe's change where `x` moves by
/// `4ε·x` (given `h`) or `2ε·√(2x) + 4ε·x` (through `reflect` or `halfway`), at most 1 (every
/// lobe is in `[0, 1]`).
fn allowance<P: Pow>(alpha: f64, x: f64, exact: f64, path: Path) -> f64 {
    let own = P::bound_one_minus::<f64>(alpha).allowance(exact);
    let root = if path == Path::GivenH { 0.0 } else { 2.0 };
    let dx = root * EPS * (2.0 * x).sqrt() + 4.0 * EPS * x;
    let moved = exact * (alpha * dx / (1.0 - x)).exp_m1();
    own + moved.min(1.0)
}

/// A unit `f64` vector at the angle whose `1 − cos` is about `x` from unit `n`, towards `t`
/// (unit, orthogonal to `n`): `θ = 2·asin(√(x/2))`, without the cancellation of `acos(1 − x)`.
fn at_angle(n: [f64; 3], t: [f64; 3], x: f64) -> [f64; 3] {
    let th = 2.0 * (x / 2.0).sqrt().asin();
    let (c, s) = (th.cos(), th.sin());
    unit([0, 1, 2].map(|i| n[i] * c + t[i] * s))
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|c| c / l)
}
fn v3(a: [f64; 3]) -> Vec3<f64> {
    Vec3::new(a[0], a[1], a[2])
}

/// The exponents for `x ≈ 2⁻ᵏ`: small, the lobes near `e⁻¹`, `e⁻¹⁰`, `e⁻⁵⁰⁰`, the usual
/// `10⁴` and huge ones up to `f64::MAX`.
fn alphas(k: i32) -> [f64; 9] {
    let p = f64::from(k).exp2();
    [
        1e-3,
        1.0,
        p,
        10.0 * p,
        500.0 * p,
        1e4,
        1e12,
        1e300,
        f64::MAX,
    ]
}

/// The exact `1 − cos` between `n` and the bisector of `l` and `v`, all normalised in
/// double-double (`|l̂ + v̂|` by a Newton step on the `f64` square root).
fn one_minus_cos_bisector(n: [f64; 3], l: [f64; 3], v: [f64; 3]) -> D {
    let (l, v) = (normalise(l), normalise(v));
    let b = [0, 1, 2].map(|i| dd::add(l[i], v[i]));
    let p = dot(b, b);
    let s0 = p.0.sqrt();
    let r = sub(p, dd::mul((s0, 0.0), (s0, 0.0)));
    let s = dd::add((s0, 0.0), (r.0 / (2.0 * s0), 0.0));
    let inv = dd::recip(s);
    one_minus_cos(normalise(n), b.map(|c| dd::mul(c, inv)))
}

/// The largest error as a fraction of the allowance per [`Path`], and the same without the
/// allowance for `x` (which must exceed 1, or the inputs do not reach what the bound is
/// for), over 6 configurations per power of two.
fn worst<P: Pow>() -> ([f64; 3], [f64; 3]) {
    let mut rng = Rng::new(0x6e65_6172_6d69);
    let mut w = [0.0f64; 3];
    let mut no_x = [0.0f64; 3];
    for k in 1..=50 {
        let p = f64::from(-k).exp2();
        let mut found = 0;
        let mut tries = 0;
        while found < 6 && tries < 10_000 {
            tries += 1;
            let s = rng.sphere();
            let n = unit([s.x, s.y, s.z]);
            let s = rng.sphere();
            let d = s.x * n[0] + s.y * n[1] + s.z * n[2];
            let t = unit([s.x - d * n[0], s.y - d * n[1], s.z - d * n[2]]);
            let aim = p * (1.0 + rng.unit() / 512.0);
            let h = at_angle(n, t, aim);
            let (nn, hh) = (normalise(n), normalise(h));
            let x = one_minus_cos(nn, hh);
            if !(x.0 >= p && x.0 < p * (1.0 + 1.0 / 256.0)) {
                continue;
            }
            // Phong: v = n and l the mirror of h about n (rounded to f64), so that the
            // mirror direction of l is h again, up to the roundings `reflect` makes.
            let l = unit(mirror(nn, hh).map(|c| c.0 + c.1));
            let xr = one_minus_cos(nn, mirror(nn, normalise(l)));
            // Blinn-Phong from l and v: both 0.3 rad from h, in the plane of h and a direction
            // u orthogonal to it, so that their bisector is h up to roundings.
            let s = rng.sphere();
            let d = s.x * h[0] + s.y * h[1] + s.z * h[2];
            let u = unit([s.x - d * h[0], s.y - d * h[1], s.z - d * h[2]]);
            let (c, sn) = (0.3f64.cos(), 0.3f64.sin());
            let lh = unit([0, 1, 2].map(|i| h[i] * c + u[i] * sn));
            let vh = unit([0, 1, 2].map(|i| h[i] * c - u[i] * sn));
            let xh = one_minus_cos_bisector(n, lh, vh);
            found += 1;
            for alpha in alphas(k) {
                let a = Exponent::new(alpha).unwrap();
                let power = P::effective_exponent(alpha);
                // Rs = Ls = 1 and nothing else: the shaded value is the lobe itself.
                let m = Material::new([0.0; 3], [0.0; 3], [1.0; 3], alpha).unwrap();
                let light = Light::new([0.0; 3], [0.0; 3], [1.0; 3]).unwrap();
                type S<P> = Shader<NoDiffuse, BlinnPhong<P>>;
                let inc = S::<P>::prepare(v3(lh), v3(vh));
                let shaded = S::<P>::shade(&m, &light, &inc, v3(n)).r;
                for (x, got, path) in [
                    (x, BlinnPhong::<P>::lobe(v3(n), v3(h), a), Path::GivenH),
                    (xr, Phong::<P>::lobe(v3(n), v3(l), v3(n), a), Path::Reflect),
                    (xh, shaded, Path::Halfway),
                ] {
                    let want = lobe(x, power);
                    let gap = ((got - want.0) - want.1).abs();
                    let allowed = allowance::<P>(power, x.0, want.0, path) + 5e-324;
                    // Without the part for x the bound is too small: the test could fail.
                    let own = P::bound_one_minus::<f64>(power).allowance(want.0) + 5e-324;
                    no_x[path as usize] = no_x[path as usize].max(gap / own);
                    let r = gap / allowed;
                    assert!(
                        r <= 1.0,
                        "{}: {} k = {k}, α = {alpha:e}: {got:e} against {:e} ({r} of {allowed:e})",
                        P::NAME,
                        ["Blinn-Phong, given h", "Phong", "Blinn-Phong, halfway"][path as usize],
                        want.0
                    );
                    w[path as usize] = w[path as usize].max(r);
                }
            }
        }
        assert_eq!(found, 6, "k = {k}: configurations not found");
    }
    (w, no_x)
}

struct NearMirrorTiers(Vec<String>);
impl TierVisitor for NearMirrorTiers {
    fn visit<P: Pow>(&mut self) {
        if !P::NEAR_MIRROR {
            return;
        }
        let (w, no_x) = worst::<P>();
        let name = core::any::type_name::<P>()
            .replace("phong::precision::", "")
            .replace("faithful::", "");
        for (i, path) in [
            "Blinn-Phong given h",
            "Phong (reflect)",
            "Blinn-Phong (halfway)",
        ]
        .iter()
        .enumerate()
        {
            // Where the tier's own bound is a few ε (not `Fast`'s 5e-13), the inputs reach
            // beyond it: the part for x is needed.
            if P::bound_one_minus::<f64>(1.0).relative < 1e-14 {
                assert!(no_x[i] > 1.0, "{name} {path}: {}", no_x[i]);
            }
        }
        self.0.push(format!(
            "{name:22} f64 error / allowance: Blinn-Phong given h {:.3}, Phong (reflect) {:.3}, \
             Blinn-Phong (halfway) {:.3}; without the part for x: {:.3e}, {:.3e}, {:.3e}",
            w[0], w[1], w[2], no_x[0], no_x[1], no_x[2]
        ));
    }
}

/// Every registered near-mirror tier in `f64`, within the documented bound at the tight
/// inputs.
#[test]
fn f64_near_mirror_lobes_within_their_bound_at_the_tight_inputs() {
    let mut out = NearMirrorTiers(Vec::new());
    for_each_tier(&mut out);
    assert!(!out.0.is_empty());
    for line in out.0 {
        println!("{line}");
    }
}

/// The reference itself: at `x = 2⁻³⁰` exactly, `(1 − x)^(2³⁰)` is `e⁻¹·(1 − 2⁻³¹ − …)`, and
/// the series and the `ln` branch agree where they meet.
#[test]
fn reference_checks() {
    let x = (f64::from(-30).exp2(), 0.0);
    let r = lobe(x, f64::from(30).exp2());
    let want = (-1.0f64).exp() * (1.0 - f64::from(-31).exp2());
    assert!((r.0 - want).abs() <= 2e-16 * want, "{r:?} {want:e}");
    let x = (1.0 / 256.0 - 1e-18, 0.0);
    let (a, b) = (ln_one_minus(x), dd::ln(sub((1.0, 0.0), x)));
    assert!(((a.0 - b.0) + (a.1 - b.1)).abs() <= 1e-28, "{a:?} {b:?}");
}

/// `NearMirror<Faithful>` in `f32` states the faithful tier's own 0.55 ulp (which the
/// exhaustive sweep and `faithful::pow_one_minus_within_bound_on_a_sample` check), not `libm`'s
/// `(2 + 1.5·|ln result|)·ε`; in `f64`, where it is `libm`, `Exact`'s.
#[test]
fn faithful_near_mirror_states_its_own_f32_bound() {
    use phong::precision::{Exact, Faithful, NearMirror};
    for a in [1.0, 100.0, 1e4, 1e6] {
        assert_eq!(
            NearMirror::<Faithful>::bound::<f32>(a),
            Faithful::bound::<f32>(a)
        );
        assert_eq!(
            NearMirror::<Faithful>::bound::<f64>(a),
            Exact::bound_one_minus::<f64>(a)
        );
    }
    // At a lobe of e⁻⁸⁰ the former bound allowed 122·ε relative (122 to 244 ulps); this one
    // 0.55·ε, at most 1.1 ulps.
    let exact = (-80.0f64).exp();
    let allowed = Faithful::bound_one_minus::<f32>(1e4).allowance(exact);
    assert!(allowed <= 0.55 * 2.0 * phong_support::ulps::f32_ulp_at(exact));
}
