//! Blinn-Phong's specular term, `Rs·Ls·max(0, n·h)^α`.

use crate::math::Float;
use crate::precision::{Exact, Pow};
use crate::specular::{Incidence, Specular};
use crate::{Exponent, Intensity, Reflectance, Rgb, Vec3};
use core::marker::PhantomData;

/// The Blinn-Phong lobe `max(0, n·h)^α` for a halfway vector `h` (see
/// [`halfway`](crate::halfway)), exact tier.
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
    BlinnPhong::<Exact>::lobe(n, h, alpha)
}

/// The Blinn-Phong specular term `Is = Rs·Ls·max(0, n·h)^α`, per channel, exact tier.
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

/// The Blinn-Phong lobe at precision tier `P` (default [`Exact`]), as a type for
/// [`Shader`](crate::Shader).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct BlinnPhong<P = Exact>(PhantomData<P>);

impl<P: Pow> BlinnPhong<P> {
    /// The lobe `max(0, n·h)^α` at tier `P`; as [`blinn_phong_lobe`] otherwise.
    ///
    /// For a [`NearMirror`](crate::precision::NearMirror) tier the lobe is
    /// `(1 − x)^α` with `x = |n − h|²/2` (equal to `1 − n·h` for unit vectors, without its
    /// cancellation), and 0 where `n·h ≤ 0` or is NaN.
    #[inline]
    #[must_use]
    pub fn lobe<T: Float>(n: Vec3<T>, h: Vec3<T>, alpha: Exponent<T>) -> T {
        if P::NEAR_MIRROR {
            let x = (n - h).length_squared() * T::HALF;
            P::pow_one_minus(if n.dot(h) > T::ZERO { x } else { T::ONE }, alpha)
        } else {
            P::pow(n.dot(h).clamp01(), alpha)
        }
    }
}

impl<P: Pow> Specular for BlinnPhong<P> {
    const PRESENT: bool = true;
    const NEEDS_HALFWAY: bool = true;
    #[inline]
    fn lobe_at<T: Float>(inc: &Incidence<T>, n: Vec3<T>, alpha: Exponent<T>) -> T {
        Self::lobe(n, inc.h(), alpha)
    }
}
