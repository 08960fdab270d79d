//! The hand-derived reference cases: every expected value is derived by hand beside the case
//! (axis-aligned and 3-4-5 configurations whose arithmetic is exact or rounds a known number of
//! times), never taken from the crate's output. Tolerances count the roundings, with `u = ε/2`.
//!
//! They run on the host (`tests/it/reference.rs`, through [`Assert`]), on the Cortex-M4F under
//! QEMU (`embedded/`, through its own [`Report`] that prints and counts) and wherever else a
//! [`Report`] is given.

use crate::convert::{rgb, v3};
use crate::model::unit_roundoff;
use core::hint::black_box;
use phong::tolerance::{Tolerance, check};
use phong::{
    Exponent, Float, Intensity, Light, Material, Phong, Reflectance, Rgb, Shader, TwoSided, Vec3,
    ambient, blinn_phong, blinn_phong_lobe, blinn_phong_specular, diffuse, edge, halfway, lambert,
    lambert_two_sided, phong, phong_lobe, phong_specular, reflect, reflect_incident,
};

/// Where the outcome of each case goes.
pub trait Report {
    /// `got` is within `tol` of `want` (compared by [`phong::tolerance::check`]).
    fn close<T: Float>(&mut self, name: &str, got: T, want: T, tol: Tolerance);
    /// A property that must hold.
    fn holds(&mut self, name: &str, ok: bool);
}

/// A [`Report`] that panics on the first failure, with the case's name and numbers.
#[derive(Debug, Default)]
pub struct Assert {
    /// Cases that held.
    pub passed: usize,
}

impl Report for Assert {
    fn close<T: Float>(&mut self, name: &str, got: T, want: T, tol: Tolerance) {
        if let Err(e) = check(got, want, tol) {
            panic!("{name}: got {got:?}, want {want:?} (within {tol:?}): {e:?}");
        }
        self.passed += 1;
    }
    fn holds(&mut self, name: &str, ok: bool) {
        assert!(ok, "{name}: does not hold");
        self.passed += 1;
    }
}

fn alpha<T: Float>(a: f64) -> Exponent<T> {
    Exponent::new(T::from_f64(a)).unwrap_or_default()
}

