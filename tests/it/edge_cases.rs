//! Checks every row of the edge-case table (the docs of `phong::edge`, summarised in the
//! README's "Edge cases"): every public function on every class of `phong::edge`, for `f32`
//! and `f64`.
//!
//! Expected values are derived by hand (axis-aligned configurations), from an `f64` reference
//! (for `f32`), or from a property (an invariant of `phong::invariants`). Tolerances are stated
//! in units of the type's `ε` where they are used, with their derivation.

use phong::edge::{self, Config};
use phong::invariants::{
    bounded_by_f64, energy_is_valid, halfway_bisects, in_unit_interval, is_unit, model_bound,
    non_increasing_in_exponent, reflection_law,
};
use phong::precision::MirrorLimit;
use phong::registry::{self, CompositionVisitor, TierVisitor};
use phong::tolerance::{Tolerance, ulps_between};
use phong::{
    BlinnPhong, Clamped, Diffuse, DirectionalLight, Error, Exponent, Float, Incidence, Intensity,
    Light, Material, NoDiffuse, NoSpecular, Phong, PointLight, Pow, Reflectance, Rgb, Shader,
    Specular, TwoSided, Vec3, ambient, blinn_phong, blinn_phong_lobe, blinn_phong_specular,
    diffuse, diffuse_two_sided, halfway, lambert, lambert_two_sided, phong, phong_lobe,
    phong_specular, reflect, reflect_incident,
};
use phong_support::shade::shade_once;

fn eps<T: Float>() -> f64 {
    T::EPSILON.to_f64()
}

/// The smallest subnormal: the absolute rounding unit in the subnormal range (a result there
/// is within 2 ulps, i.e. `2·tiny`, not within `2ε` relative).
fn tiny<T: Float>() -> f64 {
    (T::MIN_POSITIVE * T::EPSILON).to_f64()
}

fn v64<T: Float>(u: Vec3<T>) -> [f64; 3] {
    u.to_array().map(Float::to_f64)
}

fn dot64(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn alpha<T: Float>(a: T) -> Exponent<T> {
    Exponent::new(a).unwrap()
}

/// Both NaN, or bit-for-bit equal up to the sign of zero.
fn same<T: Float>(a: T, b: T) -> bool {
    (a.is_nan() && b.is_nan()) || a == b
}

fn same_vec<T: Float>(a: Vec3<T>, b: Vec3<T>) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(&p, q)| same(p, q))
}

/// Every pair of edge vectors, plus the unit configurations' vectors.
fn vector_pool<T: Float>() -> Vec<Vec3<T>> {
    let mut pool: Vec<Vec3<T>> = edge::vectors::<T>().collect();
    for c in edge::configs::<T>() {
        pool.extend([c.n, c.l, c.v]);
    }
    pool
}

// ---------------------------------------------------------------------------------------------
// Directions: length, try_normalize, normalize_or, dot/length_squared, reflect, halfway.
// ---------------------------------------------------------------------------------------------

fn length_rows<T: Float>() {
    for u in edge::vectors::<T>() {
        let len = u.length();
        let a = u.to_array();
        if a.iter().any(|c| c.is_nan()) {
            assert!(len.is_nan(), "NaN component gives NaN: {u:?}");
        } else if !u.is_finite() {
            assert_eq!(len, T::INFINITY, "infinite component gives +inf: {u:?}");
        } else {
            // |u| lies in [max|c|, sqrt(3)·max|c|]; it is +inf only if the true length
            // exceeds MAX, i.e. only if sqrt(3)·max|c| > MAX.
            let m = u.max_abs().to_f64();
            let l = len.to_f64();
            assert!(
                l >= m * (1.0 - 2.0 * eps::<T>()) - 2.0 * tiny::<T>(),
                "{u:?}: {l} < {m}"
            );
            if m * 3f64.sqrt() * (1.0 + 2.0 * eps::<T>()) < T::MAX.to_f64() {
                assert!(len.is_finite(), "{u:?}");
                assert!(
                    l <= m * 3f64.sqrt() * (1.0 + 2.0 * eps::<T>()) + 2.0 * tiny::<T>(),
                    "{u:?}"
                );
            } else {
                assert!(len.is_finite() || len == T::INFINITY, "{u:?}");
            }
        }
    }
}

/// The documented 2-ulp bound of `length` and `try_normalize`, for `f32` against an `f64`
/// reference (products of `f32` values are exact in `f64`), across the whole finite range:
/// a fixed direction scaled by every power of two from the smallest subnormal to `2^127`.
#[test]
fn f32_length_and_normalize_across_the_whole_range() {
    let base = [3.0f64 / 13.0, -4.0 / 13.0, 12.0 / 13.0];
    for k in -149i32..=127 {
        let s = 2f64.powi(k);
        let u = Vec3::new(
            (base[0] * s) as f32,
            (base[1] * s) as f32,
            (base[2] * s) as f32,
        );
        if u == Vec3::ZERO {
            continue;
        }
        let w = v64(u);
        let len_ref = dot64(w, w).sqrt();
        let len = u.length();
        if len_ref <= f64::from(f32::MAX) {
            assert!(
                ulps_between(len, len_ref as f32) <= 2,
                "2^{k}: length {len} vs {len_ref}"
            );
        }
        let n = u.try_normalize().unwrap();
        for (c, r) in n.to_array().into_iter().zip(w.map(|x| x / len_ref)) {
            assert!(
                (f64::from(c) - r).abs() <= 2.0 * f64::from(f32::EPSILON),
                "2^{k}: {n:?}"
            );
        }
    }
}

