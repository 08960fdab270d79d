//! Reference tests: hand-derived cases, and every `f32` public function
//! against an `f64` evaluation of the same formula on the same (exactly representable) inputs,
//! with its maximum error measured in ulps and absolutely and asserted against a derived bound.
//!
//! Print the measured table:
//!
//! ```sh
//! cargo test --release --test it -- --nocapture reference::f32_against_f64
//! ```
//!
//! # Notation
//! `u = 2⁻²⁴` is `f32`'s unit roundoff and `u₆₄ = 2⁻⁵³` `f64`'s. The error models below bound
//! `|f32 result − f64 result|`, so they add both evaluations' rounding: they use
//! `U = u + u₆₄` and `g(k) = k·U/(1 − k·U)` (Higham's `γ_k`), which is at least
//! `γ_k(u) + γ_k(u₆₄)`. `S(a, b) = Σ|aᵢbᵢ|`; a dot product evaluated left to right is within
//! `g(3)·S(a, b)` of the exact one (Higham eq. 3.5). First-order bounds are multiplied by
//! `1 + g(4)` for the second-order terms, and `η = 32·2⁻¹⁴⁹` is added for underflow (at most 32
//! operations, each at most half the smallest subnormal off when it underflows).
//!
//! Ulps are counted with [`phong::tolerance::ulps_between`] between the `f32` result and the
//! `f64` reference rounded to `f32`. A result within `k·u` relative of the reference is then at
//! most `⌊k⌋ + 1` representable values away (the spacing at `x` is at least `u·|x|`, and rounding
//! the reference adds at most `u·|x|`), which is how the ulps bounds below follow from relative
//! ones.

use phong::edge;
use phong::tolerance::{Tolerance, check, ulps_between};
use phong::{
    Exact, Exponent, Finish, Float, Intensity, Light, Material, Pow, Reflectance, Vec3, ambient,
    blinn_phong, blinn_phong_lobe, blinn_phong_specular, diffuse, halfway, lambert,
    lambert_two_sided, phong, phong_lobe, phong_specular, reflect, reflect_incident,
};
use std::fmt::Write as _;

// ---------------------------------------------------------------------------------------------
// Hand-derived cases, for f32 and f64.
// ---------------------------------------------------------------------------------------------

// The cases live in the shared test-support crate, so that the firmware (embedded/) runs the
// same ones on the Cortex-M4F.

#[test]
fn hand_derived_f32() {
    let mut k = phong_support::hand::Assert::default();
    phong_support::hand::run::<f32>(&mut k);
    assert!(k.passed > 60, "{}", k.passed);
}

#[test]
fn hand_derived_f64() {
    let mut k = phong_support::hand::Assert::default();
    phong_support::hand::run::<f64>(&mut k);
    assert!(k.passed > 60, "{}", k.passed);
}

// ---------------------------------------------------------------------------------------------
// f32 against f64.
// ---------------------------------------------------------------------------------------------

/// Samples per function (structured and random inputs mixed): the first quarter of the same
/// sequence in debug builds (the README's `cargo test`), all of them where debug assertions are
/// off (CI's .ci/steps/30-full.sh runs this module in full).
const SAMPLES: usize = if cfg!(debug_assertions) {
    25_000
} else {
    100_000
};

/// `U = u + u₆₄`.
const U: f64 = f32::EPSILON as f64 / 2.0 + f64::EPSILON / 2.0;
const ETA: f64 = 32.0 * 1.401_298_464_324_817e-45;

fn g(k: f64) -> f64 {
    k * U / (1.0 - k * U)
}

fn second(x: f64) -> f64 {
    x * (1.0 + g(4.0))
}

