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
//! **Lights.** [`directional!`](crate::directional!), [`point_light!`](crate::point_light!)
//! (with any falloff, [`gl!`](crate::gl!) for OpenGL's) and [`spot!`](crate::spot!) build the
//! light kinds the same way, from a constant [`Light`](crate::Light):
//!
//! ```
//! use phong::{directional, gl, intensity, point_light, spot, InverseSquare, Light};
//! use phong::{DirectionalLight, Gl, PointLight, Spot};
//! const WHITE: Light<f32> = Light {
//!     ambient: intensity!(0.0),
//!     diffuse: intensity!(1.0),
//!     specular: intensity!(1.0),
//! };
//! static SUN: DirectionalLight<f32> = directional!(WHITE, [0.0, 3.0, 4.0]);
//! static LAMP: PointLight<f32, InverseSquare> = point_light!(WHITE, [0.0, 2.0, 1.0], InverseSquare);
//! static BULB: PointLight<f32, Gl<f32>> = point_light!(WHITE, [1.0, 2.0, 0.0], gl!(1.0, 0.09, 0.032));
//! static DESK: Spot<f32> = spot!(point_light!(WHITE, [0.0, 3.0, 0.0]), [0.0, -1.0, 0.0], 0.3, 0.5);
//! assert_eq!(SUN.l().to_array(), [0.0, 0.6, 0.8]);
//! assert_eq!(LAMP.position().y, 2.0);
//! assert_eq!(BULB.attenuation().coefficients().0, 1.0);
//! assert_eq!(DESK.axis().y, -1.0);
//! ```
//!
//! A direction that has none, a position that is not finite, a negative falloff coefficient or
//! a cone outside `0 ≤ inner ≤ outer ≤ π` does not compile, and the error names the field:
//!
//! ```compile_fail
//! # use phong::{directional, intensity, DirectionalLight, Light};
//! # const WHITE: Light<f32> = Light { ambient: intensity!(0.0), diffuse: intensity!(1.0), specular: intensity!(1.0) };
//! static BAD: DirectionalLight<f32> = directional!(WHITE, [0.0, 0.0, 0.0]);
//! ```
//! ```compile_fail
//! # use phong::{point_light, intensity, Light, PointLight};
//! # const WHITE: Light<f64> = Light { ambient: intensity!(0.0), diffuse: intensity!(1.0), specular: intensity!(1.0) };
//! static BAD: PointLight<f64> = point_light!(WHITE, [0.0, f64::INFINITY, 0.0]);
//! ```
//! ```compile_fail
//! const BAD: phong::Gl<f32> = phong::gl!(1.0, -0.1, 0.0);
//! ```
//! ```compile_fail
//! # use phong::{point_light, spot, intensity, Light, Spot};
//! # const WHITE: Light<f32> = Light { ambient: intensity!(0.0), diffuse: intensity!(1.0), specular: intensity!(1.0) };
//! static BAD: Spot<f32> = spot!(point_light!(WHITE, [0.0; 3]), [0.0, 0.0, -1.0], 0.5, 0.3);
//! ```
//!
//! What is computed at compile time is computed in `f64` and rounded once to the light's `T`:
//! the direction of [`directional!`](crate::directional!) and the axis of
//! [`spot!`](crate::spot!), each component within `3.5u` relative (`u = 2⁻⁵³`) of the exact
//! unit direction of the values as written before that rounding (the bound of
//! [`DirectionalLight::new`](crate::DirectionalLight::new) in `f64`), so as `f32` within
//! `0.5 + 2⁻²⁷` ulps (a correctly rounded `f32` but within `2⁻²⁷` ulps of a tie: closer than
//! the constructor's `3.5u` in `f32`, so the two may differ in the last bit); the spot's cone cosines by fdlibm's `cos` (the `libm` crate's algorithm,
//! within 1 ulp), so as `f64` within 1 ulp of `cos` and as `f32` within `0.5 + 2⁻²⁸` ulps.
//! Positions and falloff coefficients are stored as written, the same values as the checking
//! constructors store.
//!
//! Why macros and not `const fn`: a `const fn` cannot be generic over the float type (it may
//! not call the methods of the crate's float trait), while a macro's arguments are literals
//! that become the table's `T`, `f32` or `f64`, where they are written. The macros' checks and
//! the compile-time arithmetic are `const fn`s on `f64`, in a `const` block.
//!
//! [`Reflectance::new`]: crate::Reflectance::new
//! [`Reflectance::saturating`]: crate::Reflectance::saturating
//! [`Intensity::new`]: crate::Intensity::new
//! [`Exponent::new`]: crate::Exponent::new

