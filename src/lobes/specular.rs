//! The choice of specular lobe, by type, and the per-light geometry it needs.

use crate::albedo::Frame;
use crate::math::Float;
use crate::{Exponent, Finish, Vec3, halfway};
use core::fmt::Debug;
use core::marker::PhantomData;

/// Which geometry an [`Incidence`] carries, by type: [`WithHalfway`] (`l`, `v` and `h`) or
/// [`WithoutHalfway`] (`l` and `v`). Each lobe names the one it reads
/// ([`Specular::Geometry`]), so an incidence prepared for one lobe cannot reach a lobe that
/// needs more: a Phong-prepared incidence passed to a Blinn-Phong shade does not compile.
pub trait Geometry:
    Copy + Default + Debug + PartialEq + Eq + Send + Sync + 'static + sealed::Sealed
{
    /// Whether the halfway vector is computed.
    const HALFWAY: bool;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::WithHalfway {}
    impl Sealed for super::WithoutHalfway {}
}

/// An [`Incidence`] with the halfway vector `h` (for Blinn-Phong lobes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct WithHalfway;

/// An [`Incidence`] without the halfway vector (for Phong lobes and no specular): no square
/// root.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct WithoutHalfway;

impl Geometry for WithHalfway {
    const HALFWAY: bool = true;
}

impl Geometry for WithoutHalfway {
    const HALFWAY: bool = false;
}

/// The geometry of one light seen from one viewpoint: `l` towards the light, `v` towards the
/// viewer, and, for `G =` [`WithHalfway`], the halfway vector `h`.
///
/// None of it depends on the normal `n`. For a directional light and a fixed viewer build it
/// once per light with [`Shader::prepare`](crate::Shader::prepare) and reuse it for every pixel;
/// for a point light it is built per surface point. The type parameter says what was computed,
/// and [`Shader::shade`](crate::Shader::shade) takes only the kind its lobe reads:
///
/// ```compile_fail
/// use phong::{BlinnPhong, Clamped, Light, Material, Phong, Shader, Vec3};
/// let m = Material::<f32>::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
/// let inc = Shader::<Clamped, Phong>::prepare(Vec3::Z, Vec3::Z); // no `h`
/// let _ = Shader::<Clamped, BlinnPhong>::shade(&m, &Light::white(1.0).unwrap(), &inc, Vec3::Z);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Incidence<T, G = WithHalfway> {
    l: Vec3<T>,
    v: Vec3<T>,
    h: Vec3<T>,
    geometry: PhantomData<G>,
}

impl<T: Float> Incidence<T, WithHalfway> {
    /// The geometry for unit `l` and `v`, with `h = halfway(l, v)` (the zero vector where
    /// `l = −v`, see [`halfway`]).
    #[inline]
    #[must_use]
    pub fn new(l: Vec3<T>, v: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h: halfway(l, v),
            geometry: PhantomData,
        }
    }

    /// `h`, the halfway vector (the zero vector where `l = −v`).
    #[inline]
    #[must_use]
    pub fn h(&self) -> Vec3<T> {
        self.h
    }
}

impl<T: Float> Incidence<T, WithoutHalfway> {
    /// The geometry for unit `l` and `v` without the halfway vector, for lobes that do not read
    /// it: no square root.
    #[inline]
    #[must_use]
    pub fn without_halfway(l: Vec3<T>, v: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h: Vec3::ZERO,
            geometry: PhantomData,
        }
    }
}

impl<T: Float, G: Geometry> Incidence<T, G> {
    /// The geometry a lobe `S` needs: [`Incidence::new`] if `S` reads `h`, else
    /// [`Incidence::without_halfway`].
    #[inline]
    #[must_use]
    pub fn for_lobe<S: Specular<Geometry = G>>(l: Vec3<T>, v: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h: if G::HALFWAY {
                halfway(l, v)
            } else {
                Vec3::ZERO
            },
            geometry: PhantomData,
        }
    }

    /// [`Incidence::for_lobe`] for a point light's per-pixel geometry; `fast` (the tier's
    /// `Pow::FAST_GEOMETRY`) is not read: every tier takes the same `h`.
    #[inline(always)]
    pub(crate) fn for_lobe_with(l: Vec3<T>, v: Vec3<T>, fast: bool) -> Self {
        Self {
            l,
            v,
            h: if G::HALFWAY {
                crate::geometry::halfway::halfway_with(l, v, fast)
            } else {
                Vec3::ZERO
            },
            geometry: PhantomData,
        }
    }

    /// An incidence from its parts as [`Incidence::for_lobe`] computed them (for the batch
    /// kernels, which keep a chunk's parts in lane arrays).
    #[inline(always)]
    pub(crate) fn from_parts(l: Vec3<T>, v: Vec3<T>, h: Vec3<T>) -> Self {
        Self {
            l,
            v,
            h,
            geometry: PhantomData,
        }
    }

    /// `h` as stored (the zero vector where the lobe does not read it).
    #[inline(always)]
    pub(crate) fn h_stored(&self) -> Vec3<T> {
        self.h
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
}