/// The asserted bounds, per function and (where the ulps bound needs it) sub-domain. Every
/// sample must be within the function's absolute error model (the `*_err` functions below, each
/// with its derivation); rows with an ulps bound also assert it on their sub-domain. Rows with
/// no ulps bound are functions whose result can cancel to near 0 (a dot product near grazing),
/// where no ulps bound exists; their error is bounded absolutely.
///
/// Sub-domains: "well-conditioned" means unit inputs and every cosine involved `≥ 1/2`, and for
/// the lobes `α ≤ 10`.
const BOUNDS: &[(&str, Option<u64>)] = &[
    // fl(Ra·La): the product of two f32 is exact in f64, so the f32 result is the correctly
    // rounded reference: 0 ulps.
    ("ambient", Some(0)),
    // Dot product: abs g(3)·S(n, l).
    ("lambert", None),
    ("lambert_two_sided", None),
    // …which is 6u relative where the cosine is ≥ 1/2 and |n|, |l| ≈ 1: ⌊6⌋ + 1.
    ("lambert (n·l ≥ 1/2)", Some(7)),
    ("lambert_two_sided (abs(n·l) ≥ 1/2)", Some(7)),
    // Rd·Ld·cos: abs Pd·(g(3)·S·(1 + g(2)) + g(2)·cos); 8u relative where cos ≥ 1/2.
    ("diffuse", None),
    ("diffuse (n·l ≥ 1/2)", Some(9)),
    // Per component: abs 2g(3)·S(n,l)·|nᵢ| + g(1)·(2|nᵢt| + |lᵢ|), t = 2n·l; ≤ 11u for unit
    // inputs, so 22u relative where |rᵢ| ≥ 1/2.
    ("reflect", None),
    ("reflect (abs(rᵢ) ≥ 1/2)", Some(23)),
    ("reflect_incident", None),
    ("reflect_incident (abs(rᵢ) ≥ 1/2)", Some(23)),
    // Per component 6.5u relative: l + v (u), |s|² (γ₃ + 2u), √ and 1/x (2.5u + 2u), × (u).
    ("halfway", Some(7)),
    // Lobes: abs spread(α, c, E) + 2U·(lobe + spread), where E bounds the cosine's error
    // (Phong: Σ|vᵢ|·reflect_errᵢ + g(3)·S(v, r), ≤ 14u; Blinn-Phong: g(3)·S(n, h), ≤ 3u) and
    // spread is the mean-value / Hölder bound of `pow_spread`. Well-conditioned: relative
    // α·E/c + 2u ≤ 10·28u + 2u (Phong), 10·6u + 2u (Blinn-Phong).
    ("phong_lobe", None),
    ("phong_lobe (well-conditioned)", Some(283)),
    ("blinn_phong_lobe", None),
    ("blinn_phong_lobe (well-conditioned)", Some(63)),
    // Specular terms: P·lobe_err·(1 + g(2)) + g(2)·P·lobe; two more roundings: +2.
    ("phong_specular", None),
    ("phong_specular (well-conditioned)", Some(285)),
    ("blinn_phong_specular", None),
    ("blinn_phong_specular (well-conditioned)", Some(65)),
    // Full models: the three terms' models, plus Ps where |n·l| is within the dot product's
    // error of 0 (the cut "no specular below the surface" may fall on either side), plus g(2)
    // of the sum. Well-conditioned: max of the terms' relative bounds + 2u: 284u + 2u (Phong);
    // Blinn-Phong's cosine with its own h: E ≤ Σ|nᵢ|·6.5u|hᵢ| + 3u ≤ 9.5u, so
    // 10·19u + 2u + 2u + 2u.
    ("phong", None),
    ("phong (well-conditioned)", Some(287)),
    ("blinn_phong", None),
    ("blinn_phong (well-conditioned)", Some(197)),
    // c/m (u), Σ(c/m)² (γ₃ + 2u), √ (u, halves the sum's 5u), ×m (u): 4.5u.
    ("Vec3::length", Some(5)),
    // c/m (u), Σ (2.5u after √), √ (u), 1/x (u), × (u), plus c/m's u: 6.5u.
    ("Vec3::try_normalize", Some(7)),
    // libm's pow, documented within 1 ulp (the lobes' own rounding above).
    ("Exact::pow", Some(1)),
];

