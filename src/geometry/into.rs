//! [`IntoVec3`]: the one conversion every entry point that takes a direction, a point or a
//! camera position accepts, with a compile error that names the missing Cargo feature.

use crate::Vec3;
use crate::math::Float;

/// A value that goes in where the crate takes a direction, a point or a camera position: the
/// crate's [`Vec3`], `[T; 3]`, `(T, T, T)`, and with their Cargo features glam's `Vec3`, `Vec3A`
/// and `DVec3` (`glam`, `glam034`), nalgebra's `Vector3`, `Point3` and `Unit<Vector3>`
/// (`nalgebra`) and mint's `Vector3` and `Point3` (`mint`).
///
/// The conversion copies the three components unchanged, bit for bit (no normalisation, no
/// validation), as the `From` conversions do; where the crate needs a unit vector it says so
/// and does not check.
///
/// Why a trait of the crate's own rather than `impl Into<Vec3<T>>`: a missing impl of it is a
/// compile error whose message says which feature brings the conversion (the
/// `#[diagnostic::on_unimplemented]` attribute), where `Into` gave an `E0277` about `From`
/// whose help points into the crate's sources. It is implemented for each type explicitly (a
/// blanket impl over `Into` would lose that message), so a vector type of your own converts
/// with a `From<YourType> for Vec3<T>` and one line:
///
/// ```
/// use phong::{IntoVec3, Vec3};
/// struct MyVec([f32; 3]);
/// impl IntoVec3<f32> for MyVec {
///     fn into_vec3(self) -> Vec3<f32> {
///         self.0.into()
///     }
/// }
/// let h = phong::Hit::new(phong::hit::At(MyVec([0.0; 3])), phong::hit::Normal(Vec3::Z),
///     phong::hit::ToViewer([0.0, 0.0, 1.0]));
/// assert_eq!(h.point, Vec3::ZERO);
/// ```
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a vector `phong` takes as a `Vec3<{T}>`",
    label = "expected a direction, point or camera position",
    note = "glam's `Vec3`, `Vec3A` and `DVec3` convert with phong's Cargo feature `glam` (glam 0.30) or `glam034` (glam 0.34); nalgebra's `Vector3`, `Point3` and `Unit<Vector3>` with `nalgebra`; mint's `Vector3` and `Point3` with `mint`",
    note = "arrays `[T; 3]`, tuples `(T, T, T)` and `phong::Vec3<T>` always convert; a type of your own converts once it implements `phong::IntoVec3<T>`"
)]
pub trait IntoVec3<T> {
    /// The three components as a [`Vec3`], unchanged.
    fn into_vec3(self) -> Vec3<T>;
}

impl<T: Float> IntoVec3<T> for Vec3<T> {
    #[inline(always)]
    fn into_vec3(self) -> Vec3<T> {
        self
    }
}

impl<T: Float> IntoVec3<T> for [T; 3] {
    #[inline(always)]
    fn into_vec3(self) -> Vec3<T> {
        Vec3::new(self[0], self[1], self[2])
    }
}

impl<T: Float> IntoVec3<T> for (T, T, T) {
    #[inline(always)]
    fn into_vec3(self) -> Vec3<T> {
        Vec3::new(self.0, self.1, self.2)
    }
}

/// `IntoVec3` by the type's `From` conversion (defined in `src/features/`).
#[allow(unused_macros)]
macro_rules! by_from {
    ($t:ty => $f:ty) => {
        impl IntoVec3<$f> for $t {
            #[inline(always)]
            fn into_vec3(self) -> Vec3<$f> {
                Vec3::from(self)
            }
        }
    };
    (generic $t:ty) => {
        impl<T: Float + nalgebra::Scalar> IntoVec3<T> for $t {
            #[inline(always)]
            fn into_vec3(self) -> Vec3<T> {
                Vec3::from(self)
            }
        }
    };
}

#[cfg(feature = "glam")]
by_from!(glam::Vec3 => f32);
#[cfg(feature = "glam")]
by_from!(glam::Vec3A => f32);
#[cfg(feature = "glam")]
by_from!(glam::DVec3 => f64);
#[cfg(feature = "glam034")]
by_from!(glam034::Vec3 => f32);
#[cfg(feature = "glam034")]
by_from!(glam034::Vec3A => f32);
#[cfg(feature = "glam034")]
by_from!(glam034::DVec3 => f64);
#[cfg(feature = "nalgebra")]
by_from!(generic nalgebra::Vector3<T>);
#[cfg(feature = "nalgebra")]
by_from!(generic nalgebra::Point3<T>);
#[cfg(feature = "nalgebra")]
by_from!(generic nalgebra::Unit<nalgebra::Vector3<T>>);

#[cfg(feature = "mint")]
impl<T: Float> IntoVec3<T> for mint::Vector3<T> {
    #[inline(always)]
    fn into_vec3(self) -> Vec3<T> {
        Vec3::from(self)
    }
}

#[cfg(feature = "mint")]
impl<T: Float> IntoVec3<T> for mint::Point3<T> {
    #[inline(always)]
    fn into_vec3(self) -> Vec3<T> {
        Vec3::from(self)
    }
}
