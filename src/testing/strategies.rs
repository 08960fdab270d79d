//! [`proptest`](mod@proptest) strategies for the crate's inputs (feature `proptest`): directions, edge-case
//! scalars and vectors, exponents, reflectances, intensities, materials, lights and whole
//! shading configurations, for `f32` and `f64` alike.
//!
//! The crate's own property tests are built on these; so can a renderer's. Every strategy is
//! generic over the float type `T` ([`Float`]): it samples in `f64` and rounds to `T` once at
//! the end, so both types see the same distributions at their own precision. Edge cases come
//! from [`edge`], the crate's one list of them.
//!
//! **Unit vectors** are the correctly rounded `T` components of an `f64` unit vector (itself
//! normalised to within `3u₆₄` of length 1, `u₆₄ = 2⁻⁵³`), so their length is within
//! [`unit_length_error`] `= u_T + 3u₆₄` of 1, where `u_T = T::EPSILON / 2` is the unit roundoff.
//! Tolerances that assume unit inputs should allow that deviation.
//!
//! ```
//! use phong::{lambert, strategies as s};
//! use proptest::prelude::*;
//!
//! proptest!(|(n in s::unit_vector::<f32>(), l in s::unit_vector::<f32>())| {
//!     let c = lambert(n, l);
//!     prop_assert!((0.0..=1.0).contains(&c));
//! });
//! ```

use crate::edge::{self, Config};
use crate::math::Float;
use crate::{Exponent, Finish, Intensity, Light, Material, Reflectance, Rgb, Vec3, reflect};
use proptest::prelude::*;
use proptest::sample::select;
use std::vec::Vec;

/// How far from 1 the length of a vector from [`unit_vector`] (and the other unit-vector
/// strategies) may be, as a multiple of `T::EPSILON / 2` plus the `f64` normalisation error:
/// `| |v| − 1 | ≤ u_T + 3u₆₄`. Returned in `f64` for the float type `T`.
///
/// Derivation: the `f64` vector `w/|w|` has length within `3u₆₄` of 1 (a sum of three squares,
/// a square root and three divisions, each within `u₆₄`, first order); rounding each component
/// to `T` changes it by at most `u_T` times itself, so the vector by at most `u_T` times its
/// length.
#[must_use]
pub fn unit_length_error<T: Float>() -> f64 {
    T::EPSILON.to_f64() / 2.0 + 3.0 * f64::EPSILON / 2.0
}

fn to_t<T: Float>(v: Vec3<f64>) -> Vec3<T> {
    Vec3::new(T::from_f64(v.x), T::from_f64(v.y), T::from_f64(v.z))
}

fn to_f64<T: Float>(v: Vec3<T>) -> Vec3<f64> {
    Vec3::new(v.x.to_f64(), v.y.to_f64(), v.z.to_f64())
}

/// `w/|w|` in `f64` for a finite non-zero `w` of moderate size (no scaling).
fn unit64(w: Vec3<f64>) -> Vec3<f64> {
    w * (1.0 / Float::sqrt(w.length_squared()))
}