/// Panics with `message` (a compile error, in a `const` block) unless `x` is finite and
/// within `[-f32::MAX, f32::MAX]`, so that the same literal is valid, and finite, as `f32` and
/// `f64`.
#[doc(hidden)]
#[must_use]
pub const fn __finite(x: f64, message: &'static str) -> f64 {
    if x.is_nan() || x.abs() > f32::MAX as f64 {
        panic!("{}", message);
    }
    x
}

/// Panics with `message` unless `x` is a constant in `[0, f32::MAX]`, not NaN, not `-0.0`.
#[doc(hidden)]
#[must_use]
pub const fn __non_negative(x: f64, message: &'static str) -> f64 {
    if !(x >= 0.0 && x <= f32::MAX as f64 && 1.0 / x > 0.0) {
        panic!("{}", message);
    }
    x
}

/// The unit direction of `v` (each component checked by [`__finite`], the vector not zero),
/// each component within `3.5u` relative (`u = 2⁻⁵³`) of the exact one: `v` is scaled by the
/// power of two that brings its largest component into `[1, 2)` (exact), its length is the
/// correctly rounded root of the rounded squared length (three products and two sums: within
/// `3u`, so the root within `1.5u + u`), and each component one division more (`u`). Panics with `message`
/// for a zero or not finite `v`.
#[doc(hidden)]
#[must_use]
pub const fn __unit(v: [f64; 3], message: &'static str) -> [f64; 3] {
    let [x, y, z] = [
        __finite(v[0], message),
        __finite(v[1], message),
        __finite(v[2], message),
    ];
    let m = x.abs().max(y.abs()).max(z.abs());
    if m == 0.0 {
        panic!("{}", message);
    }
    // 2^-e for m in [2^e, 2^(e+1)); m ≤ f32::MAX keeps the biased exponent 2046 − E positive.
    let e = ((m.to_bits() >> 52) & 0x7ff) as i64;
    let e = if e == 0 { 1 } else { e }; // subnormal m: scale by 2^1022 (still exact)
    let scale = f64::from_bits(((2046 - e) as u64) << 52);
    let (x, y, z) = (x * scale, y * scale, z * scale);
    let len = sqrt(x * x + y * y + z * z);
    [x / len, y / len, z / len]
}

/// The correctly rounded square root of `s` in `[1, 12)` (the scaled squared lengths of
/// [`__unit`]): Newton's iteration from `s`, then the neighbour of the result
/// whose square is nearest `s`, the residuals `s − r²` exact (Dekker's product).
const fn sqrt(s: f64) -> f64 {
    let mut r = s;
    let mut i = 0;
    while i < 64 {
        let next = 0.5 * (r + s / r);
        if next == r {
            break;
        }
        r = next;
        i += 1;
    }
    // The nearest of r's neighbours: the square root is monotone, so minimising |s − c²| picks
    // the correctly rounded root (no exact ties exist for a root).
    let down = f64::from_bits(r.to_bits() - 1);
    let up = f64::from_bits(r.to_bits() + 1);
    let mut best = r;
    let mut err = residual(s, r).abs();
    if residual(s, down).abs() < err {
        best = down;
        err = residual(s, down).abs();
    }
    if residual(s, up).abs() < err {
        best = up;
    }
    best
}