fn normalize_rows<T: Float>() {
    // Power-of-two scaling is exact for normal components, so the direction is the same to
    // the last bit: robust normalisation does not depend on the magnitude.
    let base = Vec3::new(T::from_f64(0.25), T::from_f64(-0.5), T::ONE);
    let want = base.try_normalize().unwrap();
    let mut s = T::ONE;
    let mut k = 0;
    while (base * s).is_finite() {
        assert_eq!((base * s).try_normalize(), Ok(want), "2^{k}");
        s *= T::TWO;
        k += 1;
    }
    let mut s = T::ONE;
    while (base * s).x >= T::MIN_POSITIVE {
        assert_eq!((base * s).try_normalize(), Ok(want), "2^-{k}");
        s *= T::HALF;
    }
    for u in edge::vectors::<T>() {
        let r = u.try_normalize();
        if !u.is_finite() {
            assert!(matches!(r, Err(Error::NonFiniteVector { .. })), "{u:?}");
            assert_eq!(u.normalize_or(Vec3::Y), Vec3::Y);
        } else if u.max_abs() == T::ZERO {
            assert!(matches!(r, Err(Error::ZeroVector { .. })), "{u:?}");
            assert_eq!(u.normalize_or(Vec3::Y), Vec3::Y);
        } else {
            let n = r.unwrap();
            // 2 ulps of the result, plus 2ε for the check's own length evaluation.
            is_unit(n, Tolerance::abs(4.0 * eps::<T>())).unwrap();
            // Same direction: n × u = 0 relative to |u| (both scaled by max|c| first).
            let su = u.map(|c| c / u.max_abs());
            let cr = n.cross(su);
            assert!(cr.max_abs().to_f64() <= 8.0 * eps::<T>(), "{u:?} -> {n:?}");
            assert!(n.dot(su) > T::ZERO);
            assert_eq!(u.normalize_or(Vec3::Y), n);
        }
    }
}

fn dot_rows<T: Float>() {
    // Documented IEEE behaviour: overflow beyond sqrt(MAX), underflow below sqrt(MIN_POSITIVE).
    let big = T::MAX.sqrt() * T::TWO;
    assert_eq!(
        Vec3::new(big, T::ZERO, T::ZERO).length_squared(),
        T::INFINITY
    );
    let small = T::MIN_POSITIVE.sqrt() * T::EPSILON;
    assert_eq!(Vec3::new(small, T::ZERO, T::ZERO).length_squared(), T::ZERO);
    // ...where length does neither.
    assert_eq!(Vec3::new(big, T::ZERO, T::ZERO).length(), big);
    assert_eq!(Vec3::new(small, T::ZERO, T::ZERO).length(), small);
}

fn reflect_rows<T: Float>() {
    let tol = Tolerance::abs(8.0 * eps::<T>());
    for c in edge::configs::<T>() {
        let r = reflect(c.l, c.n);
        // |n·r − n·l| ≤ 3·(3-term dot rounding ≈ 1.5ε) plus the rounding of r's components: 8ε.
        reflection_law(c.n, c.l, r, tol).unwrap_or_else(|e| panic!("{}: {e}", c.name));
    }
    let n = Vec3::<T>::Z;
    assert_eq!(reflect(n, n), n, "l = n gives n");
    assert_eq!(reflect(-n, n), -n, "l = -n gives -n");
    assert_eq!(reflect(Vec3::ZERO, n), Vec3::ZERO, "zero l gives zero");
    let pool = vector_pool::<T>();
    for &l in &pool {
        for &m in &pool {
            // reflect_incident(-l, n) == reflect(l, n) exactly, NaN for NaN.
            assert!(
                same_vec(reflect_incident(-l, m), reflect(l, m)),
                "{l:?} {m:?}"
            );
            let r = reflect(l, m);
            // NaN in l or n propagates to r; finite l with unit n and |l| ≤ MAX/4 stays finite.
            if l.to_array()
                .iter()
                .chain(m.to_array().iter())
                .any(|c| c.is_nan())
            {
                assert!(r.to_array().iter().any(|c| c.is_nan()), "{l:?} {m:?}");
            }
            let unit_n = (m.length().to_f64() - 1.0).abs() <= 4.0 * eps::<T>();
            if unit_n && l.is_finite() && l.length().to_f64() <= T::MAX.to_f64() / 4.0 {
                assert!(r.is_finite(), "{l:?} {m:?} -> {r:?}");
            }
        }
    }
}

