//! Batch entry points: a [`Shader`] over slices of normals (and positions, for point lights),
//! in array-of-structs and struct-of-arrays forms.
//!
//! Each entry point evaluates exactly what [`Shader::shade_directional`] or
//! [`Shader::shade_point`] evaluates for every element, in the same order, so the results are
//! bit-equal to the scalar loop. The loops are lane-parallel: pixels are taken 8 at a time
//! with SSE2 (16 with AVX or AVX-512, 4 on other architectures) into arrays (one per
//! component), every lane runs the scalar path's own per-light body
//! (straight-line code with selects, no early exit, no division where an exact power-of-two
//! scaling serves, no square-root instruction for `f32`), and over tiles of 256 pixels the
//! lights are the outer loop: what depends only on a light (a directional light's halfway
//! vector for a fixed viewer) is prepared once per light and tile, the first light writes the
//! output and the others add to it while the tile is in L1, so the buffers are read and
//! written once whatever the number of lights. Arrays of structs are gathered chunk by chunk
//! without AVX and split into component arrays a tile at a time with it (the same bits). On the default x86-64 target (SSE2) both
//! directional and point-light loops compile to packed arithmetic, the fast and faithful
//! tiers' `pow` included; the exact tier's `pow` is a scalar `libm` call, so loops with a
//! specular term at that tier stay scalar in it. The G-buffer pass
//! ([`Shader::shade_directional_gbuffer`], [`Shader::shade_point_gbuffer`]) adds per-pixel
//! viewers, material channels and shadow planes, each chosen by type; the scene's pass
//! ([`Shader::shade_lights_gbuffer`]) shades any mix of [`SceneLight`](crate::SceneLight)s in
//! one call, overwriting or adding to the output ([`Mode`]), with a per-pixel ambient and a
//! coverage mask.
//!
//! **Totality.** Slices of different lengths are not an error: every entry point processes the
//! first `len` elements, `len` the shortest of its input and output slices, leaves the rest of
//! the output untouched, and returns `len`. No entry point panics. With no lights the output is
//! black (a scene's ambient light is part of its lights, see [`Shader`]).

use crate::lobes::specular::Specular;
use crate::math::Float;
use crate::scene::attenuation::Attenuation;
use crate::shading::gbuffer;
use crate::shading::lanes::{self, Unread};
use crate::terms::lambert::Diffuse;
use crate::{DirectionalLight, Material, PointLight, Rgb, Shader, Vec3};

pub use crate::shading::gbuffer::{
    Albedo, AmbientChannel, ColourChannel, Colours, Coverage, CoverageMask, ExponentChannel,
    Exponents, Full, GBuffer, Lit, Orthographic, Perspective, Shadowed, Uniform, View, Visibility,
};
pub use crate::shading::gbuffer_scene::Mode;

/// Struct-of-arrays input: one slice per component (normals, or surface positions).
///
/// The element `i` is `Vec3::new(x[i], y[i], z[i])`; slices of different lengths are used up to
/// the shortest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Components<'a, T> {
    /// The x components.
    pub x: &'a [T],
    /// The y components.
    pub y: &'a [T],
    /// The z components.
    pub z: &'a [T],
}

impl<'a, T> Components<'a, T> {
    /// The three component slices.
    #[inline]
    #[must_use]
    pub const fn new(x: &'a [T], y: &'a [T], z: &'a [T]) -> Self {
        Self { x, y, z }
    }

    /// The shortest of the three lengths.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len().min(self.y.len()).min(self.z.len())
    }

    /// Whether [`Components::len`] is 0.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Struct-of-arrays output: one slice per colour channel.
///
/// The element `i` is `Rgb::new(r[i], g[i], b[i])`; slices of different lengths are written up
/// to the shortest.
#[derive(Debug, PartialEq)]
pub struct Channels<'a, T> {
    /// The red channel.
    pub r: &'a mut [T],
    /// The green channel.
    pub g: &'a mut [T],
    /// The blue channel.
    pub b: &'a mut [T],
}

impl<'a, T> Channels<'a, T> {
    /// The three channel slices.
    #[inline]
    #[must_use]
    pub fn new(r: &'a mut [T], g: &'a mut [T], b: &'a mut [T]) -> Self {
        Self { r, g, b }
    }

