//! The checks the firmware runs, generic over the float type: hand-derived reference cases, then
//! the crate's named invariants (`phong::invariants`) over its edge-case lists (`phong::edge`).
//!
//! Every expected value below is derived by hand (the derivation is beside it) or taken from a
//! higher-precision constant; tolerances are multiples of the type's epsilon from the number of
//! roundings in the computation, never tuned to the output.

use core::fmt;
use core::hint::black_box;
use cortex_m_semihosting::hprintln;
use phong::invariants::{
    bounded_by, energy_is_valid, halfway_bisects, non_increasing_in_exponent, reflection_law,
    same_rgb, Violation,
};
use phong::tolerance::{check, Tolerance};
use phong::{
    blinn_phong, blinn_phong_lobe, edge, halfway, lambert, lambert_two_sided, phong, phong_lobe,
    reflect, BlinnPhong, Error, Exponent, Float, Intensity, Light, Material, Phong, Reflectance,
    Rgb, Shader, TwoSided, Vec3,
};

/// Failures printed in full; later ones are only counted.
const MAX_PRINTED: u32 = 40;

/// Pass and failure counts, and the printing of failures.
#[derive(Default)]
pub struct Kit {
    /// Checks that held.
    pub passed: u32,
    /// Checks that did not.
    pub failed: u32,
}

impl Kit {
    /// Records a failure of `name` with the details.
    pub fn fail(&mut self, name: &str, detail: fmt::Arguments) {
        self.failed += 1;
        if self.failed <= MAX_PRINTED {
            hprintln!("FAIL {}: {}", name, detail);
        }
    }

    fn pass(&mut self) {
        self.passed += 1;
    }

    /// `got` matches `want` under `tol` (via `phong::tolerance`, the crate's one comparison).
    fn close<T: Float>(&mut self, ty: &str, name: &str, got: T, want: T, tol: Tolerance) {
        match check(got, want, tol) {
            Ok(()) => self.pass(),
            Err(m) => self.fail(
                name,
                format_args!("[{ty}] got {got:?}, expected {want:?} ({m:?})"),
            ),
        }
    }

    fn holds(&mut self, ty: &str, what: &str, ok: bool) {
        if ok {
            self.pass();
        } else {
            self.fail(what, format_args!("[{ty}] does not hold"));
        }
    }

    /// An invariant check's outcome, with the inputs printed on failure.
    fn invariant(&mut self, ty: &str, r: Result<(), Violation>, inputs: impl fmt::Debug) {
        match r {
            Ok(()) => self.pass(),
            Err(v) => self.fail(v.invariant, format_args!("[{ty}] {v} at {inputs:?}")),
        }
    }
}

fn v3<T: Float>(x: f64, y: f64, z: f64) -> Vec3<T> {
    black_box(Vec3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z)))
}

fn alpha<T: Float>(a: f64) -> Exponent<T> {
    Exponent::new(T::from_f64(a)).expect("a valid exponent")
}

/// `k` machine epsilons of `T`, as an absolute tolerance.
fn eps<T: Float>(k: f64) -> Tolerance {
    Tolerance::abs(k * T::EPSILON.to_f64())
}

/// One group of checks, run for one float type.
type Group = fn(&mut Kit, &str);

/// Runs every check for float type `T`, printing one line per group.
pub fn run<T: Float>(kit: &mut Kit, ty: &str) {
    let groups: [(&str, Group); 3] = [
        ("reference cases", reference::<T>),
        ("validation", validation::<T>),
        ("invariants over edge inputs", invariants::<T>),
    ];
    for (name, group) in groups {
        let (p0, f0) = (kit.passed, kit.failed);
        group(kit, ty);
        hprintln!(
            "[{}] {}: {} passed, {} failed",
            ty,
            name,
            kit.passed - p0,
            kit.failed - f0
        );
    }
}