/// A lobe's parameters (the exponent `α` of [`Phong`](crate::Phong) and
/// [`BlinnPhong`](crate::BlinnPhong), or a struct of a lobe's own), as the crate's
/// exponent-driven code needs them: the registry-driven tests and harnesses, the G-buffer's
/// per-pixel exponent channel ([`Exponents`](crate::batch::Exponents)) and
/// [`Material::for_lobe`](crate::Material::for_lobe) build any lobe's parameters from one
/// sharpness exponent.
///
/// A lobe with more parameters keeps them at their [`Default`] in
/// [`LobeParams::from_exponent`], so its `Default` should be the lobe's usual shape (a scale of
/// 1, say), not zeros that switch it off. A lobe without an exponent of its own maps `α` to its
/// sharpness (a roughness, say) or ignores it, and documents which.
///
/// ```
/// use phong::{Exponent, LobeParams};
/// let a = Exponent::new(64.0f32).unwrap();
/// assert_eq!(Exponent::from_exponent(a), a);
/// assert_eq!(Exponent::new(8.0f32).unwrap().with_exponent(a), a);
/// ```
pub trait LobeParams<T: Float>: Copy + Debug + PartialEq + Default + Send + Sync {
    /// These parameters with their sharpness exponent replaced by `alpha` (a validated
    /// exponent: finite, `≥ 0`), the others unchanged. For [`Exponent`]: `alpha`, bit for bit.
    #[must_use]
    fn with_exponent(self, alpha: Exponent<T>) -> Self;

    /// The parameters at the sharpness exponent `alpha`, the others at their [`Default`]:
    /// `Self::default().with_exponent(alpha)`. For [`Exponent`]: `alpha`, bit for bit.
    #[inline]
    #[must_use]
    fn from_exponent(alpha: Exponent<T>) -> Self {
        Self::default().with_exponent(alpha)
    }
}

impl<T: Float> LobeParams<T> for Exponent<T> {
    /// `alpha` itself.
    #[inline(always)]
    fn with_exponent(self, alpha: Exponent<T>) -> Self {
        alpha
    }
}

