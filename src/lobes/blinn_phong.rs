//! Blinn-Phong's specular term, `Rs·Ls·max(0, n·h)^α`.

use crate::albedo::Frame;
use crate::lobes::specular::{Incidence, Specular, WithHalfway};
use crate::math::Float;
use crate::precision::{Faithful, Pow};
use crate::{Exponent, Finish, Intensity, Reflectance, Rgb, Vec3};
use core::marker::PhantomData;

/// The Blinn-Phong lobe `max(0, n·h)^α` for a halfway vector `h` (see
/// [`halfway`](crate::halfway)), default tier ([`Faithful`]).
///
/// Symmetric in `l` and `v`, since `h` is. Blinn-Phong needs about four times Phong's exponent
/// for the same highlight near normal incidence. Preconditions: `n` and `h` unit length (not
/// checked); the zero `h` that `halfway` returns for `l = −v` gives 0. For every input the result
/// is finite and in `[0, 1]`, with the same clamping and `α = 0` rules as
/// [`phong_lobe`](crate::phong_lobe).
///
/// ```
/// use phong::{blinn_phong_lobe, halfway, Exponent, Vec3};
/// let n = Vec3::new(0.0f32, 0.0, 1.0);
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// let v = Vec3::new(-0.6, 0.0, 0.8);
/// let alpha = Exponent::new(400.0).unwrap();
/// assert!((blinn_phong_lobe(n, halfway(l, v), alpha) - 1.0).abs() < 1e-4);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_lobe<T: Float>(n: Vec3<T>, h: Vec3<T>, alpha: Exponent<T>) -> T {
    BlinnPhong::<Faithful>::lobe(n, h, alpha)
}

/// The Blinn-Phong specular term `Is = Rs·Ls·max(0, n·h)^α`, per channel, default tier ([`Faithful`]).
///
/// Finite and in `[0, Rs·Ls]` per channel for every input. Does not cut light below the surface
/// (the full models do).
#[inline]
#[must_use]
pub fn blinn_phong_specular<T: Float>(
    rs: Reflectance<T>,
    ls: Intensity<T>,
    alpha: Exponent<T>,
    n: Vec3<T>,
    h: Vec3<T>,
) -> Rgb<T> {
    rs.rgb() * ls.rgb() * blinn_phong_lobe(n, h, alpha)
}

/// The Blinn-Phong lobe at precision tier `P` (default [`Faithful`]), as a type for
/// [`Shader`](crate::Shader).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct BlinnPhong<P = Faithful>(PhantomData<P>);

impl<P: Pow> BlinnPhong<P> {
    /// The lobe `max(0, n·h)^α` at tier `P`; as [`blinn_phong_lobe`] otherwise.
    ///
    /// For a [`NearMirror`](crate::precision::NearMirror) tier the lobe is `(1 − x)^α` with
    /// `x = 1 − cos` of the angle between `n` and `h`, without the cancellation of `1 − n·h`:
    /// for `f32` computed in `f64` (normalised by the lengths), for `f64` as `|n − h|²/2`; 0
    /// where `n·h ≤ 0` or NaN. In a [`Shader`](crate::Shader) the near-mirror lobe is computed
    /// from `l` and `v` (the exact bisector in `f64` for `f32`), not from the rounded `h`.
    #[inline]
    #[must_use]
    pub fn lobe<T: Float>(n: Vec3<T>, h: Vec3<T>, alpha: Exponent<T>) -> T {
        if P::NEAR_MIRROR {
            P::pow_one_minus(crate::lobes::near_mirror::one_minus_cos(n, h), alpha)
        } else {
            P::pow(n.dot(h).clamp01(), alpha)
        }
    }
}

impl<P: Pow> Specular for BlinnPhong<P> {
    const PRESENT: bool = true;
    const FAST_GEOMETRY: bool = P::FAST_GEOMETRY;
    /// The exponent `α`.
    type Params<T: Float> = Exponent<T>;
    type Geometry = WithHalfway;
    #[inline]
    fn lobe_at<T: Float>(inc: &Incidence<T, WithHalfway>, n: Vec3<T>, alpha: Exponent<T>) -> T {
        if P::NEAR_MIRROR {
            // From l and v, not the rounded h: the rounding of `halfway` is amplified by α.
            let x = crate::lobes::near_mirror::one_minus_cos_bisector(n, inc.l(), inc.v());
            P::pow_one_minus(x, alpha)
        } else {
            Self::lobe(n, inc.h(), alpha)
        }
    }
    /// The exact factor
    /// [`blinn_phong_normalization`](crate::normalized::blinn_phong_normalization).
    #[inline]
    fn normalization<T: Float>(alpha: Exponent<T>) -> T {
        crate::normalized::blinn_phong_normalization(alpha)
    }
    /// `Frame::Halfway { exponent: α }`.
    #[inline]
    fn albedo_frame(alpha: Exponent<f64>) -> Frame {
        Frame::Halfway {
            exponent: alpha.get(),
        }
    }
    /// [`Finish::blinn_phong_exponent`]: four times the Phong exponent.
    #[inline]
    fn finish_exponent<T: Float>(finish: Finish) -> Exponent<T> {
        finish.blinn_phong_exponent()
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
    fn lobe_cosine<T: Float>(inc: &Incidence<T, WithHalfway>, n: Vec3<T>) -> T {
        n.dot(inc.h()).clamp01()
    }
    /// `c^α` at the tier, as [`BlinnPhong::lobe`] raises it (near-mirror tiers: `lobe_at`).
    #[inline(always)]
    fn lobe_at_cosine<T: Float>(
        inc: &Incidence<T, WithHalfway>,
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
}
