//! Property tests of the model's physical invariants, for `f32` and `f64`.
//!
//! Inputs come from [`phong::strategies`]; the checks are the named invariants of
//! [`phong::invariants`], compared through [`phong::tolerance`]. Each tolerance is derived below
//! from the float type's unit roundoff and the size of the inputs, never tuned.
//!
//! # Notation for the tolerances
//! - `u = T::EPSILON / 2`, the unit roundoff; every `+ − × ÷ √` result is within a factor
//!   `(1 + θ)`, `|θ| ≤ u`, of the exact one (round to nearest, no FMA: see `src/math/mod.rs`).
//! - `γ_k = k·u / (1 − k·u)` (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1):
//!   a product of `k` such factors is within `γ_k` of 1.
//! - `δ = strategies::unit_length_error::<T>()`: how far from 1 the length of a "unit" vector
//!   from the strategies may be (`u + 3u₆₄`).
//! - `η`: the smallest subnormal; an underflowing operation adds at most `η/2` absolute error,
//!   and none of the formulas here has more than 32 operations, so `32η` covers underflow.
//! - `S(a, b) = Σ|aᵢbᵢ| ≤ |a||b|`: the dot product `fl(a·b)` (evaluated left to right) is within
//!   `γ₃·S(a, b)` of `a·b` (Higham, eq. 3.5).
//!
//! Second-order terms (products of two or more `u`s) are covered by multiplying first-order
//! bounds by `(1 + γ₄)`; `O(u·δ)` terms likewise.
//!
//! Case count: 512 per property and type unless `PROPTEST_CASES` is set.

use phong::invariants::{
    Violation, bounded_by, channels_independent, energy_is_valid, halfway_bisects,
    non_increasing_in_exponent, reflection_law, same_rgb, same_vec3,
};
use phong::strategies as s;
use phong::tolerance::Tolerance;
use phong::{
    BlinnPhong, Clamped, Exponent, Float, Intensity, Light, Material, NoSpecular, Phong,
    Reflectance, Rgb, Shader, TwoSided, Vec3, ambient, blinn_phong, blinn_phong_lobe,
    blinn_phong_specular, diffuse, diffuse_two_sided, halfway, lambert, lambert_two_sided, phong,
    phong_lobe, phong_specular, reflect, reflect_incident,
};
use phong_support::shade::shade_once;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn config() -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = 512;
    }
    c
}

/// A violated invariant as a proptest failure.
fn holds(r: Result<(), Violation>) -> Result<(), TestCaseError> {
    r.map_err(|v| TestCaseError::fail(v.to_string()))
}

fn u<T: Float>() -> f64 {
    T::EPSILON.to_f64() / 2.0
}

fn gamma<T: Float>(k: f64) -> f64 {
    let ku = k * u::<T>();
    ku / (1.0 - ku)
}

fn delta<T: Float>() -> f64 {
    s::unit_length_error::<T>()
}

fn eta<T: Float>() -> f64 {
    32.0 * (T::MIN_POSITIVE * T::EPSILON).to_f64()
}

/// Second-order slack: first-order bounds times `(1 + γ₄)`.
fn second_order<T: Float>(first: f64) -> f64 {
    first * (1.0 + gamma::<T>(4.0))
}

fn len<T: Float>(v: Vec3<T>) -> f64 {
    let (x, y, z) = (v.x.to_f64(), v.y.to_f64(), v.z.to_f64());
    Float::sqrt(x * x + y * y + z * z)
}

/// The channels of one colour with channel `k` replaced by `value`.
fn with_channel<T: Float>(c: Rgb<T>, k: usize, value: T) -> Rgb<T> {
    let mut a = c.to_array();
    a[k] = value;
    a.into()
}