/// `s − c²` for `c` near `√s`: `c² = p + q` exactly (Veltkamp's split, Dekker's product), and
/// `s − p` is exact (Sterbenz: `p` is within a factor 2 of `s`).
const fn residual(s: f64, c: f64) -> f64 {
    let t = 134_217_729.0 * c; // 2^27 + 1
    let hi = t - (t - c);
    let lo = c - hi;
    let p = c * c;
    let q = (((hi * hi - p) + hi * lo) + hi * lo) + lo * lo;
    (s - p) - q
}

/// `[cos inner, cos outer]` ([`__cos`]), after the check `0 ≤ inner ≤ outer ≤ π` (`f32`'s
/// π, `3.1415927`), which panics naming the spot's cone.
#[doc(hidden)]
#[must_use]
pub const fn __cone(inner: f64, outer: f64) -> [f64; 2] {
    if !(0.0 <= inner && inner <= outer && outer <= core::f32::consts::PI as f64) {
        panic!("spot cone: not 0 <= inner <= outer <= pi, or NaN");
    }
    [__cos(inner), __cos(outer)]
}

/// `cos x` for `x` in `[0, π]` (up to `f32`'s π, `3.1415927`): fdlibm's (musl's) `__cos` and
/// `__sin` kernels after the reduction `x − n·π/2`, `n = 0, 1, 2`, with `π/2` in three parts
/// (118 bits, musl's second round of `__rem_pio2`), as the `libm` crate's `cos` does: within 1 ulp of `cos x`.
#[doc(hidden)]
#[must_use]
pub const fn __cos(x: f64) -> f64 {
    const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000); // 1.57079632673412561417
    const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000); // 6.07710050630396597660e-11
    const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073); // 2.02226624879595063154e-21
    let high = (x.to_bits() >> 32) as u32;
    if high <= 0x3fe9_21fb {
        return kernel_cos(x, 0.0); // |x| ≤ π/4
    }
    let n = if high <= 0x4002_d97c { 1.0 } else { 2.0 }; // up to 3π/4, beyond
    let r = x - n * PIO2_1; // exact
    let w = n * PIO2_2;
    let t = r;
    let r = t - w;
    let w = n * PIO2_2T - ((t - r) - w);
    let y0 = r - w;
    let y1 = (r - y0) - w;
    if n == 1.0 {
        -kernel_sin(y0, y1)
    } else {
        -kernel_cos(y0, y1)
    }
}

/// fdlibm's `__cos(x, y)`: `cos(x + y)` for `|x + y| ≤ π/4`, `y` the tail of the reduced argument.
const fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C); // 4.16666666666666019037e-02
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177); // -1.38888888888741095749e-03
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590); // 2.48015872894767294178e-05
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD); // -2.75573143513906633035e-07
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4); // 2.08757232129817482790e-09
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4); // -1.13596475577881948265e-11
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// fdlibm's `__sin(x, y, 1)`: `sin(x + y)` for `|x + y| ≤ π/4`.
const fn kernel_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549); // -1.66666666666666324348e-01
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6); // 8.33333333332248946124e-03
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5); // -1.98412698298579493134e-04
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D); // 2.75573137070700676789e-06
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB); // -2.50507602534068634195e-08
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C); // 1.58969099521155010221e-10
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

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

/// A [`DirectionalLight`](crate::DirectionalLight) checked at compile time:
/// `directional!(light, [x, y, z])`, shining from the direction `(x, y, z)` (constants, each
/// finite and within `±f32::MAX`, not all zero; anything else is a compile error naming
/// `direction towards the directional light`), `light` a constant [`Light`](crate::Light).
/// The direction is normalised at compile time (see [the module](crate::constants) for its
/// bound and an example).
#[macro_export]
macro_rules! directional {
    ($light:expr, [$x:expr, $y:expr, $z:expr $(,)?] $(,)?) => {{
        let l = const {
            $crate::constants::__unit(
                [($x) as f64, ($y) as f64, ($z) as f64],
                "direction towards the directional light: zero, not finite or beyond f32::MAX",
            )
        };
        $crate::DirectionalLight::__checked_at_compile_time(
            $light,
            $crate::Vec3::new(l[0] as _, l[1] as _, l[2] as _),
        )
    }};
}

