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
/// say monotone up to `4ε` relative (two-ulp reversals exist elsewhere, `tests/claims.rs`), and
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

/// The real direction of `d` (exact `f64` differences of `f32` points) and the relative error
/// of `got`'s components against it, in `u = 2⁻²⁴`.
fn direction_err_u(got: Vec3<f32>, d: [f64; 3]) -> f64 {
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    got.to_array()
        .into_iter()
        .zip(d)
        .map(|(c, e)| (f64::from(c) - e / len).abs() / (e / len).abs() * 16_777_216.0)
        .fold(0.0, f64::max)
}

/// Found by an independent reference check: `PointLight::l_at` documented each component
/// within `3u` of the exact direction, but the `f32` subtraction `position − p` is a rounding
/// that budget left out: here z is 3.77u from the direction between the given points. The doc
/// now states `3.5u` against the direction of the rounded offset (here 1.95u) and `5.5u`
/// against the direction between the points.
#[test]
fn point_light_direction_bound_counts_the_subtraction() {
    let f = f32::from_bits;
    let q = Vec3::new(f(0xc0cf_ee8a), f(0x4004_26f7), f(0x3fb9_a319));
    let p = Vec3::new(f(0x411e_077e), f(0x4094_8811), f(0x3e9f_ab52));
    let light = PointLight::new(Light::<f32>::white(1.0).unwrap(), q).unwrap();
    let l = light.l_at(p);
    let real = [0, 1, 2].map(|i| f64::from(q.to_array()[i]) - f64::from(p.to_array()[i]));
    let off = (q - p).to_array().map(f64::from);
    let (e_real, e_off) = (direction_err_u(l, real), direction_err_u(l, off));
    assert!(
        e_real > 3.0 && e_real <= 5.5,
        "{e_real} u against the points"
    );
    assert!(e_off <= 3.5, "{e_off} u against the rounded offset");
}

/// Found by an independent reference check: `Vec3::lerp` documented 1.5 ulps, also for `t`
/// outside `[0, 1]`, where the rounding of `o − self` is multiplied by `|t|`: here 1.805 ulps of
/// `M = |self| + |o − self|·|t|` from the real `−7.549595740039935`. The doc now says 2 ulps of
/// `M` for every `t`.
#[test]
fn lerp_bound_outside_the_unit_interval() {
    let f = f32::from_bits;
    let (s, o, t) = (f(0x3d51_9ac1), f(0x4085_a7ee), f(0xbfeb_d23b));
    let got = f64::from(Vec3::splat(s).lerp(Vec3::splat(o), t).x);
    let (s, o, t) = (f64::from(s), f64::from(o), f64::from(t));
    let want = s + (o - s) * t;
    let m = s.abs() + (o - s).abs() * t.abs();
    let ulp = f64::from(f32::EPSILON) * 2f64.powi(m.log2().floor() as i32);
    let err = (got - want).abs() / ulp;
    assert!(err > 1.5 && err <= 2.0, "{err} ulps of M");
}

/// Found by an independent reference check: `Vec3::distance` said `length` is within 2 ulps,
/// but gave 0x3e7220e2 here, 3 floats from the correctly rounded 0x3e7220df (the subtraction's
/// roundings and the old scaled length's together). The length is now glam's root of the sum
/// of squares where that is ordinary (1 float off here), and its one documented bound, `2.5u`
/// of `|fl(a − b)|`, `3.5u` of the real distance, is checked by `tests/geometry.rs`.
#[test]
fn distance_within_its_bound() {
    let f = f32::from_bits;
    let a = Vec3::new(f(0x3919_327f), f(0x3e67_ed68), f(0xbb89_eadb));
    let b = Vec3::new(f(0xbaa1_89d3), f(0xbc20_9389), f(0x3b90_8159));
    let d = a.distance(b);
    let real = [0, 1, 2].map(|i| f64::from(a.to_array()[i]) - f64::from(b.to_array()[i]));
    let len = (real[0] * real[0] + real[1] * real[1] + real[2] * real[2]).sqrt();
    let cr = len as f32;
    assert_eq!(cr.to_bits(), 0x3e72_20df);
    assert!(d.to_bits().abs_diff(cr.to_bits()) <= 2, "{:x}", d.to_bits());
    assert!(
        (f64::from(d) - len).abs() <= 3.5 * len / 16_777_216.0,
        "{d}"
    );
}

/// Found by an independent reference check: at the eye (`v = 0`) the G-buffer docs said
/// Blinn-Phong's halfway vector "is `l`"; it is `l` renormalised, one float off in about a
/// third of unit `l`. The docs now say so; the bound is `halfway`'s.
#[test]
fn halfway_at_the_eye_is_l_renormalised() {
    let mut moved = 0;
    for k in 0..1000 {
        let k = f64::from(k);
        let w = [(1.7 * k).sin(), (2.3 * k).cos(), (0.37 * k).sin() + 1.5];
        let n = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let l = Vec3::new((w[0] / n) as f32, (w[1] / n) as f32, (w[2] / n) as f32);
        let h = phong::halfway(l, Vec3::ZERO);
        moved += usize::from(h != l);
        let e = direction_err_u(h, l.to_array().map(f64::from));
        assert!(e <= 3.5, "{l:?}: {e} u");
    }
    assert!(moved > 100, "{moved}");
}
