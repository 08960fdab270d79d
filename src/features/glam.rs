//! `glam` interop (features `glam` for glam 0.30 and `glam034` for glam 0.34): direct `From`
//! conversions both ways, no `mint` detour.
//!
//! | this crate | glam |
//! |---|---|
//! | [`Vec3<f32>`] | `Vec3`, `Vec3A` |
//! | [`Vec3<f64>`] | `DVec3` |
//! | [`Rgb<f32>`] | `Vec3`, `Vec3A` (`r, g, b` as `x, y, z`) |
//! | [`Rgb<f64>`] | `DVec3` |
//!
//! Every conversion copies the three components unchanged, bit for bit (no normalisation, no
//! validation; `−0`, NaN and infinities included): a converted [`Vec3`] that must be unit
//! length, or an [`Rgb`] that must be a valid [`Reflectance`](crate::Reflectance), is checked
//! where the crate checks it. A colour is carried in a glam vector because glam has no colour
//! type; the conversion is explicit, so a colour still cannot be passed where a direction is
//! expected by accident.
//!
//! The entry points that take directions and positions (`DirectionalLight::new`, `PointLight::new`, …)
//! accept `impl Into<Vec3<T>>`, so glam values go in directly:
//!
//! ```
//! # #[cfg(feature = "glam")] {
//! use phong::{DirectionalLight, Light, Vec3};
//! let sun = DirectionalLight::new(Light::<f32>::white(1.0)?, glam::Vec3::new(0.0, 1.0, 1.0))?;
//! let l: glam::Vec3 = sun.l().into();
//! assert!((l.length() - 1.0).abs() < 1e-6);
//! let n: Vec3<f64> = glam::DVec3::Z.into();
//! assert_eq!(n, Vec3::Z);
//! # }
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! glam is used without its `std` feature and with `nostd-libm`, so the `no_std` build works;
//! a program that enables glam's `std` itself keeps glam's std math.

use crate::{Rgb, Vec3};

/// The conversions for one glam version, named by its crate path.
macro_rules! glam_conversions {
    ($glam:ident) => {
        impl From<$glam::Vec3> for Vec3<f32> {
            #[inline]
            fn from(v: $glam::Vec3) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<Vec3<f32>> for $glam::Vec3 {
            #[inline]
            fn from(v: Vec3<f32>) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<$glam::Vec3A> for Vec3<f32> {
            #[inline]
            fn from(v: $glam::Vec3A) -> Self {
                Self::from(v.to_array())
            }
        }

        impl From<Vec3<f32>> for $glam::Vec3A {
            #[inline]
            fn from(v: Vec3<f32>) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<$glam::DVec3> for Vec3<f64> {
            #[inline]
            fn from(v: $glam::DVec3) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<Vec3<f64>> for $glam::DVec3 {
            #[inline]
            fn from(v: Vec3<f64>) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<$glam::Vec3> for Rgb<f32> {
            #[inline]
            fn from(v: $glam::Vec3) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<Rgb<f32>> for $glam::Vec3 {
            #[inline]
            fn from(c: Rgb<f32>) -> Self {
                Self::new(c.r, c.g, c.b)
            }
        }

        impl From<$glam::Vec3A> for Rgb<f32> {
            #[inline]
            fn from(v: $glam::Vec3A) -> Self {
                Self::from(v.to_array())
            }
        }

        impl From<Rgb<f32>> for $glam::Vec3A {
            #[inline]
            fn from(c: Rgb<f32>) -> Self {
                Self::new(c.r, c.g, c.b)
            }
        }

        impl From<$glam::DVec3> for Rgb<f64> {
            #[inline]
            fn from(v: $glam::DVec3) -> Self {
                Self::new(v.x, v.y, v.z)
            }
        }

        impl From<Rgb<f64>> for $glam::DVec3 {
            #[inline]
            fn from(c: Rgb<f64>) -> Self {
                Self::new(c.r, c.g, c.b)
            }
        }
    };
}

#[cfg(feature = "glam")]
glam_conversions!(glam);
#[cfg(feature = "glam034")]
glam_conversions!(glam034);
