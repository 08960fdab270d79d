//! `nalgebra` interop (feature `nalgebra`, nalgebra 0.33): direct conversions both ways, no
//! `mint` detour.
//!
//! | this crate | nalgebra | how |
//! |---|---|---|
//! | [`Vec3<T>`] | `Vector3<T>` | `From` both ways |
//! | [`Vec3<T>`] | `Point3<T>` (a position) | `From` both ways |
//! | [`Vec3<T>`] | `Unit<Vector3<T>>` (a direction) | `From` to [`Vec3`]; `TryFrom` from it |
//! | [`Rgb<T>`] | `Vector3<T>` (`r, g, b` as `x, y, z`) | `From` both ways |
//!
//! `From` conversions copy the three components unchanged, bit for bit (no normalisation, no
//! validation). `Unit<Vector3<T>>::try_from(Vec3<T>)` normalises with
//! [`Vec3::try_normalize`] (within 7 ulps per component; robust for subnormal and huge
//! vectors) rather than trusting the input, so a `Unit` built this way is unit length to
//! rounding: it fails with [`Error::ZeroVector`] or [`Error::NonFiniteVector`] where there is no
//! direction.
//!
//! ```
//! # #[cfg(feature = "nalgebra")] {
//! use nalgebra::{Point3, Unit, Vector3};
//! use phong::{Light, PointLight, Vec3};
//! let lamp = PointLight::new(Light::<f64>::white(1.0)?, Point3::new(0.0, 0.0, 10.0))?;
//! let n: Vec3<f64> = Vector3::z_axis().into();
//! assert_eq!(lamp.l_at(Point3::origin()), n);
//! let u = Unit::<Vector3<f64>>::try_from(Vec3::new(0.0, 3.0, 4.0))?;
//! assert!((u.y - 0.6).abs() < 1e-15);
//! # }
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! nalgebra is used without its `std` feature and with `libm`, so the `no_std` build works.

use crate::math::Float;
use crate::{Error, Rgb, Vec3};
use nalgebra::{Point3, Scalar, Unit, Vector3};

impl<T: Float + Scalar> From<Vector3<T>> for Vec3<T> {
    #[inline]
    fn from(v: Vector3<T>) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl<T: Float + Scalar> From<Vec3<T>> for Vector3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl<T: Float + Scalar> From<Point3<T>> for Vec3<T> {
    #[inline]
    fn from(p: Point3<T>) -> Self {
        Self::new(p.x, p.y, p.z)
    }
}

impl<T: Float + Scalar> From<Vec3<T>> for Point3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl<T: Float + Scalar> From<Unit<Vector3<T>>> for Vec3<T> {
    #[inline]
    fn from(u: Unit<Vector3<T>>) -> Self {
        Self::new(u.x, u.y, u.z)
    }
}

impl<T: Float + Scalar> TryFrom<Vec3<T>> for Unit<Vector3<T>> {
    type Error = Error;
    /// [`Vec3::try_normalize`], wrapped as a `Unit`.
    #[inline]
    fn try_from(v: Vec3<T>) -> Result<Self, Error> {
        v.try_normalize().map(|u| Unit::new_unchecked(u.into()))
    }
}

impl<T: Float + Scalar> From<Vector3<T>> for Rgb<T> {
    #[inline]
    fn from(v: Vector3<T>) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl<T: Float + Scalar> From<Rgb<T>> for Vector3<T> {
    #[inline]
    fn from(c: Rgb<T>) -> Self {
        Self::new(c.r, c.g, c.b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge;

    fn each<T: Float + Scalar>() {
        let bits = |a: [T; 3]| a.map(Float::to_bits_u64);
        for v in edge::vectors::<T>() {
            let n: Vector3<T> = v.into();
            assert_eq!(bits([n.x, n.y, n.z]), bits(v.to_array()));
            assert_eq!(bits(Vec3::from(n).to_array()), bits(v.to_array()));
            let p: Point3<T> = v.into();
            assert_eq!(bits([p.x, p.y, p.z]), bits(v.to_array()));
            assert_eq!(bits(Vec3::from(p).to_array()), bits(v.to_array()));
            let c = Rgb::new(v.x, v.y, v.z);
            let g: Vector3<T> = c.into();
            assert_eq!(bits(Rgb::from(g).to_array()), bits(c.to_array()));
            // Unit: the same result as try_normalize, bit for bit, and back unchanged.
            match (Unit::<Vector3<T>>::try_from(v), v.try_normalize()) {
                (Ok(u), Ok(w)) => {
                    assert_eq!(bits(Vec3::from(u).to_array()), bits(w.to_array()));
                    // Unit length against an f64 reference norm (7 ulps per component).
                    let len2: f64 = [u.x, u.y, u.z]
                        .iter()
                        .map(|c| c.to_f64() * c.to_f64())
                        .sum();
                    assert!(
                        (len2.sqrt() - 1.0).abs() < 16.0 * T::EPSILON.to_f64(),
                        "{v:?}"
                    );
                }
                // NaN components make the errors unequal under `==`: compare their messages.
                (Err(a), Err(b)) => assert_eq!(std::format!("{a}"), std::format!("{b}")),
                (a, b) => panic!("{v:?}: {a:?} vs {b:?}"),
            }
        }
        let v = Vector3::new(T::ONE, T::TWO, T::HALF);
        assert_eq!(Vec3::from(v), Vec3::new(T::ONE, T::TWO, T::HALF));
        assert_eq!(Rgb::from(v), Rgb::new(T::ONE, T::TWO, T::HALF));
        let y = Unit::new_unchecked(Vector3::new(T::ZERO, T::ONE, T::ZERO));
        assert_eq!(Vec3::from(y), Vec3::Y);
    }

    #[test]
    fn round_trips_bit_for_bit() {
        each::<f32>();
        each::<f64>();
    }
}
