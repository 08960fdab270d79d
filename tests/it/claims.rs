//! Documented claims that an independent adversarial campaign found false, each with the input
//! that broke it. Every claim is now either kept by the code or restated to what holds; each
//! test checks the claim as the docs now state it, against a reference that does not share the
//! crate's roundings (`f64` for `f32`, double-double for `f64`), never against the crate's own
//! output. The crafted fuzz inputs (`fuzz/src/codec.rs`, `regressions`) run through the fuzz
//! targets' own checks at the end.

use phong::albedo::{Frame, GaussLegendre, directional_albedo};
use phong::normalized::{blinn_phong_normalization, blinn_phong_normalization_approx, phong_brdf};
use phong::precision::{Fast, NearMirror, SchlickPow, SphericalGaussian};
use phong::tolerance::{Mismatch, Tolerance, check, ulps_between};
use phong::{
    BlinnPhong, Clamped, Exact, Exponent, Float, Light, Material, Phong, Pow, Reflectance, Shader,
    Vec3, ambient, phong_lobe, reflect, reflect_incident,
};

use phong_support::checks as fuzz;
use phong_support::dd::length_dd;

fn ex<T: Float>(a: T) -> Exponent<T> {
    Exponent::new(a).unwrap()
}

/// `at_larger` may fall below `at_smaller` by at most `ulps` (a monotonicity claim "up to").
fn reversal_within<T: Float>(at_smaller: T, at_larger: T, tol: Tolerance) -> bool {
    at_larger >= at_smaller || tol.accepts(at_larger, at_smaller)
}

/// Claim 1, restated: the exact tier is libm's `pow`, within 1 ulp of the correctly rounded
/// result, so it is monotone only up to one ulp: `powf` steps down by one ulp as `c` steps up.
#[test]
fn exact_tier_is_monotone_up_to_one_ulp() {
    let a = ex(f32::from_bits(0x3cc8_21d7));
    let (c, c_up) = (f32::from_bits(0x0da2_4260), f32::from_bits(0x0da2_4261));
    let (y, y_up) = (Exact::pow(c, a), Exact::pow(c_up, a));
    for (x, r) in [(c, y), (c_up, y_up)] {
        let want = libm::pow(f64::from(x), f64::from(a.get())) as f32;
        assert!(ulps_between(r, want) <= 1, "{x:e}: {r:e} vs {want:e}");
    }
    assert!(
        reversal_within(y, y_up, Tolerance::ulps(1)),
        "{y:e} > {y_up:e}"
    );
    let a = ex(f64::from_bits(0x3f79_c4d0_75d0_0c98));
    let (c, c_up) = (
        f64::from_bits(0x000f_2e27_2c2b_5cfb),
        f64::from_bits(0x000f_2e27_2c2b_5cfc),
    );
    assert!(reversal_within(
        Exact::pow(c, a),
        Exact::pow(c_up, a),
        Tolerance::ulps(1)
    ));
}

/// Claim 2, restated: next to `c = 1` the fast kernels are monotone only up to rounding
/// between adjacent exponents (one ulp apart): within twice `Fast::MAX_REL_ERROR_F32`.
#[test]
fn fast_kernels_next_to_one_reverse_within_their_bound() {
    let tol = Tolerance::ulps(1).or_rel(2.0 * Fast::MAX_REL_ERROR_F32);
    let c = f32::from_bits(0x3f7f_deff);
    let (a, a_up) = (
        ex(f32::from_bits(0x43fc_c000)),
        ex(f32::from_bits(0x43fc_c001)),
    );
    let (y, y_up) = (Fast::pow(c, a), Fast::pow(c, a_up));
    assert!(reversal_within(y_up, y, tol), "{y:e} < {y_up:e}");
    for (e, r) in [(a, y), (a_up, y_up)] {
        let want = libm::pow(f64::from(c), f64::from(e.get()));
        assert!((f64::from(r) - want).abs() <= Fast::MAX_REL_ERROR_F32 * want);
    }
    let c = f32::from_bits(0x3f7f_d208);
    let (a, a_up) = (
        ex(f32::from_bits(0x43ad_c000)),
        ex(f32::from_bits(0x43ad_c001)),
    );
    let (y, y_up) = (
        SphericalGaussian::pow(c, a),
        SphericalGaussian::pow(c, a_up),
    );
    assert!(reversal_within(y_up, y, tol), "{y:e} < {y_up:e}");
    // The near-mirror form of the fast kernel, at the same point.
    let x = 1.0 - f32::from_bits(0x3f7f_deff);
    let (a, a_up) = (
        ex(f32::from_bits(0x43fc_c000)),
        ex(f32::from_bits(0x43fc_c001)),
    );
    let (y, y_up) = (
        NearMirror::<Fast>::pow_one_minus(x, a),
        NearMirror::<Fast>::pow_one_minus(x, a_up),
    );
    assert!(reversal_within(y_up, y, tol), "{y:e} < {y_up:e}");
}

