//! The G-buffer pass of a whole scene: every light of a [`SceneLight`] slice, whatever its
//! kind, in one call ([`Shader::shade_lights_gbuffer`]), written into the output or added to
//! it ([`Mode`]), with the G-buffer's optional per-pixel ambient and coverage mask.
//!
//! Each light is dispatched once per tile of pixels (never per pixel; an ambient light or a
//! spot once per chunk of pixels) to its kind's lane kernel: a directional light to the directional pass's, a point
//! light (each falloff) to the point pass's, so each of their parts is the bits of the
//! per-kind pass; a spot light runs the one per-light body of the per-hit call
//! ([`LightSource::incident`], then [`Shader::shade_incident`]) in each lane, and an ambient
//! light adds `Ra·La` per pixel. The lights loop inside each tile, so the output is read and
//! written once per light while the tile is in L1, and the tile's positions' bounds are
//! folded once for every point light.

use crate::batch::Channels;
use crate::hit::Hit;
use crate::lobes::specular::Specular;
use crate::math::Float;
use crate::scene::attenuation::{Gl, InverseSquare, NoFalloff};
use crate::shading::gbuffer::{
    AmbientChannel, ColourChannel, CoverageMask, Directional, ExponentChannel, GBuffer, Point,
    View, Visibility, cut,
};
use crate::shading::lanes::{self, Bounds, Kernel, LANES, Lanes, lane};
use crate::terms::lambert::Diffuse;
use crate::{Light, LightSource, Material, SceneLight, Shader, Spot};
use core::marker::PhantomData;

/// What [`Shader::shade_lights_gbuffer`] does with the output: write the sum over the lights
/// into it, or add the sum to what it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Mode {
    /// `out[i]` is the sum over the lights (the per-kind passes' behaviour).
    #[default]
    Overwrite,
    /// The lights' parts are added to `out[i]` (a previous pass's colours, an emissive or
    /// sky term), saturating at `T::MAX` after each light as the sum does.
    Add,
}

/// The part of the scene pass that has no lane kernel of its own: ambient lights and spots.
pub(crate) struct Each<'m, T: Float, D, S: Specular, V, Rd, Rs, Ex, Vis, Ra> {
    m: &'m Material<T, S::Params<T>>,
    view: V,
    rd: Rd,
    rs: Rs,
    ex: Ex,
    vis: Vis,
    ra: Ra,
    model: PhantomData<(D, S)>,
}

impl<T, D, S, V, Rd, Rs, Ex, Vis, Ra> Each<'_, T, D, S, V, Rd, Rs, Ex, Vis, Ra>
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
    /// Each lane's material, from the chunk's channels.
    #[inline(always)]
    fn materials(
        &self,
        material: &Material<T, S::Params<T>>,
        start: usize,
        count: usize,
    ) -> impl Fn(usize) -> Material<T, S::Params<T>> {
        let (rd, rs, ex, ra) = (
            self.rd.load(start, count),
            self.rs.load(start, count),
            self.ex.load(start, count),
            self.ra.load(start, count),
        );
        let material = *material;
        move |i| GBuffer::<'_, T, Rd, Rs, Ex>::material::<_, Ra>(&material, &rd, &rs, &ex, &ra, i)
    }

    /// An ambient light's chunk: `Ra·La` per pixel (what [`Shader::shade_lights`] adds for
    /// it), whatever the visibility.
    #[inline(always)]
    fn ambient(
        &self,
        material: &Material<T, S::Params<T>>,
        light: &Light<T>,
        start: usize,
        count: usize,
    ) -> Lanes<T> {
        if Ra::UNIFORM {
            // The same `Ra·La` in every lane, computed once.
            let c = material.ambient.rgb() * light.ambient.rgb();
            return [[c.r; LANES], [c.g; LANES], [c.b; LANES]];
        }
        let m = self.materials(material, start, count);
        lanes::colours(|i| m(i).ambient.rgb() * light.ambient.rgb())
    }

    /// A light's chunk through the per-hit body: per lane its [`LightSource::incident`] at
    /// the pixel's position (the weight times the pixel's shadow factor limited to `[0, 1]`,
    /// where there are factors), shaded by [`Shader::shade_incident`] with the pixel's
    /// material, normal and `v`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn incident<L: LightSource<T>>(
        &self,
        material: &Material<T, S::Params<T>>,
        light: &L,
        k: usize,
        start: usize,
        count: usize,
        n: &Lanes<T>,
        p: &Lanes<T>,
    ) -> Lanes<T> {
        let m = self.materials(material, start, count);
        let vis = self.vis.load(k, start, count);
        lanes::colours(|i| {
            let point = lane(p, i);
            let hit = Hit {
                point,
                normal: lane(n, i),
                view: self.view.v_at(point),
            };
            let mut incident = light.incident(point);
            if Vis::PRESENT {
                incident.weight = vis[i].clamp01() * incident.weight;
            }
            Shader::<D, S>::shade_incident(&m(i), &incident, &hit)
        })
    }
}