/// A [`PointLight`](crate::PointLight) checked at compile time: `point_light!(light, [x, y,
/// z])` at position `(x, y, z)` without falloff, or `point_light!(light, [x, y, z], falloff)`
/// with a constant [`Attenuation`](crate::Attenuation) (`InverseSquare`, `NoFalloff`, or
/// [`gl!`](crate::gl!)`(k_c, k_l, k_q)`). Each coordinate must be a constant, finite and within
/// `±f32::MAX`; anything else is a compile error naming `position of the point light`. The
/// position is stored as written.
#[macro_export]
macro_rules! point_light {
    ($light:expr, [$x:expr, $y:expr, $z:expr $(,)?] $(,)?) => {
        $crate::point_light!($light, [$x, $y, $z], $crate::NoFalloff)
    };
    ($light:expr, [$x:expr, $y:expr, $z:expr $(,)?], $falloff:expr $(,)?) => {{
        const {
            let m = "position of the point light: not finite or beyond f32::MAX";
            let _ = $crate::constants::__finite(($x) as f64, m);
            let _ = $crate::constants::__finite(($y) as f64, m);
            let _ = $crate::constants::__finite(($z) as f64, m);
        }
        $crate::PointLight::__checked_at_compile_time(
            $light,
            $crate::Vec3::new($x, $y, $z),
            $falloff,
        )
    }};
}

/// OpenGL's falloff [`Gl`](crate::Gl) checked at compile time: `gl!(k_c, k_l, k_q)`, each
/// coefficient a constant in `[0, f32::MAX]` (`-0.0` is stored as `+0`, as by
/// [`Gl::new`](crate::Gl::new)); anything else is a compile error naming the coefficient.
#[macro_export]
macro_rules! gl {
    ($c:expr, $l:expr, $q:expr $(,)?) => {{
        const {
            let _ = $crate::constants::__non_negative(
                ($c) as f64 + 0.0,
                "attenuation (constant): negative, above f32::MAX or NaN",
            );
            let _ = $crate::constants::__non_negative(
                ($l) as f64 + 0.0,
                "attenuation (linear): negative, above f32::MAX or NaN",
            );
            let _ = $crate::constants::__non_negative(
                ($q) as f64 + 0.0,
                "attenuation (quadratic): negative, above f32::MAX or NaN",
            );
        }
        $crate::Gl::__checked_at_compile_time(($c) + 0.0, ($l) + 0.0, ($q) + 0.0)
    }};
}

/// A [`Spot`](crate::Spot) checked at compile time: `spot!(point, [x, y, z], inner, outer)`,
/// the constant point light `point` (from [`point_light!`](crate::point_light!)) shining along
/// the axis `(x, y, z)` (finite, within `±f32::MAX`, not all zero: else a compile error naming
/// `axis of the spot`), fully lit within `inner` radians of the axis and dark beyond `outer`,
/// `0 ≤ inner ≤ outer ≤ π` (else a compile error naming `spot cone`). `π` here is `f32`'s
/// `3.1415927`, the larger of the two types' values, so either `PI` is accepted. The axis is
/// normalised and the cosines computed at compile time (see [the module](crate::constants)
/// for their bounds).
#[macro_export]
macro_rules! spot {
    ($point:expr, [$x:expr, $y:expr, $z:expr $(,)?], $inner:expr, $outer:expr $(,)?) => {{
        let (axis, cone) = const {
            (
                $crate::constants::__unit(
                    [($x) as f64, ($y) as f64, ($z) as f64],
                    "axis of the spot: zero, not finite or beyond f32::MAX",
                ),
                $crate::constants::__cone(($inner) as f64, ($outer) as f64),
            )
        };
        $crate::Spot::__checked_at_compile_time(
            $point,
            $crate::Vec3::new(axis[0] as _, axis[1] as _, axis[2] as _),
            cone[0] as _,
            cone[1] as _,
        )
    }};
}