fn halfway_rows<T: Float>() {
    let tol = Tolerance::abs(8.0 * eps::<T>());
    for c in edge::configs::<T>() {
        let h = halfway(c.l, c.v);
        if c.l == -c.v {
            assert_eq!(h, Vec3::ZERO, "{}: l = -v gives the zero vector", c.name);
        } else {
            halfway_bisects(c.l, c.v, h, tol).unwrap_or_else(|e| panic!("{}: {e}", c.name));
            is_unit(h, tol).unwrap();
        }
    }
    assert_eq!(halfway(Vec3::<T>::Z, Vec3::Z), Vec3::Z, "l = v = n gives n");
    let pool = vector_pool::<T>();
    for &l in &pool {
        assert_eq!(halfway(l, -l), Vec3::ZERO, "l = -v gives zero: {l:?}");
        for &v in &pool {
            let h = halfway(l, v);
            assert!(h.is_finite(), "halfway is always finite: {l:?} {v:?}");
            if !(l.is_finite() && v.is_finite()) {
                assert_eq!(h, Vec3::ZERO, "non-finite input gives zero: {l:?} {v:?}");
            }
            if h != Vec3::ZERO {
                // 1/sqrt rounding plus the product: 3ε, plus 2ε for the check.
                is_unit(h, Tolerance::abs(5.0 * eps::<T>())).unwrap();
            }
        }
    }
}

#[test]
fn directions_f32() {
    length_rows::<f32>();
    normalize_rows::<f32>();
    dot_rows::<f32>();
    reflect_rows::<f32>();
    halfway_rows::<f32>();
}

