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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge;

    #[test]
    fn vec3_round_trips_bit_for_bit() {
        // Includes -0, NaN and infinities: the conversion must copy, not compute.
        for v in edge::vectors::<f32>() {
            let m: mint::Vector3<f32> = v.into();
            assert_eq!(
                [m.x, m.y, m.z].map(f32::to_bits),
                v.to_array().map(f32::to_bits)
            );
            let back: Vec3<f32> = m.into();
            assert_eq!(
                back.to_array().map(f32::to_bits),
                v.to_array().map(f32::to_bits)
            );
        }
        let p = mint::Point3 {
            x: 1.0f64,
            y: -2.0,
            z: 3.0,
        };
        assert_eq!(Vec3::from(p), Vec3::new(1.0, -2.0, 3.0));
    }

    #[test]
    fn rgb_maps_r_g_b_to_x_y_z() {
        let c = Rgb::new(0.25f64, 0.5, 1.0);
        let m: mint::Vector3<f64> = c.into();
        assert_eq!((m.x, m.y, m.z), (0.25, 0.5, 1.0));
        assert_eq!(Rgb::from(m), c);
    }
}