fn ulps_bound(name: &str) -> Option<u64> {
    BOUNDS
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("no bound for {name}"))
        .1
}

use phong_support::Rng;
use phong_support::convert::{rgb_to_f64 as f64c, vec_from_f64, vec_to_f64 as f64v};

fn f32v(v: Vec3<f64>) -> Vec3<f32> {
    vec_from_f64(v)
}

fn sum_abs(a: Vec3<f64>, b: Vec3<f64>) -> f64 {
    (a.x * b.x).abs() + (a.y * b.y).abs() + (a.z * b.z).abs()
}

/// Unit `f32` configurations `(n, l, v)`: random, both above the surface, grazing light,
/// mirror and near-mirror viewer, `l = −v`, and the edge list.
fn config(rng: &mut Rng) -> (Vec3<f32>, Vec3<f32>, Vec3<f32>) {
    let n = rng.sphere();
    let up = |w: Vec3<f64>| if w.dot(n) < 0.0 { -w } else { w };
    match rng.below(8) {
        0 | 1 => (f32v(n), f32v(rng.sphere()), f32v(rng.sphere())),
        2 | 3 => (f32v(n), f32v(up(rng.sphere())), f32v(up(rng.sphere()))),
        4 => {
            let w = rng.sphere();
            let t = w - n * n.dot(w);
            let t = t * (1.0 / Float::sqrt(t.length_squared()));
            let c = rng.range(-1e-6, 1e-6);
            let l = n * c + t * Float::sqrt(1.0 - c * c);
            (f32v(n), f32v(l), f32v(rng.sphere()))
        }
        5 => {
            // Mirror, or near it: v = r turned by up to 1e-3 rad towards a random direction.
            let l = up(rng.sphere());
            let r = reflect(l, n);
            let k = rng.range(0.0, 1e-3) * f64::from(u8::from(rng.below(2) == 0));
            let v = r + rng.sphere() * k;
            (
                f32v(n),
                f32v(l),
                f32v(v * (1.0 / Float::sqrt(v.length_squared()))),
            )
        }
        6 => {
            let l = rng.sphere();
            (f32v(n), f32v(l), f32v(-l))
        }
        _ => {
            let c = rng.pick(edge::configs::<f32>()).unwrap();
            (c.n, c.l, c.v)
        }
    }
}

/// Exponents: the edge list (0 … 1e6 and MAX), the Finish presets, integers to 1000, uniform
/// in [0, 10] and log-uniform in [1e-6, 1e6].
fn exponent(rng: &mut Rng) -> f32 {
    match rng.below(5) {
        0 => rng.pick(edge::exponents::<f32>()).unwrap(),
        1 => {
            rng.pick(Finish::ALL.iter())
                .unwrap()
                .exponent::<f32>()
                .get()
                * [1.0, 4.0][rng.below(2)]
        }
        2 => rng.below(1001) as f32,
        3 => rng.range(0.0, 10.0) as f32,
        _ => Float::powf(10.0, rng.range(-6.0, 6.0)) as f32,
    }
}

fn channel01(rng: &mut Rng) -> f32 {
    match rng.below(6) {
        0 => [0.0, 1.0, 0.5, 1.0 - f32::EPSILON / 2.0][rng.below(4)],
        _ => rng.unit() as f32,
    }
}

fn reflectance(rng: &mut Rng) -> Reflectance<f32> {
    Reflectance::new([channel01(rng), channel01(rng), channel01(rng)]).unwrap()
}

fn intensity(rng: &mut Rng) -> Intensity<f32> {
    let mut c = || rng.range(0.0, 4.0) as f32;
    Intensity::new([c(), c(), c()]).unwrap()
}

fn to64r(r: Reflectance<f32>) -> Reflectance<f64> {
    Reflectance::new(f64c(r.rgb())).unwrap()
}

fn to64i(i: Intensity<f32>) -> Intensity<f64> {
    Intensity::new(f64c(i.rgb())).unwrap()
}

