//! The G-buffer pass: what a software rasteriser or a ray tracer has after visibility (a normal
//! and a position per pixel, optionally material channels per pixel and a shadow factor per
//! light and pixel), shaded under the crate's lights, from a camera position or a fixed
//! viewing direction.
//!
//! Every optional input is a type parameter with a "not given" choice that costs nothing:
//! [`Uniform`] material channels read the [`Material`] (no loads), [`Lit`] visibility
//! multiplies nothing, an [`Orthographic`] view has one `v` (so a directional light's halfway
//! vector is prepared once per light, not per pixel). The per-pixel work is the scalar path's
//! own functions run in lanes (see [`batch`](crate::batch)), so each pixel is bit-equal to the
//! scalar sum it stands for.

use crate::batch::{Channels, Components};
use crate::geometry::halfway::{MAY_REACH_MIN_CUT, halfway_cosine_bound, halfway_part};
use crate::lobes::specular::{Incidence, LobeParams, Specular};
use crate::math::Float;
use crate::scene::attenuation::Attenuation;
use crate::scene::light::{facing_bound, plain_box, plain_score, towards_plain, towards_unit};
use crate::shading::lanes::{self, Kernel, LANES, Lanes, Unread, lane, set_vec};
use crate::shading::model::Cosines;
use crate::terms::lambert::Diffuse;
use crate::{DirectionalLight, Exponent, Material, PointLight, Reflectance, Rgb, Shader, Vec3};
use core::marker::PhantomData;

mod sealed {
    pub trait Sealed {}
}

/// Where the viewer is: [`Orthographic`] (one direction `v` for every pixel) or
/// [`Perspective`] (a camera position; `v` per pixel). Sealed.
pub trait View<T: Float>: Copy + sealed::Sealed {
    /// Whether `v` depends on the pixel (and so is computed per pixel, with the halfway
    /// vector).
    const PER_PIXEL: bool;
    /// The unit direction from surface point `p` towards the viewer.
    fn v_at(&self, p: Vec3<T>) -> Vec3<T>;
    /// Crate-internal (the batches' plain chunks): `0` where the offset from `p` to the
    /// viewer's position is plain (as a point light's, [`plain_score`]), else positive; `0`
    /// for a view without a position.
    #[doc(hidden)]
    fn plain_score_at(&self, p: Vec3<T>) -> T;
    /// Crate-internal: whether the offset from every point of the box `[lo, hi]` to the
    /// viewer's position is plain ([`plain_box`]); `true` for a view without a position.
    #[doc(hidden)]
    fn plain_box(&self, lo: Vec3<T>, hi: Vec3<T>) -> bool;
    /// Crate-internal: [`View::v_at`] where [`View::plain_score_at`] is `0`, the same bits
    /// without the scaling and overflow handling (unspecified elsewhere).
    #[doc(hidden)]
    fn v_at_plain(&self, p: Vec3<T>) -> Vec3<T>;
}

/// A viewer at infinity: the same unit direction `v` towards it from every surface point
/// (an orthographic camera, or a distant viewer's approximation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orthographic<T> {
    /// The unit direction towards the viewer (not checked).
    pub v: Vec3<T>,
}

impl<T> Orthographic<T> {
    /// The view from direction `v` (unit length, not checked; as the `v` of
    /// [`Shader::shade`]).
    #[inline]
    #[must_use]
    pub const fn new(v: Vec3<T>) -> Self {
        Self { v }
    }
}

impl<T> sealed::Sealed for Orthographic<T> {}
impl<T: Float> View<T> for Orthographic<T> {
    const PER_PIXEL: bool = false;
    #[inline(always)]
    fn v_at(&self, _: Vec3<T>) -> Vec3<T> {
        self.v
    }
    #[inline(always)]
    fn plain_score_at(&self, _: Vec3<T>) -> T {
        T::ZERO
    }
    #[inline(always)]
    fn plain_box(&self, _: Vec3<T>, _: Vec3<T>) -> bool {
        true
    }
    #[inline(always)]
    fn v_at_plain(&self, _: Vec3<T>) -> Vec3<T> {
        self.v
    }
}

/// A camera at position `eye`: `v = (eye − p)/|eye − p|` per surface point `p`.
///
/// `v` is computed as a point light's `l` ([`PointLight::l_at`]: glam's arithmetic where
/// `|eye − p|²` is an ordinary number, exact power-of-two scaling elsewhere; each component
/// within `3.5u` relative of the exact direction of `fl(eye − p)` and `5.5u` of the exact
/// direction from `p` to the eye, `u = ε/2`), also where `eye − p` overflows. Degenerate
/// input: a surface point at the eye itself (or a non-finite one) gets the zero `v`: Phong's
/// lobe is 0 there and Blinn-Phong's halfway vector is `l` renormalised
/// ([`halfway`](crate::halfway)`(l, 0)`, `l/|l|` within its bound, not `l` bit for bit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Perspective<T> {
    /// The camera position (finite, not checked).
    pub eye: Vec3<T>,
}

impl<T> Perspective<T> {
    /// The view from the camera position `eye` (a [`Vec3`], an array, or a glam or nalgebra
    /// point: [`IntoVec3`](crate::IntoVec3)).
    #[inline]
    #[must_use]
    pub fn new(eye: impl crate::IntoVec3<T>) -> Self {
        Self {
            eye: eye.into_vec3(),
        }
    }
}

impl<T> sealed::Sealed for Perspective<T> {}
impl<T: Float> View<T> for Perspective<T> {
    const PER_PIXEL: bool = true;
    #[inline(always)]
    fn v_at(&self, p: Vec3<T>) -> Vec3<T> {
        towards_unit(self.eye, p)
    }
    #[inline(always)]
    fn plain_score_at(&self, p: Vec3<T>) -> T {
        plain_score(self.eye - p)
    }
    #[inline(always)]
    fn plain_box(&self, lo: Vec3<T>, hi: Vec3<T>) -> bool {
        plain_box(self.eye, lo, hi)
    }
    #[inline(always)]
    fn v_at_plain(&self, p: Vec3<T>) -> Vec3<T> {
        towards_plain(self.eye - p, false).0
    }
}

/// A material channel that is not given per pixel: the [`Material`]'s own value is used, and
/// nothing is loaded. The default of every [`GBuffer`] channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Uniform;

/// A colour per pixel (struct of arrays): pixel `i` has `(r[i], g[i], b[i])`, used as a
/// reflectance through [`Reflectance::saturating`] (each channel limited to `[0, 1]`, NaN to
/// 0: a bad texel shades black, it is not an error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Colours<'a, T> {
    /// The red channel.
    pub r: &'a [T],
    /// The green channel.
    pub g: &'a [T],
    /// The blue channel.
    pub b: &'a [T],
}

impl<'a, T> Colours<'a, T> {
    /// The three channel slices (used up to the shortest).
    #[inline]
    #[must_use]
    pub const fn new(r: &'a [T], g: &'a [T], b: &'a [T]) -> Self {
        Self { r, g, b }
    }
}

/// An exponent per pixel, used through [`Exponent::saturating`] (limited to `[0, T::MAX]`,
/// NaN to 0) as the sharpness exponent of the lobe's parameters
/// ([`LobeParams::with_exponent`]: the exponent itself for [`Phong`](crate::Phong) and
/// [`BlinnPhong`](crate::BlinnPhong); a lobe with more parameters keeps the material's others).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exponents<'a, T> {
    /// The exponents `α`, one per pixel.
    pub alpha: &'a [T],
}

impl<'a, T> Exponents<'a, T> {
    /// The exponent slice.
    #[inline]
    #[must_use]
    pub const fn new(alpha: &'a [T]) -> Self {
        Self { alpha }
    }
}

/// A colour channel of a [`GBuffer`]: [`Uniform`] or [`Colours`]. Sealed.
pub trait ColourChannel<T: Float>: Copy + sealed::Sealed {
    /// What one chunk of pixels loads (nothing for [`Uniform`]).
    type Chunk: Copy;
    /// The number of pixels given (`usize::MAX` for [`Uniform`]).
    fn len(&self) -> usize;
    /// Loads pixels `start..start + count`.
    fn load(&self, start: usize, count: usize) -> Self::Chunk;
    /// Pixel `i` of a loaded chunk, or `uniform` where the channel is not given.
    fn at(chunk: &Self::Chunk, i: usize, uniform: Reflectance<T>) -> Reflectance<T>;
    /// The first `len` pixels (`len` at most [`ColourChannel::len`]): the passes cut every
    /// slice to the pixels they shade, so a chunk's bounds are checked once for all of them.
    #[doc(hidden)]
    fn first(&self, len: usize) -> Self;
    /// Whether no pixel is given ([`Uniform`]: never).
    #[inline]
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl sealed::Sealed for Uniform {}
impl<T: Float> ColourChannel<T> for Uniform {
    type Chunk = ();
    #[inline(always)]
    fn len(&self) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize) {}
    #[inline(always)]
    fn at(_: &(), _: usize, uniform: Reflectance<T>) -> Reflectance<T> {
        uniform
    }
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        *self
    }
}

