//! The checks behind phong's fuzz targets (`fuzz/`, which re-exports this module), also run on
//! crafted inputs by `tests/it/claims.rs`: one function per family, asserting the same named
//! invariants (`phong::invariants`) as the property and edge-case tests. A violated invariant
//! panics, which libFuzzer reports as a crash and saves under `fuzz/artifacts/`.

pub use crate::codec;

use codec::Case;
use core::fmt::Display;
use phong::invariants::{
    bounded_by_f64, energy_is_valid, halfway_bisects, in_unit_interval, is_unit, model_bound,
    non_increasing_in_exponent, reflection_law,
};
use phong::registry::{self, CompositionVisitor, TierVisitor};
use phong::tolerance::Tolerance;
use phong::{
    BlinnPhong, Clamped, Diffuse, DirectionalLight, Error, Exponent, Float, Intensity, Light,
    Material, NoDiffuse, NoSpecular, Phong, PointLight, Pow, Reflectance, Rgb, Shader, Specular,
    TwoSided, Vec3, ambient, blinn_phong, blinn_phong_lobe, blinn_phong_specular, diffuse,
    diffuse_two_sided, halfway, lambert, lambert_two_sided, phong, phong_lobe, phong_specular,
    reflect, reflect_incident,
};
use std::vec;
use std::vec::Vec;

fn eps<T: Float>() -> f64 {
    T::EPSILON.to_f64()
}

/// The smallest subnormal: the absolute rounding unit in the subnormal range (a result there
/// is within 2 ulps, i.e. `2·tiny`, not within `2ε` relative).
fn tiny<T: Float>() -> f64 {
    (T::MIN_POSITIVE * T::EPSILON).to_f64()
}

#[track_caller]
fn ok<T: core::fmt::Debug>(r: Result<(), impl Display>, what: &str, case: &T) {
    if let Err(e) = r {
        panic!("{what}: {e}\n{case:?}");
    }
}

fn in_range<T: Float>(x: T, lo: T, hi: T) -> bool {
    x >= lo && x <= hi
}

/// Directions: `length`, `try_normalize`/`normalize_or`, `reflect`/`reflect_incident`,
/// `halfway`.
pub fn directions<T: Float>(c: &Case<T>) {
    for u in [c.n, c.l, c.v, c.p, c.q] {
        let len = u.length();
        let any_nan = u.to_array().iter().any(|x| x.is_nan());
        if any_nan {
            assert!(len.is_nan(), "length of a NaN vector is NaN: {u:?}");
        } else if !u.is_finite() {
            assert_eq!(len, T::INFINITY, "{u:?}");
        } else {
            let m = u.max_abs().to_f64();
            let l = len.to_f64();
            // `length` is within 4.5u = 2.25ε relative of the real length, which is ≥ max|c|.
            assert!(
                l >= m * (1.0 - 2.25 * eps::<T>()) - 2.0 * tiny::<T>(),
                "length below max|c|: {u:?} {l}"
            );
            if m * 3f64.sqrt() * (1.0 + 2.25 * eps::<T>()) < T::MAX.to_f64() {
                assert!(
                    l <= m * 3f64.sqrt() * (1.0 + 2.25 * eps::<T>()) + 2.0 * tiny::<T>(),
                    "{u:?} {l}"
                );
            }
        }
        match u.try_normalize() {
            Ok(n) => {
                assert!(u.is_finite() && u.max_abs() > T::ZERO, "{u:?}");
                ok(
                    is_unit(n, Tolerance::abs(4.0 * eps::<T>())),
                    "try_normalize",
                    &u,
                );
                assert_eq!(u.normalize_or(Vec3::Z), n);
            }
            Err(Error::NonFiniteVector { .. }) => assert!(!u.is_finite(), "{u:?}"),
            Err(Error::ZeroVector { .. }) => assert!(u.max_abs() == T::ZERO, "{u:?}"),
            Err(e) => panic!("unexpected error {e} for {u:?}"),
        }
    }
    // reflect_incident(−l, n) == reflect(l, n) bit for bit (NaN for NaN), for any input.
    let (r, ri) = (reflect(c.l, c.n), reflect_incident(-c.l, c.n));
    for (a, b) in r.to_array().into_iter().zip(ri.to_array()) {
        assert!(a == b || (a.is_nan() && b.is_nan()), "{r:?} {ri:?} {c:?}");
    }
    // With unit n and l (robustly normalised), the reflection law holds.
    if let (Ok(n), Ok(l)) = (c.n.try_normalize(), c.l.try_normalize()) {
        let r = reflect(l, n);
        ok(
            reflection_law(n, l, r, Tolerance::abs(16.0 * eps::<T>())),
            "reflection law",
            c,
        );
        if let Ok(v) = c.v.try_normalize() {
            let h = halfway(l, v);
            let s = (l + v).length().to_f64();
            if h == Vec3::ZERO {
                assert!(
                    s <= 2.0 * T::MIN_POSITIVE.sqrt().to_f64(),
                    "zero h for |l+v| = {s}"
                );
            } else {
                // h·(l − v) is rounding over |l + v|: 8ε/|l + v| plus 4ε.
                let tol = Tolerance::abs(8.0 * eps::<T>() / s + 4.0 * eps::<T>());
                ok(halfway_bisects(l, v, h, tol), "halfway", c);
            }
        }
    }
    // halfway of raw vectors: always finite; zero for non-finite input; else zero or unit.
    let h = halfway(c.l, c.v);
    assert!(h.is_finite(), "{h:?}");
    if !(c.l.is_finite() && c.v.is_finite()) {
        assert_eq!(h, Vec3::ZERO);
    } else if h != Vec3::ZERO {
        ok(
            is_unit(h, Tolerance::abs(5.0 * eps::<T>())),
            "halfway is unit",
            c,
        );
    }
}

