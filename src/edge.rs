//! The one list of edge-case inputs, reused by the crate's unit tests, its property-test
//! strategies, its fuzz seed corpus and the test kit.
//!
//! Every list is a function of the float type, so `f32` and `f64` get the same classes at their
//! own limits. The classes are documented on each function; the outcome of every public
//! function on every class is in the crate's README ("Edge cases").

use crate::math::Float;
use crate::Vec3;

/// Scalar edge values: `±0`, the smallest and largest subnormals, the smallest normal,
/// `1 − ulp`, `1`, `1 + ulp`, `0.5`, `±1e-30`, `±1e30`, `±MAX`, `±∞` and NaN, with `−1`.
///
/// ```
/// let s = phong::edge::scalars::<f32>();
/// assert!(s.iter().any(|x| x.is_nan()));
/// assert!(s.iter().any(|&x| x > 0.0 && x < f32::MIN_POSITIVE));
/// ```
#[must_use]
pub fn scalars<T: Float>() -> [T; 20] {
    let tiny = T::MIN_POSITIVE * T::EPSILON; // smallest subnormal
    let one_below = T::ONE - T::EPSILON * T::HALF;
    [
        T::ZERO,
        -T::ZERO,
        tiny,
        T::MIN_POSITIVE - tiny, // largest subnormal
        T::MIN_POSITIVE,
        one_below,
        T::ONE,
        T::ONE + T::EPSILON,
        T::HALF,
        -T::ONE,
        T::from_f64(1e-30),
        T::from_f64(-1e-30),
        T::from_f64(1e30),
        T::from_f64(-1e30),
        T::MAX,
        -T::MAX,
        T::INFINITY,
        -T::INFINITY,
        T::NAN,
        -tiny,
    ]
}

/// Specular exponents at the edges of the domain: `0`, `1e-6`, `0.5`, `1`, `10`, `1e4`, `1e6`,
/// `1e30` and `MAX` (all valid: finite and `≥ 0`).
#[must_use]
pub fn exponents<T: Float>() -> [T; 9] {
    [
        T::ZERO,
        T::from_f64(1e-6),
        T::HALF,
        T::ONE,
        T::from_f64(10.0),
        T::from_f64(1e4),
        T::from_f64(1e6),
        T::from_f64(1e30),
        T::MAX,
    ]
}

/// Valid reflectance channels at the edges of `[0, 1]`: `0`, the smallest subnormal, the
/// smallest normal, `1e-30`, `0.5`, `1 − ulp` and `1`.
#[must_use]
pub fn reflectances<T: Float>() -> [T; 7] {
    [
        T::ZERO,
        T::MIN_POSITIVE * T::EPSILON,
        T::MIN_POSITIVE,
        T::from_f64(1e-30),
        T::HALF,
        T::ONE - T::EPSILON * T::HALF,
        T::ONE,
    ]
}

/// Valid light-intensity channels at the edges of "finite and `≥ 0`": `0`, the smallest
/// subnormal, `1`, `1e30`, `MAX / 4` and `MAX` (where a full model's sum `Ia + Id + Is` would
/// overflow).
#[must_use]
pub fn intensities<T: Float>() -> [T; 6] {
    [
        T::ZERO,
        T::MIN_POSITIVE * T::EPSILON,
        T::ONE,
        T::from_f64(1e30),
        T::MAX * T::HALF * T::HALF,
        T::MAX,
    ]
}

/// Vectors of extreme magnitude and with special components: zero, subnormal, tiny, huge,
/// `MAX`, mixed subnormal and mixed huge-and-tiny components, one just short of unit length,
/// infinite and NaN components, next to the three unit axes.
#[must_use]
pub fn vectors<T: Float>() -> [Vec3<T>; 18] {
    let tiny = T::MIN_POSITIVE * T::EPSILON;
    [
        Vec3::ZERO,
        Vec3::new(-T::ZERO, T::ZERO, -T::ZERO),
        Vec3::X,
        -Vec3::Y,
        Vec3::Z,
        Vec3::new(tiny, T::ZERO, T::ZERO),
        Vec3::splat(T::MIN_POSITIVE),
        Vec3::new(T::from_f64(1e-30), T::from_f64(-1e-30), T::ZERO),
        Vec3::new(T::from_f64(1e30), T::ZERO, T::from_f64(1e30)),
        Vec3::splat(T::MAX),
        Vec3::new(-T::MAX, T::MAX, T::ONE),
        Vec3::new(tiny, -tiny, tiny * T::from_f64(3.0)),
        Vec3::new(T::MIN_POSITIVE - tiny, T::ZERO, -(T::MIN_POSITIVE - tiny)),
        Vec3::new(T::from_f64(1e30), T::from_f64(1e-30), tiny),
        Vec3::new(T::ONE - T::EPSILON * T::HALF, T::ZERO, T::ZERO),
        Vec3::new(T::INFINITY, T::ZERO, T::ZERO),
        Vec3::new(T::ONE, T::NAN, T::ZERO),
        Vec3::new(T::INFINITY, -T::INFINITY, T::NAN),
    ]
}