fn to64a(a: Exponent<f32>) -> Exponent<f64> {
    Exponent::new(f64::from(a.get())).unwrap()
}

/// Measured error of one row of the table.
#[derive(Default)]
struct Stat {
    samples: usize,
    max_ulps: u64,
    max_abs: f64,
    max_ratio: f64,
    worst: String,
    failures: Vec<String>,
}

impl Stat {
    /// Records one f32 result against its f64 reference and its absolute error model; fails
    /// (later, with the input) if the error exceeds the model or the row's ulps bound.
    fn record(
        &mut self,
        name: &str,
        found: f32,
        want: f64,
        model: f64,
        input: &dyn Fn() -> String,
    ) {
        self.samples += 1;
        let abs = (f64::from(found) - want).abs();
        let ulps = ulps_between(found, want as f32);
        let ratio = if model > 0.0 {
            abs / model
        } else if abs == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        if ulps > self.max_ulps {
            self.max_ulps = ulps;
            self.worst = format!("{} → {found} vs {want}", input());
        }
        self.max_abs = self.max_abs.max(abs);
        self.max_ratio = self.max_ratio.max(ratio);
        let within_model = check(f64::from(found), want, Tolerance::abs(model)).is_ok();
        let within_ulps = match ulps_bound(name) {
            Some(b) => check(found, want as f32, Tolerance::ulps(b)).is_ok(),
            None => true,
        };
        if !(within_model && within_ulps) && self.failures.len() < 5 {
            self.failures.push(format!(
                "{name}: {} → {found}, reference {want}, error {abs:e} ({ulps} ulps), model {model:e}",
                input()
            ));
        }
    }
}