fn refl<T: Float>(a: [T; 3]) -> Option<Reflectance<T>> {
    let r = Reflectance::new(a);
    assert_eq!(
        r.is_ok(),
        a.iter().all(|&x| in_range(x, T::ZERO, T::ONE)),
        "{a:?}"
    );
    r.ok()
}

fn inten<T: Float>(a: [T; 3]) -> Option<Intensity<T>> {
    let r = Intensity::new(a);
    assert_eq!(
        r.is_ok(),
        a.iter().all(|&x| x.is_finite() && x >= T::ZERO),
        "{a:?}"
    );
    r.ok()
}

fn expo<T: Float>(a: T) -> Option<Exponent<T>> {
    let r = Exponent::new(a);
    assert_eq!(r.is_ok(), a.is_finite() && a >= T::ZERO, "{a:?}");
    r.ok()
}

fn le_rgb<T: Float>(a: Rgb<T>, b: Rgb<T>) -> bool {
    a.to_array().iter().zip(b.to_array()).all(|(&x, y)| x <= y)
}

/// Terms: `lambert`, `lambert_two_sided`, `ambient`, `diffuse`, `diffuse_two_sided`, the
/// Phong and Blinn-Phong lobes and specular terms, for raw (any) directions.
pub fn terms<T: Float>(c: &Case<T>) {
    ok(in_unit_interval(lambert(c.n, c.l)), "lambert", c);
    ok(
        in_unit_interval(lambert_two_sided(c.n, c.l)),
        "two-sided",
        c,
    );
    let h = halfway(c.l, c.v);
    let (r, i, a, a2) = (refl(c.rd), inten(c.ld), expo(c.alpha), expo(c.alpha2));
    if let (Some(a), Some(a2)) = (a, a2) {
        let (lo, hi) = if a.get() <= a2.get() {
            (a, a2)
        } else {
            (a2, a)
        };
        let p = |x| phong_lobe(c.n, c.l, c.v, x);
        let b = |x| blinn_phong_lobe(c.n, h, x);
        for y in [p(lo), p(hi), b(lo), b(hi)] {
            ok(in_unit_interval(y), "lobe", c);
        }
        // The exact tier (libm's pow) is monotone up to one ulp (`phong::precision`).
        ok(
            non_increasing_in_exponent(p(lo), p(hi), Tolerance::ulps(1)),
            "phong lobe in α",
            c,
        );
        ok(
            non_increasing_in_exponent(b(lo), b(hi), Tolerance::ulps(1)),
            "blinn lobe in α",
            c,
        );
    }
    if let (Some(r), Some(i)) = (r, i) {
        let bound = r.rgb() * i.rgb();
        assert_eq!(ambient(r, i), bound);
        ok(energy_is_valid(bound), "ambient", c);
        let mut terms = vec![diffuse(r, i, c.n, c.l), diffuse_two_sided(r, i, c.n, c.l)];
        if let Some(a) = a {
            terms.push(phong_specular(r, i, a, c.n, c.l, c.v));
            terms.push(blinn_phong_specular(r, i, a, c.n, h));
        }
        for t in terms {
            ok(energy_is_valid(t), "term", c);
            assert!(le_rgb(t, bound), "term {t:?} above R·L {bound:?}\n{c:?}");
        }
    }
}