#[test]
fn directions_f64() {
    length_rows::<f64>();
    normalize_rows::<f64>();
    dot_rows::<f64>();
    reflect_rows::<f64>();
    halfway_rows::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Terms: lambert, two-sided, ambient, diffuse, lobes and specular terms.
// ---------------------------------------------------------------------------------------------

fn rgb_bound<T: Float>(r: Reflectance<T>, l: Intensity<T>) -> Rgb<T> {
    r.rgb() * l.rgb()
}

fn le_rgb<T: Float>(a: Rgb<T>, b: Rgb<T>) -> bool {
    a.to_array().iter().zip(b.to_array()).all(|(&x, y)| x <= y)
}

fn term_rows<T: Float>() {
    let pool = vector_pool::<T>();
    // Cosines: always in [0, 1]; NaN gives 0; two-sided is lambert of ±n.
    for &n in &pool {
        for &l in &pool {
            let (c, t) = (lambert(n, l), lambert_two_sided(n, l));
            in_unit_interval(c).unwrap();
            in_unit_interval(t).unwrap();
            let d = n.dot(l);
            if d.is_nan() {
                assert_eq!((c, t), (T::ZERO, T::ZERO), "NaN dot gives 0: {n:?} {l:?}");
            } else if d == T::INFINITY || d == -T::INFINITY {
                assert_eq!(t, T::ONE, "±inf gives 1 (two-sided): {n:?} {l:?}");
            }
            assert_eq!(t, lambert(n, l).max(lambert(-n, l)), "{n:?} {l:?}");
        }
    }
    // Hand-derived configuration values (n = z: the dot product is l.z exactly).
    for c in edge::configs::<T>() {
        let z = c.l.z;
        assert_eq!(lambert(c.n, c.l), z.clamp01(), "{}", c.name);
        assert_eq!(lambert_two_sided(c.n, c.l), z.abs().clamp01(), "{}", c.name);
    }
    // Colour terms: exactly R·L for ambient; in [0, fl(R·L)] for diffuse and specular.
    for r in edge::reflectances::<T>() {
        for i in edge::intensities::<T>() {
            let (r, i) = (
                Reflectance::new([r; 3]).unwrap(),
                Intensity::new([i; 3]).unwrap(),
            );
            let bound = rgb_bound(r, i);
            assert_eq!(ambient(r, i), bound);
            energy_is_valid(bound).unwrap();
            for c in edge::configs::<T>() {
                for a in edge::exponents::<T>() {
                    let a = alpha(a);
                    let h = halfway(c.l, c.v);
                    for e in [
                        diffuse(r, i, c.n, c.l),
                        diffuse_two_sided(r, i, c.n, c.l),
                        phong_specular(r, i, a, c.n, c.l, c.v),
                        blinn_phong_specular(r, i, a, c.n, h),
                    ] {
                        energy_is_valid(e).unwrap();
                        assert!(le_rgb(e, bound), "{}: {e:?} > {bound:?}", c.name);
                    }
                }
            }
            for &n in &pool {
                for &l in &pool {
                    for e in [diffuse(r, i, n, l), diffuse_two_sided(r, i, n, l)] {
                        energy_is_valid(e).unwrap();
                        assert!(le_rgb(e, bound), "{n:?} {l:?}");
                    }
                }
            }
        }
    }
}

/// The lobe cosines of a configuration, from an `f64` reference: Phong's
/// `v·r = 2(n·l)(n·v) − l·v` and Blinn-Phong's `n·h`, `h = (l + v)/|l + v|`.
fn reference_cosines<T: Float>(c: &Config<T>) -> (f64, Option<f64>) {
    let (n, l, v) = (v64(c.n), v64(c.l), v64(c.v));
    let vr = 2.0 * dot64(n, l) * dot64(n, v) - dot64(l, v);
    let s = [l[0] + v[0], l[1] + v[1], l[2] + v[2]];
    let len = dot64(s, s).sqrt();
    let nh = (len > 0.0).then(|| dot64(n, s) / len);
    (vr, nh)
}

fn lobe_rows<T: Float>() {
    let pool = vector_pool::<T>();
    // For every input: finite and in [0, 1].
    for a in edge::exponents::<T>() {
        let a = alpha(a);
        for &n in &pool {
            for &l in &pool {
                in_unit_interval(blinn_phong_lobe(n, l, a)).unwrap();
                for &v in pool.iter().step_by(3) {
                    in_unit_interval(phong_lobe(n, l, v, a)).unwrap();
                }
            }
        }
    }
    // The configurations, against the f64 reference cosine: where it is clearly positive the
    // lobe at α = 0 is 1, where clearly negative (or h is zero) the lobe is 0 for every α.
    // "Clearly": beyond 8ε, the rounding of the cosine (two dot products and a reflection).
    let band = 8.0 * eps::<T>();
    for c in edge::configs::<T>() {
        let (vr, nh) = reference_cosines(&c);
        let h = halfway(c.l, c.v);
        for a in edge::exponents::<T>() {
            let (p, b) = (
                phong_lobe(c.n, c.l, c.v, alpha(a)),
                blinn_phong_lobe(c.n, h, alpha(a)),
            );
            if vr < -band {
                assert_eq!(p, T::ZERO, "{}: α = {a}", c.name);
            }
            match nh {
                None => assert_eq!(b, T::ZERO, "{}: zero h gives 0", c.name),
                Some(x) if x < -band => assert_eq!(b, T::ZERO, "{}", c.name),
                _ => {}
            }
            if a == T::ZERO {
                if vr > band {
                    assert_eq!(p, T::ONE, "{}: α = 0, positive cosine gives 1", c.name);
                }
                if nh.is_some_and(|x| x > band) {
                    assert_eq!(b, T::ONE, "{}: α = 0", c.name);
                }
            }
        }
    }
    // l = v = n: r = n and h = n exactly, so both lobes are exactly 1 for every α.
    let n = Vec3::<T>::Z;
    for a in edge::exponents::<T>() {
        assert_eq!(phong_lobe(n, n, n, alpha(a)), T::ONE);
        assert_eq!(blinn_phong_lobe(n, halfway(n, n), alpha(a)), T::ONE);
    }
}

#[test]
fn terms_f32() {
    term_rows::<f32>();
    lobe_rows::<f32>();
}

#[test]
fn terms_f64() {
    term_rows::<f64>();
    lobe_rows::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Precision tiers: every tier of `phong::registry`, generic over `P: Pow`; what differs between
// tiers is read from `P::FACTS`. A tier that does not use the material's exponent (`Integer<N>`)
// skips the `α = 0` and `α → ∞` rows (tests/it/precision.rs checks it against `c^N`).
// ---------------------------------------------------------------------------------------------

/// The `Pow` contract on the edge scalars (clamped, as callers do) and exponents: `[0, 1]`,
/// 0 for `c = 0` and NaN whatever `α`, 1 for `c = 1`, and the α → ∞ mirror limit.
fn tier_contract<P: Pow, T: Float>() {
    for s in edge::scalars::<T>() {
        for a in edge::exponents::<T>() {
            let y = P::pow(s.clamp01(), alpha(a));
            in_unit_interval(y).unwrap_or_else(|e| panic!("{}: {s} ^ {a}: {e}", P::NAME));
            if s.is_nan() || s <= T::ZERO {
                assert_eq!(y, T::ZERO, "{}: c = {s} gives 0 for α = {a}", P::NAME);
            }
        }
        assert_eq!(P::pow(T::NAN, alpha(T::ZERO)), T::ZERO);
    }
    let below_one = T::ONE - T::EPSILON * T::HALF;
    for a in edge::exponents::<T>() {
        assert_eq!(P::pow(T::ONE, alpha(a)), T::ONE, "{}: 1^{a}", P::NAME);
        if a.to_f64() >= 1e30 && P::FACTS.uses_exponent {
            // The mirror limit: only the exact mirror direction keeps any light. Schlick's
            // rational decays only as 1/(α(1 − c)), so it approaches the limit without reaching
            // 0: bound it by that tail instead (derived from c/(α(1 − c) + c) ≤ 1/(α(1 − c))).
            let y = P::pow(below_one, alpha(a));
            if P::FACTS.mirror_limit == MirrorLimit::RationalTail {
                let tail = 1.0 / (a.to_f64() * (1.0 - below_one.to_f64()));
                assert!(
                    y.to_f64() <= tail * (1.0 + 4.0 * T::EPSILON.to_f64()),
                    "{y} > {tail}"
                );
            } else {
                assert_eq!(y, T::ZERO, "{}", P::NAME);
            }
        }
    }
    // α = 0 gives 1 wherever the cosine is positive, down to the smallest subnormal (Schlick's
    // rational documents that it flushes subnormal cosines to 0, so from the smallest normal).
    if !P::FACTS.uses_exponent {
        return;
    }
    let smallest = if P::FACTS.subnormal_cosines_are_zero {
        T::MIN_POSITIVE
    } else {
        T::ZERO
    };
    for s in edge::scalars::<T>() {
        if s > T::ZERO && s >= smallest {
            let y = P::pow(s.clamp01(), alpha(T::ZERO));
            assert_eq!(y, T::ONE, "{}: {s}^0", P::NAME);
        }
    }
}

/// How much sparser the monotonicity sweeps' cosines are in debug builds (`cargo test`) than in
/// builds without debug assertions (`cargo test --release`, CI's .ci/steps/30-full.sh), where
/// every one is taken.
const SPARSER: usize = if cfg!(debug_assertions) { 16 } else { 1 };

/// Monotonicity in α (non-increasing) and in c (non-decreasing), within the tier's
/// `FACTS.monotone.near_one` (0 for most: exactly, no tolerance), for every f32 cosine in `[1 − 2^-10, 1]` (all 16385 of them; every 16th in debug builds) against a grid of 241 exponents
/// from 0 through 1e-6 … 1e30 (log-spaced, 10 per decade) to MAX.
fn tier_monotone_f32<P: Pow>() {
    let mut alphas = vec![0.0f32];
    alphas.extend((0..=360).map(|k| 10f64.powf(-6.0 + f64::from(k) * 0.1) as f32));
    alphas.push(f32::MAX);
    let lo = 1.0f32 - 2f32.powi(-10);
    // Down from 1 (every one, or every `SPARSER`-th), then in increasing order.
    let mut cosines: Vec<f32> = (lo.to_bits()..=1.0f32.to_bits())
        .rev()
        .step_by(SPARSER)
        .map(f32::from_bits)
        .collect();
    cosines.reverse();
    assert_eq!(cosines.len(), (1 << 14) / SPARSER + 1);
    assert_eq!(cosines.last(), Some(&1.0));
    let tol = P::FACTS.monotone.near_one.tolerance::<f32>();
    let mut prev_row: Option<Vec<f32>> = None;
    for &c in &cosines {
        let row: Vec<f32> = alphas.iter().map(|&a| P::pow(c, alpha(a))).collect();
        for (k, w) in row.windows(2).enumerate() {
            non_increasing_in_exponent(w[0], w[1], tol).unwrap_or_else(|e| {
                panic!(
                    "{}: c = {c:e}, α {} → {}: {e}",
                    P::NAME,
                    alphas[k],
                    alphas[k + 1]
                )
            });
        }
        if let Some(prev) = &prev_row {
            for (k, (&p, &q)) in prev.iter().zip(&row).enumerate() {
                non_increasing_in_exponent(q, p, tol).unwrap_or_else(|e| {
                    panic!("{}: not monotone in c at α = {}: {e}", P::NAME, alphas[k])
                });
            }
        }
        prev_row = Some(row);
    }
}

/// The same in f64, on a dense subset: the 2^14 cosines just below 1, and every 2^30-th one
/// further down to `1 − 2^-20`.
fn tier_monotone_f64<P: Pow>() {
    let mut alphas = vec![0.0f64];
    alphas.extend((0..=360).map(|k| 10f64.powf(-6.0 + f64::from(k) * 0.1)));
    alphas.push(f64::MAX);
    let one = 1.0f64.to_bits();
    let lo = (1.0f64 - 2f64.powi(-20)).to_bits();
    let cosines = ((one - (1 << 14))..=one)
        .step_by(SPARSER)
        .chain((lo..one).step_by(1 << 30));
    let tol = P::FACTS.monotone.near_one.tolerance::<f64>();
    for c in cosines.map(f64::from_bits) {
        let row: Vec<f64> = alphas.iter().map(|&a| P::pow(c, alpha(a))).collect();
        for w in row.windows(2) {
            non_increasing_in_exponent(w[0], w[1], tol)
                .unwrap_or_else(|e| panic!("{}: c = {c:e}: {e}", P::NAME));
        }
    }
}

struct Contract;
impl TierVisitor for Contract {
    fn visit<P: Pow>(&mut self) {
        tier_contract::<P, f32>();
        tier_contract::<P, f64>();
    }
}

#[test]
fn tiers_contract() {
    registry::for_each_tier(&mut Contract);
}

struct MonotoneNextToOne;
impl TierVisitor for MonotoneNextToOne {
    fn visit<P: Pow>(&mut self) {
        tier_monotone_f32::<P>();
        tier_monotone_f64::<P>();
    }
}

#[test]
fn tiers_monotone_next_to_one() {
    registry::for_each_tier(&mut MonotoneNextToOne);
}

// ---------------------------------------------------------------------------------------------
// Full models: phong, blinn_phong, Shader<D, S> for each D × S, shade_directional, shade_point.
// ---------------------------------------------------------------------------------------------

fn materials<T: Float>() -> Vec<Material<T>> {
    let r: Vec<T> = edge::reflectances::<T>().collect();
    let a: Vec<T> = edge::exponents::<T>().collect();
    (0..a.len())
        .map(|k| {
            let ch = |o: usize| {
                [
                    r[(k + o) % r.len()],
                    r[(k + o + 2) % r.len()],
                    r[(k + o + 5) % r.len()],
                ]
            };
            Material::new(ch(0), ch(1), ch(3), a[k]).unwrap()
        })
        .chain([Material::new([T::ONE; 3], [T::ONE; 3], [T::ONE; 3], T::ZERO).unwrap()])
        .collect()
}

fn lights<T: Float>() -> Vec<Light<T>> {
    let i: Vec<T> = edge::intensities::<T>().collect();
    (0..i.len())
        .map(|k| {
            Light::new(
                [i[k]; 3],
                [i[(k + 1) % i.len()]; 3],
                [i[(k + 3) % i.len()]; 3],
            )
            .unwrap()
        })
        .collect()
}

fn check_model<T: Float, D: Diffuse, S: Specular>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    let i = shade_once::<D, S, T>(m, light, n, l, v);
    energy_is_valid(i).unwrap_or_else(|e| panic!("{n:?} {l:?} {v:?}: {e}"));
    bounded_by_f64(i, model_bound(m, light), 4.0 * eps::<T>()).unwrap_or_else(|e| panic!("{e}"));
    // No specular where the light is below the surface (n·l ≤ 0 or NaN).
    let nl = n.dot(l);
    if nl.is_nan() || nl <= T::ZERO {
        let without =
            Shader::<D, NoSpecular>::shade(m, light, &Incidence::without_halfway(l, v), n);
        assert_eq!(i, without, "{n:?} {l:?}");
    }
    i
}

/// Every registered composition on one input; the named entry points agree with theirs.
fn each_model<T: Float>(m: &Material<T>, light: &Light<T>, n: Vec3<T>, l: Vec3<T>, v: Vec3<T>) {
    struct Each<'a, T: Float>(&'a Material<T>, &'a Light<T>, [Vec3<T>; 3]);
    impl<T: Float> CompositionVisitor for Each<'_, T> {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            let [n, l, v] = self.2;
            check_model::<T, D, S>(self.0, self.1, n, l, v);
        }
    }
    registry::for_each_composition(&mut Each(m, light, [n, l, v]));
    let a = check_model::<T, NoDiffuse, NoSpecular>(m, light, n, l, v);
    assert_eq!(a, ambient(m.ambient, light.ambient), "ambient only");
    assert_eq!(
        phong(m, light, n, l, v),
        check_model::<T, Clamped, Phong>(m, light, n, l, v)
    );
    assert_eq!(
        blinn_phong(m, light, n, l, v),
        check_model::<T, Clamped, BlinnPhong>(m, light, n, l, v)
    );
}