impl<T> sealed::Sealed for Colours<'_, T> {}
impl<T: Float> ColourChannel<T> for Colours<'_, T> {
    type Chunk = Lanes<T>;
    #[inline(always)]
    fn len(&self) -> usize {
        self.r.len().min(self.g.len()).min(self.b.len())
    }
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        [
            lanes::load(self.r, start, count),
            lanes::load(self.g, start, count),
            lanes::load(self.b, start, count),
        ]
    }
    #[inline(always)]
    fn at(chunk: &Lanes<T>, i: usize, _: Reflectance<T>) -> Reflectance<T> {
        Reflectance::saturating(Rgb::new(chunk[0][i], chunk[1][i], chunk[2][i]))
    }
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Colours::new(&self.r[..len], &self.g[..len], &self.b[..len])
    }
}

/// The exponent channel of a [`GBuffer`]: [`Uniform`] or [`Exponents`]. Sealed.
pub trait ExponentChannel<T: Float>: Copy + sealed::Sealed {
    /// Whether every pixel has the material's exponent ([`Uniform`]).
    const UNIFORM: bool;
    /// What one chunk of pixels loads (nothing for [`Uniform`]).
    type Chunk: Copy;
    /// The number of pixels given (`usize::MAX` for [`Uniform`]).
    fn len(&self) -> usize;
    /// Loads pixels `start..start + count`.
    fn load(&self, start: usize, count: usize) -> Self::Chunk;
    /// Pixel `i`'s lobe parameters: `uniform` (the material's) with pixel `i`'s exponent from
    /// a loaded chunk ([`LobeParams::with_exponent`]), or `uniform` itself where the channel is
    /// not given.
    fn at<L: LobeParams<T>>(chunk: &Self::Chunk, i: usize, uniform: L) -> L;
    /// The first `len` pixels (`len` at most [`ExponentChannel::len`]), as
    /// [`ColourChannel::first`].
    #[doc(hidden)]
    fn first(&self, len: usize) -> Self;
    /// Whether no pixel is given ([`Uniform`]: never).
    #[inline]
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<T: Float> ExponentChannel<T> for Uniform {
    const UNIFORM: bool = true;
    type Chunk = ();
    #[inline(always)]
    fn len(&self) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize) {}
    #[inline(always)]
    fn at<L: LobeParams<T>>(_: &(), _: usize, uniform: L) -> L {
        uniform
    }
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        *self
    }
}

impl<T> sealed::Sealed for Exponents<'_, T> {}
impl<T: Float> ExponentChannel<T> for Exponents<'_, T> {
    const UNIFORM: bool = false;
    type Chunk = [T; LANES];
    #[inline(always)]
    fn len(&self) -> usize {
        self.alpha.len()
    }
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> [T; LANES] {
        lanes::load(self.alpha, start, count)
    }
    #[inline(always)]
    fn at<L: LobeParams<T>>(chunk: &[T; LANES], i: usize, uniform: L) -> L {
        uniform.with_exponent(Exponent::saturating(chunk[i]))
    }
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Exponents::new(&self.alpha[..len])
    }
}

/// Every light fully visible (no shadow factors): nothing is loaded or multiplied. The
/// default of a [`GBuffer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Lit;

/// A visibility (shadow) factor per light and pixel, one plane per light, as a shadow pass
/// writes them: light `k`'s factor at pixel `i` is `planes[k][i]`, limited to `[0, 1]` (NaN to
/// 0; 0 in shadow, 1 lit). Lights beyond `planes.len()` are fully visible. The factor scales
/// the light's direct part (diffuse and specular), not its ambient part, as in
/// [`Shader::shade_point_visible`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shadowed<'a, T> {
    /// One plane of factors per light, in light order.
    pub planes: &'a [&'a [T]],
}

impl<'a, T> Shadowed<'a, T> {
    /// The planes, one per light.
    #[inline]
    #[must_use]
    pub const fn new(planes: &'a [&'a [T]]) -> Self {
        Self { planes }
    }
}

/// The visibility input of a pass: [`Lit`] or [`Shadowed`]. Sealed.
pub trait Visibility<T: Float>: Copy + sealed::Sealed {
    /// Whether there are factors (`false`: the plain sums, nothing multiplied).
    const PRESENT: bool;
    /// The number of pixels that have a factor for each of `lights` lights (`usize::MAX` for
    /// [`Lit`]).
    fn len(&self, lights: usize) -> usize;
    /// Light `k`'s factors for pixels `start..start + count` (1 where there is none).
    fn load(&self, k: usize, start: usize, count: usize) -> [T; LANES];
}

impl sealed::Sealed for Lit {}
impl<T: Float> Visibility<T> for Lit {
    const PRESENT: bool = false;
    #[inline(always)]
    fn len(&self, _: usize) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize, _: usize) -> [T; LANES] {
        [T::ONE; LANES]
    }
}

impl<T> sealed::Sealed for Shadowed<'_, T> {}
impl<T: Float> Visibility<T> for Shadowed<'_, T> {
    const PRESENT: bool = true;
    #[inline(always)]
    fn len(&self, lights: usize) -> usize {
        self.planes
            .iter()
            .take(lights)
            .map(|p| p.len())
            .min()
            .unwrap_or(usize::MAX)
    }
    #[inline(always)]
    fn load(&self, k: usize, start: usize, count: usize) -> [T; LANES] {
        match self.planes.get(k) {
            Some(plane) => lanes::load(plane, start, count),
            None => [T::ONE; LANES],
        }
    }
}

/// Factors laid out pixel by pixel (`vis[i·k + j]` for light `j` of `k`), as the
/// `*_visible_slice` batch forms take them.
#[derive(Clone, Copy)]
pub(crate) struct PixelMajor<'a, T> {
    pub(crate) vis: &'a [T],
    pub(crate) k: usize,
}

impl<T> sealed::Sealed for PixelMajor<'_, T> {}
impl<T: Float> Visibility<T> for PixelMajor<'_, T> {
    const PRESENT: bool = true;
    #[inline(always)]
    fn len(&self, _: usize) -> usize {
        self.vis.len().checked_div(self.k).unwrap_or(usize::MAX)
    }
    #[inline(always)]
    fn load(&self, j: usize, start: usize, count: usize) -> [T; LANES] {
        let mut a = [T::ONE; LANES];
        for (i, o) in a.iter_mut().enumerate().take(count) {
            *o = self
                .vis
                .get((start + i) * self.k + j)
                .copied()
                .unwrap_or(T::ONE);
        }
        a
    }
}

/// The ambient reflectance of the diffuse channel: `Ra = Rd` per pixel (an albedo-weighted
/// ambient, `Ia = Rd·La`), the pixel's diffuse reflectance as the [`GBuffer`]'s diffuse channel
/// gives it (the [`Material`]'s where that is [`Uniform`]). Nothing more is loaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Albedo;

/// The ambient channel of a [`GBuffer`]: [`Uniform`] (the material's `Ra`), [`Colours`] (an
/// `Ra` per pixel, limited as the other colour channels) or [`Albedo`] (`Ra = Rd` per pixel).
/// Sealed.
pub trait AmbientChannel<T: Float>: Copy + sealed::Sealed {
    /// Whether every pixel has the material's `Ra` ([`Uniform`]).
    const UNIFORM: bool;
    /// What one chunk of pixels loads (nothing for [`Uniform`] and [`Albedo`]).
    type Chunk: Copy;
    /// The number of pixels given (`usize::MAX` where none is loaded).
    fn len(&self) -> usize;
    /// Loads pixels `start..start + count`.
    fn load(&self, start: usize, count: usize) -> Self::Chunk;
    /// Pixel `i`'s `Ra`: `uniform` (the material's), the loaded texel, or `diffuse` (the
    /// pixel's `Rd`).
    fn at(
        chunk: &Self::Chunk,
        i: usize,
        uniform: Reflectance<T>,
        diffuse: Reflectance<T>,
    ) -> Reflectance<T>;
    /// The first `len` pixels, as [`ColourChannel::first`].
    #[doc(hidden)]
    fn first(&self, len: usize) -> Self;
    /// Whether no pixel is given (never where none is loaded).
    #[inline]
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<T: Float> AmbientChannel<T> for Uniform {
    const UNIFORM: bool = true;
    type Chunk = ();
    #[inline(always)]
    fn len(&self) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize) {}
    #[inline(always)]
    fn at(_: &(), _: usize, uniform: Reflectance<T>, _: Reflectance<T>) -> Reflectance<T> {
        uniform
    }
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        *self
    }
}

impl<T: Float> AmbientChannel<T> for Colours<'_, T> {
    const UNIFORM: bool = false;
    type Chunk = Lanes<T>;
    #[inline(always)]
    fn len(&self) -> usize {
        ColourChannel::<T>::len(self)
    }
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> Lanes<T> {
        ColourChannel::<T>::load(self, start, count)
    }
    #[inline(always)]
    fn at(
        chunk: &Lanes<T>,
        i: usize,
        uniform: Reflectance<T>,
        _: Reflectance<T>,
    ) -> Reflectance<T> {
        <Self as ColourChannel<T>>::at(chunk, i, uniform)
    }
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        ColourChannel::<T>::first(self, len)
    }
}

impl sealed::Sealed for Albedo {}
impl<T: Float> AmbientChannel<T> for Albedo {
    const UNIFORM: bool = false;
    type Chunk = ();
    #[inline(always)]
    fn len(&self) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize) {}
    #[inline(always)]
    fn at(_: &(), _: usize, _: Reflectance<T>, diffuse: Reflectance<T>) -> Reflectance<T> {
        diffuse
    }
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        *self
    }
}