/// What the scene pass prepares per light and tile: the kind's own preparation (the
/// directional and point passes'), or a copy of the material and the light.
pub(crate) enum Prepared<T: Float, M, Dir, Pn, Pi, Pg> {
    Ambient(M, Light<T>),
    Directional(Dir),
    Point(Pn),
    PointInverseSquare(Pi),
    PointGl(Pg),
    Spot(M, Spot<T, NoFalloff>),
    SpotInverseSquare(M, Spot<T, InverseSquare>),
    SpotGl(M, Spot<T, Gl<T>>),
}

/// The point pass of falloff `A`, as a kernel.
type PointPass<'m, T, A, D, S, V, Rd, Rs, Ex, Vis, Ra> =
    (Point<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra>, PhantomData<A>);

/// The scene pass: a kernel per light kind and the coverage mask; `ADD` for [`Mode::Add`].
pub(crate) struct Scene<'m, T: Float, D, S: Specular, V, Rd, Rs, Ex, Vis, Ra, Cov, const ADD: bool>
{
    dir: Directional<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    point: PointPass<'m, T, NoFalloff, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    square: PointPass<'m, T, InverseSquare, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    gl: PointPass<'m, T, Gl<T>, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    each: Each<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    cov: Cov,
}

type DirPrep<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra> =
    <Directional<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra> as Kernel<T>>::Prep;
type PointPrep<'m, T, A, D, S, V, Rd, Rs, Ex, Vis, Ra> =
    <PointPass<'m, T, A, D, S, V, Rd, Rs, Ex, Vis, Ra> as Kernel<T>>::Prep;