fn model_rows<T: Float>() {
    let (ms, ls) = (materials::<T>(), lights::<T>());
    let pool = vector_pool::<T>();
    for m in &ms {
        for light in &ls {
            for c in edge::configs::<T>() {
                each_model(m, light, c.n, c.l, c.v);
            }
            for &u in pool.iter().step_by(2) {
                each_model(m, light, u, Vec3::Z, Vec3::Z);
                each_model(m, light, Vec3::Z, u, Vec3::Z);
                each_model(m, light, Vec3::Z, Vec3::Z, u);
            }
        }
    }
    // α = 0 (the all-ones material): Is = Rs·Ls exactly where n·l > 0 and the lobe's cosine
    // is positive (l = v = n), and 0 at l = −v (zero h), for Blinn-Phong.
    let m = Material::new([T::ZERO; 3], [T::ZERO; 3], [T::ONE; 3], T::ZERO).unwrap();
    let light = Light::white(T::ONE).unwrap();
    let n = Vec3::Z;
    assert_eq!(blinn_phong(&m, &light, n, n, n), Rgb::WHITE);
    assert_eq!(phong(&m, &light, n, n, n), Rgb::WHITE);
    let c = edge::configs::<T>().find(|c| c.l == -c.v).unwrap();
    assert_eq!(
        blinn_phong(&m, &light, c.n, c.l, c.v),
        Rgb::BLACK,
        "l = -v, α = 0"
    );
}