/// Every hand-derived case for float type `T`. The inputs pass through
/// [`core::hint::black_box`], so the target's arithmetic computes them (no constant folding).
pub fn run<T: Float>(k: &mut impl Report) {
    let u = unit_roundoff::<T>();
    let exact = Tolerance::EXACT;
    let z = black_box(Vec3::<T>::Z);
    let (zero, one) = (T::ZERO, T::ONE);
    let relu = |m: f64| Tolerance::abs(m * u);

    // A light 60° from the normal: cos 60° = 1/2. With n = z only the z component survives,
    // and 0·x + 0·0 + 1·0.5 is exact.
    let l60 = black_box(v3::<T>(0.75f64.sqrt(), 0.0, 0.5));
    k.close("Lambert at 60° = 1/2", lambert(z, l60), T::HALF, exact);
    k.close("Lambert, light below = 0", lambert(z, -l60), zero, exact);
    k.close(
        "two-sided Lambert, below = 1/2",
        lambert_two_sided(z, -l60),
        T::HALF,
        exact,
    );
    k.close("Lambert, grazing = 0", lambert(z, Vec3::X), zero, exact);
    // The same angle about a tilted normal n = (0.6, 0.8, 0), l = n/2 + (√3/2)·(−0.8, 0.6, 0):
    // the dot product is within γ₃·S ≤ 3u of n·l, and n·l is 1/2 up to the rounding of the
    // inputs (each component within u relative, so n·l within 2u·S): 5u (6u allowed).
    let n = black_box(v3::<T>(0.6, 0.8, 0.0));
    let s3 = 0.75f64.sqrt();
    let l = black_box(v3::<T>(0.3 - 0.8 * s3, 0.4 + 0.6 * s3, 0.0));
    k.close("Lambert at 60° (tilted)", lambert(n, l), T::HALF, relu(6.0));

    // 3-4-5 triangle: n = (0, 0.6, 0.8), l = z gives n·l = 0.8 exactly as rounded;
    // Rd·Ld with powers of two keeps it exact: (1, 0.5, 0.25)·2·0.8 = (1.6, 0.8, 0.4).
    let n345 = black_box(v3::<T>(0.0, 0.6, 0.8));
    k.close(
        "Lambert 3-4-5 = 0.8",
        lambert(n345, z),
        T::from_f64(0.8),
        exact,
    );
    let rd = Reflectance::new(rgb::<T>(1.0, 0.5, 0.25)).unwrap_or_default();
    let ld = Intensity::new(Rgb::splat(T::TWO)).unwrap_or_default();
    k.holds(
        "diffuse 3-4-5 = (1.6, 0.8, 0.4)",
        diffuse(rd, ld, n345, z) == rgb::<T>(1.6, 0.8, 0.4),
    );
    // Its mirror image about z: r = 2(0.8)z − (0.6, 0, 0.8) = (−0.6, 0, 0.8), exact
    // (1.6 − 0.8 = 0.8 by Sterbenz, and 0·1.6 − 0.6 = −0.6).
    let l345 = black_box(v3::<T>(0.6, 0.0, 0.8));
    let mirror = black_box(v3::<T>(-0.6, 0.0, 0.8));
    k.holds("reflect 3-4-5 is the mirror", reflect(l345, z) == mirror);
    k.holds(
        "reflect_incident(-l) is the mirror",
        reflect_incident(-l345, z) == mirror,
    );
    k.holds("reflect(n, n) = n", reflect(z, z) == z);

    // Mirror configuration along the normal: v·r = 1 exactly, so every exponent, 0 and MAX
    // included, gives exactly Rs·Ls (powers of two: exact products).
    let rs = Reflectance::new(rgb::<T>(0.5, 0.25, 1.0)).unwrap_or_default();
    let ls = Intensity::new(rgb::<T>(2.0, 4.0, 0.5)).unwrap_or_default();
    let rsls = rgb::<T>(1.0, 1.0, 0.5);
    for a in edge::exponents::<T>() {
        let a = Exponent::new(a).unwrap_or_default();
        k.holds(
            "Phong specular along n = Rs·Ls",
            phong_specular(rs, ls, a, z, z, z) == rsls,
        );
        k.holds(
            "Blinn-Phong specular along n = Rs·Ls",
            blinn_phong_specular(rs, ls, a, z, z) == rsls,
        );
    }
    // Tilted (3-4-5) mirror: r is exact (above), v·r = fl(0.6)² + fl(0.8)² is within 2u (input
    // rounding, doubled by squaring) + γ₂ of 1, so the lobe is ≥ (1 − 4u)^α ≥ 1 − 4uα, and pow
    // adds 2u: |lobe − 1| ≤ 4uα + 2u.
    for a in [1.0, 10.0, 100.0, 1000.0] {
        k.close(
            "Phong lobe at the mirror = 1",
            phong_lobe(z, l345, mirror, alpha(a)),
            one,
            relu(4.0 * a + 2.0),
        );
    }
    // h for perpendicular l, v: (1, 1, 0)/√2. l + v and |l + v|² = 2 are exact; √2 and its
    // reciprocal round once each: within 2 ulps of 1/√2 rounded.
    let h = halfway(black_box(Vec3::<T>::X), Vec3::Y);
    let r2 = T::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    k.close("halfway(x, y).x = 1/√2", h.x, r2, Tolerance::ulps(2));
    k.close("halfway(x, y).y = 1/√2", h.y, r2, Tolerance::ulps(2));
    k.close("halfway(x, y).z = 0", h.z, zero, exact);
    k.holds(
        "halfway(l, -l) is the zero vector",
        halfway(l345, -l345) == Vec3::ZERO,
    );
    // The 3-4-5 mirror: l + v = (0, 0, 1.6) exactly, sqrt(fl(1.6²)) = 1.6 (correctly rounded
    // square root of a correctly rounded square), and 1.6·fl(1/1.6) within 1 ulp of 1.
    let h = halfway(l345, mirror);
    k.holds(
        "halfway of the 3-4-5 mirror is on z",
        h.x == zero && h.y == zero,
    );
    k.close(
        "halfway of the 3-4-5 mirror = z",
        h.z,
        one,
        Tolerance::ulps(1),
    );
    // Blinn-Phong at the mirror: n·h = h.z within 1 ulp (2u) of 1, so the lobe within 2uα of
    // 1, plus 2u for pow.
    for a in [4.0, 40.0, 400.0, 4000.0] {
        k.close(
            "Blinn-Phong lobe at the mirror = 1",
            blinn_phong_lobe(z, h, alpha(a)),
            one,
            relu(2.0 * a + 2.0),
        );
    }
    // n = l = z gives r = z exactly; v at 60° gives v·r = 1/2 exactly (as for Lambert), and
    // (1/2)² = 1/4 is exact: within the tier's rounding of 1/4 (1 ulp).
    k.close(
        "Phong lobe, cos = 1/2, α = 2: 1/4",
        phong_lobe(z, z, l60, alpha(2.0)),
        T::from_f64(0.25),
        Tolerance::ulps(1),
    );
    // halfway(z, z) = z exactly; n at 60° gives n·h = 1/2.
    k.close(
        "Blinn-Phong lobe, cos = 1/2, α = 3: 1/8",
        blinn_phong_lobe(l60, halfway(z, z), alpha(3.0)),
        T::from_f64(0.125),
        Tolerance::ulps(1),
    );
    // A cosine of 0 gives 0 for every exponent, 0 included: no pow(0, 0) = 1 artefact.
    k.close(
        "Phong lobe, cos = 0, α = 0: 0",
        phong_lobe(z, z, Vec3::X, alpha(0.0)),
        zero,
        exact,
    );
    k.close(
        "Blinn-Phong lobe, cos = 0, α = 0: 0",
        blinn_phong_lobe(z, Vec3::X, alpha(0.0)),
        zero,
        exact,
    );
    k.close(
        "Phong lobe, cos = 1/2, α = 0: 1",
        phong_lobe(z, z, l60, alpha(0.0)),
        one,
        exact,
    );

    // Ambient products: powers of two times decimals scale exactly: 0.5·0.2 = 0.1,
    // 0.25·0.4 = 0.1 (fl(0.4) = 4·fl(0.1)), 1·3 = 3.
    let ra = Reflectance::new(rgb::<T>(0.5, 0.25, 1.0)).unwrap_or_default();
    let la = Intensity::new(rgb::<T>(0.2, 0.4, 3.0)).unwrap_or_default();
    k.holds(
        "ambient products",
        ambient(ra, la) == rgb::<T>(0.1, 0.1, 3.0),
    );

    // The full models by hand: see [`models`].
    for c in models::<T>() {
        let got = c.model.eval(&c.material, &c.light, c.n, c.l, c.v);
        for (got, want) in got.to_array().into_iter().zip(c.want.to_array()) {
            k.close(c.name, got, want, c.tol);
        }
    }
    // Robust normalisation and length on a 3-4-5 vector at the extremes of the range: 3·2^k,
    // 4·2^k scale exactly, so the result is (0.6, 0.8, 0) and 5·2^k up to the documented
    // bounds (within 5 and 7 ulps).
    for e in [-140i32, -60, 0, 60, 120] {
        let s = Float::powf(2.0f64, f64::from(e));
        if T::from_f64(3.0 * s) == T::ZERO || !T::from_f64(5.0 * s).is_finite() {
            continue;
        }
        let w = black_box(v3::<T>(3.0 * s, 4.0 * s, 0.0));
        k.close(
            "|(3, 4, 0)·2^k| = 5·2^k",
            w.length(),
            T::from_f64(5.0 * s),
            Tolerance::ulps(5),
        );
        match w.try_normalize() {
            Ok(n) => {
                k.close(
                    "x of (3, 4, 0)/5",
                    n.x,
                    T::from_f64(0.6),
                    Tolerance::ulps(7),
                );
                k.close(
                    "y of (3, 4, 0)/5",
                    n.y,
                    T::from_f64(0.8),
                    Tolerance::ulps(7),
                );
                k.close("z of (3, 4, 0)/5", n.z, zero, exact);
            }
            Err(_) => k.holds("try_normalize((3, 4, 0)·2^k) succeeds", false),
        }
    }
    let tiny = T::MIN_POSITIVE * T::EPSILON;
    k.holds(
        "try_normalize(smallest subnormal, 0, 0) = x",
        black_box(Vec3::new(tiny, zero, zero)).try_normalize() == Ok(Vec3::X),
    );
    match black_box(Vec3::new(T::MAX, T::MAX, zero)).try_normalize() {
        // Division by the max component is exact, then one sqrt and one division.
        Ok(n) => k.close(
            "try_normalize(MAX, MAX, 0).x = 1/√2",
            n.x,
            r2,
            Tolerance::ulps(2),
        ),
        Err(_) => k.holds("try_normalize(MAX, MAX, 0) succeeds", false),
    }
    k.holds(
        "try_normalize(0) fails",
        Vec3::<T>::ZERO.try_normalize().is_err(),
    );
    k.holds(
        "try_normalize(NaN, 0, 0) fails",
        black_box(Vec3::new(T::NAN, zero, zero))
            .try_normalize()
            .is_err(),
    );
}

