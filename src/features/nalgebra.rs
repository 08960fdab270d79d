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