/// Hand-derived values of the terms and the full models.
fn reference<T: Float>(k: &mut Kit, ty: &str) {
    let exact = Tolerance::EXACT;
    let z = v3::<T>(0.0, 0.0, 1.0);
    let zero = T::ZERO;
    let one = T::ONE;
    let c60 = T::from_f64(0.75).sqrt(); // sin 60°
    let l60 = black_box(Vec3::new(c60, zero, T::HALF));
    let l = v3::<T>(0.6, 0.0, 0.8);
    let mirror = v3::<T>(-0.6, 0.0, 0.8);

    // n = z, so n·l = l.z with the other products exactly 0: no rounding at all.
    k.close(ty, "Lambert at 60° = 1/2", lambert(z, l60), T::HALF, exact);
    k.close(
        ty,
        "Lambert 3-4-5 = 0.8",
        lambert(z, l),
        T::from_f64(0.8),
        exact,
    );
    k.close(ty, "Lambert, light below = 0", lambert(z, -l), zero, exact);
    k.close(
        ty,
        "Lambert, grazing = 0",
        lambert(z, v3(1.0, 0.0, 0.0)),
        zero,
        exact,
    );
    k.close(
        ty,
        "two-sided Lambert, light behind = |n·l| = 0.8",
        lambert_two_sided(z, v3(0.0, 0.6, -0.8)),
        T::from_f64(0.8),
        exact,
    );

    // r = 2(n·l)n − l = (0, 0, 1.6) − (0.6, 0, 0.8): 2·0.8 is exact and 1.6 − 0.8 = 0.8 exactly
    // (Sterbenz), so r is exactly the mirror direction (−0.6, 0, 0.8).
    let r = reflect(l, z);
    k.close(ty, "reflect: r.x = -l.x", r.x, mirror.x, exact);
    k.close(ty, "reflect: r.y = 0", r.y, zero, exact);
    k.close(ty, "reflect: r.z = l.z", r.z, mirror.z, exact);
    k.close(ty, "reflect(n, n) = n", reflect(z, z).z, one, exact);

    // h = (1, 1, 0)/√2: one correctly rounded sqrt and one division, ≤ 1 ulp each.
    let h = halfway(v3::<T>(1.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
    let s = T::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    k.close(ty, "halfway(x, y).x = 1/√2", h.x, s, Tolerance::ulps(2));
    k.close(ty, "halfway(x, y).y = 1/√2", h.y, s, Tolerance::ulps(2));
    k.close(ty, "halfway(x, y).z = 0", h.z, zero, exact);
    let h = halfway(l, -l);
    k.holds(ty, "halfway(l, -l) is the zero vector", h == Vec3::ZERO);

    // Mirror configuration, v = r: the cosine v·r = 0.6² + 0.8² is 1 within 3 roundings of the
    // products and sums plus |l|² − 1 within 2 roundings (0.6 and 0.8 are not representable), so
    // c ≥ 1 − 5u (u = ε/2) and c^α ≥ 1 − 5uα: a tolerance of (2.5α + 1)ε.
    for a in [1.0, 10.0, 100.0, 1000.0] {
        let tol = eps::<T>(2.5 * a + 1.0);
        k.close(
            ty,
            "Phong lobe at the mirror = 1",
            phong_lobe(z, l, mirror, alpha(a)),
            one,
            tol,
        );
        k.close(
            ty,
            "Blinn-Phong lobe at the mirror = 1",
            blinn_phong_lobe(z, halfway(l, mirror), alpha(a)),
            one,
            tol,
        );
    }
    // n = l = z gives r = z exactly; v at 60° gives v·r = 1/2 exactly (as for Lambert), and
    // pow(1/2, 2) = 1/4 within libm pow's 1 ulp.
    k.close(
        ty,
        "Phong lobe cos = 1/2, α = 2: 1/4",
        phong_lobe(z, z, l60, alpha(2.0)),
        T::from_f64(0.25),
        Tolerance::ulps(1),
    );
    // h = halfway(z, z) = z exactly (s = (0, 0, 2), |s| = 2); n at 60° gives n·h = 1/2.
    k.close(
        ty,
        "Blinn-Phong lobe cos = 1/2, α = 3: 1/8",
        blinn_phong_lobe(l60, halfway(z, z), alpha(3.0)),
        T::from_f64(0.125),
        Tolerance::ulps(1),
    );
    // A cosine of 0 gives 0 for every exponent, 0 included: no pow(0, 0) = 1 artefact.
    let x = v3::<T>(1.0, 0.0, 0.0);
    k.close(
        ty,
        "Phong lobe, cos = 0, α = 0: 0",
        phong_lobe(z, z, x, alpha(0.0)),
        zero,
        exact,
    );
    k.close(
        ty,
        "Blinn-Phong lobe, cos = 0, α = 0: 0",
        blinn_phong_lobe(z, x, alpha(0.0)),
        zero,
        exact,
    );
    k.close(
        ty,
        "Phong lobe, cos = 1/2, α = 0: 1",
        phong_lobe(z, z, l60, alpha(0.0)),
        one,
        exact,
    );

    // Full models. Ra = 0, Rd = Rs = 1/2, white light 1, n = l = v: 0 + 1/2·1 + 1/2·1^α = 1.
    let m = Material::new(
        Rgb::splat(zero),
        Rgb::splat(T::HALF),
        Rgb::splat(T::HALF),
        T::from_f64(10.0),
    )
    .expect("valid");
    let white = Light::white(one).expect("valid");
    let i = phong(&m, &white, z, z, z);
    k.close(ty, "full Phong, n = l = v: 1", i.g, one, exact);
    let i = blinn_phong(&m, &white, z, z, z);
    k.close(ty, "full Blinn-Phong, n = l = v: 1", i.b, one, exact);
    // Mirror gives full specular: Ra = Rd = 0, Rs = Ls = 1, tolerance as for the lobe.
    let shiny = Material::new(
        Rgb::splat(zero),
        Rgb::splat(zero),
        Rgb::splat(one),
        T::from_f64(100.0),
    )
    .expect("valid");
    let tol = eps::<T>(2.5 * 100.0 + 1.0);
    k.close(
        ty,
        "full Phong at the mirror: Rs·Ls",
        phong(&shiny, &white, z, l, mirror).r,
        one,
        tol,
    );
    k.close(
        ty,
        "full Blinn-Phong at the mirror: Rs·Ls",
        blinn_phong(&shiny, &white, z, l, mirror).r,
        one,
        tol,
    );
    // Light below the surface: no diffuse, no specular, only ambient (0 here).
    let below = v3::<T>(0.0, 0.6, -0.8);
    k.holds(
        ty,
        "full Blinn-Phong, light below: black",
        blinn_phong(&m, &white, z, below, below) == Rgb::BLACK,
    );
    k.holds(
        ty,
        "full Phong, light below: black",
        phong(&m, &white, z, below, below) == Rgb::BLACK,
    );
    // Two-sided diffuse lights the back (|n·l| = 0.8 → 1/2·0.8) but still no specular there.
    type TwoSidedPhong = Shader<TwoSided, Phong>;
    let inc = TwoSidedPhong::prepare(below, z);
    let i = TwoSidedPhong::shade(&m, &white, &inc, z);
    k.close(
        ty,
        "two-sided Phong, light behind: Rd·|n·l| = 0.4",
        i.r,
        T::from_f64(0.4),
        Tolerance::ulps(1),
    );

    // Robust normalisation.
    let tiny = T::MIN_POSITIVE * T::EPSILON;
    k.holds(
        ty,
        "try_normalize(smallest subnormal, 0, 0) = x",
        Vec3::new(tiny, zero, zero).try_normalize() == Ok(Vec3::X),
    );
    match Vec3::new(T::MAX, T::MAX, zero).try_normalize() {
        // Division by the max component is exact, then one sqrt and one division.
        Ok(u) => k.close(
            ty,
            "try_normalize(MAX, MAX, 0).x = 1/√2",
            u.x,
            s,
            Tolerance::ulps(2),
        ),
        Err(e) => k.fail("try_normalize(MAX, MAX, 0)", format_args!("[{ty}] {e}")),
    }
    k.holds(
        ty,
        "try_normalize(0) = ZeroVector",
        Vec3::<T>::ZERO.try_normalize() == Err(Error::ZeroVector),
    );
    k.holds(
        ty,
        "try_normalize(NaN, 0, 0) = NonFiniteVector",
        Vec3::new(T::NAN, zero, zero).try_normalize() == Err(Error::NonFiniteVector),
    );
}

/// Constructors accept exactly the documented domains, over the scalar edge list.
fn validation<T: Float>(k: &mut Kit, ty: &str) {
    for s in black_box(edge::scalars::<T>()) {
        let finite_nonneg = s.is_finite() && s >= T::ZERO;
        k.holds(
            ty,
            "Exponent::new accepts exactly finite α ≥ 0",
            Exponent::new(s).is_ok() == finite_nonneg,
        );
        k.holds(
            ty,
            "Intensity::new accepts exactly finite L ≥ 0",
            Intensity::new([s; 3]).is_ok() == finite_nonneg,
        );
        let unit = s >= T::ZERO && s <= T::ONE;
        k.holds(
            ty,
            "Reflectance::new accepts exactly R in [0, 1]",
            Reflectance::new([T::HALF, s, T::HALF]).is_ok() == unit,
        );
    }
    for a in edge::exponents::<T>() {
        k.holds(ty, "every edge exponent is valid", Exponent::new(a).is_ok());
    }
}

/// The named invariants over the edge-case lists.
fn invariants<T: Float>(k: &mut Kit, ty: &str) {
    let c = |x: f64| T::from_f64(x);
    let ra = [c(0.2), c(0.1), c(0.0)];
    let rd = [c(0.7), c(0.3), c(1.0)];
    let rs = [c(0.5), c(1.0), c(0.25)];
    let (la, ld, ls) = (
        [c(0.3); 3],
        [c(1.0), c(2.0), c(0.5)],
        [c(2.0), c(1.0), c(4.0)],
    );
    let light = Light::new(la, ld, ls).expect("valid");
    let rl = |r: [T; 3], l: [T; 3]| Rgb::new(r[0] * l[0], r[1] * l[1], r[2] * l[2]);
    // The bound Ra·La + Rd·Ld + Rs·Ls, computed as the models do (three products, two sums): the
    // result can exceed it only by the roundings of the sums, 2 ulps; allow 4.
    let bound = rl(ra, la) + rl(rd, ld) + rl(rs, ls);
    let bound_tol = Tolerance::ulps(4);

    let vectors = black_box(edge::vectors::<T>());
    let exponents = black_box(edge::exponents::<T>());
    for a in exponents {
        let m = Material::new(ra, rd, rs, a).expect("valid");
        let alpha = m.exponent;
        for n in vectors {
            for l in vectors {
                let d = lambert(n, l);
                k.holds(
                    ty,
                    "Lambert in [0, 1] for every input",
                    (T::ZERO..=T::ONE).contains(&d),
                );
                let d2 = lambert_two_sided(n, l);
                k.holds(
                    ty,
                    "two-sided Lambert in [0, 1] for every input",
                    (T::ZERO..=T::ONE).contains(&d2),
                );
                for v in vectors {
                    let p = phong_lobe(n, l, v, alpha);
                    let b = blinn_phong_lobe(n, halfway(l, v), alpha);
                    k.holds(
                        ty,
                        "Phong lobe in [0, 1] for every input",
                        (T::ZERO..=T::ONE).contains(&p),
                    );
                    k.holds(
                        ty,
                        "Blinn-Phong lobe in [0, 1] for every input",
                        (T::ZERO..=T::ONE).contains(&b),
                    );
                    // l + v = v + l exactly, so h and the lobe are bit-identical.
                    k.invariant(
                        ty,
                        same_rgb(
                            "Blinn-Phong reciprocity (l ↔ v)",
                            Rgb::splat(b),
                            Rgb::splat(blinn_phong_lobe(n, halfway(v, l), alpha)),
                            Tolerance::EXACT,
                        ),
                        (n, l, v, a),
                    );
                    let models = [
                        phong(&m, &light, n, l, v),
                        blinn_phong(&m, &light, n, l, v),
                        Shader::<TwoSided, Phong>::shade(
                            &m,
                            &light,
                            &Shader::<TwoSided, Phong>::prepare(l, v),
                            n,
                        ),
                        Shader::<TwoSided, BlinnPhong>::shade(
                            &m,
                            &light,
                            &Shader::<TwoSided, BlinnPhong>::prepare(l, v),
                            n,
                        ),
                    ];
                    for i in models {
                        k.invariant(ty, energy_is_valid(i), (n, l, v, a));
                        k.invariant(ty, bounded_by(i, bound, bound_tol), (n, l, v, a));
                    }
                }
            }
        }
    }

    // Geometry on the unit configurations. |n·r − n·l|: n·l has 3 roundings (≤ 3u), each
    // component of r = 2(n·l)n − l two more on values ≤ 3 in size, and n·r 3 more: ≤ 16u in all,
    // so 8ε. The same budget covers |r| = |l| (one more sqrt) and (n × l)·r = 0.
    let geometry = eps::<T>(8.0);
    for cfg in edge::configs::<T>() {
        let (n, l, v) = (cfg.n, cfg.l, cfg.v);
        k.invariant(ty, reflection_law(n, l, reflect(l, n), geometry), cfg.name);
        k.invariant(ty, reflection_law(n, v, reflect(v, n), geometry), cfg.name);
        k.invariant(ty, halfway_bisects(l, v, halfway(l, v), geometry), cfg.name);
        // Where n·l ≥ 0, two-sided and clamped diffuse agree exactly (|x| = max(0, x) there).
        if n.dot(l) >= T::ZERO {
            k.invariant(
                ty,
                same_rgb(
                    "two-sided equals clamped where n·l ≥ 0",
                    Rgb::splat(lambert(n, l)),
                    Rgb::splat(lambert_two_sided(n, l)),
                    Tolerance::EXACT,
                ),
                cfg.name,
            );
        }
        // Along the edge exponents (ascending), the lobes do not increase; two evaluations each
        // within pow's 1 ulp may be 2 ulps out of order.
        let mut prev: Option<(T, T)> = None;
        for a in exponents {
            let p = phong_lobe(n, l, v, Exponent::new(a).expect("valid"));
            let b = blinn_phong_lobe(n, halfway(l, v), Exponent::new(a).expect("valid"));
            if let Some((pp, pb)) = prev {
                k.invariant(
                    ty,
                    non_increasing_in_exponent(pp, p, Tolerance::ulps(2)),
                    (cfg.name, a),
                );
                k.invariant(
                    ty,
                    non_increasing_in_exponent(pb, b, Tolerance::ulps(2)),
                    (cfg.name, a),
                );
            }
            prev = Some((p, b));
        }
    }
}
