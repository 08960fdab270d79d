//! Compile-time checked values for `static` and `const` tables (materials kept in flash):
//! [`reflectance!`](crate::reflectance!), [`intensity!`](crate::intensity!) and
//! [`exponent!`](crate::exponent!). Each checks its arguments in an inline `const` block, so an
//! invalid constant is a compile error, and builds the value with no run-time check. With the
//! named fields of [`Material`](crate::Material) and [`Light`](crate::Light), a table entry
//! cannot swap its colours:
//!
//! ```
//! use phong::{exponent, intensity, reflectance, Light, Material};
//! static RED_PLASTIC: Material<f32> = Material {
//!     ambient: reflectance!(0.1, 0.0, 0.0),
//!     diffuse: reflectance!(0.8, 0.1, 0.1),
//!     specular: reflectance!(0.4),
//!     lobe: exponent!(30.0),
//! };
//! const SUN: Light<f64> = Light {
//!     ambient: intensity!(0.0),
//!     diffuse: intensity!(1.0, 0.95, 0.9),
//!     specular: intensity!(1.0),
//! };
//! assert_eq!(RED_PLASTIC.diffuse.rgb().r, 0.8);
//! assert_eq!(SUN.diffuse.rgb().b, 0.9);
//! ```
//!
//! An out-of-range value does not compile:
//!
//! ```compile_fail
//! static BAD: phong::Reflectance<f32> = phong::reflectance!(0.5, 1.5, 0.0);
//! ```
//! ```compile_fail
//! const BAD: phong::Exponent<f64> = phong::exponent!(-1.0);
//! ```
//! ```compile_fail
//! const BAD: phong::Intensity<f32> = phong::intensity!(1.0, f32::NAN, 0.0);
//! ```
//!
//! The arguments must be constant expressions (literals, `const` items, arithmetic on them);
//! for values known only at run time use the checking constructors ([`Reflectance::new`],
//! [`Reflectance::saturating`], [`Intensity::new`], [`Exponent::new`]).
//!
//! **The check's type.** An unsuffixed literal is checked as an `f64` and then stored as the
//! table's `T`. Every `f64` in `[0, 1]` rounds to an `f32` in `[0, 1]`, so that is exact for
//! reflectances; intensities and exponents must in addition be at most `f32::MAX`
//! (3.4028235·10³⁸), so that the same literal is valid, and finite, as `f32` and `f64`.
//!
//! Why macros and not `const fn`: a `const fn` that compares floats needs Rust 1.82, one newer
//! than this crate's minimum (1.81); an inline `const` block compares floats on 1.79 and later.
//!
//! [`Reflectance::new`]: crate::Reflectance::new
//! [`Reflectance::saturating`]: crate::Reflectance::saturating
//! [`Intensity::new`]: crate::Intensity::new
//! [`Exponent::new`]: crate::Exponent::new

/// A [`Reflectance`](crate::Reflectance) checked at compile time: `reflectance!(r, g, b)`, or
/// `reflectance!(c)` for a grey `(c, c, c)`. Each channel must be a constant in `[0, 1]` (not
/// NaN); anything else is a compile error. See [the module](crate::constants) for an example.
#[macro_export]
macro_rules! reflectance {
    ($c:expr $(,)?) => {
        $crate::reflectance!($c, $c, $c)
    };
    ($r:expr, $g:expr, $b:expr $(,)?) => {{
        const {
            assert!(
                ($r) >= 0.0 && ($r) <= 1.0,
                "reflectance (r) outside [0, 1] or NaN"
            );
            assert!(
                ($g) >= 0.0 && ($g) <= 1.0,
                "reflectance (g) outside [0, 1] or NaN"
            );
            assert!(
                ($b) >= 0.0 && ($b) <= 1.0,
                "reflectance (b) outside [0, 1] or NaN"
            );
        }
        $crate::Reflectance::__checked_at_compile_time($crate::Rgb::new($r, $g, $b))
    }};
}

/// An [`Intensity`](crate::Intensity) checked at compile time: `intensity!(r, g, b)`, or
/// `intensity!(c)` for `(c, c, c)`. Each channel must be a constant in `[0, f32::MAX]` (finite,
/// not negative, not NaN); anything else is a compile error. `-0.0` is rejected rather than
/// stored as `+0` (write `0.0`).
#[macro_export]
macro_rules! intensity {
    ($c:expr $(,)?) => {
        $crate::intensity!($c, $c, $c)
    };
    ($r:expr, $g:expr, $b:expr $(,)?) => {{
        const {
            assert!(
                ($r) >= 0.0 && ($r) <= 3.402_823_5e38 && (1.0 / ($r)) > 0.0,
                "intensity (r) negative, -0, above f32::MAX or NaN"
            );
            assert!(
                ($g) >= 0.0 && ($g) <= 3.402_823_5e38 && (1.0 / ($g)) > 0.0,
                "intensity (g) negative, -0, above f32::MAX or NaN"
            );
            assert!(
                ($b) >= 0.0 && ($b) <= 3.402_823_5e38 && (1.0 / ($b)) > 0.0,
                "intensity (b) negative, -0, above f32::MAX or NaN"
            );
        }
        $crate::Intensity::__checked_at_compile_time($crate::Rgb::new($r, $g, $b))
    }};
}

/// An [`Exponent`](crate::Exponent) checked at compile time: the constant must lie in
/// `[0, f32::MAX]` (not NaN, not `-0.0`); anything else is a compile error.
#[macro_export]
macro_rules! exponent {
    ($alpha:expr $(,)?) => {{
        const {
            assert!(
                ($alpha) >= 0.0 && ($alpha) <= 3.402_823_5e38 && (1.0 / ($alpha)) > 0.0,
                "exponent negative, -0, above f32::MAX or NaN"
            );
        }
        $crate::Exponent::__checked_at_compile_time($alpha)
    }};
}

#[cfg(test)]
mod tests {
    use crate::{Exponent, Intensity, Light, Material, Reflectance, Rgb};

    const F: f32 = 0.25;
    static M: Material<f32> = Material {
        ambient: reflectance!(0.0),
        diffuse: reflectance!(1.0, 0.5, F),
        specular: reflectance!(F * 2.0, 0.0, 1.0),
        lobe: exponent!(0.0),
    };

    /// The macros build exactly what the checking constructors build.
    #[test]
    fn same_values_as_the_checking_constructors() {
        assert_eq!(M.diffuse, Reflectance::new([1.0f32, 0.5, 0.25]).unwrap());
        assert_eq!(M.specular, Reflectance::new([0.5f32, 0.0, 1.0]).unwrap());
        assert_eq!(M.lobe, Exponent::new(0.0f32).unwrap());
        let l: Light<f64> = Light {
            ambient: intensity!(0.0),
            diffuse: intensity!(3.402_823_5e38, 1.0, 1e-300),
            specular: intensity!(2.0),
        };
        assert_eq!(
            l.diffuse,
            Intensity::new([3.402_823_5e38f64, 1.0, 1e-300]).unwrap()
        );
        assert_eq!(l.specular.rgb(), Rgb::splat(2.0));
        let e: Exponent<f32> = exponent!(3.402_823_5e38);
        assert_eq!(e.get(), f32::MAX);
    }
}