/// Which composition a [`ModelCase`] evaluates, each for one light along `l`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// [`phong()`]: clamped Lambert, `max(0, v·r)^α`, the default tier.
    Phong,
    /// [`blinn_phong()`]: clamped Lambert, `max(0, n·h)^α`, the default tier.
    BlinnPhong,
    /// `Shader<TwoSided, Phong>`: `|n·l|` diffuse, still no specular where `n·l ≤ 0`.
    TwoSidedPhong,
}

impl Model {
    /// The colour of material `m` under `light` towards `l`, at normal `n`, seen from `v`.
    #[must_use]
    pub fn eval<T: Float>(
        self,
        m: &Material<T>,
        light: &Light<T>,
        n: Vec3<T>,
        l: Vec3<T>,
        v: Vec3<T>,
    ) -> Rgb<T> {
        match self {
            Model::Phong => phong(m, light, n, l, v),
            Model::BlinnPhong => blinn_phong(m, light, n, l, v),
            Model::TwoSidedPhong => {
                type TwoSidedPhong = Shader<TwoSided, Phong>;
                TwoSidedPhong::shade(m, light, &TwoSidedPhong::prepare(l, v), n)
            }
        }
    }
}

/// A full-model case derived by hand: the composition, its material and light, the unit
/// vectors `n`, `l`, `v` (each already unit length as rounded, so normalising them again
/// changes nothing), and the colour every channel must be within `tol` of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelCase<T> {
    /// What the case checks.
    pub name: &'static str,
    /// The composition.
    pub model: Model,
    /// The material.
    pub material: Material<T>,
    /// The light.
    pub light: Light<T>,
    /// The normal.
    pub n: Vec3<T>,
    /// Towards the light.
    pub l: Vec3<T>,
    /// Towards the viewer.
    pub v: Vec3<T>,
    /// The expected colour, derived by hand.
    pub want: Rgb<T>,
    /// How far each channel may be from `want`.
    pub tol: Tolerance,
}