impl<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra, Cov, const ADD: bool> Kernel<T>
    for Scene<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra, Cov, ADD>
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
    Cov: CoverageMask,
{
    type Light = SceneLight<T>;
    #[allow(clippy::type_complexity)]
    type Prep = Prepared<
        T,
        Material<T, S::Params<T>>,
        DirPrep<'m, T, D, S, V, Rd, Rs, Ex, Vis, Ra>,
        PointPrep<'m, T, NoFalloff, D, S, V, Rd, Rs, Ex, Vis, Ra>,
        PointPrep<'m, T, InverseSquare, D, S, V, Rd, Rs, Ex, Vis, Ra>,
        PointPrep<'m, T, Gl<T>, D, S, V, Rd, Rs, Ex, Vis, Ra>,
    >;
    const BOUNDS: bool = true;
    const MASKED: bool = Cov::PRESENT;

    #[inline(always)]
    fn prepare(&self, light: &SceneLight<T>, bounds: Option<&Bounds<T>>) -> Self::Prep {
        let m = *self.each.m;
        match light {
            SceneLight::Ambient(a) => Prepared::Ambient(m, a.incident(crate::Vec3::ZERO).light),
            SceneLight::Directional(d) => Prepared::Directional(self.dir.prepare(d, None)),
            SceneLight::Point(l) => Prepared::Point(self.point.prepare(l, bounds)),
            SceneLight::PointInverseSquare(l) => {
                Prepared::PointInverseSquare(self.square.prepare(l, bounds))
            }
            SceneLight::PointGl(l) => Prepared::PointGl(self.gl.prepare(l, bounds)),
            SceneLight::Spot(s) => Prepared::Spot(m, *s),
            SceneLight::SpotInverseSquare(s) => Prepared::SpotInverseSquare(m, *s),
            SceneLight::SpotGl(s) => Prepared::SpotGl(m, *s),
        }
    }

    #[inline(always)]
    fn tile_plain(&self, prep: &Self::Prep) -> bool {
        match prep {
            Prepared::Point(p) => self.point.tile_plain(p),
            Prepared::PointInverseSquare(p) => self.square.tile_plain(p),
            Prepared::PointGl(p) => self.gl.tile_plain(p),
            _ => false,
        }
    }

    #[inline(always)]
    fn covered(&self, start: usize, count: usize) -> [bool; LANES] {
        self.cov.load(start, count)
    }

    #[inline(always)]
    fn adds(&self) -> bool {
        ADD
    }

    /// The directional and point lights go to their kinds' kernels, chosen here once per
    /// light and tile (a match inside the chunks' loop kept their products from being hoisted
    /// out of it); the others to [`Kernel::chunk`] below. Each kernel reads its light from
    /// its preparation, so the light is taken from there.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn light_chunks(
        &self,
        light: &SceneLight<T>,
        prep: &Self::Prep,
        k: usize,
        n: &impl lanes::Source<T>,
        p: &impl lanes::Source<T>,
        out: &mut impl lanes::Sink<T>,
        from: usize,
        to: usize,
        count: usize,
    ) {
        match prep {
            Prepared::Directional(pr) => {
                lanes::light_chunks(self, &self.dir, &pr.2, pr, k, n, p, out, from, to, count)
            }
            Prepared::Point(pr) => {
                lanes::light_chunks(self, &self.point, &pr.1, pr, k, n, p, out, from, to, count)
            }
            Prepared::PointInverseSquare(pr) => {
                lanes::light_chunks(self, &self.square, &pr.1, pr, k, n, p, out, from, to, count);
            }
            Prepared::PointGl(pr) => {
                lanes::light_chunks(self, &self.gl, &pr.1, pr, k, n, p, out, from, to, count)
            }
            _ => lanes::light_chunks(self, self, light, prep, k, n, p, out, from, to, count),
        }
    }

    // Ambient lights and spots (the others go to their kernels in `light_chunks`).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn chunk<const TILE_PLAIN: bool>(
        &self,
        _: &SceneLight<T>,
        prep: &Self::Prep,
        k: usize,
        start: usize,
        count: usize,
        n: &Lanes<T>,
        p: &Lanes<T>,
        emit: impl lanes::Emit<T>,
    ) {
        let each = &self.each;
        match prep {
            Prepared::Ambient(m, light) => emit.emit(&each.ambient(m, light, start, count)),
            Prepared::Directional(pr) => {
                let light = &pr.2;
                self.dir
                    .chunk::<TILE_PLAIN>(light, pr, k, start, count, n, p, emit);
            }
            Prepared::Point(pr) => {
                let light = &pr.1;
                self.point
                    .chunk::<TILE_PLAIN>(light, pr, k, start, count, n, p, emit);
            }
            Prepared::PointInverseSquare(pr) => {
                let light = &pr.1;
                self.square
                    .chunk::<TILE_PLAIN>(light, pr, k, start, count, n, p, emit);
            }
            Prepared::PointGl(pr) => {
                let light = &pr.1;
                self.gl
                    .chunk::<TILE_PLAIN>(light, pr, k, start, count, n, p, emit);
            }
            Prepared::Spot(m, s) => emit.emit(&each.incident(m, s, k, start, count, n, p)),
            Prepared::SpotInverseSquare(m, s) => {
                emit.emit(&each.incident(m, s, k, start, count, n, p));
            }
            Prepared::SpotGl(m, s) => emit.emit(&each.incident(m, s, k, start, count, n, p)),
        }
    }
}

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The G-buffer pass of a whole scene: every light of `lights`, whatever its kind, at
    /// each pixel of `g` seen from `view`, in one call; `out[i]` is overwritten with the sum
    /// ([`Mode::Overwrite`]) or the sum is added to it ([`Mode::Add`]).
    ///
    /// Per pixel `i` (covered, see below) and light `k`: the light's part `Ia + w·(Id + Is)`
    /// as [`Shader::shade_lights`] shades it at the hit `(p, n, v) = (g.positions[i],
    /// g.normals[i], view.v_at(p))` with the pixel's material (the [`Material`] `m` with the
    /// channels `g` gives per pixel in place of its own, `Ra` included: [`GBuffer::with_ambient`],
    /// or `Ra = Rd` with [`GBuffer::with_albedo_ambient`]) and `w` the light's weight (falloff,
    /// cone) times its shadow factor `g.visibility[k][i]` limited to `[0, 1]` (1 with
    /// [`Lit`](crate::batch::Lit)); an ambient light ([`SceneLight::Ambient`]) adds `Ra·La` and
    /// takes no factor (its plane, if given, is not read). The parts are added in slice order
    /// to `0` ([`Mode::Overwrite`]) or to `out[i]` ([`Mode::Add`]), saturating at `T::MAX`
    /// after each light: `out[i] = sat(…sat(sat(o + I₀) + I₁)…)`.
    ///
    /// Bits: a directional light's part is that of [`Shader::shade_directional_gbuffer`] of
    /// it alone, a point light's (each falloff) that of [`Shader::shade_point_gbuffer`] of it
    /// alone, so the result is bit for bit the per-kind passes of each light summed in order
    /// (and, as those, the scalar per-kind sums per pixel); with [`Lit`](crate::batch::Lit),
    /// reflectances in `[0, 1]` and a tier without
    /// [`Pow::FAST_GEOMETRY`](crate::precision::Pow::FAST_GEOMETRY), the bits of
    /// [`Shader::shade_lights`] per pixel (at the fast tier a point light's `l` and `h` are
    /// the per-kind passes' own, within their bounds of the per-hit call's). A spot light
    /// runs the per-hit call's own body per pixel ([`LightSource::incident`], then
    /// [`Shader::shade_incident`]), bit-equal to it; the bounds are the scalar path's.
    ///
    /// Coverage ([`GBuffer::with_coverage`]): a pixel whose mask is `false` (the
    /// background) is not shaded, and its output is left as it was in both modes (so a sky
    /// drawn first stays); a chunk of pixels with none covered costs only the reading of its
    /// mask. Without a mask every pixel is shaded.
    ///
    /// Preconditions: unit normals and (orthographic) a unit `v`, not checked; in
    /// [`Mode::Add`], an output of finite non-negative colours (a NaN there becomes
    /// `T::MAX`). Degenerate input: a pixel whose position is NaN or infinite gets the zero
    /// `v` from a [`Perspective`](crate::batch::Perspective) view and the zero `l` from
    /// every point and spot light (so their ambient parts only), a finite colour; a pixel at
    /// a light's position gets that light's ambient part only; out-of-range texels are
    /// limited ([`Reflectance::saturating`](crate::Reflectance::saturating),
    /// [`Exponent::saturating`](crate::Exponent::saturating)). With no lights the covered
    /// pixels are black in [`Mode::Overwrite`] and untouched in [`Mode::Add`]. Processes
    /// `len`, the shortest of the given slices (the mask and each shadow plane of a light in
    /// `lights` included) and `out`, leaves the rest of `out` untouched and returns `len`;
    /// never panics.
    ///
    /// ```
    /// use phong::batch::{Channels, Components, GBuffer, Mode, Perspective};
    /// use phong::{DirectionalLight, Intensity, InverseSquare, Light, Material, PointLight, SceneLight, Shader};
    /// type Model = Shader;
    /// let m = Material::<f32>::new([0.0; 3], [0.5; 3], [0.0; 3], 1.0)?;
    /// let lights: [SceneLight<f32>; 3] = [
    ///     Intensity::new([0.5; 3])?.into(),
    ///     DirectionalLight::new(Light::white(1.0)?, [0.0, 0.0, 1.0])?.into(),
    ///     PointLight::new(Light::white(4.0)?, [0.0, 0.0, 2.0])?.with_attenuation(InverseSquare).into(),
    /// ];
    /// let (x, y, z) = ([0.0f32; 2], [0.0f32; 2], [1.0f32; 2]);
    /// let albedo = [0.2f32, 0.4]; // `Ra = Rd` per pixel below
    /// let rd = phong::batch::Colours::new(&albedo, &albedo, &albedo);
    /// let covered = [true, false]; // the second pixel is background
    /// let g = GBuffer::new(Components::new(&x, &y, &x), Components::new(&x, &y, &z))
    ///     .with_diffuse(rd)
    ///     .with_albedo_ambient()
    ///     .with_coverage(&covered);
    /// let (mut r, mut gr, mut b) = ([0.25f32; 2], [0.25f32; 2], [0.25f32; 2]); // the sky
    /// let eye = Perspective::new([0.0, 0.0, 5.0]);
    /// let out = Channels::new(&mut r, &mut gr, &mut b);
    /// assert_eq!(Model::shade_lights_gbuffer(&m, &lights, eye, &g, out, Mode::Overwrite), 2);
    /// // 0.2·0.5 (ambient) + 0.2·1 (sun) + 0.2·1 (the lamp: 4/2²); the background kept.
    /// assert!((r[0] - 0.5).abs() < 1e-6 && r[1] == 0.25);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_lights_gbuffer<T, V, Rd, Rs, Ex, Vis, Ra, Cov>(
        m: &Material<T, S::Params<T>>,
        lights: &[SceneLight<T>],
        view: V,
        g: &GBuffer<'_, T, Rd, Rs, Ex, Vis, Ra, Cov>,
        out: Channels<'_, T>,
        mode: Mode,
    ) -> usize
    where
        T: Float,
        V: View<T>,
        Rd: ColourChannel<T>,
        Rs: ColourChannel<T>,
        Ex: ExponentChannel<T>,
        Vis: Visibility<T>,
        Ra: AmbientChannel<T>,
        Cov: CoverageMask,
    {
        let mut out = out;
        let len = g
            .geometry_len()
            .min(out.len())
            .min(g.visibility.len(lights.len()));
        let (rd, rs, ex, ra) = (
            g.diffuse.first(len),
            g.specular.first(len),
            g.exponent.first(len),
            g.ambient.first(len),
        );
        let cut = cut::<T, S, Ex>(m);
        let vis = g.visibility;
        let point = || Point::<'_, T, D, S, V, Rd, Rs, Ex, Vis, Ra> {
            m,
            cut,
            view,
            rd,
            rs,
            ex,
            vis,
            ra,
            model: PhantomData,
        };
        // The mode as a constant of the kernel, so that neither loop tests it per chunk.
        macro_rules! scene {
            ($add:literal) => {
                Scene::<'_, T, D, S, V, Rd, Rs, Ex, Vis, Ra, Cov, $add> {
                    dir: Directional {
                        m,
                        cut,
                        view,
                        rd,
                        rs,
                        ex,
                        vis,
                        ra,
                        model: PhantomData,
                    },
                    point: (point(), PhantomData),
                    square: (point(), PhantomData),
                    gl: (point(), PhantomData),
                    each: Each {
                        m,
                        view,
                        rd,
                        rs,
                        ex,
                        vis,
                        ra,
                        model: PhantomData,
                    },
                    cov: g.coverage.first(len),
                }
            };
        }
        let (n, p) = (&g.normals, &g.positions);
        match mode {
            Mode::Overwrite => lanes::run(&scene!(false), lights, n, p, &mut out, len),
            Mode::Add => lanes::run(&scene!(true), lights, n, p, &mut out, len),
        }
        len
    }
}