    /// The shortest of the three lengths.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.r.len().min(self.g.len()).min(self.b.len())
    }

    /// Whether [`Channels::len`] is 0.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// [`Shader::shade_directional`] for every normal: `out[i]` is the sum over `lights` seen
    /// from the fixed unit viewer `v`, at unit normal `normals[i]`.
    ///
    /// Each light's geometry (its halfway vector, if `S` reads it) is prepared once per call,
    /// so the per-pixel loop has no square root. Processes `len = min(normals.len(),
    /// out.len())` elements, leaves the rest of `out` untouched, and returns `len`; never
    /// panics. Bit-equal to calling [`Shader::shade_directional`] per normal.
    ///
    /// ```
    /// use phong::{Clamped, DirectionalLight, Light, Material, NoSpecular, Rgb, Shader, Vec3};
    /// type Matte = Shader<Clamped, NoSpecular>;
    /// let m = Material::<f32>::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0)?;
    /// let sun = DirectionalLight::new(Light::white(1.0)?, [0.0, 0.0, 1.0])?;
    /// let normals = [Vec3::Z, Vec3::X, -Vec3::Z];
    /// let mut out = [Rgb::BLACK; 2]; // shorter than `normals`: the third is not shaded
    /// assert_eq!(Matte::shade_directional_slice(&m, &[sun], Vec3::Z, &normals, &mut out), 2);
    /// assert_eq!(out, [Rgb::WHITE, Rgb::BLACK]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_directional_slice<T: Float>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        v: Vec3<T>,
        normals: &[Vec3<T>],
        out: &mut [Rgb<T>],
    ) -> usize {
        let len = normals.len().min(out.len());
        let mut out = lanes::AosOut(&mut out[..len]);
        let kernel = gbuffer::directional::<T, D, S, _>(m, v, Lit);
        lanes::run(
            &kernel,
            lights,
            &lanes::Aos(normals),
            &Unread,
            &mut out,
            len,
        );
        len
    }

    /// [`Shader::shade_directional_slice`] in struct-of-arrays form: normal `i` is
    /// `(normals.x[i], normals.y[i], normals.z[i])`, its colour goes to `(out.r[i], out.g[i],
    /// out.b[i])`.
    ///
    /// Processes `len`, the shortest of the six slices, leaves the rest of `out` untouched and
    /// returns `len`; never panics. Bit-equal to [`Shader::shade_directional`] per normal.
    /// This is the form that vectorises best.
    ///
    /// ```
    /// use phong::batch::{Channels, Components};
    /// use phong::{DirectionalLight, Light, Material, NoDiffuse, NoSpecular, Shader, Vec3};
    /// type Ambient = Shader<NoDiffuse, NoSpecular>;
    /// let m = Material::<f32>::new([0.5; 3], [1.0; 3], [0.0; 3], 1.0)?;
    /// let sky = DirectionalLight::new(Light::new([0.5; 3], [0.0; 3], [0.0; 3])?, [0.0, 0.0, 1.0])?;
    /// let (x, y, z) = ([0.0f32; 4], [0.0f32; 4], [1.0f32; 4]);
    /// let (mut r, mut g, mut b) = ([0.0f32; 4], [0.0f32; 4], [0.0f32; 4]);
    /// let out = Channels::new(&mut r, &mut g, &mut b);
    /// let len = Ambient::shade_directional_soa(&m, &[sky], Vec3::Z, Components::new(&x, &y, &z), out);
    /// assert_eq!((len, r), (4, [0.25; 4]));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_directional_soa<T: Float>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        v: Vec3<T>,
        normals: Components<'_, T>,
        out: Channels<'_, T>,
    ) -> usize {
        let mut out = out;
        let len = normals.len().min(out.len());
        let kernel = gbuffer::directional::<T, D, S, _>(m, v, Lit);
        lanes::run(&kernel, lights, &normals, &Unread, &mut out, len);
        len
    }

    /// [`Shader::shade_point`] for every surface point: `out[i]` is the sum over the point
    /// `lights` at position `positions[i]` with unit normal `normals[i]`, seen from the unit
    /// direction `v` (a distant viewer, the same for every point).
    ///
    /// Each light's `l` (and `h`, if `S` reads it) is computed per point, as in
    /// [`Shader::shade_point`]. Processes `len = min(positions.len(), normals.len(),
    /// out.len())`, leaves the rest of `out` untouched and returns `len`; never panics.
    /// Bit-equal to [`Shader::shade_point`] per point.
    ///
    /// ```
    /// use phong::{Clamped, Light, Material, NoSpecular, PointLight, Rgb, Shader, Vec3};
    /// type Matte = Shader<Clamped, NoSpecular>;
    /// let m = Material::<f64>::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0)?;
    /// let bulb = PointLight::new(Light::white(1.0)?, [0.0, 0.0, 2.0])?;
    /// let p = [Vec3::ZERO, Vec3::new(0.0, 0.0, 2.0)]; // the second is the light's own position
    /// let mut out = [Rgb::BLACK; 2];
    /// Matte::shade_point_slice(&m, &[bulb], Vec3::Z, &p, &[Vec3::Z; 2], &mut out);
    /// assert_eq!(out, [Rgb::WHITE, Rgb::BLACK]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_point_slice<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        v: Vec3<T>,
        positions: &[Vec3<T>],
        normals: &[Vec3<T>],
        out: &mut [Rgb<T>],
    ) -> usize {
        let len = positions.len().min(normals.len()).min(out.len());
        let mut out = lanes::AosOut(&mut out[..len]);
        let kernel = gbuffer::point::<T, A, D, S, _>(m, v, Lit);
        lanes::run(
            &kernel,
            lights,
            &lanes::Aos(normals),
            &lanes::Aos(positions),
            &mut out,
            len,
        );
        len
    }

    /// [`Shader::shade_point_slice`] in struct-of-arrays form.
    ///
    /// Processes `len`, the shortest of the nine slices, leaves the rest of `out` untouched and
    /// returns `len`; never panics. Bit-equal to [`Shader::shade_point`] per point.
    pub fn shade_point_soa<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        v: Vec3<T>,
        positions: Components<'_, T>,
        normals: Components<'_, T>,
        out: Channels<'_, T>,
    ) -> usize {
        let mut out = out;
        let len = positions.len().min(normals.len()).min(out.len());
        let kernel = gbuffer::point::<T, A, D, S, _>(m, v, Lit);
        lanes::run(&kernel, lights, &normals, &positions, &mut out, len);
        len
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::CompositionVisitor;
    // Every composition where debug assertions are off (`cargo test --release`, CI's
    // .ci/steps/30-full.sh); a spanning set
    // of them (every diffuse term, lobe and tier) in debug builds, where each composition's
    // kernels cost compile time (see `registry::for_each_composition_spanning`).
    #[cfg(not(debug_assertions))]
    use crate::registry::for_each_composition;
    #[cfg(debug_assertions)]
    use crate::registry::for_each_composition_spanning as for_each_composition;
    use crate::{BlinnPhong, Clamped, Light, NoSpecular, edge, invariants};
    use std::vec;
    use std::vec::Vec;

    /// Normals: a ring of unit vectors over the whole sphere (both hemispheres, so every branch
    /// of the clamps is taken), then every edge-case vector and every edge configuration's
    /// `n`, `l` and `v` (the whole lists, whatever their length), then a sphere's normals in
    /// raster order (a 32 × 32 image: neighbours alike, so the kernels meet whole chunks where
    /// every lobe is `+0`, chunks where none is, and chunks across the edge of a highlight).
    fn normals<T: Float>() -> Vec<Vec3<T>> {
        let ring = (0..40).map(|i| {
            let (t, p) = (i as f64 * 0.7, i as f64 * 0.31);
            let u = Vec3::new(t.cos() * p.sin(), t.sin() * p.sin(), p.cos());
            Vec3::new(T::from_f64(u.x), T::from_f64(u.y), T::from_f64(u.z))
        });
        let sphere = (0..32 * 32).map(|i| {
            let x = ((i % 32) as f64 + 0.5) / 16.0 - 1.0;
            let y = 1.0 - ((i / 32) as f64 + 0.5) / 16.0;
            let r2 = x * x + y * y;
            let u = if r2 < 1.0 {
                [x, y, (1.0 - r2).sqrt()]
            } else {
                [x / r2.sqrt(), y / r2.sqrt(), 0.0]
            };
            Vec3::new(T::from_f64(u[0]), T::from_f64(u[1]), T::from_f64(u[2]))
        });
        ring.chain(edge::vectors())
            .chain(edge::configs().flat_map(|c| [c.n, c.l, c.v]))
            .chain(sphere)
            .collect()
    }

    /// The inputs of the bit-equality tests meet both kinds of chunk for the tiers that have a
    /// cut: whole chunks where every lobe is `+0` (so the kernel leaves it out) and chunks where
    /// some lobe is not, under the first light and the viewer of `batch_equals_scalar`.
    #[test]
    fn batch_inputs_hold_dark_and_lit_chunks() {
        fn count<S: Specular>() -> (usize, usize) {
            let (m, dirs, _) = scene::<f32>();
            let v = Vec3::new(0.0, 0.6, 0.8);
            let inc = Shader::<Clamped, S>::prepare(dirs[0].l(), v);
            let cut = S::zero_cut(m.for_lobe::<S>().lobe);
            assert!(cut > 0.0);
            let ns = normals::<f32>();
            let mut kinds = (0, 0);
            for c in ns.chunks_exact(crate::shading::lanes::LANES) {
                let dark = c
                    .iter()
                    .all(|&n| !Shader::<Clamped, S>::cosines(&inc, n).may_be_lit(cut));
                if dark {
                    kinds.0 += 1;
                } else {
                    kinds.1 += 1;
                }
            }
            kinds
        }
        for (dark, lit) in [
            count::<BlinnPhong>(),
            count::<BlinnPhong<crate::precision::Fast>>(),
            count::<crate::Phong>(),
        ] {
            // Ten chunks of each kind with 4 lanes; as many pixels' worth with wider chunks
            // (16 lanes with AVX-512: fewer, wider chunks, fewer of them all dark).
            let least = 40 / crate::shading::lanes::LANES;
            assert!(dark >= least && lit >= least, "{dark} dark, {lit} lit");
        }
    }

    /// The positions of [`batch_equals_scalar`] give each point light chunks whose offsets
    /// are all plain (the kernels' path without scaling) and chunks that are not (the robust
    /// path), and tiles known to be plain from their bounds (the second light's first) as well
    /// as tiles tested chunk by chunk, so the bit-equality covers every path.
    #[test]
    fn batch_positions_hold_plain_and_other_chunks() {
        use crate::shading::lanes::{Source, TILE};
        let (_, _, points) = scene::<f32>();
        let ps = positions::<f32>(normals::<f32>().len());
        let (px, py, pz) = split(&ps);
        let soa = Components::new(&px, &py, &pz);
        let tile_plain = |pl: &PointLight<f32>, k: usize| {
            let b = soa.bounds(k * TILE, (k + 1) * TILE);
            b.finite && crate::scene::light::plain_box(pl.position(), b.lo, b.hi)
        };
        let plain_tiles =
            points.map(|pl| (0..ps.len() / TILE).filter(|&k| tile_plain(&pl, k)).count());
        assert_eq!(plain_tiles, [0, 1, 0]);
        assert!(soa.bounds(TILE, 2 * TILE).finite);
        for pl in &points {
            let (mut plain, mut other) = (0, 0);
            for c in ps.chunks_exact(crate::shading::lanes::LANES) {
                if c.iter()
                    .all(|&p| crate::scene::light::plain_offset(pl.position() - p))
                {
                    plain += 1;
                } else {
                    other += 1;
                }
            }
            assert!(plain >= 5 && other >= 5, "{plain} plain, {other} other");
        }
    }

    /// Positions: two tiles of points on a plane, one of them at the third light and one in
    /// the second tile so far away that the squares of its offsets overflow (so that tile is
    /// not plain, its bounds finite), then the edge vectors.
    fn positions<T: Float>(len: usize) -> Vec<Vec3<T>> {
        let tile = crate::shading::lanes::TILE;
        (0..2 * tile)
            .map(|i| {
                let f = |x: usize| T::from_f64(x as f64 * 0.125 - 1.0);
                if i == tile + 7 {
                    Vec3::new(T::MAX.sqrt() * T::TWO, T::ONE, T::ZERO)
                } else {
                    Vec3::new(f(i % 16), f(i / 16), T::ZERO)
                }
            })
            .chain(edge::vectors().cycle())
            .take(len)
            .collect()
    }

    /// The components of `a`, one vector each (struct-of-arrays form).
    fn split<T: Float>(a: &[Vec3<T>]) -> (Vec<T>, Vec<T>, Vec<T>) {
        (
            a.iter().map(|u| u.x).collect(),
            a.iter().map(|u| u.y).collect(),
            a.iter().map(|u| u.z).collect(),
        )
    }

    fn same_bits<T: Float>(a: Vec3<T>, b: Vec3<T>) -> bool {
        [a.x, a.y, a.z].map(T::to_bits_u64) == [b.x, b.y, b.z].map(T::to_bits_u64)
    }

    /// The batch inputs hold every edge vector and every configuration's vectors: a list that
    /// grows cannot overwrite or drop any of them.
    #[test]
    fn batch_inputs_hold_every_edge_case() {
        let ns = normals::<f32>();
        for e in edge::vectors::<f32>() {
            assert!(ns.iter().any(|&u| same_bits(u, e)), "{e:?}");
        }
        for c in edge::configs::<f32>() {
            for e in [c.n, c.l, c.v] {
                assert!(ns.iter().any(|&u| same_bits(u, e)), "{}", c.name);
            }
        }
        assert!(
            ns.iter()
                .any(|u| u.x.is_nan() || u.y.is_nan() || u.z.is_nan())
        );
        assert!(ns.iter().any(|u| u.x.is_infinite()));
    }

    fn scene<T: Float>() -> (Material<T>, [DirectionalLight<T>; 3], [PointLight<T>; 3]) {
        let f = T::from_f64;
        let m = Material::new([f(0.1); 3], [0.7, 0.4, 0.2].map(f), [f(0.5); 3], f(40.0)).unwrap();
        let light = |a: f64, d: f64| Light::new([f(a); 3], [f(d); 3], [f(d); 3]).unwrap();
        let dir = |li, l: [f64; 3]| DirectionalLight::new(li, l.map(f)).unwrap();
        let pt = |li, p: [f64; 3]| PointLight::new(li, p.map(f)).unwrap();
        (
            m,
            [
                dir(light(0.2, 1.0), [0.0, 0.3, 1.0]),
                dir(light(0.0, 0.5), [-1.0, 0.2, -0.1]),
                dir(light(0.1, 2.0), [0.6, -0.6, 0.5]),
            ],
            [
                pt(light(0.2, 1.0), [0.0, 0.0, 3.0]),
                pt(light(0.0, 0.5), [-2.0, 1.0, 0.5]),
                // On one of the positions below: that point gets only the ambient part.
                pt(light(0.1, 2.0), [0.0, 0.0, 0.0]),
            ],
        )
    }

    /// Regression: the batch sums over lights did not saturate as the scalar sums do, so three
    /// lights of intensity `MAX` gave `+∞` instead of `MAX`.
    #[test]
    fn bright_lights_saturate_like_the_scalar_sum() {
        type M = Shader<Clamped, NoSpecular>;
        let m = Material::<f32>::new([1.0; 3], [1.0; 3], [1.0; 3], 1.0).unwrap();
        let light = Light::new([f32::MAX; 3], [f32::MAX; 3], [0.0; 3]).unwrap();
        let dirs = [DirectionalLight::new(light, [0.0, 0.0, 1.0]).unwrap(); 3];
        let points = [PointLight::new(light, [0.0, 0.0, 1.0]).unwrap(); 3];
        let want = Rgb::splat(f32::MAX);
        assert_eq!(M::shade_directional(&m, &dirs, Vec3::Z, Vec3::Z), want);
        let (normals, positions) = ([Vec3::Z; 4], [Vec3::ZERO; 4]);
        let mut out = [Rgb::BLACK; 4];
        M::shade_directional_slice(&m, &dirs, Vec3::Z, &normals, &mut out);
        assert_eq!(out, [want; 4]);
        M::shade_point_slice(&m, &points, Vec3::Z, &positions, &normals, &mut out);
        assert_eq!(out, [want; 4]);
        let (x, y, z) = ([0.0f32; 4], [0.0f32; 4], [1.0f32; 4]);
        let (mut r, mut g, mut b) = ([0.0f32; 4], [0.0f32; 4], [0.0f32; 4]);
        let n = Components::new(&x, &y, &z);
        M::shade_directional_soa(&m, &dirs, Vec3::Z, n, Channels::new(&mut r, &mut g, &mut b));
        assert_eq!((r, g, b), ([f32::MAX; 4], [f32::MAX; 4], [f32::MAX; 4]));
        let p = Components::new(&[0.0f32; 4], &[0.0f32; 4], &[0.0f32; 4]);
        let out = Channels::new(&mut r, &mut g, &mut b);
        M::shade_point_soa(&m, &points, Vec3::Z, p, n, out);
        assert_eq!((r, g, b), ([f32::MAX; 4], [f32::MAX; 4], [f32::MAX; 4]));
    }

    fn bits<T: Float>(c: Rgb<T>) -> [u64; 3] {
        c.to_array().map(Float::to_bits_u64)
    }

    /// The point-light batch's chunks left out before their halfway vectors (every pixel's
    /// bound of the lobe's cosine below the cut) or facing away are exactly the dark ones:
    /// random unit normals about the halfway direction, so that many chunks have their
    /// largest cosine just above the cut (and many just below), and random normals facing
    /// away, at exponents from 2 to 10⁴, against the scalar `shade_point` bit for bit; with
    /// each test made slightly too eager (its cut raised by a tenth, or facing counted from
    /// `n·l > 0.01`) this fails.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn point_chunks_left_out_are_dark() {
        use crate::precision::{Faithful, Fast};
        fn run<S: Specular<Params<f32> = crate::Exponent<f32>>>(alpha: f32, seed: u64) {
            let m = Material::<f32>::new([0.01; 3], [0.6; 3], [0.5; 3], alpha).unwrap();
            let light =
                PointLight::new(Light::<f32>::white(1.0).unwrap(), [0.3, 0.4, 5.0]).unwrap();
            let v = Vec3::new(0.0f32, 0.0, 1.0);
            let cut = S::zero_cut::<f32>(m.lobe).to_f64();
            let mut next = crate::math::xorshift(seed);
            let mut unit = move || (next() >> 11) as f64 / 9_007_199_254_740_992.0 * 2.0 - 1.0;
            let unit_of = |u: [f64; 3]| {
                let r = libm::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
                [u[0] / r, u[1] / r, u[2] / r]
            };
            let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            let len = 4096;
            let (mut ps, mut ns) = (vec![Vec3::<f32>::ZERO; len], vec![Vec3::<f32>::ZERO; len]);
            for i in 0..len {
                let p = [
                    unit() as f32 * 0.5,
                    unit() as f32 * 0.5,
                    unit() as f32 * 0.1,
                ];
                let q = light.position().to_array();
                let l = unit_of([0, 1, 2].map(|k| f64::from(q[k]) - f64::from(p[k])));
                let h = unit_of([l[0], l[1], l[2] + 1.0]);
                // A unit normal at cosine `c` from `h` spread about the cut (or, for a quarter
                // of the pixels, at a small negative cosine from `l`: facing away).
                let (axis, c) = if i % 4 == 3 {
                    (l, -0.2 * unit().abs())
                } else {
                    (h, (cut * (1.0 + 0.05 * unit())).clamp(-1.0, 1.0))
                };
                let w = [unit(), unit(), unit()];
                let along = dot(w, axis);
                let perp = unit_of([0, 1, 2].map(|k| w[k] - axis[k] * along));
                let s = libm::sqrt(1.0 - c * c);
                let n = [0, 1, 2].map(|k| (axis[k] * c + perp[k] * s) as f32);
                ps[i] = Vec3::new(p[0], p[1], p[2]);
                ns[i] = Vec3::new(n[0], n[1], n[2]);
            }
            let (px, py, pz) = split(&ps);
            let (nx, ny, nz) = split(&ns);
            let (mut r, mut g, mut b) = (vec![0.0f32; len], vec![0.0f32; len], vec![0.0f32; len]);
            Shader::<Clamped, S>::shade_point_soa(
                &m,
                &[light],
                v,
                Components::new(&px, &py, &pz),
                Components::new(&nx, &ny, &nz),
                Channels::new(&mut r, &mut g, &mut b),
            );
            for i in 0..len {
                let want = Shader::<Clamped, S>::shade_point(&m, &[light], v, ps[i], ns[i]);
                assert_eq!(
                    bits(Rgb::new(r[i], g[i], b[i])),
                    bits(want),
                    "α = {alpha}, pixel {i}"
                );
            }
        }
        for (k, alpha) in [2.0f32, 10.0, 100.0, 1000.0, 10_000.0]
            .into_iter()
            .enumerate()
        {
            run::<BlinnPhong<Faithful>>(alpha, 0x9e37_79b9 + k as u64);
            run::<BlinnPhong<Fast>>(alpha, 0x7f4a_7c15 + k as u64);
            run::<crate::Phong<Faithful>>(alpha, 0x2545_f491 + k as u64);
        }
    }

    /// Every batch form equals the scalar `shade_directional` / `shade_point` bit for bit, for
    /// 0, 1 and 3 lights (and [`BOUNDS_FROM`](crate::shading::lanes::BOUNDS_FROM) point lights,
    /// from which the tiles' bounds are folded), and the outputs are valid energies. With `ALL`
    /// false, the array-of-structs entry points only: the struct-of-arrays ones and both
    /// array-of-structs kernel forms are then not instantiated (the `if ALL` is decided at
    /// monomorphisation), and they are what a debug build of these tests spends its time on.
    fn batch_equals_scalar<D: Diffuse, S: Specular, T: Float, const ALL: bool>() {
        let (m, dirs, points) = scene::<T>();
        let many = crate::shading::lanes::BOUNDS_FROM;
        let points: Vec<_> = points.iter().copied().cycle().take(many).collect();
        let m = m.for_lobe::<S>();
        let ns = normals::<T>();
        let len = ns.len();
        let v = Vec3::new(T::ZERO, T::from_f64(0.6), T::from_f64(0.8));
        let ps = positions::<T>(len);
        let (nx, ny, nz) = split(&ns);
        let (px, py, pz) = split(&ps);
        for k in [0, 1, 3, many] {
            let mut aos = vec![Rgb::splat(T::NAN); len];
            let (mut r, mut g, mut b) = (vec![T::NAN; len], vec![T::NAN; len], vec![T::NAN; len]);
            let n =
                Shader::<D, S>::shade_directional_slice(&m, &dirs[..k.min(3)], v, &ns, &mut aos);
            let n2 = if ALL {
                Shader::<D, S>::shade_directional_soa(
                    &m,
                    &dirs[..k.min(3)],
                    v,
                    Components::new(&nx, &ny, &nz),
                    Channels::new(&mut r, &mut g, &mut b),
                )
            } else {
                len
            };
            assert_eq!((n, n2), (len, len));
            for i in 0..len {
                let want = Shader::<D, S>::shade_directional(&m, &dirs[..k.min(3)], v, ns[i]);
                assert_eq!(bits(aos[i]), bits(want), "AoS directional, {k} lights, {i}");
                if ALL {
                    assert_eq!(bits(Rgb::new(r[i], g[i], b[i])), bits(want), "SoA, {i}");
                }
                invariants::energy_is_valid(want).unwrap();
            }
            if ALL {
                // Both array-of-structs forms, whichever this target's entry points use.
                let kernel = gbuffer::directional::<T, D, S, _>(&m, v, Lit);
                let lights = &dirs[..k.min(3)];
                both_aos_forms(
                    &kernel,
                    lights,
                    &ns,
                    (&Unread, &Unread),
                    &aos,
                    "directional",
                );
            }
            let n = Shader::<D, S>::shade_point_slice(&m, &points[..k], v, &ps, &ns, &mut aos);
            let n2 = if ALL {
                Shader::<D, S>::shade_point_soa(
                    &m,
                    &points[..k],
                    v,
                    Components::new(&px, &py, &pz),
                    Components::new(&nx, &ny, &nz),
                    Channels::new(&mut r, &mut g, &mut b),
                )
            } else {
                len
            };
            assert_eq!((n, n2), (len, len));
            for i in 0..len {
                let want = Shader::<D, S>::shade_point(&m, &points[..k], v, ps[i], ns[i]);
                assert_eq!(bits(aos[i]), bits(want), "AoS point, {k} lights, {i}");
                if ALL {
                    assert_eq!(bits(Rgb::new(r[i], g[i], b[i])), bits(want), "SoA, {i}");
                }
                invariants::energy_is_valid(want).unwrap();
            }
            if ALL {
                let kernel = gbuffer::point::<T, _, D, S, _>(&m, v, Lit);
                let p = (&lanes::Split(&ps), &lanes::Interleaved(&ps));
                both_aos_forms(&kernel, &points[..k], &ns, p, &aos, "point");
            }
        }
    }

    /// `kernel` run over the normals `ns` (and positions: `p`, split and gathered) in both
    /// array-of-structs forms, [`lanes::Split`] / [`lanes::SplitOut`] and
    /// [`lanes::Interleaved`] / [`lanes::InterleavedOut`], each equal to `want` bit for bit.
    fn both_aos_forms<T: Float, K: lanes::Kernel<T>>(
        kernel: &K,
        lights: &[K::Light],
        ns: &[Vec3<T>],
        p: (&impl lanes::Input<T>, &impl lanes::Input<T>),
        want: &[Rgb<T>],
        what: &str,
    ) {
        let len = ns.len();
        let (mut split, mut gathered) =
            (vec![Rgb::splat(T::NAN); len], vec![Rgb::splat(T::NAN); len]);
        let out = &mut lanes::SplitOut(&mut split);
        lanes::run(kernel, lights, &lanes::Split(ns), p.0, out, len);
        let out = &mut lanes::InterleavedOut(&mut gathered);
        lanes::run(kernel, lights, &lanes::Interleaved(ns), p.1, out, len);
        for i in 0..len {
            assert_eq!(
                bits(split[i]),
                bits(want[i]),
                "split {what}, {} lights, {i}",
                lights.len()
            );
            assert_eq!(
                bits(gathered[i]),
                bits(want[i]),
                "gathered {what}, {} lights, {i}",
                lights.len()
            );
        }
    }

    /// Every form for each composition visited where debug assertions are off; in debug
    /// builds, the array-of-structs entry points for each composition of the spanning set and
    /// every form for [`every_form_in_debug`]'s compositions.
    struct BatchEqualsScalar<T>(core::marker::PhantomData<T>);
    impl<T: Float> CompositionVisitor for BatchEqualsScalar<T> {
        fn visit<D: Diffuse, S: Specular>(&mut self) {
            batch_equals_scalar::<D, S, T, { !cfg!(debug_assertions) }>();
        }
    }

    /// The compositions that meet every batch form in debug builds: each diffuse term, each
    /// lobe and none; the lobes at two tiers, one of them `Fast`, whose batches order their
    /// work differently (`Pow::FAST_GEOMETRY`).
    fn every_form_in_debug<T: Float>() {
        if cfg!(debug_assertions) {
            batch_equals_scalar::<Clamped, crate::Phong<crate::precision::Faithful>, T, true>();
            batch_equals_scalar::<crate::TwoSided, BlinnPhong<crate::precision::Fast>, T, true>();
            batch_equals_scalar::<crate::NoDiffuse, NoSpecular, T, true>();
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn batch_is_bit_equal_to_scalar_f32() {
        for_each_composition(&mut BatchEqualsScalar::<f32>(core::marker::PhantomData));
        every_form_in_debug::<f32>();
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn batch_is_bit_equal_to_scalar_f64() {
        for_each_composition(&mut BatchEqualsScalar::<f64>(core::marker::PhantomData));
        every_form_in_debug::<f64>();
    }

    /// Mismatched lengths: the shortest common length is processed, the rest of the output is
    /// left as it was, and nothing panics.
    #[test]
    fn mismatched_lengths_use_the_shortest() {
        type M = Shader<Clamped, BlinnPhong>;
        let (m, dirs, points) = scene::<f32>();
        let ns = normals::<f32>();
        let sentinel = Rgb::splat(-1.0f32);
        let mut out = [sentinel; 10];
        assert_eq!(
            M::shade_directional_slice(&m, &dirs, Vec3::Z, &ns[..7], &mut out),
            7
        );
        assert!(out[..7].iter().all(|c| c.min_channel() >= 0.0));
        assert!(out[7..].iter().all(|&c| c == sentinel));
        assert_eq!(
            M::shade_point_slice(&m, &points, Vec3::Z, &ns[..3], &ns, &mut out),
            3
        );
        assert_eq!(
            M::shade_directional_slice(&m, &dirs, Vec3::Z, &ns, &mut []),
            0
        );

        let (x, y, z) = ([0.0f32; 5], [0.0f32; 4], [1.0f32; 6]);
        let (mut r, mut g, mut b) = ([-1.0f32; 6], [-1.0f32; 6], [-1.0f32; 3]);
        let n = M::shade_directional_soa(
            &m,
            &dirs,
            Vec3::Z,
            Components::new(&x, &y, &z),
            Channels::new(&mut r, &mut g, &mut b),
        );
        assert_eq!(n, 3);
        assert!(r[..3].iter().all(|&c| c >= 0.0) && r[3..] == [-1.0; 3]);
        let n = M::shade_point_soa(
            &m,
            &points,
            Vec3::Z,
            Components::new(&x, &y, &[]),
            Components::new(&x, &y, &z),
            Channels::new(&mut r, &mut g, &mut b),
        );
        assert_eq!(n, 0);
    }
}