/// Unit vectors in `f64`, uniform on the sphere (Marsaglia 1972: `(x₁, x₂)` uniform in the unit
/// disc gives `(2x₁√(1−s), 2x₂√(1−s), 1 − 2s)` with `s = x₁² + x₂²`).
fn unit64_strategy() -> impl Strategy<Value = Vec3<f64>> {
    (-1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("inside the unit disc", |&(a, b)| {
            let s = a * a + b * b;
            s > 0.0 && s < 1.0
        })
        .prop_map(|(a, b)| {
            let s = a * a + b * b;
            let k = 2.0 * Float::sqrt(1.0 - s);
            unit64(Vec3::new(a * k, b * k, 1.0 - 2.0 * s))
        })
}

/// Unit vectors uniformly distributed on the sphere; length within [`unit_length_error`] of 1.
pub fn unit_vector<T: Float>() -> impl Strategy<Value = Vec3<T>> {
    unit64_strategy().prop_map(to_t::<T>)
}

/// Unit vectors uniformly distributed on the closed hemisphere around `n` (`n·w ≥ 0` in exact
/// arithmetic on the `f64` sample; after rounding to `T`, `n·w` may be below 0 by a few ulps
/// for samples on the horizon). `n` may have any finite non-zero length: only its direction is
/// used. A zero or non-finite `n` gives the whole sphere.
pub fn unit_vector_in_hemisphere<T: Float>(n: Vec3<T>) -> impl Strategy<Value = Vec3<T>> {
    let n = to_f64(n);
    unit64_strategy().prop_map(move |w| to_t::<T>(if n.dot(w) < 0.0 { -w } else { w }))
}

/// Cosines for grazing angles, in `[−1e-6, 1e-6]`: exactly `0`, `±1e-30`, `±1e-7`, `±1e-6`
/// and uniform values in between, both signs equally often.
pub fn grazing_cosine() -> impl Strategy<Value = f64> {
    prop_oneof![
        select(&[0.0, 1e-30, -1e-30, 1e-7, -1e-7, 1e-6, -1e-6][..]),
        -1e-6f64..=1e-6,
    ]
}

/// Unit vectors `l` at a grazing angle to `n`: `n̂·l` is a [`grazing_cosine`] (within `±1e-6`
/// of 0, both signs) in exact arithmetic on the `f64` sample, where `n̂ = n/|n|`; after rounding
/// to `T` the cosine moves by at most about `2u_T`. The tangential part is uniform around `n`.
/// `n` must be finite and non-zero.
pub fn grazing_to<T: Float>(n: Vec3<T>) -> impl Strategy<Value = Vec3<T>> {
    let n = to_f64(n);
    let n = n.try_normalize().unwrap_or(Vec3::Z);
    (unit64_strategy(), grazing_cosine())
        .prop_filter("not parallel to n", move |(w, _)| {
            (*w - n * n.dot(*w)).length_squared() > 1e-6
        })
        .prop_map(move |(w, c)| {
            let t = unit64(w - n * n.dot(w));
            to_t::<T>(n * c + t * Float::sqrt(1.0 - c * c))
        })
}

/// A random unit normal `n` and a unit `l` grazing it ([`grazing_to`]), as `(n, l)`.
pub fn grazing<T: Float>() -> impl Strategy<Value = (Vec3<T>, Vec3<T>)> {
    unit_vector::<T>().prop_flat_map(|n| (Just(n), grazing_to(n)))
}

/// Whole shading configurations of unit vectors (`n`, `l`, `v`), named by what they exercise:
/// independent uniform directions (`"random"`), light and viewer in the hemisphere of `n`
/// (`"both above"`), a grazing light (`"grazing light"`), the viewer at the mirror direction of
/// the light (`"mirror"`), the viewer opposite the light (`"l = -v"`), and every configuration
/// of [`edge::configs`] under its own name.
pub fn config<T: Float>() -> impl Strategy<Value = Config<T>> {
    let cfg = |name: &'static str| move |(n, l, v)| Config { n, l, v, name };
    let random = (unit_vector(), unit_vector(), unit_vector()).prop_map(cfg("random"));
    let above = unit_vector::<T>()
        .prop_flat_map(|n| {
            (
                Just(n),
                unit_vector_in_hemisphere(n),
                unit_vector_in_hemisphere(n),
            )
        })
        .prop_map(cfg("both above"));
    let grazing = (grazing::<T>(), unit_vector())
        .prop_map(|((n, l), v)| (n, l, v))
        .prop_map(cfg("grazing light"));
    let mirror = unit_vector::<T>()
        .prop_flat_map(|n| (Just(n), unit_vector_in_hemisphere(n)))
        .prop_map(|(n, l)| {
            let r = unit64(reflect(to_f64(l), unit64(to_f64(n))));
            (n, l, to_t::<T>(r))
        })
        .prop_map(cfg("mirror"));
    let opposite = (unit_vector::<T>(), unit_vector::<T>())
        .prop_map(|(n, l)| (n, l, -l))
        .prop_map(cfg("l = -v"));
    let edges = select(edge::configs::<T>().collect::<std::vec::Vec<_>>());
    prop_oneof![
        3 => random,
        3 => above,
        2 => grazing,
        2 => mirror,
        1 => opposite,
        1 => edges,
    ]
}

/// Magnitudes log-uniform in `[1e-30, 1e30]`.
pub fn magnitude<T: Float>() -> impl Strategy<Value = T> {
    (-30.0f64..=30.0).prop_map(|e| T::from_f64(Float::powf(10.0f64, e)))
}

/// Positive finite magnitudes log-uniform over the whole range of `T`, from the smallest
/// subnormal to just below `T::MAX`.
pub fn magnitude_full<T: Float>() -> impl Strategy<Value = T> {
    let lo = Float::log2((T::MIN_POSITIVE * T::EPSILON).to_f64());
    let hi = Float::log2(T::MAX.to_f64());
    (lo..hi)
        .prop_map(|e| T::from_f64(Float::powf(2.0f64, e)))
        .prop_filter("finite and non-zero", |m| m.is_finite() && *m > T::ZERO)
}

/// Finite, non-zero, generally non-unit vectors of extreme size: a uniform direction scaled by
/// a [`magnitude`] (`1e-30` to `1e30`); vectors whose components have independent magnitudes
/// over the whole range of `T` (subnormal to near `MAX`, each possibly 0 or negative, not all
/// 0); and the finite non-zero vectors of [`edge::vectors`] (subnormal, `MIN_POSITIVE`, `MAX`).
pub fn extreme_vector<T: Float>() -> impl Strategy<Value = Vec3<T>> {
    let scaled = (unit64_strategy(), -30.0f64..=30.0)
        .prop_map(|(u, e)| to_t::<T>(u * Float::powf(10.0f64, e)))
        .prop_filter("non-zero", |v| *v != Vec3::ZERO);
    let component = prop_oneof![
        1 => Just(T::ZERO),
        4 => (magnitude_full::<T>(), any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m }),
    ];
    let ragged = (component.clone(), component.clone(), component)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
        .prop_filter("non-zero", |v| *v != Vec3::ZERO);
    let edges: Vec<Vec3<T>> = edge::vectors::<T>()
        .filter(|v| v.is_finite() && *v != Vec3::ZERO)
        .collect();
    prop_oneof![2 => scaled, 2 => ragged, 1 => select(edges)]
}