fn multi_light_rows<T: Float>() {
    let ls = lights::<T>();
    let m = materials::<T>().pop().unwrap();
    let bound = ls
        .iter()
        .map(|l| model_bound(&m, l))
        .fold([0.0; 3], |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
    let dirs: Vec<DirectionalLight<T>> = ls
        .iter()
        .zip(vector_pool::<T>().into_iter().cycle())
        .filter_map(|(&l, d)| DirectionalLight::new(l, d).ok())
        .collect();
    let points: Vec<PointLight<T>> = ls
        .iter()
        .zip(edge::vectors::<T>().cycle())
        .filter_map(|(&l, p)| PointLight::new(l, p).ok())
        .collect();
    assert!(!dirs.is_empty() && !points.is_empty());
    for c in edge::configs::<T>() {
        for p in edge::vectors::<T>() {
            let i = Shader::<Clamped, BlinnPhong>::shade_point(&m, &points, c.v, p, c.n);
            energy_is_valid(i).unwrap();
            bounded_by_f64(i, bound, 8.0 * eps::<T>()).unwrap();
            for pl in &points {
                let l = pl.l_at(p);
                assert!(l == Vec3::ZERO || is_unit(l, Tolerance::abs(4.0 * eps::<T>())).is_ok());
                assert_eq!(
                    l == Vec3::ZERO,
                    !p.is_finite() || p == pl.position(),
                    "{p:?}"
                );
            }
        }
        let i = Shader::<TwoSided, Phong>::shade_directional(&m, &dirs, c.v, c.n);
        energy_is_valid(i).unwrap();
        bounded_by_f64(i, bound, 8.0 * eps::<T>()).unwrap();
    }
}

#[test]
fn models_f32() {
    model_rows::<f32>();
    multi_light_rows::<f32>();
}

#[test]
fn models_f64() {
    model_rows::<f64>();
    multi_light_rows::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Continuity across grazing.
// ---------------------------------------------------------------------------------------------

/// A tilted unit normal and a unit tangent to it, in f64, and `l` at true cosine `c` to `n`.
fn grazing_light(c: f64) -> ([f64; 3], [f64; 3]) {
    let n = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    let t = [2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0]; // n·t = 0, |t| = 1
    let s = (1.0 - c * c).sqrt();
    (
        n,
        [
            s * t[0] + c * n[0],
            s * t[1] + c * n[1],
            s * t[2] + c * n[2],
        ],
    )
}

/// The clamped cosine is within `4ε` of `max(0, c)` for the true cosine `c` of the *intended*
/// unit vectors: `1.5ε` for the rounding of a three-term dot product of unit vectors (γ₃),
/// `ε` for rounding the inputs to `T`, and `1.5ε` for constructing them in `f64` (which matters
/// for `T = f64`). So across `n·l = 0` two samples differ by at most `|Δc| + 8ε`: the stated
/// continuity bound, `8ε` at the crossing itself (f32: 9.5e-7, f64: 1.8e-15). Diffuse adds the
/// rounding of `Rd·Ld·c` (relative 2ε) and the full model the addition of `Ia` (1 ulp of it).
fn grazing_continuity<T: Float>() {
    let e = eps::<T>();
    let r = Reflectance::new([T::ONE, T::HALF, T::from_f64(0.75)]).unwrap();
    let li = Intensity::new([T::ONE, T::from_f64(3.0), T::HALF]).unwrap();
    let m = Material::new([T::HALF; 3], r.rgb(), [T::HALF; 3], T::from_f64(10.0)).unwrap();
    let light = Light::new([T::from_f64(0.2); 3], li.rgb(), [T::ONE; 3]).unwrap();
    let to_t = |a: [f64; 3]| Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]));
    let steps = 4000;
    let span = 1e-5;
    // (c, lambert, two-sided, diffuse, full model) of the previous sample.
    type Sample<T> = (f64, T, T, Rgb<T>, Rgb<T>);
    let mut prev: Option<Sample<T>> = None;
    for k in 0..=steps {
        let c = -span + 2.0 * span * f64::from(k) / f64::from(steps);
        let (n, l) = grazing_light(c);
        let (n, l) = (to_t(n), to_t(l));
        let (lc, tc) = (lambert(n, l).to_f64(), lambert_two_sided(n, l).to_f64());
        assert!(
            (lc - c.max(0.0)).abs() <= 4.0 * e,
            "c = {c:e}: lambert {lc:e}"
        );
        assert!(
            (tc - c.abs()).abs() <= 4.0 * e,
            "c = {c:e}: two-sided {tc:e}"
        );
        let d = diffuse(r, li, n, l);
        // Viewer on the normal: Phong's lobe cosine is n·l itself, so the specular part is at
        // most (|c| + 4ε)^10: the full model is continuous here too.
        let full = phong(&m, &light, n, l, n);
        if let Some((pc, pl, pt, pd, pf)) = prev {
            let jump = (c - pc).abs() + 8.0 * e;
            assert!(
                (lambert(n, l).to_f64() - pl.to_f64()).abs() <= jump,
                "c = {c:e}"
            );
            assert!((lambert_two_sided(n, l).to_f64() - pt.to_f64()).abs() <= jump);
            for ((a, b), rl) in d
                .to_array()
                .iter()
                .zip(pd.to_array())
                .zip((r.rgb() * li.rgb()).to_array())
            {
                let bound = rl.to_f64() * jump * (1.0 + 2.0 * e) + 2.0 * rl.to_f64() * e;
                assert!(
                    (a.to_f64() - b.to_f64()).abs() <= bound,
                    "diffuse at c = {c:e}"
                );
            }
            for ((a, b), rl) in full
                .to_array()
                .iter()
                .zip(pf.to_array())
                .zip((r.rgb() * li.rgb()).to_array())
            {
                let spec = (c.abs().max(pc.abs()) + 4.0 * e).powi(10);
                let bound = rl.to_f64() * jump * (1.0 + 2.0 * e) + 4.0 * e + spec;
                assert!(
                    (a.to_f64() - b.to_f64()).abs() <= bound,
                    "full model at c = {c:e}"
                );
            }
        }
        prev = Some((c, lambert(n, l), lambert_two_sided(n, l), d, full));
    }
}