fn one_model<T: Float, D: Diffuse, S: Specular>(m: &Material<T>, light: &Light<T>, c: &Case<T>) {
    let ms = m.for_lobe::<S>();
    let i = Shader::<D, S>::shade(&ms, light, &Shader::<D, S>::prepare(c.l, c.v), c.n);
    ok(energy_is_valid(i), "model energy", c);
    // A zero energy is `+0`, never `−0` (the constructors store `+0` for `−0`).
    assert!(
        i.to_array()
            .iter()
            .all(|x| x.to_bits_u64() >> (T::BITS - 1) == 0),
        "negative sign bit: {i:?}\n{c:?}"
    );
    ok(
        bounded_by_f64(i, model_bound(m, light), 4.0 * eps::<T>()),
        "model bound",
        c,
    );
    let nl = c.n.dot(c.l);
    if nl.is_nan() || nl <= T::ZERO {
        let no_spec = Shader::<D, NoSpecular>::shade(
            m,
            light,
            &Shader::<D, NoSpecular>::prepare(c.l, c.v),
            c.n,
        );
        assert_eq!(i, no_spec, "specular below the surface\n{c:?}");
    }
}

/// Full models: `phong`, `blinn_phong`, `Shader<D, S>::shade` for every `D × S`,
/// `shade_directional` and `shade_point`, for raw directions and validated values.
pub fn models<T: Float>(c: &Case<T>) {
    let m = match (refl(c.ra), refl(c.rd), refl(c.rs), expo(c.alpha)) {
        (Some(a), Some(d), Some(s), Some(e)) => Material {
            ambient: a,
            diffuse: d,
            specular: s,
            lobe: e,
        },
        _ => return,
    };
    let light = match (inten(c.la), inten(c.ld), inten(c.ls)) {
        (Some(a), Some(d), Some(s)) => Light {
            ambient: a,
            diffuse: d,
            specular: s,
        },
        _ => return,
    };
    struct Every<'a, T>(&'a Material<T>, &'a Light<T>, &'a Case<T>);
    impl<T: Float> CompositionVisitor for Every<'_, T> {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            one_model::<T, D, S>(self.0, self.1, self.2);
        }
    }
    registry::for_each_composition(&mut Every(&m, &light, c));
    one_model::<T, NoDiffuse, NoSpecular>(&m, &light, c);
    let sh = |x| {
        Shader::<Clamped, Phong>::shade(&m, &light, &Shader::<Clamped, Phong>::prepare(c.l, c.v), x)
    };
    assert_eq!(phong(&m, &light, c.n, c.l, c.v), sh(c.n));
    let shb = Shader::<Clamped, BlinnPhong>::shade(
        &m,
        &light,
        &Shader::<Clamped, BlinnPhong>::prepare(c.l, c.v),
        c.n,
    );
    assert_eq!(blinn_phong(&m, &light, c.n, c.l, c.v), shb);
    // Two lights: bound is twice one light's.
    let b = model_bound(&m, &light).map(|x| 2.0 * x);
    let dirs: Vec<DirectionalLight<T>> = [c.l, c.q]
        .iter()
        .filter_map(|&d| DirectionalLight::new(light, d).ok())
        .collect();
    let i = Shader::<TwoSided, BlinnPhong>::shade_directional(&m, &dirs, c.v, c.n);
    ok(energy_is_valid(i), "shade_directional energy", c);
    ok(
        bounded_by_f64(i, b, 8.0 * eps::<T>()),
        "shade_directional bound",
        c,
    );
    let pts: Vec<PointLight<T>> = [c.q, c.l]
        .iter()
        .filter_map(|&q| PointLight::new(light, q).ok())
        .collect();
    for pl in &pts {
        let l = pl.l_at(c.p);
        if c.p.is_finite() && c.p != pl.position() {
            ok(
                is_unit(l, Tolerance::abs(4.0 * eps::<T>())),
                "l_at is unit",
                c,
            );
        } else {
            assert_eq!(l, Vec3::ZERO, "{c:?}");
        }
    }
    let i = Shader::<Clamped, Phong>::shade_point(&m, &pts, c.v, c.p, c.n);
    ok(energy_is_valid(i), "shade_point energy", c);
    ok(
        bounded_by_f64(i, b, 8.0 * eps::<T>()),
        "shade_point bound",
        c,
    );
}