/// Every term and model whose output is a colour, for one set of inputs (unit or not).
fn all_colour_outputs<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> [(&'static str, Rgb<T>); 9] {
    let h = halfway(l, v);
    let (rs, ls, a) = (m.specular, light.specular, m.lobe);
    [
        ("ambient", ambient(m.ambient, light.ambient)),
        ("diffuse", diffuse(m.diffuse, light.diffuse, n, l)),
        (
            "diffuse_two_sided",
            diffuse_two_sided(m.diffuse, light.diffuse, n, l),
        ),
        ("phong_specular", phong_specular(rs, ls, a, n, l, v)),
        (
            "blinn_phong_specular",
            blinn_phong_specular(rs, ls, a, n, h),
        ),
        ("phong", phong(m, light, n, l, v)),
        ("blinn_phong", blinn_phong(m, light, n, l, v)),
        (
            "Shader<TwoSided, Phong>",
            shade_once::<TwoSided, Phong, _>(m, light, n, l, v),
        ),
        (
            "Shader<TwoSided, BlinnPhong>",
            shade_once::<TwoSided, BlinnPhong, _>(m, light, n, l, v),
        ),
    ]
}

/// The `R·L` bound of each output of [`all_colour_outputs`], evaluated in `T` in the same order
/// as the model evaluates its terms. Rounding is monotone and every cosine is clamped to
/// `[0, 1]`, so `fl(fl(R·L)·c) ≤ fl(R·L)` and `fl(a + b) ≤ fl(A + B)` for `a ≤ A`, `b ≤ B`:
/// the bounds hold exactly, with no tolerance, for every input.
fn bounds_of<T: Float>(m: &Material<T>, light: &Light<T>) -> [Rgb<T>; 9] {
    let ia = m.ambient.rgb() * light.ambient.rgb();
    let id = m.diffuse.rgb() * light.diffuse.rgb();
    let is = m.specular.rgb() * light.specular.rgb();
    let full = ia + id + is;
    [ia, id, id, is, is, full, full, full, full]
}

/// Energy is never negative (nor infinite, nor NaN), and each term is at most `R·L`, for any
/// inputs at all.
fn energy_and_bounds<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    alpha: Exponent<T>,
    (n, l, v): (Vec3<T>, Vec3<T>, Vec3<T>),
) -> Result<(), TestCaseError> {
    let m = Material { lobe: alpha, ..*m };
    let outputs = all_colour_outputs(&m, light, n, l, v);
    for ((name, out), bound) in outputs.into_iter().zip(bounds_of(&m, light)) {
        holds(energy_is_valid(out)).map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
        holds(bounded_by(out, bound, Tolerance::EXACT))
            .map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
    }
    let scalars = [
        ("lambert", lambert(n, l)),
        ("lambert_two_sided", lambert_two_sided(n, l)),
        ("phong_lobe", phong_lobe(n, l, v, alpha)),
        (
            "blinn_phong_lobe",
            blinn_phong_lobe(n, halfway(l, v), alpha),
        ),
    ];
    for (name, c) in scalars {
        let c = Rgb::splat(c);
        holds(energy_is_valid(c)).map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
        holds(bounded_by(c, Rgb::WHITE, Tolerance::EXACT))
            .map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
    }
    Ok(())
}

/// The reflection law for unit `n` and `l` of length `L`.
///
/// Bound on `r̂ = fl(reflect(l, n))`: with `d̂ = fl(n·l)`, `|d̂ − n·l| ≤ γ₃·L`; `t = 2d̂` is
/// exact; `r̂ᵢ = fl(fl(nᵢt) − lᵢ)`, so `|r̂ᵢ − rᵢ| ≤ 2γ₃L|nᵢ| + u|nᵢt| + u(|nᵢt| + |lᵢ|)` and,
/// summing in quadrature with `|t| ≤ 2L`, `|r̂ − r| ≤ (6u + 4u + u)·L ≤ 12u·L`.
/// - `n·r = n·l`: exactly, `n·r = (n·l)(2|n|² − 1)`, off by `2L·2δ`; computing `n·r̂` adds
///   `|n||r̂ − r| + γ₃|n||r̂| ≤ 15u·L` and `n·l` adds `3u·L`: `(18u + 4δ)·L`.
/// - `|r| = |l|`: exactly `|r|² = |l|² + 4(n·l)²(|n|² − 1)`, off by `4δ·L`; rounding of `r̂`
///   `12u·L`; [`Vec3::length`] is within `4.5u` relative (scaling, squares, two additions,
///   square root, rescaling; measured in `tests/it/reference.rs`) on each side: `(21u + 4δ)·L`.
/// - coplanarity: `(n × l)·r = 0` exactly for any `n`; the cross product is within
///   `γ₂(|nⱼlₖ| + |nₖlⱼ|)` per component, which contributes at most `2γ₂·L·|r|`, `r̂`'s error
///   `|n × l|·12u·L`, the dot product `γ₃·L·|r̂|`: `19u·L²`.
///
/// [`reflection_law`] takes one tolerance for the three, so it gets the largest.
fn reflection_law_tolerance<T: Float>(length: f64) -> Tolerance {
    let (u, d) = (u::<T>(), delta::<T>());
    let linear = (21.0 * u + 4.0 * d) * length;
    let quadratic = 19.0 * u * length * length;
    Tolerance::abs(second_order::<T>(linear.max(quadratic)) + eta::<T>())
}