#[cfg(test)]
mod tests {
    use super::{__cos, __unit};
    use crate::{
        DirectionalLight, Exponent, Gl, Intensity, InverseSquare, Light, Material, PointLight,
        Reflectance, Rgb, Spot, Vec3,
    };
    use phong_support::Rng;
    use phong_support::dd::two_sum;
    use phong_support::ulps::f32_ulp_at;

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

    const WHITE: Light<f32> = Light {
        ambient: intensity!(0.0),
        diffuse: intensity!(1.0, 0.5, 0.25),
        specular: intensity!(1.0),
    };
    static SUN: DirectionalLight<f32> = directional!(WHITE, [1.0, -2.0, 2.0]);
    static LAMP: PointLight<f32, InverseSquare> =
        point_light!(WHITE, [0.1, -2.0, 3.5], InverseSquare);
    static BULB: PointLight<f32, Gl<f32>> =
        point_light!(WHITE, [1.0, 2.0, 0.0], gl!(1.0, 0.09, -0.0));
    static DESK: Spot<f32, Gl<f32>> = spot!(BULB, [0.0, -1.0, 0.0], 0.3, 0.5);

    /// The light macros store what the checking constructors store: the light, positions and
    /// coefficients as written; the directions and cone cosines of their own arithmetic (see
    /// the next tests) are compared here through the public results.
    #[test]
    fn light_macros_build_the_constructors_values() {
        let sun = DirectionalLight::new(WHITE, [1.0f32, -2.0, 2.0]).unwrap();
        assert_eq!(SUN.light, sun.light);
        // (1, −2, 2)/3: each component within 1 ulp of the constructor's.
        for (a, b) in SUN.l().to_array().into_iter().zip(sun.l().to_array()) {
            assert!((a - b).abs() <= f32::EPSILON, "{a} {b}");
        }
        let lamp = PointLight::new(WHITE, [0.1f32, -2.0, 3.5])
            .unwrap()
            .with_attenuation(InverseSquare);
        assert_eq!(LAMP, lamp);
        let gl = Gl::new(1.0f32, 0.09, -0.0).unwrap();
        assert_eq!(BULB.attenuation(), gl);
        assert!(BULB.attenuation().coefficients().2.is_sign_positive());
        assert_eq!(BULB.position(), Vec3::new(1.0, 2.0, 0.0));
        let desk = Spot::new(BULB, [0.0f32, -1.0, 0.0], 0.3, 0.5).unwrap();
        assert_eq!(DESK.point, desk.point);
        assert_eq!(DESK.axis(), desk.axis());
        // The cone: the same factors wherever the cosines agree (these do: cos 0.3, cos 0.5
        // round to the same f32 either way).
        for i in 0..=100 {
            let t = f64::from(i) * 0.006;
            let l = Vec3::new(libm::sin(t) as f32, libm::cos(t) as f32, 0.0);
            assert_eq!(DESK.cone(l), desk.cone(l), "{t}");
        }
        let d64: DirectionalLight<f64> = directional!(
            Light {
                ambient: intensity!(0.0),
                diffuse: intensity!(1.0),
                specular: intensity!(1.0)
            },
            [0.0, 3.0, 4.0]
        );
        assert_eq!(d64.l().to_array(), [0.0, 0.6, 0.8]);
    }