/// Every pixel covered (no mask): the default of a [`GBuffer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Full;

/// A coverage mask: pixel `i` is shaded where `covered[i]` is `true`; a pixel where it is
/// `false` (the background) is not shaded and keeps its output as it was, whatever the
/// [`Mode`](crate::batch::Mode). A chunk of pixels none of which is covered costs no more than
/// reading its mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coverage<'a> {
    /// Whether each pixel is covered.
    pub covered: &'a [bool],
}

impl<'a> Coverage<'a> {
    /// The mask.
    #[inline]
    #[must_use]
    pub const fn new(covered: &'a [bool]) -> Self {
        Self { covered }
    }
}

/// The coverage of a [`GBuffer`]: [`Full`] or [`Coverage`]. Sealed.
pub trait CoverageMask: Copy + sealed::Sealed {
    /// Whether there is a mask (`false`: every pixel shaded, nothing loaded).
    const PRESENT: bool;
    /// The number of pixels given (`usize::MAX` for [`Full`]).
    fn len(&self) -> usize;
    /// Whether pixels `start..start + count` are covered (`false` past `count`).
    fn load(&self, start: usize, count: usize) -> [bool; LANES];
    /// The first `len` pixels, as [`ColourChannel::first`].
    #[doc(hidden)]
    fn first(&self, len: usize) -> Self;
    /// Whether no pixel is given (never where none is loaded).
    #[inline]
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl sealed::Sealed for Full {}
impl CoverageMask for Full {
    const PRESENT: bool = false;
    #[inline(always)]
    fn len(&self) -> usize {
        usize::MAX
    }
    #[inline(always)]
    fn load(&self, _: usize, _: usize) -> [bool; LANES] {
        [true; LANES]
    }
    #[inline(always)]
    fn first(&self, _: usize) -> Self {
        *self
    }
}

impl sealed::Sealed for Coverage<'_> {}
impl CoverageMask for Coverage<'_> {
    const PRESENT: bool = true;
    #[inline(always)]
    fn len(&self) -> usize {
        self.covered.len()
    }
    #[inline(always)]
    fn load(&self, start: usize, count: usize) -> [bool; LANES] {
        let mut a = [false; LANES];
        if count == LANES {
            if let Some(c) = self.covered.get(start..start + LANES) {
                a.copy_from_slice(c);
            }
        } else {
            for (o, &x) in a
                .iter_mut()
                .zip(self.covered.iter().skip(start).take(count))
            {
                *o = x;
            }
        }
        a
    }
    #[inline(always)]
    fn first(&self, len: usize) -> Self {
        Coverage::new(&self.covered[..len])
    }
}

/// A G-buffer: per-pixel positions and unit normals (struct of arrays), and the optional
/// per-pixel material channels and shadow factors, each chosen by type (see the module docs).
///
/// Built with [`GBuffer::new`] and the `with_*` methods; a channel not given costs nothing.
///
/// ```
/// use phong::batch::{Colours, Components, GBuffer};
/// let (x, y, z) = ([0.0f32; 4], [0.0f32; 4], [1.0f32; 4]);
/// let (r, g, b) = ([1.0f32; 4], [0.5f32; 4], [0.0f32; 4]);
/// let g = GBuffer::new(Components::new(&x, &y, &x), Components::new(&x, &y, &z))
///     .with_diffuse(Colours::new(&r, &g, &b));
/// assert_eq!(g.len(), 4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GBuffer<
    'a,
    T,
    Rd = Uniform,
    Rs = Uniform,
    Ex = Uniform,
    Vis = Lit,
    Ra = Uniform,
    Cov = Full,
> {
    /// Surface positions.
    pub positions: Components<'a, T>,
    /// Unit normals (not checked).
    pub normals: Components<'a, T>,
    /// The diffuse reflectance `Rd` per pixel, or [`Uniform`].
    pub diffuse: Rd,
    /// The specular reflectance `Rs` per pixel, or [`Uniform`].
    pub specular: Rs,
    /// The exponent `α` per pixel, or [`Uniform`].
    pub exponent: Ex,
    /// Shadow factors per light and pixel, or [`Lit`].
    pub visibility: Vis,
    /// The ambient reflectance `Ra` per pixel ([`Colours`]), the diffuse one ([`Albedo`]),
    /// or [`Uniform`]; read by [`Shader::shade_lights_gbuffer`].
    pub ambient: Ra,
    /// Which pixels are shaded ([`Coverage`]), or [`Full`]; read by
    /// [`Shader::shade_lights_gbuffer`].
    pub coverage: Cov,
}

impl<'a, T> GBuffer<'a, T> {
    /// Positions and normals only: the material's channels for every pixel, every light
    /// visible.
    #[inline]
    #[must_use]
    pub const fn new(positions: Components<'a, T>, normals: Components<'a, T>) -> Self {
        Self {
            positions,
            normals,
            diffuse: Uniform,
            specular: Uniform,
            exponent: Uniform,
            visibility: Lit,
            ambient: Uniform,
            coverage: Full,
        }
    }
}

impl<'a, T, Rd, Rs, Ex, Vis, Ra, Cov> GBuffer<'a, T, Rd, Rs, Ex, Vis, Ra, Cov> {
    /// The same buffer with a diffuse colour per pixel.
    #[inline]
    #[must_use]
    pub fn with_diffuse(
        self,
        rd: Colours<'a, T>,
    ) -> GBuffer<'a, T, Colours<'a, T>, Rs, Ex, Vis, Ra, Cov> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: rd,
            specular: self.specular,
            exponent: self.exponent,
            visibility: self.visibility,
            ambient: self.ambient,
            coverage: self.coverage,
        }
    }

    /// The same buffer with a specular colour per pixel.
    #[inline]
    #[must_use]
    pub fn with_specular(
        self,
        rs: Colours<'a, T>,
    ) -> GBuffer<'a, T, Rd, Colours<'a, T>, Ex, Vis, Ra, Cov> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: self.diffuse,
            specular: rs,
            exponent: self.exponent,
            visibility: self.visibility,
            ambient: self.ambient,
            coverage: self.coverage,
        }
    }

    /// The same buffer with an exponent per pixel.
    #[inline]
    #[must_use]
    pub fn with_exponent(
        self,
        alpha: Exponents<'a, T>,
    ) -> GBuffer<'a, T, Rd, Rs, Exponents<'a, T>, Vis, Ra, Cov> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: self.diffuse,
            specular: self.specular,
            exponent: alpha,
            visibility: self.visibility,
            ambient: self.ambient,
            coverage: self.coverage,
        }
    }

    /// The same buffer with shadow factors, one plane per light.
    #[inline]
    #[must_use]
    pub fn with_visibility(
        self,
        vis: Shadowed<'a, T>,
    ) -> GBuffer<'a, T, Rd, Rs, Ex, Shadowed<'a, T>, Ra, Cov> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: self.diffuse,
            specular: self.specular,
            exponent: self.exponent,
            visibility: vis,
            ambient: self.ambient,
            coverage: self.coverage,
        }
    }

    /// The same buffer with an ambient reflectance `Ra` per pixel (read by
    /// [`Shader::shade_lights_gbuffer`]).
    #[inline]
    #[must_use]
    pub fn with_ambient(
        self,
        ra: Colours<'a, T>,
    ) -> GBuffer<'a, T, Rd, Rs, Ex, Vis, Colours<'a, T>, Cov> {
        self.with_ambient_channel(ra)
    }

    /// The same buffer with the diffuse reflectance as the ambient one, `Ra = Rd` per pixel
    /// (an albedo-weighted ambient; read by [`Shader::shade_lights_gbuffer`]).
    #[inline]
    #[must_use]
    pub fn with_albedo_ambient(self) -> GBuffer<'a, T, Rd, Rs, Ex, Vis, Albedo, Cov> {
        self.with_ambient_channel(Albedo)
    }

    /// The same buffer with a coverage mask: only pixels where `covered[i]` is `true` are
    /// shaded (read by [`Shader::shade_lights_gbuffer`]; see [`Coverage`]).
    #[inline]
    #[must_use]
    pub fn with_coverage(
        self,
        covered: &'a [bool],
    ) -> GBuffer<'a, T, Rd, Rs, Ex, Vis, Ra, Coverage<'a>> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: self.diffuse,
            specular: self.specular,
            exponent: self.exponent,
            visibility: self.visibility,
            ambient: self.ambient,
            coverage: Coverage::new(covered),
        }
    }

    fn with_ambient_channel<A>(self, ambient: A) -> GBuffer<'a, T, Rd, Rs, Ex, Vis, A, Cov> {
        GBuffer {
            positions: self.positions,
            normals: self.normals,
            diffuse: self.diffuse,
            specular: self.specular,
            exponent: self.exponent,
            visibility: self.visibility,
            ambient,
            coverage: self.coverage,
        }
    }
}

impl<
    T: Float,
    Rd: ColourChannel<T>,
    Rs: ColourChannel<T>,
    Ex: ExponentChannel<T>,
    Ra: AmbientChannel<T>,
    Cov: CoverageMask,
> GBuffer<'_, T, Rd, Rs, Ex, Lit, Ra, Cov>
{
    /// The number of pixels every slice covers: the shortest of the positions, the normals,
    /// the given material channels and the coverage mask (a pass also limits it by its
    /// output and shadow factors).
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.geometry_len()
    }

    /// Whether [`GBuffer::len`] is 0.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<
    T: Float,
    Rd: ColourChannel<T>,
    Rs: ColourChannel<T>,
    Ex: ExponentChannel<T>,
    Vis,
    Ra: AmbientChannel<T>,
    Cov: CoverageMask,