/// The vectors of [`edge::vectors`], all of them: zero, subnormal, huge, infinite and NaN
/// components included.
pub fn edge_vector<T: Float>() -> impl Strategy<Value = Vec3<T>> {
    select(edge::vectors::<T>().collect::<std::vec::Vec<_>>())
}

/// Any vector a caller might pass: unit vectors, [`extreme_vector`]s and [`edge_vector`]s.
/// Evaluation functions must stay total on all of them.
pub fn any_vector<T: Float>() -> impl Strategy<Value = Vec3<T>> {
    prop_oneof![
        2 => unit_vector::<T>(),
        2 => extreme_vector::<T>(),
        1 => edge_vector::<T>(),
    ]
}

/// The scalars of [`edge::scalars`]: `±0`, subnormals, `1 ± ulp`, `±MAX`, `±∞`, NaN, ….
pub fn edge_scalar<T: Float>() -> impl Strategy<Value = T> {
    select(edge::scalars::<T>().collect::<std::vec::Vec<_>>())
}

/// Scalars of every kind: [`edge_scalar`]s, ordinary values uniform in `[−10, 10]`, and
/// signed magnitudes log-uniform over the whole finite range of `T` ([`magnitude_full`]).
pub fn scalar<T: Float>() -> impl Strategy<Value = T> {
    prop_oneof![
        1 => edge_scalar::<T>(),
        2 => (-10.0f64..=10.0).prop_map(T::from_f64),
        1 => (magnitude_full::<T>(), any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m }),
    ]
}

/// Valid exponent values in `[0, 1e6]`: the entries of [`edge::exponents`] up to `1e6`, the
/// [`Finish`] presets (Phong and Blinn-Phong), integers up to 1000, uniform values in
/// `[0, 10]`, and values log-uniform in `[1e-6, 1e6]`.
pub fn exponent_value<T: Float>() -> impl Strategy<Value = T> {
    let million = T::from_f64(1e6);
    let mut listed: Vec<T> = edge::exponents::<T>().filter(|&a| a <= million).collect();
    for f in Finish::ALL {
        listed.push(f.exponent::<T>().get());
        listed.push(f.blinn_phong_exponent::<T>().get());
    }
    prop_oneof![
        2 => select(listed),
        1 => (0u32..=1000).prop_map(|k| T::from_f64(f64::from(k))),
        1 => (0.0f64..=10.0).prop_map(T::from_f64),
        2 => (-6.0f64..=6.0).prop_map(|e| T::from_f64(Float::powf(10.0f64, e))),
    ]
}

/// Validated exponents from [`exponent_value`] (`α ∈ [0, 1e6]`).
pub fn exponent<T: Float>() -> impl Strategy<Value = Exponent<T>> {
    exponent_value::<T>().prop_filter_map("valid exponent", |a| Exponent::new(a).ok())
}

/// Validated exponents over the whole valid domain: [`exponent`] and every entry of
/// [`edge::exponents`], `T::MAX` included.
pub fn any_exponent<T: Float>() -> impl Strategy<Value = Exponent<T>> {
    prop_oneof![
        4 => exponent::<T>(),
        1 => select(edge::exponents::<T>().collect::<std::vec::Vec<_>>())
            .prop_filter_map("valid exponent", |a| Exponent::new(a).ok()),
    ]
}

