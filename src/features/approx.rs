//! `approx` interop (feature `approx`): [`AbsDiffEq`], [`RelativeEq`] and [`UlpsEq`] for
//! [`Vec3`], [`Rgb`], the validated values ([`Reflectance`], [`Intensity`], [`Exponent`]) and
//! the values made of them ([`Material`], [`Light`]), so `assert_relative_eq!` and friends work
//! on them as on glam's and nalgebra's vectors.
//!
//! Each comparison is component-wise (glam's and nalgebra's rule): two values are equal under
//! a tolerance if **every** component is, with `T`'s own `approx` comparison and the same
//! `epsilon`, `max_relative` and `max_ulps` for each component; the defaults are `T`'s
//! (`T::EPSILON` for `epsilon` and `max_relative`, 4 ulps).
//!
//! How this relates to [`tolerance`](crate::tolerance): `approx` covers "within an absolute
//! epsilon", "within a relative error, or an absolute epsilon near zero" and "within `n` ulps,
//! or an absolute epsilon"; [`tolerance`](crate::tolerance) keeps only what `approx` does not
//! express: an acceptance that is *either* `n` ulps *or* `abs + rel·|expected|`, measured
//! against an expected value (asymmetric in the arguments, as an error bound is), with the
//! reason for a rejection ([`Mismatch`](crate::tolerance::Mismatch)) and a ulp distance that
//! counts across zero ([`ulps_between`](crate::tolerance::ulps_between)).
//!
//! ```
//! # #[cfg(feature = "approx")] {
//! use approx::{assert_relative_eq, assert_ulps_eq};
//! use phong::{Rgb, Vec3};
//! let u = Vec3::new(3.0f32, 4.0, 0.0).try_normalize().unwrap();
//! assert_relative_eq!(u, Vec3::new(0.6, 0.8, 0.0));
//! assert_ulps_eq!(Rgb::splat(0.1f64) * 3.0, Rgb::splat(0.3), max_ulps = 1);
//! # }
//! ```

use crate::math::Float;
use crate::{Exponent, Intensity, Light, Material, Reflectance, Rgb, Vec3};
use approx::{AbsDiffEq, RelativeEq, UlpsEq};

/// The three traits for a type whose comparison is the conjunction of its parts' comparisons,
/// each part given as an expression of `a` (self) and `b` (other).
macro_rules! componentwise {
    ($ty:ident, |$a:ident, $b:ident| [$(($pa:expr, $pb:expr)),+ $(,)?]) => {
        impl<T: Float + UlpsEq<Epsilon = T>> AbsDiffEq for $ty<T> {
            type Epsilon = T;
            #[inline]
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            #[inline]
            fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                let ($a, $b) = (self, other);
                true $(&& $pa.abs_diff_eq(&$pb, epsilon))+
            }
        }

        impl<T: Float + UlpsEq<Epsilon = T> + RelativeEq> RelativeEq for $ty<T> {
            #[inline]
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            #[inline]
            fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                let ($a, $b) = (self, other);
                true $(&& $pa.relative_eq(&$pb, epsilon, max_relative))+
            }
        }

        impl<T: Float + UlpsEq<Epsilon = T>> UlpsEq for $ty<T> {
            #[inline]
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }
            #[inline]
            fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                let ($a, $b) = (self, other);
                true $(&& $pa.ulps_eq(&$pb, epsilon, max_ulps))+
            }
        }
    };
}

componentwise!(Vec3, |a, b| [(a.x, b.x), (a.y, b.y), (a.z, b.z)]);
componentwise!(Rgb, |a, b| [(a.r, b.r), (a.g, b.g), (a.b, b.b)]);
componentwise!(Reflectance, |a, b| [(a.rgb(), b.rgb())]);
componentwise!(Intensity, |a, b| [(a.rgb(), b.rgb())]);
componentwise!(Exponent, |a, b| [(a.get(), b.get())]);
componentwise!(Material, |a, b| [
    (a.ambient, b.ambient),
    (a.diffuse, b.diffuse),
    (a.specular, b.specular),
    (a.lobe, b.lobe),
]);
componentwise!(Light, |a, b| [
    (a.ambient, b.ambient),
    (a.diffuse, b.diffuse),
    (a.specular, b.specular),
]);