> GBuffer<'_, T, Rd, Rs, Ex, Vis, Ra, Cov>
{
    pub(crate) fn geometry_len(&self) -> usize {
        self.positions
            .len()
            .min(self.normals.len())
            .min(self.diffuse.len())
            .min(self.specular.len())
            .min(self.exponent.len())
            .min(self.ambient.len())
            .min(self.coverage.len())
    }
}

impl<T: Float, Rd: ColourChannel<T>, Rs: ColourChannel<T>, Ex: ExponentChannel<T>>
    GBuffer<'_, T, Rd, Rs, Ex>
{
    /// Pixel `i`'s material: `m` with the given channels replaced (`Ra` from `ra`, which may
    /// read the pixel's `Rd`).
    #[inline(always)]
    pub(crate) fn material<L: LobeParams<T>, Ra: AmbientChannel<T>>(
        m: &Material<T, L>,
        rd: &Rd::Chunk,
        rs: &Rs::Chunk,
        ex: &Ex::Chunk,
        ra: &Ra::Chunk,
        i: usize,
    ) -> Material<T, L> {
        let diffuse = Rd::at(rd, i, m.diffuse);
        Material {
            ambient: Ra::at(ra, i, m.ambient, diffuse),
            diffuse,
            specular: Rs::at(rs, i, m.specular),
            lobe: Ex::at(ex, i, m.lobe),
        }
    }
}

/// The cosine below which the lobe of `m` is `+0` in every pixel ([`Specular::zero_cut`]), or
/// 0 where there is none to test (no lobe, an exponent per pixel).
#[inline]
pub(crate) fn cut<T: Float, S: Specular, Ex: ExponentChannel<T>>(
    m: &Material<T, S::Params<T>>,
) -> T {
    if S::PRESENT && Ex::UNIFORM {
        S::zero_cut(m.lobe)
    } else {
        T::ZERO
    }
}

/// A chunk's [`Cosines`] under the incidence `inc(i)` of lane `i`, as two lane arrays (an
/// array of pairs was not vectorised), read back per lane by the closure returned.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn cosine_lanes<T: Float, D: Diffuse, S: Specular>(
    inc: impl Fn(usize) -> Incidence<T, S::Geometry>,
    n: &Lanes<T>,
) -> impl Fn(usize) -> Cosines<T> {
    let (mut n_dot_l, mut lobe) = ([T::ZERO; LANES], [T::ZERO; LANES]);
    for i in 0..LANES {
        let c = Shader::<D, S>::cosines(&inc(i), lane(n, i));
        (n_dot_l[i], lobe[i]) = (c.n_dot_l, c.lobe);
    }
    move |i| Cosines {
        n_dot_l: n_dot_l[i],
        lobe: lobe[i],
    }
}

/// The directional-light pass.
pub(crate) struct Directional<'m, T: Float, D, S: Specular, V, Rd, Rs, Ex, Vis, Ra = Uniform> {
    pub(crate) m: &'m Material<T, S::Params<T>>,
    /// [`Specular::zero_cut`] of the material's lobe (0 with an exponent per pixel).
    pub(crate) cut: T,
    pub(crate) view: V,
    pub(crate) rd: Rd,
    pub(crate) rs: Rs,
    pub(crate) ex: Ex,
    pub(crate) vis: Vis,
    /// The ambient channel.
    pub(crate) ra: Ra,
    pub(crate) model: PhantomData<(D, S)>,
}

impl<T, D, S, V, Rd, Rs, Ex, Vis, Ra> Kernel<T> for Directional<'_, T, D, S, V, Rd, Rs, Ex, Vis, Ra>
where
    T: Float,
    D: Diffuse,
    S: Specular,
    V: View<T>,
    Rd: ColourChannel<T>,
    Rs: ColourChannel<T>,
    Ex: ExponentChannel<T>,
    Vis: Visibility<T>,
    Ra: AmbientChannel<T>,
{
    type Light = DirectionalLight<T>;
    /// The light's geometry for a fixed viewer, and copies of the material and the light:
    /// locals of the tile loop, so their products stay in registers (read through the
    /// references, they were reloaded and multiplied again in every chunk).
    type Prep = (
        Incidence<T, S::Geometry>,
        Material<T, S::Params<T>>,
        DirectionalLight<T>,
    );

    #[inline(always)]
    fn prepare(&self, d: &DirectionalLight<T>, _: Option<&lanes::Bounds<T>>) -> Self::Prep {
        // The incidence is only read for a fixed viewer (`V::PER_PIXEL` false).
        (
            Shader::<D, S>::prepare(d.l(), self.view.v_at(Vec3::ZERO)),
            *self.m,
            *d,
        )
    }

    // Lane `i` indexes every lane array at once: the form the vectoriser takes.
    #[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
    #[inline(always)]
    fn chunk<const TILE_PLAIN: bool>(
        &self,
        _: &DirectionalLight<T>,
        (prep, material, d): &Self::Prep,
        k: usize,
        start: usize,
        count: usize,
        n: &Lanes<T>,
        p: &Lanes<T>,
        emit: impl lanes::Emit<T>,
    ) {
        let (rd, rs, ex, ra) = (
            self.rd.load(start, count),
            self.rs.load(start, count),
            self.ex.load(start, count),
            self.ra.load(start, count),
        );
        let vis = self.vis.load(k, start, count);
        // With a viewer per pixel, each lane's `v` and `h` in lane arrays, one per component
        // (computed per lane with the colours, they were not vectorised); `v` without the
        // scaling and overflow handling where every lane's offset to the eye is plain (the
        // same bits), and `h` as `Shader::prepare` normalises it.
        let zero = [[T::ZERO; LANES]; 3];
        let (v, h) = if V::PER_PIXEL {
            let mut odd = 0u32;
            for i in 0..LANES {
                odd |= u32::from(self.view.plain_score_at(lane(p, i)) != T::ZERO);
            }
            let v = if odd == 0 {
                view_lanes(&self.view, p, true)
            } else {
                view_lanes(&self.view, p, false)
            };
            let l = d.l();
            let l = [[l.x; LANES], [l.y; LANES], [l.z; LANES]];
            (v, halfway_lanes::<T, S>(&l, &v, false))
        } else {
            (zero, zero)
        };
        let at = |i: usize| {
            if V::PER_PIXEL {
                Incidence::<T, S::Geometry>::from_parts(d.l(), lane(&v, i), lane(&h, i))
            } else {
                *prep
            }
        };
        // Each pixel's cosines once, for the test and the colours (computed apart, their
        // normals were gathered twice from an array of structs).
        let cos = cosine_lanes::<T, D, S>(at, n);
        // A dark chunk: in every pixel the light is below the surface or the lobe's cosine
        // below the cut, so every lobe is `+0`: the same colours without evaluating it. The
        // lanes' test runs even without a cut (a compare per lane beside the cosines: fewer
        // instructions than a branch around it, unlike the point pass's).
        let mut lit = 0u32;
        for i in 0..LANES {
            lit |= u32::from(cos(i).may_be_lit(self.cut));
        }
        let dark = (self.cut > T::ZERO) & (lit == 0);
        let colour = |i: usize, lobe: bool| {
            let m =
                GBuffer::<'_, T, Rd, Rs, Ex>::material::<_, Ra>(material, &rd, &rs, &ex, &ra, i);
            let (n, inc) = (lane(n, i), at(i));
            if Vis::PRESENT {
                let w = vis[i].clamp01();
                Shader::<D, S>::shade_scaled_cosines(&m, &d.light, &inc, n, cos(i), w, lobe)
            } else {
                Shader::<D, S>::shade_cosines(&m, &d.light, &inc, n, cos(i), lobe)
            }
        };
        // One loop per case, so that each is straight-line code in lanes.
        if dark {
            emit.emit(&lanes::colours(|i| colour(i, false)));
        } else {
            emit.emit(&lanes::colours(|i| colour(i, true)));
        }
    }
}

/// The point-light pass.
pub(crate) struct Point<'m, T: Float, D, S: Specular, V, Rd, Rs, Ex, Vis, Ra = Uniform> {
    pub(crate) m: &'m Material<T, S::Params<T>>,
    /// [`Specular::zero_cut`] of the material's lobe (0 with an exponent per pixel).
    pub(crate) cut: T,
    pub(crate) view: V,
    pub(crate) rd: Rd,
    pub(crate) rs: Rs,
    pub(crate) ex: Ex,
    pub(crate) vis: Vis,
    /// The ambient channel.
    pub(crate) ra: Ra,
    pub(crate) model: PhantomData<(D, S)>,
}

