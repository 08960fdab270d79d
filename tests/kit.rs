//! The test kit (`phong::kit`) run against the crate's own shaders (they pass) and against
//! deliberately wrong ones (each is caught, by the invariant that names its mistake).
//!
//! Inputs here are deterministic (the crate's edge configurations and a grid of directions);
//! property-based runs with generated inputs come with the public strategies.
#![cfg(feature = "proptest")]

use phong::albedo::{Frame, GaussLegendre};
use phong::kit::{self, check_shader, Lobe};
use phong::normalized::{blinn_phong_brdf, phong_brdf};
use phong::tolerance::Tolerance;
use phong::{
    blinn_phong, blinn_phong_lobe, edge, halfway, phong, phong_lobe, reflect, reflect_incident,
    Exponent, Float, Light, Material, Rgb, Vec3,
};

/// Unit directions on a grid over the whole sphere (above, on and below the surface), in a
/// frame tilted away from the axes so that every dot product rounds, plus the crate's edge
/// configurations, as (n, l, v) triples.
fn configs<T: Float>() -> Vec<edge::Config<T>> {
    // A rotation by 0.7 rad about the unit axis (1, 2, 2)/3 (Rodrigues), applied in f64.
    let (k, a) = ([1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0], 0.7f64);
    let rot = |x: [f64; 3]| {
        let (c, s) = (a.cos(), a.sin());
        let kx = [
            k[1] * x[2] - k[2] * x[1],
            k[2] * x[0] - k[0] * x[2],
            k[0] * x[1] - k[1] * x[0],
        ];
        let kd = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
        let r: Vec<f64> = (0..3)
            .map(|i| x[i] * c + kx[i] * s + k[i] * kd * (1.0 - c))
            .collect();
        Vec3::new(T::from_f64(r[0]), T::from_f64(r[1]), T::from_f64(r[2]))
    };
    let mut dirs = Vec::new();
    for th in [
        0.0f64, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0, 90.0, 91.0, 120.0, 180.0,
    ] {
        for ph in [0.0f64, 45.0, 90.0, 180.0, 270.0] {
            let (t, p) = (th.to_radians(), ph.to_radians());
            dirs.push(rot([t.sin() * p.cos(), t.sin() * p.sin(), t.cos()]));
        }
    }
    let n = rot([0.0, 0.0, 1.0]);
    let mut out: Vec<_> = edge::configs::<T>().into_iter().collect();
    for &l in &dirs {
        for &v in &dirs {
            out.push(edge::Config {
                n,
                l,
                v,
                name: "tilted grid",
            });
        }
    }
    out
}

/// Reciprocity and bound tolerance for a lobe of exponent `alpha`: the two sides compute the
/// cosine `v·r` and `l·r'` with different roundings, each within 8ε of the true cosine, and
/// `d(c^α)/dc ≤ α`; plus 1 ulp of `pow` each side.
fn lobe_tol<T: Float>(alpha: f64) -> Tolerance {
    let eps = T::EPSILON.to_f64();
    Tolerance::abs(16.0 * alpha.max(1.0) * eps).or_rel(4.0 * eps)
}

fn material<T: Float>(alpha: f64) -> (Material<T>, Light<T>, Rgb<T>) {
    let m = Material::new(
        [T::ZERO; 3],
        [T::from_f64(0.6), T::from_f64(0.3), T::from_f64(0.1)],
        [T::from_f64(0.4); 3],
        T::from_f64(alpha),
    )
    .unwrap();
    let light = Light::white(T::ONE).unwrap();
    // Direct light is at most Rd·Ld + Rs·Ls per channel.
    let bound = m.diffuse.rgb() * light.diffuse.rgb() + m.specular.rgb() * light.specular.rgb();
    (m, light, bound)
}

fn own_shaders_pass<T: Float>() {
    let cfgs = configs::<T>();
    for alpha in [0.0, 1.0, 10.0, 100.0] {
        let (m, light, bound) = material::<T>(alpha);
        let a = Exponent::new(T::from_f64(alpha)).unwrap();
        let tol = lobe_tol::<T>(alpha);
        let p_lobe = |n, l, v| phong_lobe(n, l, v, a);
        let b_lobe = |n, l, v| blinn_phong_lobe(n, halfway(l, v), a);
        // At α = 0 the lobe jumps from 0 to 1 where the cosine crosses 0, so the two sides of
        // reciprocity, rounded differently, can land on either side of the jump: there check
        // the shaders only.
        let (p_lobe, b_lobe): (Option<Lobe<T>>, Option<Lobe<T>>) = if alpha == 0.0 {
            (None, None)
        } else {
            (Some(&p_lobe), Some(&b_lobe))
        };
        check_shader(
            |n, l, v| phong(&m, &light, n, l, v),
            p_lobe,
            bound,
            &cfgs,
            tol,
        )
        .unwrap_or_else(|e| panic!("phong α={alpha}: {e:?}"));
        check_shader(
            |n, l, v| blinn_phong(&m, &light, n, l, v),
            b_lobe,
            bound,
            &cfgs,
            tol,
        )
        .unwrap_or_else(|e| panic!("blinn-phong α={alpha}: {e:?}"));
    }
    let t = Tolerance::abs(16.0 * T::EPSILON.to_f64());
    for c in &cfgs {
        if c.l.dot(c.v) > T::from_f64(-0.999) {
            kit::halfway_independent_of_n(|_, l, v| halfway(l, v), c.n, Vec3::X, c.l, c.v, t)
                .unwrap_or_else(|e| panic!("{}: {e:?}", c.name));
        }
        kit::reflection_law(reflect, c.n, c.l, t).unwrap_or_else(|e| panic!("{}: {e:?}", c.name));
    }
}