/// A choice of specular lobe, made by type: [`Phong`](crate::Phong),
/// [`BlinnPhong`](crate::BlinnPhong) (each at a precision tier) or [`NoSpecular`].
///
/// Each lobe carries its own parameters ([`Specular::Params`], as each BxDF of pbrt-v4 has
/// its own parameter struct): a [`Material`](crate::Material) for lobe `S` is a
/// `Material<T, S::Params<T>>`, and every [`Shader<D, S>`](crate::Shader) function takes one.
/// For the exponent lobes ([`Phong`](crate::Phong), [`BlinnPhong`](crate::BlinnPhong) and
/// [`NoSpecular`]) that is `Material<T>`, with the exponent `α`.
pub trait Specular: Copy + Default + Debug + PartialEq + Send + Sync + 'static {
    /// Whether the term is present; a scene with `PRESENT = false` evaluates and links no
    /// `pow` and no halfway vector.
    const PRESENT: bool;
    /// The geometry [`Specular::lobe_at`] reads: [`WithHalfway`] or [`WithoutHalfway`].
    type Geometry: Geometry;
    /// Whether [`Specular::lobe_at`] reads [`Incidence::h`] (from [`Specular::Geometry`]).
    const NEEDS_HALFWAY: bool = <Self::Geometry as Geometry>::HALFWAY;
    /// The tier's [`Pow::FAST_GEOMETRY`](crate::precision::Pow::FAST_GEOMETRY) for
    /// [`Phong`](crate::Phong) and [`BlinnPhong`](crate::BlinnPhong), `false` by default. The
    /// batches read it to order their work (whether a chunk's halfway vectors wait for its
    /// dark test); the directions themselves are the same at every tier (a point light's `l`
    /// and `h` in [`Shader::shade_point`](crate::Shader::shade_point) and the batches: glam's
    /// root and divisions where the squared length is ordinary, see
    /// [`PointLight::l_at`](crate::PointLight::l_at)).
    const FAST_GEOMETRY: bool = false;
    /// The lobe's parameters, validated when built: [`Exponent`] for [`Phong`](crate::Phong),
    /// [`BlinnPhong`](crate::BlinnPhong) and [`NoSpecular`] (which does not read it, so a
    /// material made for a lobe shades matte unchanged).
    type Params<T: Float>: LobeParams<T>;

    /// The scalar lobe (`max(0, v·r)^α` or `max(0, n·h)^α`), in `[0, 1]` for every input and
    /// every valid `params`. This is the bare lobe: it does not check which side of the surface
    /// the light is on.
    fn lobe_at<T: Float>(
        inc: &Incidence<T, Self::Geometry>,
        n: Vec3<T>,
        params: Self::Params<T>,
    ) -> T;

    /// The factor `N` that makes the lobe an energy-normalised BRDF `N·lobe` (directional
    /// albedo 1 at normal incidence, below 1 elsewhere): see [`normalized`](crate::normalized).
    /// Finite and `≥ 0` for every valid `params`. [`NoSpecular`]: 0.
    fn normalization<T: Float>(params: Self::Params<T>) -> T;

    /// The quadrature [`Frame`] centred on the lobe, for its directional albedo
    /// ([`directional_albedo`](crate::albedo::directional_albedo)): cones around the mirror
    /// direction for [`Phong`](crate::Phong), halfway vectors around `n` for
    /// [`BlinnPhong`](crate::BlinnPhong), each with its exponent. The default,
    /// `Frame::Mirror { exponent: 0.0 }` (the frame of Lambert, and of [`NoSpecular`]), is
    /// correct for any lobe but converges slowly for a narrow one.
    #[inline]
    #[must_use]
    fn albedo_frame(params: Self::Params<f64>) -> Frame {
        let _ = params;
        Frame::Mirror { exponent: 0.0 }
    }

    /// The exponent of a [`Finish`] preset for this lobe: the lobe chooses, so the same finish
    /// gives about the same highlight under Phong and Blinn-Phong. The default (Phong's, and
    /// [`NoSpecular`]'s, where it is unused) is [`Finish::exponent`]; Blinn-Phong's is
    /// [`Finish::blinn_phong_exponent`], four times it. For a lobe with more parameters,
    /// [`LobeParams::from_exponent`] of it gives them all.
    #[inline]
    #[must_use]
    fn finish_exponent<T: Float>(finish: Finish) -> Exponent<T> {
        finish.exponent()
    }

    /// The cosine below which the lobe is exactly `+0` with parameters `params`, for the batch
    /// kernels' test of a dark chunk ([`Specular::lobe_cosine`] below it in every pixel): 0
    /// (never) by default, and for lobes not raised from one cosine. Computed once per call.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    fn zero_cut<T: Float>(params: Self::Params<T>) -> T {
        let _ = params;
        T::ZERO
    }

    /// The clamped cosine the lobe raises ([`Specular::lobe_at`] is the tier's `c^α` of it),
    /// where [`Specular::zero_cut`] is not 0: `n·h` (Blinn-Phong) or `v·r` (Phong), the
    /// same value `lobe_at` computes. 1 by default.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    fn lobe_cosine<T: Float>(inc: &Incidence<T, Self::Geometry>, n: Vec3<T>) -> T {
        let _ = (inc, n);
        T::ONE
    }

    /// Whether [`Specular::lobe_at`] is known to be `+0` (bits 0) from `c`, its
    /// [`Specular::lobe_cosine`], without evaluating it: for [`Phong`](crate::Phong) and
    /// [`BlinnPhong`](crate::BlinnPhong) the tier's
    /// [`pow_is_zero`](crate::precision::Pow::ZERO_AT_ZERO) (a zero cosine, or
    /// `α'·(1 − c)` beyond [`Pow::ZERO_BEYOND_F32`](crate::precision::Pow::ZERO_BEYOND_F32)),
    /// except at the near-mirror tiers (whose lobe is not raised from that cosine); `false` by
    /// default. The per-hit sums ([`Shader::shade_lights`](crate::Shader::shade_lights)) then
    /// leave the power out, with the same bits.
    #[doc(hidden)]
    #[inline(always)]
    #[must_use]
    fn lobe_is_zero<T: Float>(c: T, params: Self::Params<T>) -> bool {
        let _ = (c, params);
        false
    }

    /// [`Specular::lobe_at`] given `c`, the [`Specular::lobe_cosine`] of the same `inc` and
    /// `n`, bit for bit: a lobe that raises that cosine raises `c` (so a caller that has it
    /// does not compute it twice), any other computes `lobe_at`, as by default.
    #[doc(hidden)]
    #[inline(always)]
    #[must_use]
    fn lobe_at_cosine<T: Float>(
        inc: &Incidence<T, Self::Geometry>,
        n: Vec3<T>,
        c: T,
        params: Self::Params<T>,
    ) -> T {
        let _ = c;
        Self::lobe_at(inc, n, params)
    }
}