/// A chunk's point-light geometry in lane arrays, one per component (an array of incidences
/// was not vectorised): `l`, `v`, `h` as stored (the zero vector unless `halfway`), and the
/// falloff; `plain` as in [`Shader::point_geometry_with`], and then `v` by
/// [`View::v_at_plain`] (every lane's offset to the eye plain too). Both flags are constants
/// at each call. With `halfway`, the parts of [`Shader::point_geometry_with`], bit for bit.
#[allow(clippy::type_complexity, clippy::needless_range_loop)]
#[inline(always)]
fn point_lanes<T: Float, A: Attenuation<T>, D: Diffuse, S: Specular, V: View<T>>(
    pl: &PointLight<T, A>,
    view: &V,
    p: &Lanes<T>,
    plain: bool,
    halfway: bool,
) -> (Lanes<T>, Lanes<T>, Lanes<T>, [T; LANES]) {
    let zero = [[T::ZERO; LANES]; 3];
    let (mut l, mut v, mut h, mut falloff) = (zero, zero, zero, [T::ZERO; LANES]);
    if plain {
        // `Shader::point_l_with`'s plain `l` and falloff (`towards_plain`: the offset over the
        // root of its squared length) a step at a time across the lanes: the roots (scalar
        // `sqrtss`, inline assembly) in a loop of their own, so that the rest runs in lanes.
        let mut d = zero;
        for i in 0..LANES {
            set_vec(&mut d, i, pl.position() - lane(p, i));
        }
        let (mut len2, mut len) = ([T::ZERO; LANES], [T::ZERO; LANES]);
        for i in 0..LANES {
            len2[i] = lane(&d, i).length_squared();
        }
        for i in 0..LANES {
            len[i] = len2[i].sqrt();
        }
        for c in 0..3 {
            for i in 0..LANES {
                l[c][i] = d[c][i] / len[i];
            }
        }
        for i in 0..LANES {
            falloff[i] = if A::NEEDS_DISTANCE {
                pl.attenuation_at(len[i])
            } else {
                T::ONE
            };
        }
        let v = view_lanes(view, p, true);
        if halfway {
            h = halfway_lanes::<T, S>(&l, &v, S::FAST_GEOMETRY);
        }
        return (l, v, h, falloff);
    }
    for i in 0..LANES {
        let p = lane(p, i);
        let (li, a) = Shader::<D, S>::point_l_with(pl, p, plain);
        let vi = if plain {
            view.v_at_plain(p)
        } else {
            view.v_at(p)
        };
        set_vec(&mut l, i, li);
        set_vec(&mut v, i, vi);
        if halfway {
            set_vec(&mut h, i, halfway_lanes_at::<T, S>(li, vi));
        }
        falloff[i] = a;
    }
    (l, v, h, falloff)
}

/// Each lane's `v` from `view`: by [`View::v_at_plain`] where `plain` (every lane's offset to
/// the eye plain; a constant at each call), else by [`View::v_at`].
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn view_lanes<T: Float, V: View<T>>(view: &V, p: &Lanes<T>, plain: bool) -> Lanes<T> {
    let mut v = [[T::ZERO; LANES]; 3];
    for i in 0..LANES {
        let p = lane(p, i);
        let vi = if plain {
            view.v_at_plain(p)
        } else {
            view.v_at(p)
        };
        set_vec(&mut v, i, vi);
    }
    v
}

/// The halfway vector of each lane as [`halfway_lanes_at`] stores it (and as
/// [`Shader::prepare`] computes it: the same at every tier, `_fast` is not read), a component
/// at a time across the lanes (per lane, after the chunk's other geometry, it was not
/// vectorised).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn halfway_lanes<T: Float, S: Specular>(l: &Lanes<T>, v: &Lanes<T>, _fast: bool) -> Lanes<T> {
    let mut s = [[T::ZERO; LANES]; 3];
    for c in 0..3 {
        for i in 0..LANES {
            s[c][i] = l[c][i] + v[c][i];
        }
    }
    let mut h = [[T::ZERO; LANES]; 3];
    if S::NEEDS_HALFWAY {
        let (mut len2, mut len) = ([T::ZERO; LANES], [T::ZERO; LANES]);
        for i in 0..LANES {
            len2[i] = lane(&s, i).length_squared();
        }
        // The roots apart: one per lane (a square-root instruction does not run in lanes), the
        // divisions in lanes.
        for i in 0..LANES {
            len[i] = len2[i].sqrt();
        }
        for c in 0..3 {
            for i in 0..LANES {
                h[c][i] = halfway_part(s[c][i], len2[i], len[i]);
            }
        }
    }
    h
}

/// `h` as [`Incidence::for_lobe_with`] stores it for lobe `S` at its tier's geometry.
#[inline(always)]
fn halfway_lanes_at<T: Float, S: Specular>(l: Vec3<T>, v: Vec3<T>) -> Vec3<T> {
    Incidence::<T, S::Geometry>::for_lobe_with(l, v, S::FAST_GEOMETRY).h_stored()
}

