//! Lambert's cosine law: the clamped and two-sided cosines and the diffuse term.

use crate::math::Float;
use crate::{Intensity, Reflectance, Rgb, Vec3};
use core::fmt::Debug;

/// The clamped Lambert cosine `max(0, n·l)`, limited to `[0, 1]`.
///
/// Preconditions: `n` and `l` unit length (not checked). For any input the result is finite
/// and in `[0, 1]`: a cosine that rounding (or non-unit input) pushes above 1 gives 1, a NaN
/// dot product (NaN component, or `∞·0`) gives 0, `+∞` gives 1. Continuous across grazing
/// (`n·l = 0`). Error: that of the dot product, at most `3ε` absolute for unit inputs.
///
/// ```
/// use phong::{lambert, Vec3};
/// let n = Vec3::new(0.0f64, 0.0, 1.0);
/// // A light 60° from the normal: cos 60° = 1/2.
/// let l = Vec3::new(0.75f64.sqrt(), 0.0, 0.5);
/// assert!((lambert(n, l) - 0.5).abs() < 1e-15);
/// assert_eq!(lambert(n, -l), 0.0);
/// ```
#[inline]
#[must_use]
pub fn lambert<T: Float>(n: Vec3<T>, l: Vec3<T>) -> T {
    Clamped::cosine(n.dot(l))
}

/// The two-sided Lambert cosine `|n·l|`, limited to `[0, 1]`: a light behind the surface
/// lights it as its mirror image in front would.
///
/// Equal to [`lambert`] where `n·l ≥ 0`, and unchanged by `n → −n`. Degenerate input as for
/// [`lambert`] (NaN gives 0, `±∞` gives 1).
///
/// ```
/// use phong::{lambert_two_sided, Vec3};
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let behind = Vec3::new(0.0f32, 0.6, -0.8);
/// assert!((lambert_two_sided(n, behind) - 0.8).abs() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn lambert_two_sided<T: Float>(n: Vec3<T>, l: Vec3<T>) -> T {
    TwoSided::cosine(n.dot(l))
}

/// The diffuse term `Id = Rd·Ld·max(0, n·l)`, per channel.
///
/// Finite and in `[0, Rd·Ld]` per channel for every input, by [`lambert`]'s clamp.
///
/// ```
/// use phong::{diffuse, Intensity, Reflectance, Rgb, Vec3};
/// let rd = Reflectance::new([1.0f32, 0.5, 0.0]).unwrap();
/// let ld = Intensity::new([1.0f32; 3]).unwrap();
/// let n = Vec3::new(0.0, 0.0, 1.0);
/// assert_eq!(diffuse(rd, ld, n, n), Rgb::new(1.0, 0.5, 0.0));
/// ```
#[inline]
#[must_use]
pub fn diffuse<T: Float>(rd: Reflectance<T>, ld: Intensity<T>, n: Vec3<T>, l: Vec3<T>) -> Rgb<T> {
    Clamped::diffuse(rd, ld, n.dot(l))
}

/// The two-sided diffuse term `Rd·Ld·|n·l|`, per channel. As [`diffuse`], with
/// [`lambert_two_sided`]'s cosine.
#[inline]
#[must_use]
pub fn diffuse_two_sided<T: Float>(
    rd: Reflectance<T>,
    ld: Intensity<T>,
    n: Vec3<T>,
    l: Vec3<T>,
) -> Rgb<T> {
    TwoSided::diffuse(rd, ld, n.dot(l))
}

/// A choice of diffuse term, made by type: [`Clamped`], [`TwoSided`] or [`NoDiffuse`].
pub trait Diffuse: Copy + Default + Debug + PartialEq + Send + Sync + 'static {
    /// Whether the term is present; a scene with `PRESENT = false` evaluates and links nothing
    /// of it.
    const PRESENT: bool;

    /// Whether [`Diffuse::cosine`] is `+0` wherever `n·l ≤ 0` or NaN, so that a pixel facing
    /// away from a light gets only the light's ambient part (the specular part is 0 there in
    /// every model): `true` for [`Clamped`] and [`NoDiffuse`], `false` by default and for
    /// [`TwoSided`]. The point-light batches then leave out the geometry of a chunk of pixels
    /// that all face away.
    const ZERO_FACING_AWAY: bool = false;

    /// The cosine factor from `n·l`, in `[0, 1]` for every input.
    fn cosine<T: Float>(n_dot_l: T) -> T;

    /// `Rd·Ld·cosine(n·l)`, per channel; black without evaluating anything where the term is
    /// absent.
    #[inline]
    #[must_use]
    fn diffuse<T: Float>(rd: Reflectance<T>, ld: Intensity<T>, n_dot_l: T) -> Rgb<T> {
        if Self::PRESENT {
            rd.rgb() * ld.rgb() * Self::cosine(n_dot_l)
        } else {
            Rgb::BLACK
        }
    }
}

