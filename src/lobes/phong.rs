//! Phong's specular term, `Rs·Ls·max(0, v·r)^α`.

use crate::albedo::Frame;
use crate::lobes::specular::{Incidence, Specular, WithoutHalfway};
use crate::math::Float;
use crate::precision::{Faithful, Pow};
use crate::{Exponent, Intensity, Reflectance, Rgb, Vec3, reflect};
use core::marker::PhantomData;

/// The Phong lobe `max(0, v·r)^α` with `r = reflect(l, n) = 2(n·l)n − l`, default tier ([`Faithful`]).
///
/// Symmetric in `l` and `v` (Helmholtz reciprocity: `v·r = 2(n·l)(n·v) − l·v`). The bare lobe
/// follows the formula as written: it does not cut the light below the surface (the full models
/// do). Preconditions: `n`, `l`, `v` unit length (not checked). For every input the result is
/// finite and in `[0, 1]`: the cosine is clamped to `[0, 1]` (NaN gives 0), a cosine of 0 gives 0
/// for every `α` including 0, `α = 0` gives 1 where the cosine is positive. Error: the dot
/// products' rounding (a few ε in the cosine, amplified by `α` near the peak, see the
/// [`precision`](crate::precision) module) plus the tier's error (0.55 ulp in `f32`, 1 ulp of
/// `libm` in `f64`).
///
/// ```
/// use phong::{phong_lobe, Exponent, Vec3};
/// let n = Vec3::new(0.0f64, 0.0, 1.0);
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// let mirror = Vec3::new(-0.6, 0.0, 0.8);
/// let alpha = Exponent::new(100.0).unwrap();
/// assert!((phong_lobe(n, l, mirror, alpha) - 1.0).abs() < 1e-13);
/// ```
#[inline]
#[must_use]
pub fn phong_lobe<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>, alpha: Exponent<T>) -> T {
    Phong::<Faithful>::lobe(n, l, v, alpha)
}

/// The Phong specular term `Is = Rs·Ls·max(0, v·r)^α`, per channel, default tier ([`Faithful`]).
///
/// Finite and in `[0, Rs·Ls]` per channel for every input; see [`phong_lobe`] for the lobe's
/// degenerate cases. Does not cut light below the surface (the full models do).
#[inline]
#[must_use]
pub fn phong_specular<T: Float>(
    rs: Reflectance<T>,
    ls: Intensity<T>,
    alpha: Exponent<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    rs.rgb() * ls.rgb() * phong_lobe(n, l, v, alpha)
}

/// The Phong lobe at precision tier `P` (default [`Faithful`]), as a type for
/// [`Shader`](crate::Shader).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Phong<P = Faithful>(PhantomData<P>);

impl<P: Pow> Phong<P> {
    /// The lobe `max(0, v·r)^α` at tier `P`; as [`phong_lobe`] otherwise.
    ///
    /// For a [`NearMirror`](crate::precision::NearMirror) tier the lobe is `(1 − x)^α` with
    /// `x = 1 − cos` of the angle between `v` and the mirror direction of `l`, without the
    /// cancellation of `1 − v·r`: for `f32` computed in `f64` from the given vectors (the exact
    /// mirror `2(n·l)/(n·n)·n − l`, the cosine normalised by the lengths), so the rounding of
    /// `reflect` is not amplified by `α`; for `f64` `x = |v − r|²/2`. 0 where `v·r ≤ 0` or NaN.
    #[inline]
    #[must_use]
    pub fn lobe<T: Float>(n: Vec3<T>, l: Vec3<T>, v: Vec3<T>, alpha: Exponent<T>) -> T {
        if P::NEAR_MIRROR {
            P::pow_one_minus(
                crate::lobes::near_mirror::one_minus_cos_mirror(n, l, v),
                alpha,
            )
        } else {
            P::pow(v.dot(reflect(l, n)).clamp01(), alpha)
        }
    }
}

impl<P: Pow> Specular for Phong<P> {
    const PRESENT: bool = true;
    const FAST_GEOMETRY: bool = P::FAST_GEOMETRY;
    /// The exponent `α`.
    type Params<T: Float> = Exponent<T>;
    type Geometry = WithoutHalfway;
    #[inline]
    fn lobe_at<T: Float>(inc: &Incidence<T, WithoutHalfway>, n: Vec3<T>, alpha: Exponent<T>) -> T {
        Self::lobe(n, inc.l(), inc.v(), alpha)
    }
    /// [`phong_normalization`](crate::normalized::phong_normalization): `(α + 2)/(2π)`.
    #[inline]
    fn normalization<T: Float>(alpha: Exponent<T>) -> T {
        crate::normalized::phong_normalization(alpha)
    }
    #[inline]
    fn zero_cut<T: Float>(alpha: Exponent<T>) -> T {
        crate::precision::zero_cut::<P, T>(alpha)
    }
    #[inline(always)]
    fn lobe_is_zero<T: Float>(c: T, alpha: Exponent<T>) -> bool {
        !P::NEAR_MIRROR && crate::precision::pow_is_zero::<P, T>(c, alpha)
    }
    #[inline(always)]
    fn lobe_cosine<T: Float>(inc: &Incidence<T, WithoutHalfway>, n: Vec3<T>) -> T {
        inc.v().dot(reflect(inc.l(), n)).clamp01()
    }
    /// `c^α` at the tier, as [`Phong::lobe`] raises it (near-mirror tiers: `lobe_at`).
    #[inline(always)]
    fn lobe_at_cosine<T: Float>(
        inc: &Incidence<T, WithoutHalfway>,
        n: Vec3<T>,
        c: T,
        alpha: Exponent<T>,
    ) -> T {
        if P::NEAR_MIRROR {
            Self::lobe_at(inc, n, alpha)
        } else {
            P::pow(c, alpha)
        }
    }
    /// `Frame::Mirror { exponent: α }`.
    #[inline]
    fn albedo_frame(alpha: Exponent<f64>) -> Frame {
        Frame::Mirror {
            exponent: alpha.get(),
        }
    }
}