/// The full models' specular cut at `n·l = 0` is the documented step: above the surface the
/// specular part is exactly the bare term, below it is 0 (grazing mirror configuration, where
/// the bare lobe is about 1 on both sides).
fn grazing_step<T: Float>() {
    let m = Material::new([T::ZERO; 3], [T::ZERO; 3], [T::ONE; 3], T::from_f64(10.0)).unwrap();
    let light = Light::white(T::ONE).unwrap();
    let n = Vec3::<T>::Z;
    for c in [-1e-7, -1e-9, 0.0, 1e-9, 1e-7] {
        let s = T::from_f64((1.0 - c * c).sqrt());
        let l = Vec3::new(s, T::ZERO, T::from_f64(c));
        let v = Vec3::new(-s, T::ZERO, T::from_f64(c));
        let bare = phong_lobe(n, l, v, m.lobe);
        let h = halfway(l, v);
        let bare_b = blinn_phong_lobe(n, h, m.lobe);
        let (p, b) = (phong(&m, &light, n, l, v), blinn_phong(&m, &light, n, l, v));
        if c > 0.0 {
            assert_eq!(p, Rgb::splat(bare));
            assert_eq!(b, Rgb::splat(bare_b));
            assert!(bare.to_f64() > 0.99, "the step is about Rs·Ls here: {bare}");
        } else {
            assert_eq!((p, b), (Rgb::BLACK, Rgb::BLACK), "c = {c}");
        }
    }
}