/// Two exponents from [`exponent`], ordered: `(smaller, larger)` (possibly equal).
pub fn exponent_pair<T: Float>() -> impl Strategy<Value = (Exponent<T>, Exponent<T>)> {
    (exponent::<T>(), exponent::<T>()).prop_map(|(a, b)| if a <= b { (a, b) } else { (b, a) })
}

/// Reflectance channels in `[0, 1]`: `0`, `1`, `1 − ulp`, the smallest subnormal, `0.5`, and
/// uniform values.
pub fn reflectance_channel<T: Float>() -> impl Strategy<Value = T> {
    let listed = [
        T::ZERO,
        T::ONE,
        T::ONE - T::EPSILON * T::HALF,
        T::MIN_POSITIVE * T::EPSILON,
        T::HALF,
    ];
    prop_oneof![
        1 => select(listed.to_vec()),
        3 => (0.0f64..=1.0).prop_map(T::from_f64),
    ]
}

fn rgb<T: Float, S: Strategy<Value = T>>(channel: fn() -> S) -> impl Strategy<Value = Rgb<T>> {
    (channel(), channel(), channel()).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

/// Valid reflectances: three independent [`reflectance_channel`]s.
pub fn reflectance<T: Float>() -> impl Strategy<Value = Reflectance<T>> {
    rgb(reflectance_channel::<T>).prop_filter_map("valid reflectance", |c| Reflectance::new(c).ok())
}

/// Valid materials: independent [`reflectance`]s `Ra`, `Rd`, `Rs` and an [`exponent`] in
/// `[0, 1e6]`.
pub fn material<T: Float>() -> impl Strategy<Value = Material<T>> {
    (
        reflectance::<T>(),
        reflectance::<T>(),
        reflectance::<T>(),
        exponent::<T>(),
    )
        .prop_map(|(ambient, diffuse, specular, exponent)| Material {
            ambient,
            diffuse,
            specular,
            lobe: exponent,
        })
}

/// Ordinary light-intensity channels: `0`, `1`, the smallest subnormal, uniform values in
/// `[0, 10]` and values log-uniform in `[1e-3, 1e3]`.
pub fn intensity_channel<T: Float>() -> impl Strategy<Value = T> {
    prop_oneof![
        1 => select([T::ZERO, T::ONE, T::MIN_POSITIVE * T::EPSILON].to_vec()),
        2 => (0.0f64..=10.0).prop_map(T::from_f64),
        2 => (-3.0f64..=3.0).prop_map(|e| T::from_f64(Float::powf(10.0f64, e))),
    ]
}

/// Light-intensity channels over the whole valid domain: [`intensity_channel`]s, magnitudes
/// up to near `T::MAX` ([`magnitude_full`]) and `T::MAX` itself.
pub fn extreme_intensity_channel<T: Float>() -> impl Strategy<Value = T> {
    prop_oneof![
        3 => intensity_channel::<T>(),
        1 => magnitude_full::<T>(),
        1 => Just(T::MAX),
    ]
}

/// Valid ordinary intensities: three independent [`intensity_channel`]s.
pub fn intensity<T: Float>() -> impl Strategy<Value = Intensity<T>> {
    rgb(intensity_channel::<T>).prop_filter_map("valid intensity", |c| Intensity::new(c).ok())
}

/// Valid intensities up to `T::MAX`: three independent [`extreme_intensity_channel`]s.
pub fn extreme_intensity<T: Float>() -> impl Strategy<Value = Intensity<T>> {
    rgb(extreme_intensity_channel::<T>)
        .prop_filter_map("valid intensity", |c| Intensity::new(c).ok())
}

/// Valid lights with ordinary intensities: independent [`intensity`]s `La`, `Ld`, `Ls`.
pub fn light<T: Float>() -> impl Strategy<Value = Light<T>> {
    (intensity::<T>(), intensity::<T>(), intensity::<T>()).prop_map(
        |(ambient, diffuse, specular)| Light {
            ambient,
            diffuse,
            specular,
        },
    )
}

/// Valid lights with intensities up to `T::MAX`: independent [`extreme_intensity`]s.
pub fn extreme_light<T: Float>() -> impl Strategy<Value = Light<T>> {
    (
        extreme_intensity::<T>(),
        extreme_intensity::<T>(),
        extreme_intensity::<T>(),
    )
        .prop_map(|(ambient, diffuse, specular)| Light {
            ambient,
            diffuse,
            specular,
        })
}

/// A colour channel index, `0` (r), `1` (g) or `2` (b), as [`Rgb::to_array`] orders them.
pub fn channel() -> impl Strategy<Value = usize> {
    0usize..3
}
