//! The reflection vector, in the model's outgoing convention and in the GLSL incident one.

use crate::Vec3;
use crate::math::Float;

/// The mirror direction of `l` about `n`: `r = 2(n·l)n − l`.
///
/// **Coming from GLSL, HLSL or glam:** their `reflect(i, n)` takes `i` pointing *into* the
/// surface and gives `i − 2(n·i)n`; passing `l` there (or GLSL's `i` here) gives the *negated*
/// mirror direction. Their function is [`reflect_incident`].
///
/// Both `l` (towards the light) and `n` point away from the surface, and so does `r`: the
/// angle of incidence equals the angle of reflection, `n·r = n·l` and `|r| = |l|`, and `r` lies
/// in the plane of `n` and `l`. This is pbrt's `Reflect(wo, n)`, not GLSL's `reflect` (see
/// [`reflect_incident`]).
///
/// Preconditions: `n` unit length (not checked; `l` may have any length). Degenerate input:
/// a zero `l` gives the zero vector; `l = n` gives `n` and `l = −n` gives `−n`; for unit `n`
/// the result is finite whenever `|l| ≤ T::MAX/4`; beyond that, and for infinite or NaN
/// components, the result is what IEEE arithmetic gives (a NaN in `l` or `n` makes `r` NaN).
/// Error: each component within a few ulps of `|l|` for unit `n`.
///
/// ```
/// use phong::{reflect, Vec3};
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let l = Vec3::new(0.6f32, 0.0, 0.8);
/// let r = reflect(l, n);
/// assert!((r.x + 0.6).abs() < 1e-6 && (r.z - 0.8).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn reflect<T: Float>(l: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    n * (T::TWO * n.dot(l)) - l
}

/// GLSL's and glam's `reflect`: `i − 2(n·i)n`, where the incident direction `i` points *into*
/// the surface (from the light towards the point).
///
/// Computed as [`reflect`]`(−i, n)`, so `reflect_incident(-l, n) == reflect(l, n)` bit for bit,
/// signed zeros included (negation is exact, and `−(−l) = l`). It equals GLSL's
/// `i − 2(n·i)n` except possibly in the sign of a zero component (a dot product of zeros
/// rounds to `+0` whatever the signs, so `n·(−l)` need not be `−(n·l)` there). Preconditions
/// and degenerate input as for [`reflect`].
///
/// ```
/// use phong::{reflect, reflect_incident, Vec3};
/// let n = Vec3::new(0.0f64, 1.0, 0.0);
/// let l = Vec3::new(0.28f64, 0.96, 0.0);
/// assert_eq!(reflect_incident(-l, n), reflect(l, n));
/// ```
#[doc(alias = "glsl")]
#[doc(alias = "hlsl")]
#[inline]
#[must_use]
pub fn reflect_incident<T: Float>(i: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    reflect(-i, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_about_z() {
        let n = Vec3::<f64>::Z;
        assert_eq!(
            reflect(Vec3::new(1.0, 2.0, 3.0), n),
            Vec3::new(-1.0, -2.0, 3.0)
        );
        assert_eq!(reflect(n, n), n);
        assert_eq!(reflect(-n, n), -n);
        assert_eq!(reflect(Vec3::ZERO, n), Vec3::ZERO);
    }

    #[test]
    fn incident_form_agrees() {
        let n = Vec3::new(0.0f32, 0.6, 0.8);
        let l = Vec3::new(0.48f32, 0.6, 0.64);
        assert_eq!(reflect_incident(-l, n), reflect(l, n));
    }
}