/// `reflect(reflect(l, n), n) = l`: exactly, the double reflection is
/// `l + 4(n·l)(|n|² − 1)n`, off by `8δ·L`; the first reflection's rounding (`≤ 12u·L`, see
/// [`reflection_law_tolerance`]) passes through the second, a map of norm `≤ 1 + 4δ`, and the
/// second adds its own `12u·L`: `(24u + 8δ)·L` per component.
fn involution_tolerance<T: Float>(length: f64) -> Tolerance {
    let (u, d) = (u::<T>(), delta::<T>());
    Tolerance::abs(second_order::<T>((24.0 * u + 8.0 * d) * length) + eta::<T>())
}

/// `h·l = h·v` and `|h| = 1` for unit `l`, `v`.
///
/// `ĥ = fl(halfway(l, v))`: `sᵢ = fl(lᵢ + vᵢ)` is within `u` of the exact sum (relative: the
/// inputs are exact), `fl(|s|²)` within `γ₃ + 2u` of `|s|²`, the square root and reciprocal add
/// `2.5u + 2u`, the final products `u`: each component within `6.5u` relative, so
/// `|ĥ − h| ≤ 6.5u` for the exact bisector `h` of the given `l`, `v`.
/// - `h·l − h·v = (|l|² − |v|²)/|l + v|`, at most `4δ/|l + v|` in exact arithmetic (it grows
///   as `l → −v`, where the bisector is ill-conditioned); the two rounded dot products
///   `ĥ·l`, `ĥ·v` each add `6.5u + γ₃`: `19u + 4δ/|l + v|`.
/// - `|ĥ| = 1` within `6.5u` plus [`Vec3::length`]'s `4.5u`: `11u`.
fn halfway_tolerance<T: Float>(l: Vec3<T>, v: Vec3<T>) -> Tolerance {
    let (u, d) = (u::<T>(), delta::<T>());
    let sum = len(l + v).max(f64::MIN_POSITIVE);
    Tolerance::abs(second_order::<T>(19.0 * u + 4.0 * d / sum) + eta::<T>())
}

/// How far apart `x^α` and `y^α` can be for `x, y ∈ [0, 1]` with `|x − y| ≤ dc`, before the
/// rounding of `pow` itself. By the mean value theorem, `|x^α − y^α| = α·ξ^(α−1)·|x − y|` for
/// some `ξ` between them: for `α ≥ 1`, `ξ^(α−1) ≤ max(x, y)^(α−1)`; for `α < 1`,
/// `ξ^(α−1) ≤ min(x, y)^(α−1)`, and also `|x^α − y^α| ≤ |x − y|^α` (x^α is α-Hölder with
/// constant 1). At `α = 0` the lobe steps from 0 to 1 at `c = 0`, and the bound is 1 there.
fn pow_spread(alpha: f64, x: f64, y: f64, dc: f64) -> f64 {
    phong_support::model::pow_spread(alpha, x.min(y), x.max(y), dc)
}

