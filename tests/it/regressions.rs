//! Regression tests for bugs found by the edge-case table and the fuzz targets. Each test names
//! the input that failed and the invariant it broke.

use phong::invariants::energy_is_valid;
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Light, Material, NoDiffuse, Phong, PointLight, Shader,
    TwoSided, Vec3,
};

/// Found by the edge-case table (intensity class `MAX`): valid lights of intensity `f32::MAX`
/// made `Ia + Id + Is` overflow to `+∞`, breaking "energy is finite". The sum now saturates at
/// `T::MAX`, which is also at most the (infinite) `R·L` bound.
#[test]
fn full_model_sum_of_max_intensities_is_finite() {
    let m = Material::<f32>::new([1.0; 3], [1.0; 3], [1.0; 3], 1.0).unwrap();
    let light = Light::new([f32::MAX; 3], [f32::MAX; 3], [f32::MAX; 3]).unwrap();
    let n = Vec3::Z;
    for i in [
        phong::phong(&m, &light, n, n, n),
        phong::blinn_phong(&m, &light, n, n, n),
        Shader::<TwoSided, Phong>::shade(&m, &light, &Shader::<TwoSided, Phong>::prepare(n, n), n),
    ] {
        assert!(energy_is_valid(i).is_ok(), "{i:?}");
        assert_eq!(i.r, f32::MAX);
    }
    // Two lights whose sum overflows even though each light's sum does not.
    let half = Light::new([0.0; 3], [f32::MAX * 0.75; 3], [0.0; 3]).unwrap();
    let lights = [DirectionalLight::new(half, n).unwrap(); 2];
    let i = Shader::<Clamped, BlinnPhong>::shade_directional(&m, &lights, n, n);
    assert!(energy_is_valid(i).is_ok(), "{i:?}");
    let points = [PointLight::new(half, [0.0, 0.0, 1.0]).unwrap(); 2];
    let i = Shader::<Clamped, NoSpecular>::shade_point(&m, &points, n, Vec3::ZERO, n);
    assert!(energy_is_valid(i).is_ok(), "{i:?}");
    let _ = NoDiffuse;
}

use phong::NoSpecular;

/// Found by the edge-case table (vector class `±MAX`): a point light at `(MAX, 0, 0)` seen from
/// the finite point `(−MAX, 0, 0)` gave the zero vector for `l` (the difference overflows), so
/// the light was ignored although it has a well-defined direction `+x`.
#[test]
fn point_light_direction_survives_overflowing_difference() {
    let p = PointLight::new(Light::<f32>::default(), [f32::MAX, 0.0, 0.0]).unwrap();
    assert_eq!(p.l_at(Vec3::new(-f32::MAX, 0.0, 0.0)), Vec3::X);
    let p = PointLight::new(Light::<f64>::default(), [-f64::MAX, f64::MAX, 0.0]).unwrap();
    let l = p.l_at(Vec3::new(f64::MAX, -f64::MAX, 0.0));
    let want = core::f64::consts::FRAC_1_SQRT_2;
    assert!((l.x + want).abs() <= 2.0 * f64::EPSILON && (l.y - want).abs() <= 2.0 * f64::EPSILON);
    // Still no direction at the light itself or from a non-finite point.
    assert_eq!(p.l_at(p.position()), Vec3::ZERO);
    assert_eq!(p.l_at(Vec3::new(f64::NAN, 0.0, 0.0)), Vec3::ZERO);
}

/// Found by the `directions` fuzz target (crash-18eda332…): not a library bug but a check that
/// was too strict. `length` of `(4.5918e-41, 4.5918e-41, 4.5918e-41)` rounds to a subnormal,
/// where the documented "within 2 ulps" is 2 of the smallest subnormal, not `2ε` relative. The
/// shared checks now allow that; this pins the library's side: 2 ulps of the f64 reference.
#[test]
fn subnormal_length_is_within_two_ulps() {
    let x = 4.5918e-41f32;
    let u = Vec3::splat(x);
    let want = (3.0 * f64::from(x) * f64::from(x)).sqrt() as f32;
    assert!(phong::tolerance::ulps_between(u.length(), want) <= 2);
}

/// Found by the `models` fuzz target (crash-b9018fce…): again the check, not the library. With
/// every reflectance and intensity `1.283e-22` (products ~1.6e-44, subnormal in f32) the sum
/// `Ia + Id + Is` legitimately rounds a few subnormals above the exact `R·L` bound;
/// `invariants::bounded_by_f64` now allows four of them. The library's result must still be
/// valid and within that allowance.
#[test]
fn subnormal_products_stay_within_the_bound() {
    let r = f32::from_bits(0x1b1b_1b1b);
    let m = Material::new([r; 3], [r; 3], [r; 3], r).unwrap();
    let light = Light::new([r; 3], [r; 3], [r; 3]).unwrap();
    let n = Vec3::Z;
    let i = phong::phong(&m, &light, n, n, n);
    energy_is_valid(i).unwrap();
    phong::invariants::bounded_by_f64(
        i,
        phong::invariants::model_bound(&m, &light),
        4.0 * f32::EPSILON as f64,
    )
    .unwrap();
    let exact = 3.0 * f64::from(r) * f64::from(r);
    let tiny = f64::from(f32::from_bits(1));
    assert!(
        (f64::from(i.r) - exact).abs() <= 4.0 * tiny,
        "{} vs {exact}",
        i.r
    );
}

/// Found by the `tiers` fuzz target: Schlick's rational `c/(α(1 − c) + c)` is monotone in `c`
/// only up to rounding. With a subnormal exponent `α = 8.8e-44` and two cosines near the smallest
/// normal, the true difference of the results (about `α·Δc/c² ≈ 1.6e-8`) is below half an ulp of
/// the results (`≈ 1 − 3.7e-6`), so the larger cosine rounded one ulp lower. The tier's docs
/// say monotone up to `4ε` relative (two-ulp reversals exist elsewhere, `tests/it/claims.rs`), and
/// the fuzz target checks Schlick with that tolerance; this pins that this reversal is one ulp.
#[test]
fn schlick_is_monotone_in_c_up_to_one_ulp() {
    use phong::tolerance::ulps_between;
    use phong::{Exponent, Pow, SchlickPow};
    let alpha = Exponent::new(8.8e-44f32).unwrap();
    let (lo, hi) = (2.341_805_2e-38f32, 2.350_988_7e-38f32);
    let (at_lo, at_hi) = (SchlickPow::pow(lo, alpha), SchlickPow::pow(hi, alpha));
    // Both within Schlick's bound of the true c^α ≈ 1 (α·|ln c| ≈ 8e-42).
    assert!(
        (1.0 - at_lo) < 4e-6 && (1.0 - at_hi) < 4e-6,
        "{at_lo} {at_hi}"
    );
    assert!(
        at_hi >= at_lo || ulps_between(at_hi, at_lo) <= 1,
        "{at_lo} > {at_hi}"
    );
}