impl<T, A, D, S, V, Rd, Rs, Ex, Vis, Ra> Kernel<T>
    for (Point<'_, T, D, S, V, Rd, Rs, Ex, Vis, Ra>, PhantomData<A>)
where
    T: Float,
    A: Attenuation<T>,
    D: Diffuse,
    S: Specular,
    V: View<T>,
    Rd: ColourChannel<T>,
    Rs: ColourChannel<T>,
    Ex: ExponentChannel<T>,
    Vis: Visibility<T>,
    Ra: AmbientChannel<T>,
{
    type Light = PointLight<T, A>;
    /// Copies of the material and the light (see the directional pass), and whether the
    /// offset from every position of the tile to the light (and to a [`Perspective`] view's
    /// eye) is plain.
    type Prep = (Material<T, S::Params<T>>, PointLight<T, A>, bool);
    const BOUNDS: bool = true;

    #[inline(always)]
    fn prepare(&self, pl: &PointLight<T, A>, bounds: Option<&lanes::Bounds<T>>) -> Self::Prep {
        let plain = bounds.is_some_and(|b| {
            b.finite && plain_box(pl.position(), b.lo, b.hi) && self.0.view.plain_box(b.lo, b.hi)
        });
        (*self.0.m, *pl, plain)
    }

    #[inline(always)]
    fn tile_plain(&self, prep: &Self::Prep) -> bool {
        prep.2
    }

    // Lane `i` indexes every lane array at once: the form the vectoriser takes.
    #[allow(clippy::needless_range_loop, clippy::too_many_arguments)]
    #[inline(always)]
    fn chunk<const TILE_PLAIN: bool>(
        &self,
        _: &PointLight<T, A>,
        (material, pl, _): &Self::Prep,
        k: usize,
        start: usize,
        count: usize,
        n: &Lanes<T>,
        p: &Lanes<T>,
        emit: impl lanes::Emit<T>,
    ) {
        let pass = &self.0;
        let (rd, rs, ex, ra) = (
            pass.rd.load(start, count),
            pass.rs.load(start, count),
            pass.ex.load(start, count),
            pass.ra.load(start, count),
        );
        let vis = pass.vis.load(k, start, count);
        // Each lane's geometry first, then (as in the directional pass) whether the chunk is
        // dark, then the colours.
        // In lane arrays, one per component (an array of incidences was not vectorised).
        // Where every lane's offset to the light is plain (the common case), and with a
        // `Perspective` view its offset to the eye, the geometry without the scaling and
        // overflow handling: the same bits, one branch per chunk.
        // Known for a whole tile where `TILE_PLAIN` (from the bounds of its positions, see
        // `lanes`): then no chunk of it is tested.
        let plain = TILE_PLAIN || {
            let mut odd = 0u32;
            for i in 0..LANES {
                let light = plain_score(pl.position() - lane(p, i));
                let score = if V::PER_PIXEL {
                    light + pass.view.plain_score_at(lane(p, i))
                } else {
                    light
                };
                odd |= u32::from(score != T::ZERO);
            }
            odd == 0
        };
        // Except at the fast tier (`S::FAST_GEOMETRY`), the halfway vectors wait for a test
        // of whether any pixel may be lit without them; at the fast tier they come with the
        // geometry (fewer instructions per pixel there, measured both ways with
        // `tools/instr_per_pixel.sh`: the same directions, so the same bits either way).
        let wait = S::NEEDS_HALFWAY && !S::FAST_GEOMETRY;
        // Facing away: in every pixel `n·l` is at most 0 (`facing_bound` is only negative there), so
        // where the diffuse term is then 0 the chunk is ambient only, and its geometry is left
        // at zero (`n·l = 0` gives the same colours; the dark test below finds it dark).
        let away = D::ZERO_FACING_AWAY && plain && {
            // Each lane's bound first, into an array (reduced as it was computed, the lanes
            // were shuffled into one another), then the lanes' test.
            let mut bound = [T::ZERO; LANES];
            for i in 0..LANES {
                bound[i] = facing_bound(pl.position() - lane(p, i), lane(n, i));
            }
            let mut facing = 0u32;
            for i in 0..LANES {
                // NaN compares false: it may face.
                let away = bound[i] < T::ZERO;
                facing |= u32::from(!away);
            }
            facing == 0
        };
        // A pixel's colour from its incidence, cosines and falloff (`dark`: without the lobe).
        let colour = |i: usize, inc: &Incidence<T, S::Geometry>, cos, falloff: T, dark: bool| {
            let m =
                GBuffer::<'_, T, Rd, Rs, Ex>::material::<_, Ra>(material, &rd, &rs, &ex, &ra, i);
            let w = if Vis::PRESENT {
                Shader::<D, S>::point_weight::<T, A>(vis[i], falloff)
            } else {
                falloff
            };
            Shader::<D, S>::point_shade_cosines::<T, A>(
                &m,
                &pl.light,
                inc,
                lane(n, i),
                cos,
                w,
                Vis::PRESENT,
                dark,
            )
        };
        if away {
            // The colours of the zero geometry, without computing it: every lane's normal is
            // finite here (`facing_bound` is NaN or `+∞` otherwise), so `n·l = n·0` is 0 and no
            // lane may be lit; the tests below would find the chunk dark wherever they are made
            // (the one before the halfway vectors always, the last with a cut).
            let zero = Vec3::new(T::ZERO, T::ZERO, T::ZERO);
            let inc = Incidence::<T, S::Geometry>::from_parts(zero, zero, zero);
            let cos = |i: usize| Shader::<D, S>::cosines(&inc, lane(n, i));
            // One loop per case, so that each is straight-line code in lanes.
            emit.emit(&if wait || pass.cut > T::ZERO {
                lanes::colours(|i| colour(i, &inc, cos(i), T::ZERO, true))
            } else {
                lanes::colours(|i| colour(i, &inc, cos(i), T::ZERO, false))
            });
            return;
        }
        let (l, v, mut h, falloff) = if plain {
            point_lanes::<T, A, D, S, V>(pl, &pass.view, p, true, !wait)
        } else {
            point_lanes::<T, A, D, S, V>(pl, &pass.view, p, false, !wait)
        };
        // Dark before its halfway vectors: in every pixel the light is below the surface or
        // `halfway_cosine_bound` rules the lobe's cosine out (below the cut only where the
        // cosine the halfway vector would give is), so the chunk is dark as the test below
        // would find it; `h` stays zero, unread in a dark chunk.
        let early_dark = wait && {
            // Below the least cut the test is not made: every lane counts as lit.
            // (The cut is never NaN: `zero_cut` is finite.)
            let untested = pass.cut < T::from_f64(MAY_REACH_MIN_CUT);
            let (mut n_dot_l, mut bound) = ([T::ZERO; LANES], [T::ZERO; LANES]);
            for i in 0..LANES {
                let (li, ni) = (lane(&l, i), lane(n, i));
                n_dot_l[i] = ni.dot(li);
                bound[i] = halfway_cosine_bound(li, lane(&v, i), ni);
            }
            let mut lit = 0u32;
            for i in 0..LANES {
                // NaN compares false: it may reach the cut.
                let below = bound[i] < pass.cut;
                let may = !below;
                lit |= u32::from((n_dot_l[i] > T::ZERO) & (may | untested));
            }
            lit == 0
        };
        if wait && !early_dark {
            h = halfway_lanes::<T, S>(&l, &v, S::FAST_GEOMETRY);
        }
        let at = |i: usize| {
            Incidence::<T, S::Geometry>::from_parts(lane(&l, i), lane(&v, i), lane(&h, i))
        };
        // Each pixel's cosines once, for the test and the colours. Whether the chunk is dark,
        // without branches in the lanes (a bool `&=` became an early exit); not tested at all
        // without a cut.
        let cos = cosine_lanes::<T, D, S>(at, n);
        let dark = early_dark
            || pass.cut > T::ZERO && {
                let mut lit = 0u32;
                for i in 0..LANES {
                    lit |= u32::from(cos(i).may_be_lit(pass.cut));
                }
                lit == 0
            };
        // One emit for both cases (one in each, as in the directional pass, was slower here).
        // One loop per case, so that each is straight-line code in lanes.
        emit.emit(&if dark {
            lanes::colours(|i| colour(i, &at(i), cos(i), falloff[i], true))
        } else {
            lanes::colours(|i| colour(i, &at(i), cos(i), falloff[i], false))
        });
    }
}

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The G-buffer pass under directional lights: `out[i]` is the sum over `lights` at pixel
    /// `i` of `g`, seen from `view`.
    ///
    /// Per pixel `i` and light `k`: `Ia + w·(Id + Is)` with the pixel's material (the
    /// [`Material`] `m` with the channels `g` gives per pixel in place of its own), `n =
    /// g.normals[i]`, `v = view.v_at(g.positions[i])` and `w` light `k`'s shadow factor
    /// limited to `[0, 1]` (1 with [`Lit`]); the lights' parts summed in order, saturating at
    /// `T::MAX`. Bit-equal to [`Shader::shade_directional_visible`] per pixel with that
    /// material, `v` and factors (so, with [`Lit`], to [`Shader::shade_directional`]), and so
    /// within the scalar path's bounds: the lobe's tier bound ([`precision`](crate::precision))
    /// plus the roundings of the dot products and sums. With an [`Orthographic`] view each
    /// light's halfway vector is prepared once per light; with a [`Perspective`] one, `v` and
    /// `h` are computed per pixel (the positions are read only then).
    ///
    /// Preconditions: unit normals and (orthographic) a unit `v`, not checked. Degenerate
    /// input as for the scalar sums (see [`Shader`]); out-of-range texels are limited
    /// ([`Reflectance::saturating`], [`Exponent::saturating`]); a pixel at the eye gets the
    /// zero `v` ([`Perspective`]). Processes `len`, the shortest of the given slices (each
    /// shadow plane of a light in `lights` included) and `out`, leaves the rest of `out`
    /// untouched and returns `len`; never panics. With no lights the output is black.
    ///
    /// ```
    /// use phong::batch::{Channels, Colours, Components, GBuffer, Perspective};
    /// use phong::{DirectionalLight, Light, Material, Shader, Vec3};
    /// type Model = Shader;
    /// let m = Material::<f32>::new([0.0; 3], [0.5; 3], [0.3; 3], 64.0)?;
    /// let sun = [DirectionalLight::new(Light::white(1.0)?, [0.0, 0.0, 1.0])?];
    /// let (x, y, z) = ([0.0f32; 2], [0.0f32; 2], [1.0f32; 2]);
    /// let (red, zero, one) = ([1.0f32, 0.0], [0.0f32; 2], [1.0f32; 2]);
    /// let g = GBuffer::new(Components::new(&x, &y, &x), Components::new(&x, &y, &z))
    ///     .with_diffuse(Colours::new(&one, &zero, &red));
    /// let (mut r, mut gr, mut b) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
    /// let eye = Perspective::new(Vec3::new(0.0, 0.0, 5.0));
    /// let n = Model::shade_directional_gbuffer(&m, &sun, eye, &g, Channels::new(&mut r, &mut gr, &mut b));
    /// assert_eq!(n, 2);
    /// assert!(b[0] > b[1] && r[0] == r[1]); // per-pixel diffuse blue: 1, then 0
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_directional_gbuffer<T, V, Rd, Rs, Ex, Vis>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        view: V,
        g: &GBuffer<'_, T, Rd, Rs, Ex, Vis>,
        out: Channels<'_, T>,
    ) -> usize
    where
        T: Float,
        V: View<T>,
        Rd: ColourChannel<T>,
        Rs: ColourChannel<T>,
        Ex: ExponentChannel<T>,
        Vis: Visibility<T>,
    {
        let mut out = out;
        let len = g
            .geometry_len()
            .min(out.len())
            .min(g.visibility.len(lights.len()));
        let kernel = Directional::<T, D, S, V, Rd, Rs, Ex, Vis> {
            m,
            cut: cut::<T, S, Ex>(m),
            view,
            rd: g.diffuse.first(len),
            rs: g.specular.first(len),
            ex: g.exponent.first(len),
            vis: g.visibility,
            ra: Uniform,
            model: PhantomData,
        };
        if V::PER_PIXEL {
            lanes::run(&kernel, lights, &g.normals, &g.positions, &mut out, len);
        } else {
            lanes::run(&kernel, lights, &g.normals, &Unread, &mut out, len);
        }
        len
    }

    /// The G-buffer pass under point lights (with their falloff `A`): `out[i]` is the sum over
    /// `lights` at pixel `i` of `g`, seen from `view`.
    ///
    /// Per pixel `i` and light `k`: `Ia + w·A(d)·(Id + Is)` with `l` and `d` as in
    /// [`Shader::shade_point`] at `p = g.positions[i]`, the pixel's material (as in
    /// [`Shader::shade_directional_gbuffer`]), `n = g.normals[i]`, `v = view.v_at(p)` and `w`
    /// the shadow factor limited to `[0, 1]` (1 with [`Lit`]). Bit-equal to
    /// [`Shader::shade_point_visible`] per pixel with that material, `v` and factors (with
    /// [`Lit`], to [`Shader::shade_point`]), so within the scalar path's bounds (the tier's,
    /// plus the few ulps of `l`, `h` and the dot products).
    ///
    /// Preconditions, degenerate input and lengths as for
    /// [`Shader::shade_directional_gbuffer`]; a pixel at a light's position gets that light's
    /// ambient part only. Never panics.
    ///
    /// ```
    /// use phong::batch::{Channels, Components, GBuffer, Orthographic, Shadowed};
    /// use phong::{InverseSquare, Light, Material, PointLight, Shader, Vec3};
    /// type Model = Shader;
    /// let m = Material::<f32>::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0)?;
    /// let lamp = [PointLight::new(Light::white(4.0)?, [0.0, 0.0, 2.0])?.with_attenuation(InverseSquare)];
    /// let (x, y, z) = ([0.0f32; 2], [0.0f32; 2], [1.0f32; 2]);
    /// let shadow = [1.0f32, 0.0]; // the second pixel in shadow
    /// let planes = [&shadow[..]];
    /// let g = GBuffer::new(Components::new(&x, &y, &x), Components::new(&x, &y, &z))
    ///     .with_visibility(Shadowed::new(&planes));
    /// let (mut r, mut gr, mut b) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
    /// let view = Orthographic::new(Vec3::Z);
    /// Model::shade_point_gbuffer(&m, &lamp, view, &g, Channels::new(&mut r, &mut gr, &mut b));
    /// assert_eq!(r, [1.0, 0.0]); // 4/2² and shadow
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_point_gbuffer<T, A, V, Rd, Rs, Ex, Vis>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        view: V,
        g: &GBuffer<'_, T, Rd, Rs, Ex, Vis>,
        out: Channels<'_, T>,
    ) -> usize
    where
        T: Float,
        A: Attenuation<T>,
        V: View<T>,
        Rd: ColourChannel<T>,
        Rs: ColourChannel<T>,
        Ex: ExponentChannel<T>,
        Vis: Visibility<T>,
    {
        let mut out = out;
        let len = g
            .geometry_len()
            .min(out.len())
            .min(g.visibility.len(lights.len()));
        let kernel = (
            Point::<T, D, S, V, Rd, Rs, Ex, Vis> {
                m,
                cut: cut::<T, S, Ex>(m),
                view,
                rd: g.diffuse.first(len),
                rs: g.specular.first(len),
                ex: g.exponent.first(len),
                vis: g.visibility,
                ra: Uniform,
                model: PhantomData,
            },
            PhantomData::<A>,
        );
        lanes::run(&kernel, lights, &g.normals, &g.positions, &mut out, len);
        len
    }
}