/// Claim 3, restated: Schlick's rational is monotone up to `4ε` relative (its four roundings),
/// not one ulp: these steps of `c` reverse by two ulps.
#[test]
fn schlick_is_monotone_up_to_four_epsilon() {
    let c = f32::from_bits(0x3d93_d393);
    let a = ex(f32::from_bits(0x3c26_4a2c));
    let (y, y_up) = (SchlickPow::pow(c, a), SchlickPow::pow(c.next_up_(), a));
    assert!(reversal_within(
        y,
        y_up,
        Tolerance::rel(4.0 * f64::from(f32::EPSILON))
    ));
    // Both within the method: the rational itself, in f64.
    for (x, r) in [(c, y), (c.next_up_(), y_up)] {
        let (x, a) = (f64::from(x), f64::from(a.get()));
        let want = x / (a * (1.0 - x) + x);
        assert!((f64::from(r) - want).abs() <= 4.0 * f64::from(f32::EPSILON) * want);
    }
    let a = ex(f64::from_bits(0x3fa6_8787_069b_c2c6));
    let c = 0.25f64;
    let (y, y_up) = (
        SchlickPow::pow(c, a),
        SchlickPow::pow(f64::from_bits(c.to_bits() + 1), a),
    );
    assert!(reversal_within(y, y_up, Tolerance::rel(4.0 * f64::EPSILON)));
}

trait NextUp {
    fn next_up_(self) -> Self;
}
impl NextUp for f32 {
    fn next_up_(self) -> Self {
        f32::from_bits(self.to_bits() + 1)
    }
}

/// Claim 4, restated with one measure: `Vec3::length` is within `2.5u` relative of the real
/// length (`u = ε/2`: the root of glam's sum of squares); these inputs were 2.65 and 2.62 ulps
/// from the real value with the old scaled length, and are within the bound now.
#[test]
fn length_within_its_one_bound() {
    let v = Vec3::new(
        f32::from_bits(0x87b9_1bc9),
        f32::from_bits(0x08f0_4fb5),
        f32::from_bits(0x0816_43c7),
    );
    let real = (f64::from(v.x).powi(2) + f64::from(v.y).powi(2) + f64::from(v.z).powi(2)).sqrt();
    let len = v.length();
    let u = f64::from(f32::EPSILON) / 2.0;
    assert!(
        (f64::from(len) - real).abs() <= 2.5 * u * real,
        "{len} {real}"
    );

    let v = Vec3::new(
        f64::from_bits(0x7bba_7de6_cdb4_9980),
        f64::from_bits(0xfb80_ff0b_8027_f487),
        f64::from_bits(0x7bb1_d2c5_1630_c1cf),
    );
    let (s, corr, scale) = length_dd(v);
    let got = v.length() * scale; // exact: a power of two
    let err = ((got - s) - corr).abs() / s;
    assert!(err <= 2.5 * f64::EPSILON / 2.0, "{err}");
}

/// Claim 5, restated: `l = v = n` gives 1 for every `α` only where the computed cosine is
/// exactly 1 (axis-aligned `n`); for other unit `n` it is within `24ε` of 1, so the lobe is at
/// least `(1 − 24ε)^α`: 1 to within `24αε`, and possibly 0 at `α = MAX`.
#[test]
fn l_v_n_gives_at_least_one_minus_24_eps_to_the_alpha() {
    let n = Vec3::new(
        f32::from_bits(0xbd98_efdd),
        f32::from_bits(0x3efa_9f4b),
        f32::from_bits(0x3f5e_69cb),
    )
    .try_normalize()
    .unwrap();
    let e = f64::from(f32::EPSILON);
    for a in [1.0f32, 100.0, 1e4, 1e6, 1e30, f32::MAX] {
        let floor = (1.0 - 24.0 * e).powf(f64::from(a));
        let h = phong::halfway(n, n);
        for y in [
            phong_lobe(n, n, n, ex(a)),
            phong::blinn_phong_lobe(n, h, ex(a)),
        ] {
            assert!(f64::from(y) >= floor * (1.0 - e), "α = {a}: {y} < {floor}");
        }
    }
    // Axis-aligned: exactly 1.
    let z = Vec3::<f32>::Z;
    assert_eq!(phong_lobe(z, z, z, ex(f32::MAX)), 1.0);
}

