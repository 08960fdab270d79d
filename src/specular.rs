//! The choice of specular lobe, by type, and the per-light geometry it needs.

use crate::math::Float;
use crate::{halfway, Exponent, Vec3};
use core::fmt::Debug;

/// The geometry of one light seen from one viewpoint: `l` towards the light, `v` towards the
/// viewer, and the halfway vector `h` where the lobe needs it.
///
/// None of it depends on the normal `n`. For a directional light and a fixed viewer build it
/// once per light with [`Shader::prepare`](crate::Shader::prepare) and reuse it for every pixel;
/// for a point light it is built per surface point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Incidence<T> {
    l: Vec3<T>,
    v: Vec3<T>,
    h: Vec3<T>,
}

impl<T: Float> Incidence<T> {
    /// The geometry for unit `l` and `v`, with `h = halfway(l, v)` (the zero vector where
    /// `l = −v`, see [`halfway`]).
    #[inline]
    #[must_use]
    pub fn new(l: Vec3<T>, v: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h: halfway(l, v),
        }
    }

    /// The geometry for unit `l` and `v` without the halfway vector (left as the zero vector,
    /// for lobes that do not read it): no square root.
    #[inline]
    #[must_use]
    pub fn without_halfway(l: Vec3<T>, v: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h: Vec3::ZERO,
        }
    }

    /// The geometry a lobe `S` needs: [`Incidence::new`] if `S` reads `h`, else
    /// [`Incidence::without_halfway`].
    #[inline]
    #[must_use]
    pub fn for_lobe<S: Specular>(l: Vec3<T>, v: Vec3<T>) -> Self {
        if S::NEEDS_HALFWAY {
            Self::new(l, v)
        } else {
            Self::without_halfway(l, v)
        }
    }

    /// `l`, towards the light.
    #[inline]
    #[must_use]
    pub fn l(&self) -> Vec3<T> {
        self.l
    }

    /// `v`, towards the viewer.
    #[inline]
    #[must_use]
    pub fn v(&self) -> Vec3<T> {
        self.v
    }

    /// `h`, the halfway vector, or the zero vector if it was not computed.
    #[inline]
    #[must_use]
    pub fn h(&self) -> Vec3<T> {
        self.h
    }
}

/// A choice of specular lobe, made by type: [`Phong`](crate::Phong),
/// [`BlinnPhong`](crate::BlinnPhong) (each at a precision tier) or [`NoSpecular`].
pub trait Specular: Copy + Default + Debug + PartialEq + Send + Sync + 'static {
    /// Whether the term is present; a scene with `PRESENT = false` evaluates and links no
    /// `pow` and no halfway vector.
    const PRESENT: bool;
    /// Whether [`Specular::lobe_at`] reads [`Incidence::h`].
    const NEEDS_HALFWAY: bool;

    /// The scalar lobe (`max(0, v·r)^α` or `max(0, n·h)^α`), in `[0, 1]` for every input.
    /// This is the bare lobe: it does not check which side of the surface the light is on.
    fn lobe_at<T: Float>(inc: &Incidence<T>, n: Vec3<T>, alpha: Exponent<T>) -> T;
}

/// No specular term (a matte scene): no `pow`, no halfway vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NoSpecular;

impl Specular for NoSpecular {
    const PRESENT: bool = false;
    const NEEDS_HALFWAY: bool = false;
    #[inline]
    fn lobe_at<T: Float>(_: &Incidence<T>, _: Vec3<T>, _: Exponent<T>) -> T {
        T::ZERO
    }
}
