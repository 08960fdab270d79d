//! The stated error bounds of `Vec3::lerp` and `Spot::cone`, against `f64` evaluations of the
//! same formulas on the same (exactly widened) `f32` inputs, on seeded random inputs.

use phong::{Float, Light, PointLight, Spot, Vec3};
use phong_support::Rng;

/// `Vec3::lerp`: each component within 1.5 ulps of `|self| + |o − self|·|t|` (three roundings);
/// an ulp of `x` is at most `2⁻²³·x`. The `f64` reference `a + (b − a)·t` is within `2⁻⁵²` of
/// its magnitude, far below that.
#[test]
fn lerp_within_its_bound() {
    let mut rng = Rng::new(11);
    let mut worst = 0.0f64;
    for _ in 0..200_000 {
        let scale = Float::powf(2.0f64, rng.range(-20.0, 20.0));
        let a = Vec3::new(
            (rng.range(-1.0, 1.0) * scale) as f32,
            (rng.range(-1.0, 1.0) * scale) as f32,
            (rng.range(-1.0, 1.0) * scale) as f32,
        );
        let b = Vec3::new(
            (rng.range(-1.0, 1.0) * scale) as f32,
            (rng.range(-1.0, 1.0) * scale) as f32,
            (rng.range(-1.0, 1.0) * scale) as f32,
        );
        let t = rng.range(-1.0, 2.0) as f32;
        let got = a.lerp(b, t);
        for (g, (p, q)) in got
            .to_array()
            .into_iter()
            .zip(a.to_array().into_iter().zip(b.to_array()))
        {
            let (p, q, t) = (f64::from(p), f64::from(q), f64::from(t));
            let want = p + (q - p) * t;
            let magnitude = p.abs() + (q - p).abs() * t.abs();
            let err = (f64::from(g) - want).abs();
            let bound = 1.5 * magnitude / 8_388_608.0;
            assert!(err <= bound, "lerp({p:e}, {q:e}, {t}): {g:e} vs {want:e}");
            if magnitude > 0.0 {
                worst = worst.max(err / (magnitude / 8_388_608.0));
            }
        }
    }
    println!("lerp: worst {worst:.3} ulps of |self| + |o − self|·|t| (bound 1.5)");
    assert!(worst > 0.1, "the check is blind: {worst}");
}

/// `Spot::cone`: within `10ε` absolute of the smoothstep applied to the computed cosine
/// `c = −l·axis` (and to the `libm` cosines of the cone's angles), evaluated in `f64`.
#[test]
fn spot_cone_within_its_bound() {
    let mut rng = Rng::new(12);
    let eps = f64::from(f32::EPSILON);
    let mut worst = 0.0f64;
    let light = Light::<f32>::white(1.0).unwrap();
    for _ in 0..2_000 {
        let axis = rng.unit_vector::<f32>();
        let inner = rng.range(0.0, 1.5) as f32;
        let outer = (f64::from(inner) + rng.range(0.0, 1.5)).min(3.0) as f32;
        let spot = Spot::new(
            PointLight::new(light, [0.0; 3]).unwrap(),
            axis,
            inner,
            outer,
        )
        .unwrap();
        let a = spot.axis();
        let (ci, co) = (f64::from(Float::cos(inner)), f64::from(Float::cos(outer)));
        for _ in 0..100 {
            let l = rng.unit_vector::<f32>();
            let c = f64::from(-l.dot(a));
            let width = ci - co;
            let t = if width > 0.0 {
                ((c - co) / width).clamp(0.0, 1.0)
            } else if c >= ci {
                1.0
            } else {
                0.0
            };
            let want = t * t * (3.0 - 2.0 * t);
            let got = f64::from(spot.cone(l));
            let err = (got - want).abs();
            assert!(err <= 10.0 * eps, "cone at c = {c}: {got} vs {want}");
            worst = worst.max(err / eps);
        }
    }
    println!("Spot::cone: worst {worst:.2} ε absolute (bound 10)");
}