/// Helmholtz reciprocity of the Phong specular term: `v·r(l) = 2(n·l)(n·v) − l·v` exactly
/// (for any lengths), so the two evaluations differ only by rounding.
///
/// Each cosine `ĉ = fl(v·fl(reflect(l, n)))` is within `E` of the common exact value, with
/// (unit inputs, lengths `≤ 1 + δ`): `|v||r̂ − r| ≤ 2γ₃ + u|t|(2 + u) + u ≤ 11u` from the
/// reflection (see [`reflection_law_tolerance`]), plus `γ₃·S(v, r̂) ≤ 3u·|r̂|`, with
/// `|r̂| ≤ (2|n|² + 1)|l| ≤ 3(1 + δ)³`: `E = 20u` (first order, `(1+δ)³` folded into the
/// second-order factor with `δ ≤ 4u`). The clamped cosines are within `2E` of each other; the
/// lobes within `pow_spread(α, ĉ₁, ĉ₂, 2E)` before `pow`'s own rounding (within 1 ulp,
/// `≤ 2u·lobe`, on each side); the common factor `P = fl(Rs·Ls)` then multiplies both, and the
/// last product rounds each side by `u`: `P·(spread + 4u·max) + 2u·P·max`.
fn reciprocity_tolerance<T: Float>(alpha: f64, c1: T, c2: T, lobe_max: f64, p: f64) -> Tolerance {
    let u = u::<T>();
    let dc = second_order::<T>(2.0 * 20.0 * u);
    let (c1, c2) = (c1.clamp01().to_f64(), c2.clamp01().to_f64());
    let spread = pow_spread(alpha, c1, c2, dc);
    Tolerance::abs(second_order::<T>(p * (spread + 6.0 * u * lobe_max)) + eta::<T>())
}

/// Unit `(n, l, v)` triples of every kind: named configurations (random, both above, grazing,
/// mirror, `l = −v`, the edge list).
fn unit_triple<T: Float>() -> impl Strategy<Value = (Vec3<T>, Vec3<T>, Vec3<T>)> {
    s::config::<T>().prop_map(|c| (c.n, c.l, c.v))
}

/// Triples of every kind, unit or not: unit configurations, grazing light with a random viewer,
/// and independent vectors of any size or kind (extreme magnitudes, subnormal, `MAX`, ∞, NaN).
fn any_triple<T: Float>() -> impl Strategy<Value = (Vec3<T>, Vec3<T>, Vec3<T>)> {
    prop_oneof![
        2 => unit_triple::<T>(),
        1 => (s::grazing::<T>(), s::unit_vector::<T>()).prop_map(|((n, l), v)| (n, l, v)),
        2 => (s::any_vector::<T>(), s::any_vector::<T>(), s::any_vector::<T>()),
    ]
}