/// Every registered precision tier (`phong::registry`) on one fuzz input, each checked with the
/// monotonicity its `Pow::FACTS.monotone.anywhere` states.
pub fn tiers(data: &[u8]) {
    struct EveryTier<'a, T>(&'a Case<T>);
    impl<T: Float> TierVisitor for EveryTier<'_, T> {
        fn visit<P: Pow>(&mut self) {
            tier::<P, T>(self.0, P::FACTS.monotone.anywhere.tolerance::<T>());
        }
    }
    if codec::is_f64(data) {
        registry::for_each_tier(&mut EveryTier(&codec::decode::<f64>(data)));
    } else {
        registry::for_each_tier(&mut EveryTier(&codec::decode::<f32>(data)));
    }
}

/// A precision tier `P`: `P::pow` of a clamped cosine is in `[0, 1]`, 0 for `c ≤ 0` or NaN
/// whatever `α`, 1 at `c = 1`, non-increasing in `α` and non-decreasing in `c` within
/// `monotone` (the tolerance the tier's docs state; see [`tiers`]).
pub fn tier<P: Pow, T: Float>(c: &Case<T>, monotone: Tolerance) {
    let (Some(a), Some(a2)) = (expo(c.alpha), expo(c.alpha2)) else {
        return;
    };
    let (lo, hi) = if a.get() <= a2.get() {
        (a, a2)
    } else {
        (a2, a)
    };
    let x = c.c.clamp01();
    for e in [lo, hi] {
        let y = P::pow(x, e);
        ok(in_unit_interval(y), P::NAME, c);
        if x == T::ZERO {
            assert_eq!(y, T::ZERO, "{}: 0^{} must be 0", P::NAME, e.get());
        }
        assert_eq!(P::pow(T::ONE, e), T::ONE, "{}", P::NAME);
        assert_eq!(P::pow(T::NAN, e), T::ZERO, "{}", P::NAME);
    }
    ok(
        non_increasing_in_exponent(P::pow(x, lo), P::pow(x, hi), monotone),
        P::NAME,
        c,
    );
    // Non-decreasing in c: compare with another cosine from the input.
    let x2 = c.n.x.clamp01();
    let (cl, ch) = if x <= x2 { (x, x2) } else { (x2, x) };
    ok(
        non_increasing_in_exponent(P::pow(ch, lo), P::pow(cl, lo), monotone),
        "monotone in c",
        c,
    );
}