    /// `(s, corr, scale)`: `(s + corr)/scale` is the length of `v` to about `2⁻¹⁰⁰` relative
    /// (`phong_support::dd::length_dd`, on an array: that one takes the published crate's
    /// `Vec3`).
    fn length_dd(v: [f64; 3]) -> (f64, f64, f64) {
        let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
        let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
        let scale = f64::from(-e).exp2();
        let (mut hi, mut lo) = (0.0, 0.0);
        for c in v {
            let c = c * scale;
            let p = c * c;
            let pe = c.mul_add(c, -p);
            let (s, e1) = two_sum(hi, p);
            hi = s;
            lo += e1 + pe;
        }
        let (hi, lo) = two_sum(hi, lo);
        let s = hi.sqrt();
        let p = s * s;
        let pe = s.mul_add(s, -p);
        (s, ((hi - p) - pe + lo) / (2.0 * s), scale)
    }

    /// The compile-time normalisation within its documented bounds, against the real direction
    /// (a double-`f64` length, to about `2⁻¹⁰⁰`): `3.5u` relative per component in `f64`,
    /// `0.5 + 2⁻²⁷` ulps once rounded to `f32`; also for tiny, huge and axis-aligned vectors.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn unit_within_its_bounds() {
        let mut rng = Rng::new(0x5eed_0001);
        let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
        for i in 0..200_000 {
            let scale = libm::exp2(rng.range(-140.0, 120.0).floor());
            let mut v = [0.0; 3];
            for c in &mut v {
                *c = rng.range(-1.0, 1.0) * scale;
                if i % 7 == 0 && rng.below(3) == 0 {
                    *c = 0.0;
                }
            }
            if v == [0.0; 3] {
                continue;
            }
            let u = __unit(v, "test");
            let (s, corr, k) = length_dd(v);
            for (&x, &c) in v.iter().zip(&u) {
                let xs = x * k;
                if xs == 0.0 {
                    assert_eq!(c, 0.0);
                    continue;
                }
                // c·(s + corr) − x·k, to far below c's rounding: c·s = p + pe exactly, and
                // p − x·k is exact (Sterbenz).
                let err = |c: f64| {
                    let p = c * s;
                    let pe = c.mul_add(s, -p);
                    ((p - xs) + pe + c * corr) / (s + corr)
                };
                let rel = (err(c) / (xs / s)).abs() / f64::EPSILON * 2.0;
                assert!(rel <= 3.5, "{v:?}: {rel}u");
                worst64 = worst64.max(rel);
                let c32 = f64::from(c as f32);
                let ulps = err(c32).abs() / f32_ulp_at((xs / s).abs());
                assert!(ulps <= 0.5 + 2f64.powi(-27), "{v:?}: {ulps} f32 ulps");
                worst32 = worst32.max(ulps);
            }
        }
        assert!(worst64 > 0.5, "the check is blind: worst {worst64}u");
        assert!(worst32 > 0.49, "the check is blind: worst {worst32} ulps");
    }

    /// The compile-time cosine within 1 ulp of `f64::cos` (glibc's, another implementation)
    /// over `[0, π]`, and rounded to `f32` within 1 ulp of it; near π/2 (where the reduction
    /// cancels) too.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn cos_within_one_ulp() {
        let mut rng = Rng::new(0x5eed_0002);
        let pi32 = f64::from(core::f32::consts::PI);
        let near = core::f64::consts::FRAC_PI_2;
        for i in 0..200_000u32 {
            let x = match i % 4 {
                0 => near + f64::from(i as i32 - 100_000) * 1e-16,
                1 => f64::from(rng.uniform::<f32>(0.0, pi32)),
                _ => rng.range(0.0, pi32),
            };
            let c = __cos(x);
            let want = x.cos();
            let ulp = libm::nextafter(want.abs(), f64::INFINITY) - want.abs();
            assert!((c - want).abs() <= ulp, "cos({x:e}) = {c:e}, want {want:e}");
            let c32 = c as f32;
            let want32 = want as f32;
            assert!(
                (c32 - want32).abs() <= f32_ulp_at(want) as f32,
                "f32 cos({x:e}) = {c32:e}, want {want32:e}"
            );
        }
        assert_eq!(__cos(0.0), 1.0);
        assert_eq!(__cos(core::f64::consts::PI), -1.0);
    }
}