#[test]
fn continuity_across_grazing_f32() {
    grazing_continuity::<f32>();
    grazing_step::<f32>();
}

#[test]
fn continuity_across_grazing_f64() {
    grazing_continuity::<f64>();
    grazing_step::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Constructors: the validated domains.
// ---------------------------------------------------------------------------------------------

fn constructor_rows<T: Float>() {
    for s in edge::scalars::<T>() {
        assert_eq!(
            Reflectance::new([s; 3]).is_ok(),
            s >= T::ZERO && s <= T::ONE,
            "{s}"
        );
        assert_eq!(
            Intensity::new([s; 3]).is_ok(),
            s.is_finite() && s >= T::ZERO,
            "{s}"
        );
        assert_eq!(
            Exponent::new(s).is_ok(),
            s.is_finite() && s >= T::ZERO,
            "{s}"
        );
        if let Ok(i) = Intensity::new([s; 3]) {
            assert!(
                i.rgb().r.to_bits_u64() >> (T::BITS - 1) == 0,
                "-0 stored as +0"
            );
        }
        if let Ok(a) = Exponent::new(s) {
            assert!(
                a.get().to_bits_u64() >> (T::BITS - 1) == 0,
                "-0 stored as +0"
            );
        }
    }
    for u in edge::vectors::<T>() {
        let d = DirectionalLight::new(Light::<T>::default(), u);
        match (d.map(|d| d.l()), u.try_normalize()) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{u:?}"),
            // The same error, about the light's direction (NaN components compare by text).
            (Err(a), Err(b)) => assert_eq!(
                a.to_string(),
                b.to_string()
                    .replacen("vector", "direction towards the directional light", 1),
                "{u:?}"
            ),
            (a, b) => panic!("{u:?}: {a:?} and {b:?}"),
        }
        assert_eq!(
            PointLight::new(Light::<T>::default(), u).is_ok(),
            u.is_finite(),
            "{u:?}"
        );
    }
}

#[test]
fn constructors() {
    constructor_rows::<f32>();
    constructor_rows::<f64>();
}