/// A shading configuration: unit normal `n`, unit `l` towards the light, unit `v` towards the
/// viewer, and what it exercises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config<T> {
    /// The surface normal.
    pub n: Vec3<T>,
    /// Towards the light.
    pub l: Vec3<T>,
    /// Towards the viewer.
    pub v: Vec3<T>,
    /// What the configuration exercises.
    pub name: &'static str,
}

/// Unit-vector configurations at the edges of the model: `l = v = n`, `l = −v`, `l = −n`,
/// grazing light with `n·l = ±1e-7` and `n·l = 0`, the exact mirror configuration, near-mirror
/// configurations one angle-ulp off, viewer below the surface, the grazing mirror
/// configuration (light and viewer both at `n·l = n·v = 1e-7`, on opposite sides: the bare lobes
/// are 1 there, so the full models' cut at `n·l = 0` is a step), `l = v` at grazing, and
/// `v = −n`.
#[must_use]
pub fn configs<T: Float>() -> [Config<T>; 13] {
    let n = Vec3::Z;
    let graze = |c: f64| Vec3::new(T::from_f64((1.0 - c * c).sqrt()), T::ZERO, T::from_f64(c));
    let (s, c) = (T::from_f64(0.6), T::from_f64(0.8));
    let l = Vec3::new(s, T::ZERO, c);
    let mirror = Vec3::new(-s, T::ZERO, c);
    // One step of the cosine below 1: the smallest angle the type can tell from zero.
    let near = |sign: f64| {
        let z = T::ONE - T::EPSILON * T::HALF;
        let x = (T::ONE - z * z).sqrt();
        Vec3::new(x * T::from_f64(sign), T::ZERO, z)
    };
    let mirror_of = |u: Vec3<T>| Vec3::new(-u.x, -u.y, u.z);
    let cfg = |n, l, v, name| Config { n, l, v, name };
    [
        cfg(n, n, n, "l = v = n"),
        cfg(n, l, -l, "l = -v"),
        cfg(n, -n, n, "l = -n"),
        cfg(n, graze(1e-7), n, "grazing light, n.l = +1e-7"),
        cfg(n, graze(-1e-7), n, "grazing light, n.l = -1e-7"),
        cfg(n, graze(0.0), mirror, "grazing light, n.l = 0"),
        cfg(n, l, mirror, "mirror configuration"),
        cfg(
            n,
            near(1.0),
            near(-1.0),
            "near mirror, one angle-ulp from n",
        ),
        cfg(n, near(1.0), n, "light one angle-ulp from n, viewer on n"),
        cfg(n, l, Vec3::new(T::ZERO, s, -c), "viewer below the surface"),
        cfg(
            n,
            graze(1e-7),
            mirror_of(graze(1e-7)),
            "grazing mirror, n.l = n.v = 1e-7",
        ),
        cfg(n, graze(1e-7), graze(1e-7), "l = v at grazing"),
        cfg(n, n, -n, "v = -n"),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_are_what_they_say() {
        let s = scalars::<f32>();
        assert_eq!(s[2].to_bits(), 1, "smallest subnormal");
        assert_eq!(s[3].to_bits(), 0x007f_ffff, "largest subnormal");
        assert_eq!(s[5].to_bits(), 1.0f32.to_bits() - 1, "1 - ulp");
        assert_eq!(s[7].to_bits(), 1.0f32.to_bits() + 1, "1 + ulp");
        let d = scalars::<f64>();
        assert_eq!(d[2].to_bits(), 1);
        assert_eq!(d[5].to_bits(), 1.0f64.to_bits() - 1);
    }

    #[test]
    fn configs_are_unit_and_grazing_as_named() {
        for c in configs::<f64>() {
            for u in [c.n, c.l, c.v] {
                assert!(
                    (u.length_squared() - 1.0).abs() < 4.0 * f64::EPSILON,
                    "{}",
                    c.name
                );
            }
        }
        let g = configs::<f32>()[3];
        assert!((g.n.dot(g.l) - 1e-7).abs() < 1e-12);
        let g = configs::<f32>()[4];
        assert!((g.n.dot(g.l) + 1e-7).abs() < 1e-12);
        let g = configs::<f64>()[10];
        assert!((g.n.dot(g.v) - 1e-7).abs() < 1e-15 && (g.l.dot(g.v) + 1.0).abs() < 1e-13);
    }

    #[test]
    fn value_lists_are_valid() {
        for r in reflectances::<f32>() {
            assert!(crate::Reflectance::new([r; 3]).is_ok(), "{r}");
        }
        for i in intensities::<f64>() {
            assert!(crate::Intensity::new([i; 3]).is_ok(), "{i}");
        }
        for a in exponents::<f32>() {
            assert!(crate::Exponent::new(a).is_ok(), "{a}");
        }
        assert_eq!(reflectances::<f32>()[5].to_bits(), 1.0f32.to_bits() - 1);
    }
}
