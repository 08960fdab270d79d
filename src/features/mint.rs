//! `mint` interop (feature `mint`): conversions to and from [`mint`]'s plain vector types, the
//! common currency of glam, nalgebra and cgmath.
//!
//! - [`Vec3<T>`] ⇄ `mint::Vector3<T>` (a direction or position, component for component) and
//!   `mint::Point3<T>` → [`Vec3<T>`] (a position);
//! - [`Rgb<T>`] ⇄ `mint::Vector3<T>` with `r, g, b` as `x, y, z`: mint has no colour type, and
//!   math crates commonly carry linear RGB in a 3-vector. The conversion is explicit (`From`), so
//!   a colour still cannot be passed where a direction is expected by accident.
//!
//! All conversions copy the three components unchanged (no normalisation, no validation): a
//! converted [`Vec3`] that must be unit length, or an [`Rgb`] that must be a valid
//! [`Reflectance`](crate::Reflectance), is checked where the crate checks it.
//!
//! ```
//! # #[cfg(feature = "mint")] {
//! use phong::Vec3;
//! let m = mint::Vector3 { x: 0.0f32, y: 0.6, z: 0.8 };
//! let n: Vec3<f32> = m.into();
//! assert_eq!(mint::Vector3::from(n), m);
//! # }
//! ```

use crate::math::Float;
use crate::{Rgb, Vec3};

impl<T: Float> From<mint::Vector3<T>> for Vec3<T> {
    #[inline]
    fn from(m: mint::Vector3<T>) -> Self {
        Self::new(m.x, m.y, m.z)
    }
}

impl<T: Float> From<Vec3<T>> for mint::Vector3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        Self {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl<T: Float> From<mint::Point3<T>> for Vec3<T> {
    #[inline]
    fn from(p: mint::Point3<T>) -> Self {
        Self::new(p.x, p.y, p.z)
    }
}

impl<T: Float> From<mint::Vector3<T>> for Rgb<T> {
    #[inline]
    fn from(m: mint::Vector3<T>) -> Self {
        Self::new(m.x, m.y, m.z)
    }
}

impl<T: Float> From<Rgb<T>> for mint::Vector3<T> {
    #[inline]
    fn from(c: Rgb<T>) -> Self {
        Self {
            x: c.r,
            y: c.g,
            z: c.b,
        }
    }
}