/// The hand-derived full-model cases for `T`, the derivation beside each. [`run`] checks them
/// through [`Model::eval`]; harnesses that shade by another route (the JavaScript package's
/// light objects) take them as scenes.
pub fn models<T: Float>() -> impl Iterator<Item = ModelCase<T>> {
    let u = unit_roundoff::<T>();
    let (zero, one) = (T::ZERO, T::ONE);
    let z = black_box(Vec3::<T>::Z);
    let relu = |m: f64| Tolerance::abs(m * u);
    // A full model by hand. n = z, l = (0, 0.6, 0.8), v = z, α = 2; Ra = (0.1, 0.2, 0),
    // Rd = (0.5, 0.25, 1), Rs = 0.5; La = Ld = Ls = 1.
    //   Ia = (0.1, 0.2, 0);  n·l = 0.8, Id = (0.4, 0.2, 0.8).
    //   Phong: r = 1.6z − l = (0, −0.6, 0.8), v·r = 0.8, lobe 0.64, Is = 0.32:
    //     I = (0.82, 0.72, 1.12).
    //   Blinn-Phong: l + v = (0, 0.6, 1.8), n·h = 1.8/√3.6 = √0.9, lobe 0.9, Is = 0.45:
    //     I = (0.95, 0.85, 1.25).
    // Each term is within 8u relative (decimal inputs u each, the cosine u–2u, squared 2×,
    // pow 2u, two products 2u; Blinn-Phong's h within 6.5u); the sum adds 2u: 16u.
    let m = Material::<T>::new(
        rgb::<T>(0.1, 0.2, 0.0),
        rgb::<T>(0.5, 0.25, 1.0),
        Rgb::splat(T::HALF),
        T::TWO,
    )
    .unwrap_or_default();
    let white = Light::new(Rgb::WHITE, Rgb::WHITE, Rgb::WHITE).unwrap_or_default();
    let l = black_box(v3::<T>(0.0, 0.6, 0.8));
    let tol = Tolerance::rel(16.0 * u);
    // The light below the surface: ambient only, whatever the viewer.
    let below = black_box(v3::<T>(0.0, 0.6, -0.8));
    // Mirror gives full specular: Ra = Rd = 0, Rs = Ls = 1, tolerance as for the lobe (the
    // products by 1 and the additions of 0 are exact). The 3-4-5 mirror pair as for
    // `reflect` in [`run`].
    let shiny = Material::new(
        Rgb::splat(zero),
        Rgb::splat(zero),
        Rgb::splat(one),
        T::from_f64(100.0),
    )
    .unwrap_or_default();
    let l345 = black_box(v3::<T>(0.6, 0.0, 0.8));
    let mirror = black_box(v3::<T>(-0.6, 0.0, 0.8));
    let case = |name, model, material, n, l, v, want, tol| ModelCase {
        name,
        model,
        material,
        light: white,
        n,
        l,
        v,
        want,
        tol,
    };
    [
        case(
            "full Phong by hand",
            Model::Phong,
            m,
            z,
            l,
            z,
            rgb::<T>(0.82, 0.72, 1.12),
            tol,
        ),
        case(
            "full Blinn-Phong by hand",
            Model::BlinnPhong,
            m,
            z,
            l,
            z,
            rgb::<T>(0.95, 0.85, 1.25),
            tol,
        ),
        case(
            "full Phong, light below: ambient",
            Model::Phong,
            m,
            z,
            below,
            z,
            m.ambient.rgb(),
            Tolerance::EXACT,
        ),
        case(
            "full Blinn-Phong, light below: ambient",
            Model::BlinnPhong,
            m,
            z,
            below,
            below,
            m.ambient.rgb(),
            Tolerance::EXACT,
        ),
        // Two-sided diffuse lights the back (|n·l| = 0.8 → Rd·0.8) but still no specular
        // there: red 0.1·1 + 0.5·0.8 = 0.5, rounded twice (1 ulp); green 0.2 + 0.25·0.8 and
        // blue 0 + 1·0.8 are exact (0.25·fl(0.8) = fl(0.2), and fl(0.2) + fl(0.2) = fl(0.4)).
        case(
            "two-sided Phong, light behind: Ra + Rd·|n·l|",
            Model::TwoSidedPhong,
            m,
            z,
            below,
            z,
            rgb::<T>(0.5, 0.4, 0.8),
            Tolerance::ulps(1),
        ),
        case(
            "full Phong at the mirror: Rs·Ls",
            Model::Phong,
            shiny,
            z,
            l345,
            mirror,
            Rgb::splat(one),
            relu(4.0 * 100.0 + 2.0),
        ),
        case(
            "full Blinn-Phong at the mirror: Rs·Ls",
            Model::BlinnPhong,
            shiny,
            z,
            l345,
            mirror,
            Rgb::splat(one),
            relu(2.0 * 100.0 + 4.0),
        ),
    ]
    .into_iter()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_as_rounded<T: Float>() {
        let mut count = 0;
        for c in models::<T>() {
            for u in [c.n, c.l, c.v] {
                assert_eq!(u.try_normalize(), Ok(u), "{}: {u:?}", c.name);
                count += 1;
            }
        }
        assert!(count >= 21);
    }

    #[test]
    fn model_case_vectors_are_unit_as_rounded() {
        unit_as_rounded::<f32>();
        unit_as_rounded::<f64>();
    }
}