/// No specular term (a matte scene): no `pow`, no halfway vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct NoSpecular;

impl Specular for NoSpecular {
    const PRESENT: bool = false;
    type Geometry = WithoutHalfway;
    /// An exponent, not read: a material made for an exponent lobe shades matte unchanged.
    type Params<T: Float> = Exponent<T>;
    #[inline]
    fn lobe_at<T: Float>(_: &Incidence<T, WithoutHalfway>, _: Vec3<T>, _: Exponent<T>) -> T {
        T::ZERO
    }
    #[inline]
    fn normalization<T: Float>(_: Exponent<T>) -> T {
        T::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::{SpecularVisitor, for_each_specular};
    use crate::{Clamped, Shader, edge};

    /// `lobe_at_cosine` given the lobe's own cosine is `lobe_at`, bit for bit, for every lobe
    /// and tier, `f32` and `f64`: on the edge configurations and every pairing of the edge
    /// vectors (zero, subnormal, huge, infinite and NaN components) as `l`, `v` and `n`, at the
    /// edge exponents. The batch kernels rely on it: they compute the cosine once per pixel.
    /// And `lobe_at` is `+0` wherever [`Specular::lobe_is_zero`] says so (the per-hit sums
    /// leave the power out there).
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn lobe_at_cosine_is_lobe_at() {
        struct Check<T>(core::marker::PhantomData<T>, usize, usize);
        impl<T: Float> SpecularVisitor for Check<T> {
            fn visit<S: Specular>(&mut self) {
                let configs = edge::configs::<T>().map(|c| (c.l, c.v, c.n));
                let vectors = edge::vectors::<T>().chain(edge::configs::<T>().map(|c| c.l));
                let pairs = vectors.clone().flat_map(|l| {
                    let vectors = vectors.clone();
                    vectors
                        .clone()
                        .flat_map(move |v| vectors.clone().map(move |n| (l, v, n)))
                });
                for (l, v, n) in configs.chain(pairs) {
                    let inc = Shader::<Clamped, S>::prepare(l, v);
                    let c = S::lobe_cosine(&inc, n);
                    for a in edge::exponents::<T>() {
                        let p = S::Params::<T>::from_exponent(Exponent::saturating(a));
                        let (at, at_c) = (S::lobe_at(&inc, n, p), S::lobe_at_cosine(&inc, n, c, p));
                        assert_eq!(
                            at.to_bits_u64(),
                            at_c.to_bits_u64(),
                            "{} at l = {l:?}, v = {v:?}, n = {n:?}, α = {a:?}",
                            core::any::type_name::<S>()
                        );
                        if S::lobe_is_zero(c, p) {
                            assert_eq!(
                                at.to_bits_u64(),
                                0,
                                "{} is not +0 where lobe_is_zero: l = {l:?}, v = {v:?}, n = {n:?}, α = {a:?}",
                                core::any::type_name::<S>()
                            );
                            self.2 += 1;
                        }
                        self.1 += 1;
                    }
                }
            }
        }
        let mut c32 = Check::<f32>(core::marker::PhantomData, 0, 0);
        for_each_specular(&mut c32);
        let mut c64 = Check::<f64>(core::marker::PhantomData, 0, 0);
        for_each_specular(&mut c64);
        assert!(c32.1 > 100_000 && c64.1 == c32.1, "{} {}", c32.1, c64.1);
        // The zero-cosine check met many cases (a light behind the viewer's mirror side).
        assert!(c32.2 > 1000 && c64.2 > 1000, "{} {}", c32.2, c64.2);
    }
}