/// Claim 6, restated: `α = MAX` gives the mirror limit (0 or 1) for `P::pow` of a cosine and
/// for the lobes that take a rounded cosine; the near-mirror lobes give `(1 − x)^α` of their
/// `x` (in `f32` computed in `f64`, within about `10⁻¹⁶` absolute of the exact `1 − cos`): a
/// value in `[0, 1]`, never NaN, which at `α = MAX` is no longer the exact lobe.
#[test]
fn near_mirror_at_max_follows_one_minus_x() {
    let (n, l, v) = (
        Vec3::<f32>::Z,
        Vec3::new(0.0f32, 1e-19, 1.0),
        Vec3::<f32>::Z,
    );
    let a = ex(f32::MAX);
    assert_eq!(Phong::<Exact>::lobe(n, l, v, a), 1.0, "rounded cosine is 1");
    for y in [
        Phong::<NearMirror<Exact>>::lobe(n, l, v, a),
        Phong::<NearMirror<Fast>>::lobe(n, l, v, a),
        Phong::<NearMirror<phong::Faithful>>::lobe(n, l, v, a),
        BlinnPhong::<NearMirror<Exact>>::lobe(n, phong::halfway(l, v), a),
    ] {
        assert!((0.0..=1.0).contains(&y), "{y}");
    }
    // Where α·10⁻¹⁶ is small the lobe is the exact one: α = 10⁶, x = 5e-7.
    let l = Vec3::new(0.0f32, 1e-3, 1.0);
    let y = f64::from(l.y);
    let x = 1.0 - 1.0 / (1.0 + y * y).sqrt(); // 1 − cos of v = z and r = (0, −y, 1)/|l|
    let a6 = ex(1e6f32);
    let want = (1e6 * (-x).ln_1p()).exp();
    let got = Phong::<NearMirror<Exact>>::lobe(n, l, v, a6);
    assert!(
        (f64::from(got) - want).abs() <= 1e-5 * want,
        "{got} vs {want}"
    );
    // P::pow of every cosine below 1 at α = MAX is the mirror limit 0 (Schlick approaches it).
    for c in [1.0f32 - f32::EPSILON / 2.0, 0.5, 1e-30] {
        for y in [
            Exact::pow(c, a),
            Fast::pow(c, a),
            NearMirror::<Exact>::pow(c, a),
            NearMirror::<Fast>::pow(c, a),
            SphericalGaussian::pow(c, a),
        ] {
            assert_eq!(y, 0.0, "{c}");
        }
    }
}

/// Claim 7, kept: `reflect_incident(i, n)` is computed as `reflect(−i, n)`, so the two agree
/// bit for bit, also in the sign of a zero.
#[test]
fn reflect_incident_is_bit_equal_with_signed_zeros() {
    let (l, n) = (Vec3::new(0.0f32, 1.0, 0.0), Vec3::new(1e-30f32, -0.0, -1.0));
    let bits = |v: Vec3<f32>| v.to_array().map(f32::to_bits);
    assert_eq!(bits(reflect_incident(-l, n)), bits(reflect(l, n)));
    // Still GLSL's i − 2(n·i)n up to the sign of zeros.
    let i = -l;
    let glsl = i - n * (2.0 * n.dot(i));
    assert_eq!(reflect_incident(i, n), glsl);
}

/// Claim 8, restated: the approximate Blinn-Phong factor is never below the exact one in real
/// arithmetic, but the computed factors can cross by their rounding (at most 6 ulps by their
/// bounds) where the true ratio is within that of 1: tiny and huge `α`.
#[test]
fn approximate_factor_below_exact_only_within_rounding() {
    let a = ex(f32::from_bits(0x34ef_c118));
    let (approx, exact) = (
        blinn_phong_normalization_approx(a),
        blinn_phong_normalization(a),
    );
    assert!(approx >= exact || ulps_between(approx, exact) <= 6);
    // The true factors (f64, the unfactored formula) differ by less than that rounding.
    let af = f64::from(a.get());
    let true_exact =
        (af + 2.0) * (af + 4.0) / (8.0 * core::f64::consts::PI * (libm::exp2(-af / 2.0) + af));
    let true_approx = (af + 8.0) / (8.0 * core::f64::consts::PI);
    assert!(true_approx >= true_exact);
    assert!((true_approx / true_exact - 1.0) < 6.5 * f64::from(f32::EPSILON));
}