/// The pass every batch entry point of [`batch`](crate::batch) runs: the material's own
/// channels, a fixed viewer, the given visibility.
#[inline(always)]
pub(crate) fn directional<T: Float, D: Diffuse, S: Specular, Vis: Visibility<T>>(
    m: &Material<T, S::Params<T>>,
    v: Vec3<T>,
    vis: Vis,
) -> Directional<'_, T, D, S, Orthographic<T>, Uniform, Uniform, Uniform, Vis> {
    Directional {
        m,
        cut: cut::<T, S, Uniform>(m),
        view: Orthographic::new(v),
        rd: Uniform,
        rs: Uniform,
        ex: Uniform,
        vis,
        ra: Uniform,
        model: PhantomData,
    }
}

/// As [`directional`], for point lights with falloff `A`.
#[inline(always)]
#[allow(clippy::type_complexity)]
pub(crate) fn point<T: Float, A, D: Diffuse, S: Specular, Vis: Visibility<T>>(
    m: &Material<T, S::Params<T>>,
    v: Vec3<T>,
    vis: Vis,
) -> (
    Point<'_, T, D, S, Orthographic<T>, Uniform, Uniform, Uniform, Vis>,
    PhantomData<A>,
) {
    (
        Point {
            m,
            cut: cut::<T, S, Uniform>(m),
            view: Orthographic::new(v),
            rd: Uniform,
            rs: Uniform,
            ex: Uniform,
            vis,
            ra: Uniform,
            model: PhantomData,
        },
        PhantomData,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::CompositionVisitor;
    // Every composition where debug assertions are off (`cargo test --release`, CI's
    // .ci/steps/30-full.sh); a spanning set
    // of them (every diffuse term, lobe and tier) in debug builds, where each composition's
    // kernels cost compile time (see `registry::for_each_composition_spanning`).
    use crate::precision::{Faithful, Fast};
    #[cfg(not(debug_assertions))]
    use crate::registry::for_each_composition;
    #[cfg(debug_assertions)]
    use crate::registry::for_each_composition_spanning as for_each_composition;
    use crate::{
        BlinnPhong, Clamped, Light, NoDiffuse, NoSpecular, Phong, TwoSided, edge, invariants,
    };
    use std::vec;
    use std::vec::Vec;

    fn bits<T: Float>(c: Rgb<T>) -> [u64; 3] {
        c.to_array().map(Float::to_bits_u64)
    }

    /// Per-pixel inputs: normals over the whole sphere and every edge vector and configuration
    /// vector; positions on a plane (one at a light, one at the eye, one just beside the eye)
    /// then the edge vectors;
    /// texels from the edge scalars (out of range, NaN and infinite among them) and the edge
    /// reflectances; exponents from the edge exponents and scalars; shadow factors from the
    /// edge scalars. `len` is not a multiple of the lane width, so the padded tail runs too.
    struct Inputs<T> {
        n: Vec<Vec3<T>>,
        p: Vec<Vec3<T>>,
        texel: Vec<T>,
        alpha: Vec<T>,
        vis: Vec<T>,
    }

    fn inputs<T: Float>() -> Inputs<T> {
        let f = T::from_f64;
        let ring = (0..40).map(|i| {
            let (t, p) = (i as f64 * 0.7, i as f64 * 0.31);
            Vec3::new(f(t.cos() * p.sin()), f(t.sin() * p.sin()), f(p.cos()))
        });
        // A sphere's normals in raster order (16 × 16): whole chunks where every lobe is `+0`
        // and chunks where none is, as in a frame.
        let sphere = (0..16 * 16).map(|i| {
            let x = ((i % 16) as f64 + 0.5) / 8.0 - 1.0;
            let y = 1.0 - ((i / 16) as f64 + 0.5) / 8.0;
            let r2: f64 = x * x + y * y;
            let (x, y, z) = if r2 < 1.0 {
                (x, y, (1.0 - r2).sqrt())
            } else {
                (x / r2.sqrt(), y / r2.sqrt(), 0.0)
            };
            Vec3::new(f(x), f(y), f(z))
        });
        let mut n: Vec<Vec3<T>> = ring
            .chain(edge::vectors())
            .chain(edge::configs().flat_map(|c| [c.n, c.l, c.v]))
            .chain(sphere)
            .collect();
        if n.len() % LANES == 0 {
            n.push(Vec3::Z);
        }
        let len = n.len();
        let mut p: Vec<Vec3<T>> = [Vec3::ZERO, Vec3::new(f(0.0), f(0.0), f(4.0))]
            .into_iter()
            .chain((0..62).map(|i| {
                let c = |x: usize| f(x as f64 * 0.25 - 1.0);
                Vec3::new(c(i % 8), c(i / 8), f(0.1))
            }))
            .chain(edge::vectors().cycle())
            .take(len)
            .collect();
        // A point `2⁻⁸⁰` beside the eye, in the first chunk: an offset to the eye too short to
        // be plain (its square underflows in `f32`) where the chunk's offsets to the second
        // light are plain, at a normal facing that light with its lobe lit.
        p.insert(6, Vec3::new(f(libm::exp2(-80.0)), f(0.0), f(4.0)));
        p.truncate(len);
        let texel = edge::reflectances()
            .chain(edge::scalars())
            .cycle()
            .take(len + 7)
            .collect();
        let alpha = edge::exponents()
            .chain(edge::scalars())
            .cycle()
            .take(len + 3)
            .collect();
        let vis = [T::ONE, T::ZERO, T::HALF]
            .into_iter()
            .chain(edge::scalars())
            .cycle()
            .take(len)
            .collect();
        Inputs {
            n,
            p,
            texel,
            alpha,
            vis,
        }
    }

    type Xyz<T> = (Vec<T>, Vec<T>, Vec<T>);
    fn split<T: Float>(a: &[Vec3<T>]) -> Xyz<T> {
        (
            a.iter().map(|u| u.x).collect(),
            a.iter().map(|u| u.y).collect(),
            a.iter().map(|u| u.z).collect(),
        )
    }

    /// The G-buffer a test pass reads: geometry only, with shadow planes, or with every
    /// per-pixel channel (and the shadow planes).
    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Mode {
        Plain,
        Shadowed,
        Textured,
    }

    /// Every G-buffer form (uniform and per-pixel materials, both views, lit and shadowed, 0,
    /// 1 and 3 lights, with and without falloff) equals the scalar sums per pixel bit for bit,
    /// and gives valid energies. With `ALL` false, only the two forms that read every
    /// per-pixel channel in perspective (directional, and point with falloff): the other
    /// forms' kernels are then not instantiated at all (the `!ALL` arm below is decided at
    /// monomorphisation), and they are what a debug build of these tests spends its time on.
    fn gbuffer_equals_scalar<D: Diffuse, S: Specular, T: Float, const ALL: bool>() {
        let f = T::from_f64;
        let m = Material::new([f(0.1); 3], [0.7, 0.4, 0.2].map(f), [f(0.5); 3], f(40.0)).unwrap();
        let m = m.for_lobe::<S>();
        let light = |a: f64, d: f64| Light::new([f(a); 3], [f(d); 3], [f(d); 3]).unwrap();
        let dirs = [
            DirectionalLight::new(light(0.2, 1.0), [0.0, 0.3, 1.0].map(f)).unwrap(),
            DirectionalLight::new(light(0.0, 0.5), [-1.0, 0.2, -0.1].map(f)).unwrap(),
            DirectionalLight::new(light(0.1, 2.0), [0.6, -0.6, 0.5].map(f)).unwrap(),
        ];
        let points = [
            PointLight::new(light(0.2, 1.0), [0.0, 0.0, 3.0].map(f)).unwrap(),
            PointLight::new(light(0.0, 0.5), [-2.0, 1.0, 0.5].map(f)).unwrap(),
            PointLight::new(light(0.1, 2.0), [0.0; 3].map(f)).unwrap(),
        ];
        let falloff = points.map(|p| p.with_attenuation(crate::InverseSquare));
        let inp = inputs::<T>();
        let len = inp.n.len();
        let (nx, ny, nz) = split(&inp.n);
        let (px, py, pz) = split(&inp.p);
        let t = &inp.texel;
        let rd = Colours::new(&t[..], &t[1..], &t[2..]);
        let rs = Colours::new(&t[3..], &t[4..], &t[5..]);
        let ex = Exponents::new(&inp.alpha[..]);
        let (v1, v2): (Vec<T>, Vec<T>) = (inp.vis.iter().rev().copied().collect(), inp.vis.clone());
        let planes = [&inp.vis[..], &v1[..], &v2[..]];
        let base = GBuffer::new(
            Components::new(&px, &py, &pz),
            Components::new(&nx, &ny, &nz),
        );
        let full = base
            .with_diffuse(rd)
            .with_specular(rs)
            .with_exponent(ex)
            .with_visibility(Shadowed::new(&planes[..2]));
        let ortho = Orthographic::new(Vec3::new(T::ZERO, f(0.6), f(0.8)));
        let eye = Perspective::new(Vec3::new(f(0.0), f(0.0), f(4.0)));
        let pixel_material = |i: usize| Material {
            ambient: m.ambient,
            diffuse: Reflectance::saturating(Rgb::new(t[i], t[i + 1], t[i + 2])),
            specular: Reflectance::saturating(Rgb::new(t[i + 3], t[i + 4], t[i + 5])),
            lobe: m.lobe.with_exponent(Exponent::saturating(inp.alpha[i])),
        };
        // `shadowed`: the uniform material with shadow planes (what `full` has but its channels).
        let shadowed = base.with_visibility(Shadowed::new(&planes[..2]));
        let shade_all = |k: usize, persp: bool, mode: Mode, point: Option<bool>| {
            let (mut r, mut g, mut b) = (vec![T::NAN; len], vec![T::NAN; len], vec![T::NAN; len]);
            let out = Channels::new(&mut r, &mut g, &mut b);
            type Sh<D, S> = Shader<D, S>;
            let got = match (point, persp, mode) {
                (None, true, Mode::Textured) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], eye, &full, out)
                }
                (Some(true), true, _) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &falloff[..k], eye, &full, out)
                }
                _ if !ALL => unreachable!("only the two forms above run where not `ALL`"),
                (None, false, Mode::Shadowed) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], ortho, &shadowed, out)
                }
                (None, true, Mode::Shadowed) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], eye, &shadowed, out)
                }
                (Some(false), false, Mode::Shadowed) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], ortho, &shadowed, out)
                }
                (Some(false), true, Mode::Shadowed) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], eye, &shadowed, out)
                }
                (None, false, Mode::Plain) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], ortho, &base, out)
                }
                (None, true, Mode::Plain) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], eye, &base, out)
                }
                (None, false, Mode::Textured) => {
                    Sh::<D, S>::shade_directional_gbuffer(&m, &dirs[..k], ortho, &full, out)
                }
                (Some(false), false, Mode::Plain) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], ortho, &base, out)
                }
                (Some(false), true, Mode::Plain) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], eye, &base, out)
                }
                (Some(false), false, Mode::Textured) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], ortho, &full, out)
                }
                (Some(false), true, Mode::Textured) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &points[..k], eye, &full, out)
                }
                (Some(true), false, _) => {
                    Sh::<D, S>::shade_point_gbuffer(&m, &falloff[..k], ortho, &full, out)
                }
            };
            assert_eq!(got, len);
            (r, g, b)
        };
        for k in [0, 1, 3] {
            for persp in [false, true] {
                for mode in [Mode::Plain, Mode::Shadowed, Mode::Textured] {
                    for point in [None, Some(false), Some(true)] {
                        let mode = if point == Some(true) {
                            Mode::Textured
                        } else {
                            mode
                        };
                        let textured = mode == Mode::Textured;
                        let richest = persp && textured && point != Some(false);
                        if !(ALL || richest) {
                            continue;
                        }
                        let (r, g, b) = shade_all(k, persp, mode, point);
                        for i in 0..len {
                            let (p, n) = (inp.p[i], inp.n[i]);
                            let v = if persp { eye.v_at(p) } else { ortho.v };
                            let mi = if textured { pixel_material(i) } else { m };
                            let vis: Vec<T> = planes[..2].iter().map(|pl| pl[i]).collect();
                            let vis = if mode == Mode::Plain {
                                &[][..]
                            } else {
                                &vis[..]
                            };
                            let want = match point {
                                None => Shader::<D, S>::shade_directional_visible(
                                    &mi,
                                    &dirs[..k],
                                    v,
                                    n,
                                    vis,
                                ),
                                Some(false) => Shader::<D, S>::shade_point_visible(
                                    &mi,
                                    &points[..k],
                                    v,
                                    p,
                                    n,
                                    vis,
                                ),
                                Some(true) => Shader::<D, S>::shade_point_visible(
                                    &mi,
                                    &falloff[..k],
                                    v,
                                    p,
                                    n,
                                    vis,
                                ),
                            };
                            if mode == Mode::Plain {
                                let plain = match point {
                                    None => {
                                        Shader::<D, S>::shade_directional(&mi, &dirs[..k], v, n)
                                    }
                                    _ => Shader::<D, S>::shade_point(&mi, &points[..k], v, p, n),
                                };
                                assert_eq!(bits(plain), bits(want));
                            }
                            let got = Rgb::new(r[i], g[i], b[i]);
                            assert_eq!(
                                bits(got),
                                bits(want),
                                "{k} lights, perspective {persp}, {mode:?}, {point:?}, pixel {i}"
                            );
                            invariants::energy_is_valid(got).unwrap();
                        }
                    }
                }
            }
        }
    }

    /// Every form for each composition visited where debug assertions are off; in debug
    /// builds, the two richest forms for each composition of the spanning set and every form
    /// for [`every_form_in_debug`]'s compositions.
    struct GBufferEqualsScalar<T>(PhantomData<T>);
    impl<T: Float> CompositionVisitor for GBufferEqualsScalar<T> {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            gbuffer_equals_scalar::<D, S, T, { !cfg!(debug_assertions) }>();
        }
    }

    /// The compositions that meet every G-buffer form in debug builds: each diffuse term, each
    /// lobe and none; the lobes at two tiers, one of them `Fast`, whose batches order their
    /// work differently (`Pow::FAST_GEOMETRY`).
    fn every_form_in_debug<T: Float>() {
        if cfg!(debug_assertions) {
            gbuffer_equals_scalar::<Clamped, Phong<Faithful>, T, true>();
            gbuffer_equals_scalar::<TwoSided, BlinnPhong<Fast>, T, true>();
            gbuffer_equals_scalar::<NoDiffuse, NoSpecular, T, true>();
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn gbuffer_is_bit_equal_to_scalar_f32() {
        for_each_composition(&mut GBufferEqualsScalar::<f32>(PhantomData));
        every_form_in_debug::<f32>();
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn gbuffer_is_bit_equal_to_scalar_f64() {
        for_each_composition(&mut GBufferEqualsScalar::<f64>(PhantomData));
        every_form_in_debug::<f64>();
    }

    /// Lengths: the shortest of every given slice (a shadow plane of a light in the list
    /// included, a plane beyond the lights not), the rest of the output untouched; every
    /// length around the lane width and the tile.
    #[test]
    fn the_shortest_slice_decides_and_the_rest_is_untouched() {
        type M = Shader;
        let m = Material::<f32>::new([0.1; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
        let sun = [DirectionalLight::new(Light::white(1.0).unwrap(), [0.0, 0.0, 1.0]).unwrap()];
        let big = vec![0.5f32; 600];
        let z = vec![1.0f32; 600];
        let short = vec![1.0f32; 5];
        let planes = [&big[..], &short[..]];
        for len in [0, 1, 7, 8, 9, 15, 16, 17, 255, 256, 257, 513] {
            let c = Components::new(&big[..len], &big, &z);
            let g = GBuffer::new(c, Components::new(&big, &big, &z));
            let (mut r, mut gr, mut b) = (vec![-1.0f32; 600], vec![-1.0f32; 600], vec![-1.0; 600]);
            let out = Channels::new(&mut r, &mut gr, &mut b);
            let ortho = Orthographic::new(Vec3::Z);
            assert_eq!(M::shade_directional_gbuffer(&m, &sun, ortho, &g, out), len);
            assert!(r[..len].iter().all(|&c| c >= 0.0) && r[len..].iter().all(|&c| c == -1.0));
            // Only the first plane belongs to a light: the second is not a limit.
            let gs = g.with_visibility(Shadowed::new(&planes));
            let out = Channels::new(&mut r, &mut gr, &mut b);
            assert_eq!(M::shade_directional_gbuffer(&m, &sun, ortho, &gs, out), len);
            let two = [sun[0]; 2];
            let out = Channels::new(&mut r, &mut gr, &mut b);
            assert_eq!(
                M::shade_directional_gbuffer(&m, &two, ortho, &gs, out),
                len.min(5)
            );
            let gd = g.with_diffuse(Colours::new(&big, &short, &big));
            let out = Channels::new(&mut r, &mut gr, &mut b);
            assert_eq!(
                M::shade_directional_gbuffer(&m, &sun, ortho, &gd, out),
                len.min(5)
            );
        }
    }
}