/// All rows, in the order of [`BOUNDS`].
struct Table(Vec<(&'static str, Stat)>);

impl Table {
    fn new() -> Self {
        Self(BOUNDS.iter().map(|(n, _)| (*n, Stat::default())).collect())
    }
    fn row(&mut self, name: &str) -> &mut Stat {
        &mut self.0.iter_mut().find(|(n, _)| *n == name).unwrap().1
    }
    fn record(
        &mut self,
        name: &'static str,
        found: f32,
        want: f64,
        model: f64,
        input: &dyn Fn() -> String,
    ) {
        self.row(name).record(name, found, want, model, input);
    }
}

/// `|x^α − y^α|` for `x, y ∈ [0, 1]` within `dc` of each other, before `pow`'s rounding: the
/// mean value theorem (`α·ξ^(α−1)·dc` with `ξ ≤ min(1, c + dc)` for `α ≥ 1`, `ξ ≥ c − dc`
/// for `α < 1`) and, for `α < 1`, Hölder continuity (`≤ dc^α`). At `α = 0` the lobe steps
/// from 0 to 1 at the clamp, and the bound is 1 within `dc` of 0. Never above 1.
fn pow_spread(alpha: f64, c: f64, dc: f64) -> f64 {
    phong_support::model::pow_spread(alpha, c - dc, (c + dc).min(1.0), dc)
}

/// The lobe's absolute error model for a cosine `c` (unclamped reference) with error `e`.
fn lobe_err(alpha: f64, c: f64, e: f64, lobe: f64) -> f64 {
    let spread = pow_spread(alpha, c.clamp(0.0, 1.0), e);
    second(spread + 2.0 * U * (lobe + spread)) + ETA
}

/// The dot product's absolute error: `g(3)·S(a, b)`.
fn dot_err(a: Vec3<f64>, b: Vec3<f64>) -> f64 {
    second(g(3.0) * sum_abs(a, b)) + ETA
}

/// Component `i` of `reflect(l, n)`: with `d̂ = fl(n·l)` within `g(3)·S` and `t = 2d̂` exact,
/// `fl(fl(nᵢt) − lᵢ)` is within `2g(3)·S·|nᵢ| + g(1)·(2|nᵢt| + |lᵢ|)`.
fn reflect_err(l: Vec3<f64>, n: Vec3<f64>) -> [f64; 3] {
    let t = 2.0 * n.dot(l);
    let s = sum_abs(n, l);
    let (n, l) = (n.to_array(), l.to_array());
    core::array::from_fn(|i| {
        second(2.0 * g(3.0) * s * n[i].abs() + g(1.0) * (2.0 * (n[i] * t).abs() + l[i].abs())) + ETA
    })
}

/// The error of the Phong cosine `v·reflect(l, n)`: `Σ|vᵢ|·reflect_errᵢ + g(3)·S(v, r)`.
fn phong_cos_err(n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>) -> f64 {
    let e = reflect_err(l, n);
    let r = reflect(l, n);
    second(v.x.abs() * e[0] + v.y.abs() * e[1] + v.z.abs() * e[2] + g(3.0) * sum_abs(v, r)) + ETA
}

/// The error of the Blinn-Phong cosine `n·halfway(l, v)` computed with its own `h`:
/// `Σ|nᵢ|·g(7)|hᵢ| + g(3)·S(n, h)`.
fn blinn_cos_err(n: Vec3<f64>, h: Vec3<f64>) -> f64 {
    second(g(7.0) * sum_abs(n, h) + g(3.0) * sum_abs(n, h)) + ETA
}

fn is_unit(v: Vec3<f32>) -> bool {
    (f64v(v).length() - 1.0).abs() < 4.0 * f64::from(f32::EPSILON)
}

#[test]
fn f32_against_f64() {
    let mut t = Table::new();
    let mut rng = Rng::new(0x005e_ed0f_9407_2024);

    for _ in 0..SAMPLES {
        let (n, l, v) = config(&mut rng);
        // A tenth of the samples scale l by up to 1e±3 (non-unit input to the dot products
        // and reflections; the models scale with S and |l|).
        let l = if rng.below(10) == 0 {
            l * Float::powf(10.0, rng.range(-3.0, 3.0)) as f32
        } else {
            l
        };
        let unit = is_unit(n) && is_unit(l) && is_unit(v);
        let (n6, l6, v6) = (f64v(n), f64v(l), f64v(v));
        let inputs = || format!("n = {n:?}, l = {l:?}, v = {v:?}");
        let a = Exponent::new(exponent(&mut rng)).unwrap();
        let a6 = to64a(a);
        let alpha = a6.get();
        let m = Material {
            ambient: reflectance(&mut rng),
            diffuse: reflectance(&mut rng),
            specular: reflectance(&mut rng),
            lobe: a,
        };
        let light = Light {
            ambient: intensity(&mut rng),
            diffuse: intensity(&mut rng),
            specular: intensity(&mut rng),
        };
        let m6 = Material {
            ambient: to64r(m.ambient),
            diffuse: to64r(m.diffuse),
            specular: to64r(m.specular),
            lobe: a6,
        };
        let light6 = Light {
            ambient: to64i(light.ambient),
            diffuse: to64i(light.diffuse),
            specular: to64i(light.specular),
        };
        let inputs_m = || format!("{}, α = {alpha}, m = {m:?}, light = {light:?}", inputs());

        // Ambient.
        let (ia, ia6) = (
            ambient(m.ambient, light.ambient),
            ambient(m6.ambient, light6.ambient),
        );
        for (x, y) in ia.to_array().into_iter().zip(ia6.to_array()) {
            t.record("ambient", x, y, g(1.0) * y + ETA, &inputs_m);
        }

        // Lambert, two-sided, diffuse.
        let c6 = n6.dot(l6);
        let de = dot_err(n6, l6);
        let (c, ct) = (lambert(n, l), lambert_two_sided(n, l));
        let (cr, ctr) = (lambert(n6, l6), lambert_two_sided(n6, l6));
        t.record("lambert", c, cr, de, &inputs);
        t.record("lambert_two_sided", ct, ctr, de, &inputs);
        if unit && c6 >= 0.5 {
            t.record("lambert (n·l ≥ 1/2)", c, cr, de, &inputs);
        }
        if unit && c6.abs() >= 0.5 {
            t.record("lambert_two_sided (abs(n·l) ≥ 1/2)", ct, ctr, de, &inputs);
        }
        let (d, d6) = (
            diffuse(m.diffuse, light.diffuse, n, l),
            diffuse(m6.diffuse, light6.diffuse, n6, l6),
        );
        let pd = m6.diffuse.rgb() * light6.diffuse.rgb();
        for k in 0..3 {
            let p = pd.to_array()[k];
            let model = second(p * (de * (1.0 + g(2.0)) + g(2.0) * cr)) + ETA;
            let (x, y) = (d.to_array()[k], d6.to_array()[k]);
            t.record("diffuse", x, y, model, &inputs_m);
            if unit && c6 >= 0.5 {
                t.record("diffuse (n·l ≥ 1/2)", x, y, model, &inputs_m);
            }
        }

        // Reflections.
        let re = reflect_err(l6, n6);
        let (r, r6) = (reflect(l, n), reflect(l6, n6));
        let (ri, ri6) = (reflect_incident(-l, n), reflect_incident(-l6, n6));
        #[allow(clippy::needless_range_loop)] // k indexes four arrays
        for k in 0..3 {
            let want = r6.to_array()[k];
            t.record("reflect", r.to_array()[k], want, re[k], &inputs);
            t.record(
                "reflect_incident",
                ri.to_array()[k],
                ri6.to_array()[k],
                re[k],
                &inputs,
            );
            if unit && want.abs() >= 0.5 {
                t.record(
                    "reflect (abs(rᵢ) ≥ 1/2)",
                    r.to_array()[k],
                    want,
                    re[k],
                    &inputs,
                );
                t.record(
                    "reflect_incident (abs(rᵢ) ≥ 1/2)",
                    ri.to_array()[k],
                    ri6.to_array()[k],
                    re[k],
                    &inputs,
                );
            }
        }

        // Halfway vector (unit l, v; the degenerate |l + v|² < f32::MIN_POSITIVE, where f32
        // returns the zero vector by design, does not occur in these samples).
        let l_unit = if unit {
            l
        } else {
            f32v(l6 * (1.0 / l6.length()))
        };
        let l_unit6 = f64v(l_unit);
        let (h, h6) = (halfway(l_unit, v), halfway(l_unit6, v6));
        if f64v(l_unit + v).length_squared() >= f64::from(f32::MIN_POSITIVE) {
            for k in 0..3 {
                let want = h6.to_array()[k];
                t.record(
                    "halfway",
                    h.to_array()[k],
                    want,
                    second(g(7.0) * want.abs()) + ETA,
                    &inputs,
                );
            }
        }

        // Lobes and specular terms (unit inputs: their precondition).
        let well = |c: f64| unit && alpha <= 10.0 && c >= 0.5;
        let pc6 = v6.dot(reflect(l_unit6, n6));
        let (pl, pl6) = (phong_lobe(n, l_unit, v, a), phong_lobe(n6, l_unit6, v6, a6));
        let pe = lobe_err(alpha, pc6, phong_cos_err(n6, l_unit6, v6), pl6);
        t.record("phong_lobe", pl, pl6, pe, &inputs_m);
        if well(pc6) {
            t.record("phong_lobe (well-conditioned)", pl, pl6, pe, &inputs_m);
        }
        // Blinn-Phong lobe with h given (the f32 h, exactly representable, to both).
        let hf = f64v(h);
        let bc6 = n6.dot(hf);
        let (bl, bl6) = (blinn_phong_lobe(n, h, a), blinn_phong_lobe(n6, hf, a6));
        let be = lobe_err(alpha, bc6, dot_err(n6, hf), bl6);
        let h_unit = is_unit(h);
        t.record("blinn_phong_lobe", bl, bl6, be, &inputs_m);
        if well(bc6) && h_unit {
            t.record(
                "blinn_phong_lobe (well-conditioned)",
                bl,
                bl6,
                be,
                &inputs_m,
            );
        }
        let ps = m6.specular.rgb() * light6.specular.rgb();
        let (rs, ls) = (m.specular, light.specular);
        let (rs6, ls6) = (m6.specular, light6.specular);
        let sp = phong_specular(rs, ls, a, n, l_unit, v);
        let sp6 = phong_specular(rs6, ls6, a6, n6, l_unit6, v6);
        let sb = blinn_phong_specular(rs, ls, a, n, h);
        let sb6 = blinn_phong_specular(rs6, ls6, a6, n6, hf);
        for k in 0..3 {
            let p = ps.to_array()[k];
            let mp = second(p * pe * (1.0 + g(2.0)) + g(2.0) * p * pl6) + ETA;
            let mb = second(p * be * (1.0 + g(2.0)) + g(2.0) * p * bl6) + ETA;
            let (x, y) = (sp.to_array()[k], sp6.to_array()[k]);
            t.record("phong_specular", x, y, mp, &inputs_m);
            if well(pc6) {
                t.record("phong_specular (well-conditioned)", x, y, mp, &inputs_m);
            }
            let (x, y) = (sb.to_array()[k], sb6.to_array()[k]);
            t.record("blinn_phong_specular", x, y, mb, &inputs_m);
            if well(bc6) && h_unit {
                t.record(
                    "blinn_phong_specular (well-conditioned)",
                    x,
                    y,
                    mb,
                    &inputs_m,
                );
            }
        }

        // Full models (unit inputs).
        let c6u = n6.dot(l_unit6);
        let deu = dot_err(n6, l_unit6);
        let cut_ambiguous = c6u.abs() <= deu;
        let bce = lobe_err(
            alpha,
            n6.dot(h6),
            blinn_cos_err(n6, h6),
            blinn_phong_lobe(n6, h6, a6),
        );
        let fp = phong(&m, &light, n, l_unit, v);
        let fp6 = phong(&m6, &light6, n6, l_unit6, v6);
        let fb = blinn_phong(&m, &light, n, l_unit, v);
        let fb6 = blinn_phong(&m6, &light6, n6, l_unit6, v6);
        let pa = m6.ambient.rgb() * light6.ambient.rgb();
        for k in 0..3 {
            let (pa, pd, p) = (pa.to_array()[k], pd.to_array()[k], ps.to_array()[k]);
            let cu = c6u.clamp(0.0, 1.0);
            let base = g(1.0) * pa + pd * (deu * (1.0 + g(2.0)) + g(2.0) * cu);
            for (name, found, want, lobe_e, lobe) in [
                ("phong", fp.to_array()[k], fp6.to_array()[k], pe, pl6),
                (
                    "blinn_phong",
                    fb.to_array()[k],
                    fb6.to_array()[k],
                    bce,
                    blinn_phong_lobe(n6, h6, a6),
                ),
            ] {
                let spec = if cut_ambiguous {
                    p
                } else {
                    p * lobe_e * (1.0 + g(2.0)) + g(2.0) * p * lobe
                };
                let model = second(base + spec + g(2.0) * want) + ETA;
                t.record(name, found, want, model, &inputs_m);
            }
            let wellp = well(pc6) && c6u >= 0.5;
            let wellb = well(n6.dot(h6)) && c6u >= 0.5;
            if wellp {
                let (x, y) = (fp.to_array()[k], fp6.to_array()[k]);
                let model =
                    second(base + p * pe * (1.0 + g(2.0)) + g(2.0) * p * pl6 + g(2.0) * y) + ETA;
                t.record("phong (well-conditioned)", x, y, model, &inputs_m);
            }
            if wellb {
                let (x, y) = (fb.to_array()[k], fb6.to_array()[k]);
                let bl6b = blinn_phong_lobe(n6, h6, a6);
                let model =
                    second(base + p * bce * (1.0 + g(2.0)) + g(2.0) * p * bl6b + g(2.0) * y) + ETA;
                t.record("blinn_phong (well-conditioned)", x, y, model, &inputs_m);
            }
        }

        // pow alone, on an exactly representable cosine in (0, 1].
        let cpow = match rng.below(3) {
            0 => rng.unit() as f32,
            1 => 1.0 - (rng.unit() * 1e-3) as f32,
            _ => Float::powf(10.0, rng.range(-30.0, 0.0)) as f32,
        };
        if cpow > 0.0 {
            let (x, y) = (Exact::pow(cpow, a), Exact::pow(f64::from(cpow), a6));
            t.record("Exact::pow", x, y, second(2.0 * U * y) + ETA, &|| {
                format!("c = {cpow:e}, α = {alpha}")
            });
        }
    }

    // Length and robust normalisation over every magnitude an f32 can hold.
    let mut edge_vectors = edge::vectors::<f32>()
        .filter(|w| w.is_finite() && *w != Vec3::ZERO)
        .collect::<Vec<_>>()
        .into_iter();
    let mut overflowing_lengths = 0;
    for _ in 0..SAMPLES {
        let w: Vec3<f32> = if let Some(w) = edge_vectors.next() {
            w
        } else if rng.below(2) == 0 {
            // A uniform direction times 2^[-149, 128).
            let s = Float::powf(2.0, rng.range(-149.0, 127.99));
            f32v(rng.sphere() * s)
        } else {
            // Components of independent magnitude (or 0), any sign.
            let mut c = || {
                if rng.below(5) == 0 {
                    0.0
                } else {
                    let m = Float::powf(2.0, rng.range(-149.0, 127.99)) as f32;
                    if rng.below(2) == 0 { -m } else { m }
                }
            };
            Vec3::new(c(), c(), c())
        };
        if w == Vec3::ZERO {
            continue;
        }
        let w6 = f64v(w);
        let inputs = || format!("w = {w:?}");
        let len6 = Float::sqrt(w6.length_squared());
        if (len6 as f32).is_infinite() {
            // |w| > f32::MAX: ∞ is the correctly rounded length (the scaling avoids spurious
            // overflow of |w|², not of |w| itself).
            assert_eq!(w.length(), f32::INFINITY, "{}", inputs());
            overflowing_lengths += 1;
        } else {
            let model = second(g(5.0) * len6) + ETA;
            t.record("Vec3::length", w.length(), len6, model, &inputs);
        }
        let u = w.try_normalize().expect("finite non-zero");
        let u6 = w6 * (1.0 / len6);
        for k in 0..3 {
            let want = u6.to_array()[k];
            t.record(
                "Vec3::try_normalize",
                u.to_array()[k],
                want,
                second(g(7.0) * want.abs()) + ETA,
                &inputs,
            );
        }
    }

    // The table, as printed.
    let mut out = String::new();
    writeln!(
        out,
        "| function | samples | max ulps | bound (ulps) | max abs error | max error / model |"
    )
    .unwrap();
    writeln!(out, "|---|---:|---:|---:|---:|---:|").unwrap();
    let mut failures = Vec::new();
    for (name, s) in &t.0 {
        let bound = ulps_bound(name).map_or("—".to_string(), |b| b.to_string());
        writeln!(
            out,
            "| {name} | {} | {} | {bound} | {:.3e} | {:.3} |",
            s.samples, s.max_ulps, s.max_abs, s.max_ratio
        )
        .unwrap();
        assert!(s.samples > 0, "{name}: no samples");
        failures.extend(s.failures.iter().cloned());
    }
    println!("{out}");
    println!("(lengths above f32::MAX, correctly ∞, not in the table: {overflowing_lengths})");
    println!("worst inputs (by ulps):");
    for (name, s) in &t.0 {
        println!("  {name}: {}", s.worst);
    }
    assert!(
        failures.is_empty(),
        "bounds exceeded:\n{}",
        failures.join("\n")
    );
}