/// Claim 9, kept: `tolerance::check`'s sign rule compares signs, not the underflowing product.
#[test]
fn check_sign_rule_survives_underflow() {
    assert_eq!(
        check(-1e-200f64, 1e-200, Tolerance::rel(2.0)),
        Err(Mismatch::Sign)
    );
    assert_eq!(
        check(
            f32::from_bits(0x8000_0001),
            f32::from_bits(1),
            Tolerance::ulps(0).or_rel(2.0)
        ),
        Err(Mismatch::Sign)
    );
    // Zero is not of either sign; an absolute tolerance spanning the gap still accepts.
    assert!(check(-0.0f64, 1e-300, Tolerance::abs(1e-299)).is_ok());
    assert!(check(-1e-200f64, 1e-200, Tolerance::abs(1e-199)).is_ok());
}

/// Claim 10, kept: a `−0` reflectance is stored as `+0`, so no energy is ever `−0`.
#[test]
fn negative_zero_reflectance_gives_positive_zero_energy() {
    let r = Reflectance::new([-0.0f32; 3]).unwrap();
    assert!(r.rgb().to_array().iter().all(|c| c.is_sign_positive()));
    let m = Material::<f32>::new([-0.0; 3], [-0.0; 3], [-0.0; 3], 10.0).unwrap();
    let light = Light::white(1.0).unwrap();
    let n = Vec3::Z;
    let positive = |i: phong::Rgb<f32>| i.to_array().iter().all(|c| c.is_sign_positive());
    assert!(positive(ambient(m.ambient, light.ambient)));
    let i = Shader::<Clamped, BlinnPhong>::shade(
        &m,
        &light,
        &Shader::<Clamped, BlinnPhong>::prepare(n, n),
        n,
    );
    assert!(positive(i), "{i:?}");
}

/// Claim 11, restated: the quadrature is within 10⁻¹² of the semi-analytic integral for
/// `n = Z` (tests/it/furnace.rs); for a rotated `n`, whose `f64` components are not exactly unit,
/// the integrand's own rounding adds up to `64αε` relative (`α = 10⁴`: 1.4·10⁻¹⁰; 5.8·10⁻¹¹ measured).
#[test]
fn albedo_of_rotated_normal_within_restated_bound() {
    let gl = GaussLegendre::<48>::new();
    let a = 1e4;
    let e = Exponent::new(a).unwrap();
    let frame = Frame::Mirror { exponent: a };
    let z = Vec3::<f64>::Z;
    let base = directional_albedo(&gl, z, z, frame, |v| phong_brdf(z, z, v, e));
    // Generic unit normals (normal incidence, l = n).
    for n in [
        Vec3::new(0.48f64, -0.6, 0.64),
        Vec3::new(-0.2857142857142857, 0.42857142857142855, 0.8571428571428571),
        Vec3::new(0.1, 0.7, 0.5).try_normalize().unwrap(),
    ] {
        let rho = directional_albedo(&gl, n, n, frame, |v| phong_brdf(n, n, v, e));
        let rel = (rho - base).abs() / base;
        assert!(rel <= 1e-12 + 64.0 * a * f64::EPSILON, "{n:?}: {rel:e}");
    }
}

/// The crafted fuzz inputs pass every fuzz target's checks (which assert what the docs claim).
#[test]
fn crafted_fuzz_inputs_pass_the_targets() {
    let inputs = fuzz::codec::regressions();
    assert_eq!(inputs[0].len(), 145, "the f32 tiers input");
    for data in &inputs {
        fuzz::tiers(data);
        if fuzz::codec::is_f64(data) {
            let c = fuzz::codec::decode::<f64>(data);
            fuzz::directions(&c);
            fuzz::terms(&c);
            fuzz::models(&c);
        } else {
            let c = fuzz::codec::decode::<f32>(data);
            fuzz::directions(&c);
            fuzz::terms(&c);
            fuzz::models(&c);
        }
    }
}