#[test]
fn the_crates_own_shaders_pass() {
    own_shaders_pass::<f32>();
    own_shaders_pass::<f64>();
}

#[test]
fn normalised_brdfs_conserve_energy_and_the_seed_does_not() {
    let gl = GaussLegendre::<32>::new();
    let n = Vec3::<f64>::Z;
    // Quadrature error at 32 nodes is below 1e-10 (tests/furnace.rs measures 48 at 1e-12).
    let t = Tolerance::abs(1e-9);
    for alpha in [1.0, 10.0, 100.0, 1000.0] {
        let a = Exponent::new(alpha).unwrap();
        for deg in [0.0f64, 45.0, 80.0, 89.0] {
            let l = Vec3::new(deg.to_radians().sin(), 0.0, deg.to_radians().cos());
            let pf = Frame::Mirror { exponent: alpha };
            let hf = Frame::Halfway { exponent: alpha };
            kit::conserves_energy(&gl, |n, l, v| phong_brdf(n, l, v, a), n, l, pf, 1.0, t)
                .unwrap_or_else(|e| panic!("phong α={alpha} {deg}°: {e}"));
            kit::conserves_energy(
                &gl,
                |n, l, v| blinn_phong_brdf(n, halfway(l, v), a),
                n,
                l,
                hf,
                1.0,
                t,
            )
            .unwrap_or_else(|e| panic!("blinn-phong α={alpha} {deg}°: {e}"));
        }
    }
    // Caught: the seed's lobe read as a BRDF at α = 1 (albedo 2π/3 at normal incidence), and
    // the (α + 8)/(8π) Blinn-Phong factor at α = 10 (albedo 1.0748 at normal incidence).
    let a1 = Exponent::new(1.0).unwrap();
    let e = kit::conserves_energy(
        &gl,
        |n, l, v| phong_lobe(n, l, v, a1),
        n,
        n,
        Frame::Mirror { exponent: 1.0 },
        1.0,
        t,
    )
    .unwrap_err();
    assert!(
        (e.found - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-9,
        "{e}"
    );
    let a10 = Exponent::new(10.0).unwrap();
    let approx = |n: Vec3<f64>, l: Vec3<f64>, v: Vec3<f64>| {
        phong::normalized::blinn_phong_normalization_approx(a10)
            * blinn_phong_lobe(n, halfway(l, v), a10)
    };
    let e = kit::conserves_energy(&gl, approx, n, n, Frame::Halfway { exponent: 10.0 }, 1.0, t)
        .unwrap_err();
    assert!(e.found > 1.07, "{e}");
}

fn wrong_shaders_are_caught<T: Float>() {
    let cfgs = configs::<T>();
    let alpha = 10.0;
    let (m, light, bound) = material::<T>(alpha);
    let a = Exponent::new(T::from_f64(alpha)).unwrap();
    let tol = lobe_tol::<T>(alpha);
    let rs = m.specular.rgb() * light.specular.rgb();
    let diffuse =
        |n: Vec3<T>, l: Vec3<T>| m.diffuse.rgb() * light.diffuse.rgb() * n.dot(l).clamp01();

    // 1. Specular on back faces: the lobe without the n·l > 0 cut.
    let back = |n, l, v| diffuse(n, l) + rs * phong_lobe(n, l, v, a);
    let (name, e) = check_shader(back, None, bound, &cfgs, tol).unwrap_err();
    assert!(e.invariant.contains("below the surface"), "{name}: {e}");

    // 2. A negative lobe: the cosine not clamped before the power (odd α = 1 keeps its sign).
    let a1 = Exponent::new(T::ONE).unwrap();
    let negative = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| v.dot(reflect(l, n)) * a1.get();
    let shader = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| {
        diffuse(n, l)
            + rs * if n.dot(l) > T::ZERO {
                negative(n, l, v)
            } else {
                T::ZERO
            }
    };
    let (name, e) = check_shader(shader, Some(&negative), bound, &cfgs, tol).unwrap_err();
    assert!(e.invariant.contains("never negative"), "{name}: {e}");

    // 3. A non-reciprocal lobe: the Phong lobe weighted by n·l (the seed's radiance, not a BRDF).
    let skewed = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| n.dot(l).clamp01() * phong_lobe(n, l, v, a);
    let shader = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| phong(&m, &light, n, l, v);
    let (name, e) = check_shader(shader, Some(&skewed), bound, &cfgs, tol).unwrap_err();
    assert!(e.invariant.contains("reciprocity"), "{name}: {e}");

    // 4. A halfway vector built with n, and GLSL's reflect in place of the model's.
    let t = Tolerance::abs(16.0 * T::EPSILON.to_f64());
    let (l, v) = (cfgs[6].l, cfgs[6].v); // the mirror configuration
    let wrong_h = |n: Vec3<T>, l: Vec3<T>, v: Vec3<T>| halfway(l, reflect(v, n));
    assert!(kit::halfway_independent_of_n(wrong_h, Vec3::Z, Vec3::X, l, v, t).is_err());
    let e = kit::reflection_law(reflect_incident, Vec3::Z, l, t).unwrap_err();
    assert!(e.invariant.contains("angle of incidence"), "{e}");

    // 5. A lobe that peaks away from the mirror direction (around n instead of r).
    let off = |n: Vec3<T>, _l: Vec3<T>, v: Vec3<T>| n.dot(v).clamp01().powf(a.get());
    let caught = cfgs
        .iter()
        .any(|c| kit::peaks_at_mirror(off, c.n, c.l, c.v, tol).is_err());
    assert!(caught, "a lobe centred on n is not centred on r");
}

#[test]
fn deliberately_wrong_shaders_are_caught() {
    wrong_shaders_are_caught::<f32>();
    wrong_shaders_are_caught::<f64>();
}