macro_rules! properties {
    ($module:ident, $t:ty) => {
        mod $module {
            use super::*;
            type T = $t;

            proptest! {
                #![proptest_config(config())]

                /// Energy is never negative, and each term is at most `R·L`: every term and
                /// both full models, unit and non-unit inputs, grazing angles, any `α`, any
                /// valid intensity up to `MAX`.
                #[test]
                fn energy_is_never_negative_and_bounded(
                    m in s::material::<T>(),
                    light in s::extreme_light::<T>(),
                    alpha in s::any_exponent::<T>(),
                    nlv in any_triple::<T>(),
                ) {
                    energy_and_bounds(&m, &light, alpha, nlv)?;
                }

                /// As above with ordinary intensities and exponents in `[0, 1e6]` only, so that
                /// a failure of the extreme cases cannot hide one of the common ones.
                #[test]
                fn energy_is_never_negative_ordinary(
                    m in s::material::<T>(),
                    light in s::light::<T>(),
                    nlv in any_triple::<T>(),
                ) {
                    energy_and_bounds(&m, &light, m.lobe, nlv)?;
                }

                /// Angle of incidence equals angle of reflection, `|r| = |l|`, `r` in the
                /// plane of `n` and `l`, and reflecting twice gives `l` back; the GLSL form
                /// agrees exactly.
                #[test]
                fn reflection_law_holds(
                    n in s::unit_vector::<T>(),
                    l in s::unit_vector::<T>(),
                    scale in prop_oneof![Just(1.0f64), -3.0f64..3.0],
                ) {
                    let l = if scale == 1.0 { l } else {
                        l * <T as Float>::from_f64(Float::powf(10.0, scale))
                    };
                    let length = len(l);
                    let r = reflect(l, n);
                    holds(reflection_law(n, l, r, reflection_law_tolerance::<T>(length)))?;
                    holds(same_vec3(
                        "reflecting twice gives l back",
                        reflect(r, n),
                        l,
                        involution_tolerance::<T>(length),
                    ))?;
                    // Negation is exact, so the incident form is the same arithmetic.
                    prop_assert_eq!(reflect_incident(-l, n), r);
                }

                /// `h` bisects `l` and `v` and is unit length.
                #[test]
                fn halfway_bisects_and_is_unit(
                    l in s::unit_vector::<T>(),
                    v in s::unit_vector::<T>(),
                ) {
                    let h = halfway(l, v);
                    holds(halfway_bisects(l, v, h, halfway_tolerance(l, v)))?;
                }

                /// `h` does not depend on `n`: one `h` (prepared once per light) serves every
                /// normal, giving exactly what the per-call models and terms give.
                #[test]
                fn halfway_serves_every_normal(
                    m in s::material::<T>(),
                    light in s::light::<T>(),
                    l in s::unit_vector::<T>(),
                    v in s::unit_vector::<T>(),
                    normals in proptest::collection::vec(s::unit_vector::<T>(), 1..8),
                ) {
                    type M = Shader<Clamped, BlinnPhong>;
                    let inc = M::prepare(l, v);
                    prop_assert_eq!(inc.h(), halfway(l, v));
                    for n in normals {
                        holds(same_rgb(
                            "one h serves every normal (full model)",
                            M::shade(&m, &light, &inc, n),
                            blinn_phong(&m, &light, n, l, v),
                            Tolerance::EXACT,
                        ))?;
                        holds(same_rgb(
                            "one h serves every normal (specular term)",
                            blinn_phong_specular(m.specular, light.specular, m.lobe, n, inc.h()),
                            blinn_phong_specular(m.specular, light.specular, m.lobe, n, halfway(l, v)),
                            Tolerance::EXACT,
                        ))?;
                    }
                }

                /// Changing one channel of any colour input (`Ra`, `Rd`, `Rs`, `La`, `Ld`,
                /// `Ls`) changes only that channel of every term and full model.
                #[test]
                fn channels_are_independent(
                    m in s::material::<T>(),
                    light in s::extreme_light::<T>(),
                    nlv in any_triple::<T>(),
                    input in 0usize..6,
                    k in s::channel(),
                    reflectance in s::reflectance_channel::<T>(),
                    intensity in s::extreme_intensity_channel::<T>(),
                ) {
                    let (n, l, v) = nlv;
                    let (mut m2, mut light2) = (m, light);
                    let refl = |r: Reflectance<T>| Reflectance::new(with_channel(r.rgb(), k, reflectance)).unwrap();
                    let inten = |i: Intensity<T>| Intensity::new(with_channel(i.rgb(), k, intensity)).unwrap();
                    match input {
                        0 => m2.ambient = refl(m.ambient),
                        1 => m2.diffuse = refl(m.diffuse),
                        2 => m2.specular = refl(m.specular),
                        3 => light2.ambient = inten(light.ambient),
                        4 => light2.diffuse = inten(light.diffuse),
                        _ => light2.specular = inten(light.specular),
                    }
                    let before = all_colour_outputs(&m, &light, n, l, v);
                    let after = all_colour_outputs(&m2, &light2, n, l, v);
                    for ((name, b), (_, a)) in before.into_iter().zip(after) {
                        holds(channels_independent(b, a, k))
                            .map_err(|e| TestCaseError::fail(format!("{name}: {e}")))?;
                    }
                }

                /// Two-sided equals clamped where `n·l ≥ 0`, and is unchanged by `n → −n`:
                /// exactly, for any inputs (`(−n)·l = −(n·l)` bit for bit, since rounding to
                /// nearest is symmetric).
                #[test]
                fn two_sided_matches_clamped_and_ignores_orientation(
                    m in s::material::<T>(),
                    light in s::extreme_light::<T>(),
                    nlv in any_triple::<T>(),
                ) {
                    let (n, l, v) = nlv;
                    let (rd, ld) = (m.diffuse, light.diffuse);
                    let one = |x: T| Rgb::splat(x);
                    if n.dot(l) >= 0.0 {
                        holds(same_rgb("two-sided equals clamped where n·l ≥ 0 (cosine)",
                            one(lambert_two_sided(n, l)), one(lambert(n, l)), Tolerance::EXACT))?;
                        holds(same_rgb("two-sided equals clamped where n·l ≥ 0 (diffuse)",
                            diffuse_two_sided(rd, ld, n, l), diffuse(rd, ld, n, l), Tolerance::EXACT))?;
                    }
                    holds(same_rgb("two-sided is unchanged by n → −n (cosine)",
                        one(lambert_two_sided(-n, l)), one(lambert_two_sided(n, l)), Tolerance::EXACT))?;
                    holds(same_rgb("two-sided is unchanged by n → −n (diffuse)",
                        diffuse_two_sided(rd, ld, -n, l), diffuse_two_sided(rd, ld, n, l), Tolerance::EXACT))?;
                    type M = Shader<TwoSided, NoSpecular>;
                    let inc = M::prepare(l, v);
                    holds(same_rgb("two-sided is unchanged by n → −n (ambient + diffuse model)",
                        M::shade(&m, &light, &inc, -n), M::shade(&m, &light, &inc, n), Tolerance::EXACT))?;
                }

                /// Helmholtz reciprocity: swapping `l` and `v` leaves Phong and Blinn-Phong
                /// specular unchanged (Blinn-Phong exactly, since `l + v = v + l` in floating
                /// point; Phong within [`reciprocity_tolerance`]).
                #[test]
                fn helmholtz_reciprocity(
                    m in s::material::<T>(),
                    light in s::light::<T>(),
                    alpha in s::exponent::<T>(),
                    nlv in unit_triple::<T>(),
                ) {
                    let (n, l, v) = nlv;
                    let (rs, ls) = (m.specular, light.specular);
                    let a = phong_specular(rs, ls, alpha, n, l, v);
                    let b = phong_specular(rs, ls, alpha, n, v, l);
                    let lobe_max = phong_lobe(n, l, v, alpha).max(phong_lobe(n, v, l, alpha)).to_f64();
                    let (c1, c2) = (v.dot(reflect(l, n)), l.dot(reflect(v, n)));
                    let p = rs.rgb() * ls.rgb();
                    for (k, (x, y)) in a.to_array().into_iter().zip(b.to_array()).enumerate() {
                        let tol = reciprocity_tolerance::<T>(alpha.get().to_f64(), c1, c2, lobe_max, p.to_array()[k].to_f64());
                        holds(same_rgb("Helmholtz reciprocity (Phong)", one_channel(x), one_channel(y), tol))?;
                    }
                    holds(same_rgb(
                        "Helmholtz reciprocity (Blinn-Phong)",
                        blinn_phong_specular(rs, ls, alpha, n, halfway(l, v)),
                        blinn_phong_specular(rs, ls, alpha, n, halfway(v, l)),
                        Tolerance::EXACT,
                    ))?;
                }

                /// Specular does not increase with `α`. Exactly, `c^α₂ ≤ c^α₁` for `c ∈ [0, 1]`,
                /// `α₁ ≤ α₂`; `pow` is within 1 ulp of exact on each side, so the lobes may be
                /// out of order by at most 2 ulps. Multiplying both by `P = fl(Rs·Ls)` and
                /// rounding: `fl(P·b) − fl(P·a) ≤ P·(b − a) + u·P·(a + b)` with
                /// `b − a ≤ 2 ulp(a) ≤ 4u·a`: within `6u` relative (`γ₇` with the rounding of
                /// the expected value itself).
                #[test]
                fn specular_non_increasing_in_exponent(
                    m in s::material::<T>(),
                    light in s::light::<T>(),
                    (a1, a2) in s::exponent_pair::<T>(),
                    nlv in unit_triple::<T>(),
                ) {
                    let (n, l, v) = nlv;
                    let h = halfway(l, v);
                    let (rs, ls) = (m.specular, light.specular);
                    let lobe = Tolerance::ulps(2);
                    holds(non_increasing_in_exponent(phong_lobe(n, l, v, a1), phong_lobe(n, l, v, a2), lobe))?;
                    holds(non_increasing_in_exponent(blinn_phong_lobe(n, h, a1), blinn_phong_lobe(n, h, a2), lobe))?;
                    let term = Tolerance::ulps(2).or_rel(gamma::<T>(7.0));
                    let pairs = [
                        (phong_specular(rs, ls, a1, n, l, v), phong_specular(rs, ls, a2, n, l, v)),
                        (blinn_phong_specular(rs, ls, a1, n, h), blinn_phong_specular(rs, ls, a2, n, h)),
                    ];
                    for (small, large) in pairs {
                        for (x, y) in small.to_array().into_iter().zip(large.to_array()) {
                            holds(non_increasing_in_exponent(x, y, term))?;
                        }
                    }
                }
            }

            fn one_channel(x: T) -> Rgb<T> {
                Rgb::splat(x)
            }
        }
    };
}

properties!(f32_properties, f32);
properties!(f64_properties, f64);