/// Clamped Lambert diffuse, `max(0, n·l)`: see [`lambert`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Clamped;

/// Two-sided Lambert diffuse, `|n·l|`: see [`lambert_two_sided`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct TwoSided;

/// No diffuse term at all (an ambient-only or specular-only scene).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NoDiffuse;

impl Diffuse for Clamped {
    const PRESENT: bool = true;
    const ZERO_FACING_AWAY: bool = true;
    #[inline]
    fn cosine<T: Float>(n_dot_l: T) -> T {
        n_dot_l.clamp01()
    }
}

impl Diffuse for TwoSided {
    const PRESENT: bool = true;
    #[inline]
    fn cosine<T: Float>(n_dot_l: T) -> T {
        n_dot_l.abs().clamp01()
    }
}

impl Diffuse for NoDiffuse {
    const PRESENT: bool = false;
    const ZERO_FACING_AWAY: bool = true;
    #[inline]
    fn cosine<T: Float>(_: T) -> T {
        T::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_derived_cosines() {
        let n = Vec3::<f64>::Z;
        // 3-4-5 triangle: cos = 4/5 exactly representable up to rounding of 0.8.
        assert_eq!(lambert(n, Vec3::new(0.6, 0.0, 0.8)), 0.8);
        assert_eq!(lambert(n, Vec3::new(0.6, 0.0, -0.8)), 0.0);
        assert_eq!(lambert_two_sided(n, Vec3::new(0.6, 0.0, -0.8)), 0.8);
        assert_eq!(lambert(n, Vec3::X), 0.0);
        assert_eq!(lambert(n, n * 2.0), 1.0, "non-unit input is clamped to 1");
    }

    #[test]
    fn non_finite_inputs_are_bounded() {
        let n = Vec3::new(f32::INFINITY, 0.0, 0.0);
        assert_eq!(lambert(n, Vec3::X), 1.0);
        assert_eq!(lambert(n, Vec3::Y), 0.0, "inf * 0 = NaN clamps to 0");
        assert_eq!(lambert_two_sided(-n, Vec3::X), 1.0);
        assert_eq!(lambert(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::X), 0.0);
    }

    /// `ZERO_FACING_AWAY` holds where it is claimed: `+0` (the bits) from every `n·l ≤ 0`
    /// and NaN; and it is not claimed for the two-sided term, which is not 0 there.
    #[test]
    fn zero_facing_away_where_claimed() {
        fn zero_below<D: Diffuse>() -> bool {
            [
                0.0f32,
                -0.0,
                -1e-45,
                -f32::MIN_POSITIVE,
                -0.5,
                -1.0,
                -3.0,
                f32::NEG_INFINITY,
                f32::NAN,
            ]
            .into_iter()
            .all(|x| D::cosine(x).to_bits() == 0 && D::cosine(f64::from(x)).to_bits() == 0)
        }
        assert!(Clamped::ZERO_FACING_AWAY && zero_below::<Clamped>());
        assert!(NoDiffuse::ZERO_FACING_AWAY && zero_below::<NoDiffuse>());
        assert!(!TwoSided::ZERO_FACING_AWAY && !zero_below::<TwoSided>());
    }

    #[test]
    fn absent_diffuse_is_black() {
        let one = Reflectance::<f32>::ONE;
        let i = Intensity::new([1.0f32; 3]).unwrap();
        assert_eq!(NoDiffuse::diffuse(one, i, 1.0), Rgb::BLACK);
        assert_eq!(Clamped::diffuse(one, i, 0.5), Rgb::splat(0.5));
    }
}
