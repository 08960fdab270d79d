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
    reflect, BlinnPhong, Exponent, Float, Intensity, Light, Material, Phong, Reflectance, Rgb,
    Shader, TwoSided,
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

/// The hand-derived reference cases, shared with the host tests (`phong-support`).
fn reference<T: Float>(k: &mut Kit, ty: &str) {
    phong_support::hand::run::<T>(&mut Typed { kit: k, ty });
}

/// The kit with the float type's name, as the shared cases report to it.
struct Typed<'a> {
    kit: &'a mut Kit,
    ty: &'a str,
}

impl phong_support::hand::Report for Typed<'_> {
    fn close<T: Float>(&mut self, name: &str, got: T, want: T, tol: Tolerance) {
        self.kit.close(self.ty, name, got, want, tol);
    }
    fn holds(&mut self, name: &str, ok: bool) {
        self.kit.holds(self.ty, name, ok);
    }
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
    for a in exponents.clone() {
        let m = Material::new(ra, rd, rs, a).expect("valid");
        let alpha = m.lobe;
        for n in vectors.clone() {
            for l in vectors.clone() {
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
                for v in vectors.clone() {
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
        for a in exponents.clone() {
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
