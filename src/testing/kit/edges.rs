//! The kit's deterministic edge set: the same cases on every run, tried before the random ones.

use super::{Case, case};
use crate::edge::{self, Config};
use crate::math::Float;
use crate::{Intensity, Light, Material, Reflectance, Rgb, Vec3};
use std::vec::Vec;

/// The exponents of [`edge_cases`], smallest first (so the first failing case is the simplest).
const EXPONENTS: [f64; 10] = [0.0, 1e-6, 0.5, 1.0, 5.0, 10.0, 100.0, 1e3, 1e4, 1e6];
/// Polar angles of `l` from `n` above the surface, in degrees.
const ABOVE: [f64; 4] = [0.0, 30.0, 60.0, 80.0];
/// Polar angles of `l` at and below the horizon, in degrees.
const AT_OR_BELOW: [f64; 2] = [90.0, 110.0];
/// Azimuths of the plane of incidence, in degrees.
const AZIMUTHS: [f64; 2] = [0.0, 100.0];

/// A unit normal with no zero component (`(0.36, −0.48, 0.8)`, unit in exact arithmetic; each
/// component rounded, so its computed length and cosines round differently from those of `Z`).
fn oblique() -> Vec3<f64> {
    Vec3::new(0.36, -0.48, 0.8)
}

fn narrow<T: Float>(u: Vec3<f64>) -> Vec3<T> {
    Vec3::new(T::from_f64(u.x), T::from_f64(u.y), T::from_f64(u.z))
}

/// `u` turned by `angle` radians towards the unit `w ⊥ u`.
fn turn(u: Vec3<f64>, w: Vec3<f64>, angle: f64) -> Vec3<f64> {
    u * Float::cos(angle) + w * Float::sin(angle)
}

/// Two tangents completing the unit `n` to a right-handed frame.
fn frame(n: Vec3<f64>) -> (Vec3<f64>, Vec3<f64>) {
    let a = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let t = n.cross(a).normalize_or(Vec3::X);
    (t, n.cross(t))
}

fn materials<T: Float>(alpha: f64) -> [(Material<T>, Light<T>); 2] {
    let rgb = |r: f64, g: f64, b: f64| Rgb::new(T::from_f64(r), T::from_f64(g), T::from_f64(b));
    let refl = |c: Rgb<T>| Reflectance::new(c).unwrap_or(Reflectance::ZERO);
    let int = |c: Rgb<T>| Intensity::new(c).unwrap_or(Intensity::ZERO);
    let exponent = crate::Exponent::new(T::from_f64(alpha)).unwrap_or_default();
    let white = Material {
        ambient: refl(rgb(0.2, 0.2, 0.2)),
        diffuse: Reflectance::ONE,
        specular: Reflectance::ONE,
        lobe: exponent,
    };
    let coloured = Material {
        ambient: refl(rgb(0.1, 0.2, 0.3)),
        diffuse: refl(rgb(0.8, 0.4, 0.1)),
        specular: refl(rgb(0.1, 0.5, 0.9)),
        lobe: exponent,
    };
    let white_light = Light {
        ambient: Intensity::ZERO,
        diffuse: int(rgb(1.0, 1.0, 1.0)),
        specular: int(rgb(1.0, 1.0, 1.0)),
    };
    let coloured_light = Light {
        ambient: Intensity::ZERO,
        diffuse: int(rgb(1.0, 0.5, 2.0)),
        specular: int(rgb(2.0, 1.0, 0.5)),
    };
    [(white, white_light), (coloured, coloured_light)]
}

/// The configurations of [`edge_cases`] for exponent `alpha`, built in `f64`.
/// `n`, `l`, `v` and a name.
type Geometry = (Vec3<f64>, Vec3<f64>, Vec3<f64>, &'static str);

fn configs(alpha: f64) -> Vec<Geometry> {
    let width = 1.0 / Float::sqrt(alpha + 1.0);
    let offsets = [1e-3, width, 3.0 * width];
    let mut out = Vec::new();
    for n in [Vec3::Z, oblique()] {
        let (t, b) = frame(n);
        for phi in AZIMUTHS.map(f64::to_radians) {
            let along = t * Float::cos(phi) + b * Float::sin(phi);
            for theta in ABOVE.map(f64::to_radians) {
                let l = turn(n, along, theta);
                let r = crate::reflect(l, n);
                out.push((n, l, r, "edge set: mirror configuration"));
                // Unit vectors perpendicular to r: in the plane of incidence and across it.
                let in_plane = (n - r * n.dot(r)).normalize_or(along);
                let across = r.cross(in_plane);
                for d in offsets {
                    for w in [in_plane, -in_plane, across, -across] {
                        out.push((n, l, turn(r, w, d), "edge set: near the mirror direction"));
                    }
                }
                out.push((n, l, n, "edge set: viewer on the normal"));
                out.push((n, l, l, "edge set: l = v"));
                out.push((n, l, -l, "edge set: l = -v"));
            }
            for theta in AT_OR_BELOW.map(f64::to_radians) {
                let l = turn(n, along, theta);
                let name = "edge set: light at or below the horizon";
                out.push((n, l, crate::reflect(l, n), name));
                out.push((n, l, n, name));
                out.push((n, l, l, name));
            }
        }
    }
    out
}

/// A fixed list of test cases for every check but [`check_energy`](super::check_energy),
/// tried before the random ones by [`run_with_edges`](super::run_with_edges) and the
/// `assert_*` functions, so that what it covers is caught on every run, whatever the seed.
///
/// For each exponent `α` in `0, 1e-6, 0.5, 1, 5, 10, 100, 1e3, 1e4, 1e6`
/// (smallest first, so the first failing case is the simplest), two materials and lights (white
/// `Rd = Rs = 1` under a white light; coloured reflectances under a coloured light, no two
/// channels alike, so a channel mix-up shows), and:
/// - two normals (`Z` and the oblique `(0.36, −0.48, 0.8)`), two planes of incidence, light at
///   `0°, 30°, 60°, 80°` from `n`;
/// - the viewer at the mirror direction `r`, and at `r` turned by `1e-3` rad and by `1` and `3`
///   lobe widths `1/√(α + 1)` in four directions (in the plane of incidence, both ways,
///   and across it): where a lobe is neither 0 nor 1, so a lobe whose axis is tilted, or whose
///   exponent is off, or which is not reciprocal, shows; and in `f32`, mirror configurations
///   whose computed `n·h` or `v·r` rounds to just above 1;
/// - the viewer on `n`, `l = v` (beyond `45°` its `v·r < 0`, so the clamped cosine is exactly 0:
///   `exp(α·ln 0)` is NaN at `α = 0`) and `l = −v`;
/// - light at the horizon (`90°`) and below it (`110°`);
/// - the crate's [`edge::configs`] (grazing at `n·l = ±1e-7`, one angle-ulp from the mirror, …,
///   with `n = Z`).
///
/// Every direction is built in `f64` and rounded to `T`; `other_n` is the other of the two
/// normals. 5 860 cases in all: 10 exponents × 2 materials × (2 normals × 2 planes × (4 angles ×
/// 16 viewers + 2 angles × 3 viewers) + 13 edge configurations).
#[must_use]
pub fn edge_cases<T: Float>() -> Vec<Case<T>> {
    let mut out = Vec::new();
    for alpha in EXPONENTS {
        let configs = configs(alpha);
        for (m, light) in materials::<T>(alpha) {
            for &(n, l, v, name) in &configs {
                let other = if n == Vec3::Z { oblique() } else { Vec3::Z };
                let (n, l, v) = (narrow(n), narrow(l), narrow(v));
                out.push(case(m, light, Config { n, l, v, name }, narrow(other)));
            }
            for c in edge::configs::<T>() {
                out.push(case(m, light, c, narrow(oblique())));
            }
        }
    }
    out
}

/// A fixed list of white-furnace cases for [`check_energy`](super::check_energy), tried
/// before the random [`energy_cases`](super::energy_cases) by
/// [`run_with_edges`](super::run_with_edges) and [`assert_energy`](super::assert_energy).
///
/// The oblique normal `(0.36, −0.48, 0.8)`, light at `0°, 30°, 60°, 85°` from it, `v` the
/// mirror direction, exponents `0, 1, 4, 10, 100, 1e3, 1e4` up to `max_exponent` (smallest
/// first), and one material whose channels are the three corners of energy conservation:
/// `(Rd, Rs) = (0, 1)` in red (pure specular), `(0.5, 0.5)` in green and `(1, 0)` in blue
/// (pure diffuse); white light.
#[must_use]
pub fn energy_edge_cases<T: Float>(max_exponent: f64) -> Vec<Case<T>> {
    let mut out = Vec::new();
    let n = oblique();
    let (t, _) = frame(n);
    let rgb = |r: f64, g: f64, b: f64| Rgb::new(T::from_f64(r), T::from_f64(g), T::from_f64(b));
    for alpha in [0.0, 1.0, 4.0, 10.0, 100.0, 1e3, 1e4] {
        if alpha > max_exponent {
            continue;
        }
        let m = Material {
            ambient: Reflectance::ZERO,
            diffuse: Reflectance::new(rgb(0.0, 0.5, 1.0)).unwrap_or(Reflectance::ZERO),
            specular: Reflectance::new(rgb(1.0, 0.5, 0.0)).unwrap_or(Reflectance::ZERO),
            lobe: crate::Exponent::new(T::from_f64(alpha)).unwrap_or_default(),
        };
        let light = Light::white(T::ONE).unwrap_or_default();
        for theta in [0.0f64, 30.0, 60.0, 85.0] {
            let l = narrow(turn(n, t, theta.to_radians()));
            let nn = narrow(n);
            let c = Config {
                n: nn,
                l,
                v: crate::reflect(l, nn),
                name: "energy edge set",
            };
            out.push(case(m, light, c, nn));
        }
    }
    out
}
