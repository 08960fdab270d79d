//! The full models `I = Ia + Id + Is`, composed by type.

use crate::lobes::specular::{Incidence, Specular};
use crate::math::Float;
use crate::scene::attenuation::Attenuation;
use crate::scene::light::{towards_plain, towards_with};
use crate::terms::lambert::{Clamped, Diffuse};
use crate::{
    BlinnPhong, DirectionalLight, IntoVec3, Light, Material, Phong, PointLight, Rgb, Vec3,
};
use core::marker::PhantomData;

/// A full shading model, `I = Ia + Id + Is` per colour channel, composed by type from a
/// diffuse term `D` ([`Clamped`], [`TwoSided`](crate::TwoSided) or
/// [`NoDiffuse`](crate::NoDiffuse)) and a specular lobe `S` ([`Phong`], [`BlinnPhong`], each at a
/// precision tier, or [`NoSpecular`](crate::NoSpecular)).
///
/// For one light, with `n·l` from the given geometry:
/// - `Ia = Ra·La`;
/// - `Id = Rd·Ld·D(n·l)`;
/// - `Is = Rs·Ls·S(n, l, v)^α` where `n·l > 0`, and 0 where the light is below the surface
///   (`n·l ≤ 0`, or NaN) — also with two-sided diffuse.
///
/// **Several lights**: the intensities add, ambient included: `I = Σ_k (Ra·La_k + Id_k + Is_k)`.
/// Each light's ambient part counts once, independent of `n`; a scene-wide ambient is a light
/// with zero diffuse and specular intensity.
///
/// Every function of `Shader<D, S>` takes a `Material<T, S::Params<T>>`: the reflectances and
/// the lobe's own parameters ([`Specular::Params`]); for [`Phong`], [`BlinnPhong`] and
/// [`NoSpecular`](crate::NoSpecular) that is `Material<T>`, with the exponent `α`.
///
/// A term that is absent costs no evaluation and links no code: `Shader<Clamped, NoSpecular>`
/// evaluates no `pow` and no halfway vector. Over slices of normals, use the
/// [`batch`](crate::batch) entry points (`Shader::shade_directional_slice` and friends).
///
/// Preconditions: `n` and the directions in the [`Incidence`] unit length (not checked).
/// Total: for every input the result is finite, non-negative and at most
/// `Ra·La + Rd·Ld + Rs·Ls` per channel and light (the cosines are clamped to `[0, 1]`). A sum
/// that would exceed `T::MAX` (valid intensities near `T::MAX`, or many bright lights)
/// saturates at `T::MAX` instead of overflowing to `∞`.
///
/// Degenerate input: `n·l ≤ 0` or NaN (light below the surface, NaN or infinite directions)
/// gives `Ia` plus, for [`TwoSided`](crate::TwoSided), `Rd·Ld·|n·l|`; `l = −v` gives no
/// Blinn-Phong specular (zero `h`); at grazing the diffuse part is continuous, while the
/// specular cut at `n·l = 0` is a step of height `Rs·Ls·S(n, l, v)^α` (the bare lobe there,
/// which is 0 unless the viewer is near the grazing mirror direction); `α = 0` gives `Rs·Ls`
/// wherever `n·l > 0` and the lobe's cosine is positive, at every tier that raises to the
/// material's exponent ([`Facts::uses_exponent`](crate::precision::Facts::uses_exponent));
/// [`Integer<N>`](crate::precision::Integer) raises to `N` whatever `α`, so its lobe at
/// `α = 0` is `c^N`.
///
/// ```
/// use phong::{BlinnPhong, Clamped, Light, Material, Shader, Vec3};
/// type Model = Shader<Clamped, BlinnPhong>;
/// let m = Material::<f32>::new([0.1; 3], [0.6, 0.2, 0.2], [0.3; 3], 400.0).unwrap();
/// let light = Light::new([0.2; 3], [1.0; 3], [1.0; 3]).unwrap();
/// let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8));
/// let inc = Model::prepare(l, v); // once per light: h does not depend on n
/// let i = Model::shade(&m, &light, &inc, Vec3::Z);
/// // Ia + Id + Is for the red channel: 0.1·0.2 + 0.6·0.8 + 0.3·1.
/// assert!((i.r - (0.02 + 0.48 + 0.3)).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Shader<D = Clamped, S = BlinnPhong>(PhantomData<(D, S)>);

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The model as a value, for code that prefers `model.shade(…)` to `Model::shade(…)`.
    #[inline]
    #[must_use]
    pub const fn new() -> Self {
        Self(PhantomData)
    }

    /// The exponent of a [`Finish`](crate::Finish) preset for this shader's lobe `S`
    /// ([`Specular::finish_exponent`]): Phong's exponent for [`Phong`], four times it for
    /// [`BlinnPhong`], so a finish gives about the same highlight under either lobe. Use it in a
    /// named-field [`Material`]: `Material { lobe: Model::finish(Finish::Plastic), .. }`.
    ///
    /// ```
    /// use phong::{BlinnPhong, Clamped, Finish, Phong, Shader};
    /// assert_eq!(Shader::<Clamped, Phong>::finish::<f32>(Finish::Shiny).get(), 100.0);
    /// assert_eq!(Shader::<Clamped, BlinnPhong>::finish::<f32>(Finish::Shiny).get(), 400.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn finish<T: Float>(finish: crate::Finish) -> crate::Exponent<T> {
        S::finish_exponent(finish)
    }

    /// The per-light geometry this model needs for unit `l` and `v`: with the halfway vector
    /// only if `S` reads it. For a directional light and a fixed viewer call it once per light.
    #[inline]
    #[must_use]
    pub fn prepare<T: Float>(
        l: impl IntoVec3<T>,
        v: impl IntoVec3<T>,
    ) -> Incidence<T, S::Geometry> {
        let l = l.into_vec3();
        let v = v.into_vec3();
        Incidence::for_lobe::<S>(l, v)
    }

    /// `Ia + Id + Is` for one light with precomputed geometry, at unit normal `n`.
    ///
    /// Always inlined: it is the per-pixel body of every loop, and with the fast tier's
    /// polynomials it is large enough that the inliner would otherwise leave a call per pixel
    /// in the batch loops (measured: 25–70 ns per pixel instead of 6–7).
    #[inline(always)]
    #[must_use]
    pub fn shade<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let n = n.into_vec3();
        Self::shade_cosines(m, light, inc, n, Self::cosines(inc, n), true)
    }

    /// A pixel's [`Cosines`] under incidence `inc`: what the per-light sums read of `n` but
    /// for a lobe not raised from one cosine (the near-mirror tiers).
    #[inline(always)]
    pub(crate) fn cosines<T: Float>(inc: &Incidence<T, S::Geometry>, n: Vec3<T>) -> Cosines<T> {
        Cosines {
            n_dot_l: n.dot(inc.l()),
            lobe: S::lobe_cosine(inc, n),
        }
    }

    /// [`Shader::shade`] given `cos`, [`Shader::cosines`] of the same `inc` and `n` (the batch
    /// kernels compute the cosines once per pixel, for their test of a dark chunk and for the
    /// colours), with the lobe only if `lobe` (a constant at every call, so each caller's code
    /// has one form or the other). Without it: `saturate(Ia + Id)`, bit-equal to `shade`
    /// wherever the lobe is `+0` or the light below the surface (the specular part is then
    /// `Rs·Ls·0 = +0`, `Rs·Ls` being finite, and `Ia + Id` is never `−0`): the batch kernels'
    /// dark chunks.
    #[inline(always)]
    pub(crate) fn shade_cosines<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: Vec3<T>,
        cos: Cosines<T>,
        lobe: bool,
    ) -> Rgb<T> {
        let ia = m.ambient.rgb() * light.ambient.rgb();
        let id = D::diffuse(m.diffuse, light.diffuse, cos.n_dot_l);
        let sum = if S::PRESENT && lobe {
            ia + id + Self::specular_part(m, light, inc, n, cos)
        } else {
            ia + id
        };
        saturate(sum)
    }

    /// `Rs·Ls·lobe`, with no specular where the light is below the surface (`n·l ≤ 0` or NaN,
    /// a select): the specular part every per-light sum shares, given the pixel's
    /// [`Cosines`]. Only for `S::PRESENT`.
    #[inline(always)]
    pub(crate) fn specular_part<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: Vec3<T>,
        cos: Cosines<T>,
    ) -> Rgb<T> {
        let lobe = S::lobe_at_cosine(inc, n, cos.lobe, m.lobe);
        let lobe = if cos.n_dot_l > T::ZERO { lobe } else { T::ZERO };
        m.specular.rgb() * light.specular.rgb() * lobe
    }

    /// The sum over directional lights seen from a fixed viewer `v`, at unit normal `n`.
    ///
    /// Argument order, shared with the [`batch`](crate::batch) forms: material, lights, the
    /// viewer, then the per-pixel geometry.
    ///
    /// Builds each light's [`Incidence`] on the call; to shade many normals, call
    /// [`Shader::prepare`] once per light and [`Shader::shade`] per normal instead, or use the
    /// [`batch`](crate::batch) forms, which do so.
    ///
    /// A plain loop, always inlined, so the sum over `k` lights costs `k` times one light's
    /// [`Shader::prepare`] and [`Shader::shade`] (an iterator `fold` here stayed an out-of-line
    /// call, which cost several times that with four lights).
    #[inline(always)]
    #[must_use]
    pub fn shade_directional<T: Float>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        v: impl IntoVec3<T>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let v = v.into_vec3();
        let n = n.into_vec3();
        let mut acc = Rgb::BLACK;
        for d in lights {
            acc = saturate(acc + Self::shade(m, &d.light, &Self::prepare(d.l(), v), n));
        }
        acc
    }

    /// The sum over point lights at surface point `p`, with unit normal `n` and unit `v`; each
    /// light's `l` (and `h`, if needed) is computed here. A light at `p` itself contributes only
    /// its ambient part. A light's falloff `A` ([`Attenuation`]) scales its diffuse and
    /// specular parts by `A(d)` at distance `d` (as [`Shader::shade_scaled`]); with
    /// [`NoFalloff`](crate::NoFalloff) no distance is computed.
    ///
    /// `l` and `d` are those of [`PointLight::incident_at`] and `h` that of
    /// [`halfway`](crate::halfway), at every tier (bit for bit: glam's root and divisions
    /// where the squared lengths are ordinary, with their bounds).
    ///
    /// A plain loop, always inlined: the batch entry points run the same per-light body in
    /// lanes, and an iterator `fold` stayed an out-of-line call (measured about 4× slower).
    ///
    /// Argument order, shared with the [`batch`](crate::batch) forms: material, lights, the
    /// viewer, then the per-pixel geometry (position, normal).
    #[inline(always)]
    #[must_use]
    pub fn shade_point<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        v: impl IntoVec3<T>,
        p: impl IntoVec3<T>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let v = v.into_vec3();
        let p = p.into_vec3();
        let n = n.into_vec3();
        let mut acc = Rgb::BLACK;
        for pl in lights {
            acc = saturate(acc + Self::point_part(m, pl, v, p, n));
        }
        acc
    }

    /// One point light's part of [`Shader::shade_point`] (the per-light body every sum and
    /// batch shares): `Ia + A(d)·(Id + Is)` with `l` and `d` from [`Shader::point_geometry`].
    #[inline(always)]
    pub(crate) fn point_part<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        pl: &PointLight<T, A>,
        v: Vec3<T>,
        p: Vec3<T>,
        n: Vec3<T>,
    ) -> Rgb<T> {
        let (inc, w) = Self::point_geometry(pl, v, p);
        Self::point_shade::<T, A>(m, &pl.light, &inc, n, w, false)
    }

    /// One point light's part of [`Shader::shade_point_visible`] with the (unclamped)
    /// visibility factor `vis`: `Ia + clamp01(vis)·A(d)·(Id + Is)`.
    #[inline(always)]
    pub(crate) fn point_part_visible<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        pl: &PointLight<T, A>,
        v: Vec3<T>,
        p: Vec3<T>,
        n: Vec3<T>,
        vis: T,
    ) -> Rgb<T> {
        let (inc, w) = Self::point_geometry(pl, v, p);
        Self::point_shade::<T, A>(
            m,
            &pl.light,
            &inc,
            n,
            Self::point_weight::<T, A>(vis, w),
            true,
        )
    }

    /// A point light's geometry at `p` seen from `v`: the incidence (from
    /// [`PointLight::incident_at`], or [`PointLight::l_at`] where the falloff needs no
    /// distance) and the falloff `A(d)` (1 without one).
    #[inline(always)]
    pub(crate) fn point_geometry<T: Float, A: Attenuation<T>>(
        pl: &PointLight<T, A>,
        v: Vec3<T>,
        p: Vec3<T>,
    ) -> (Incidence<T, S::Geometry>, T) {
        Self::point_geometry_with(pl, v, p, false)
    }

    /// [`Shader::point_geometry`]; where `plain` (a constant at every call; the caller has
    /// checked that `position − p` is a [`plain_offset`](crate::scene::light::plain_offset))
    /// without the offset's scaling and overflow handling, which gives the same bits there.
    #[inline(always)]
    pub(crate) fn point_geometry_with<T: Float, A: Attenuation<T>>(
        pl: &PointLight<T, A>,
        v: Vec3<T>,
        p: Vec3<T>,
        plain: bool,
    ) -> (Incidence<T, S::Geometry>, T) {
        let (l, falloff) = Self::point_l_with(pl, p, plain);
        (Incidence::for_lobe_with(l, v, S::FAST_GEOMETRY), falloff)
    }

    /// The part of [`Shader::point_geometry_with`] before the viewer: `l` and the falloff.
    #[inline(always)]
    pub(crate) fn point_l_with<T: Float, A: Attenuation<T>>(
        pl: &PointLight<T, A>,
        p: Vec3<T>,
        plain: bool,
    ) -> (Vec3<T>, T) {
        let (l, d) = if plain {
            towards_plain(pl.position() - p, S::FAST_GEOMETRY)
        } else {
            towards_with(pl.position(), p, S::FAST_GEOMETRY)
        };
        if A::NEEDS_DISTANCE {
            (l, pl.attenuation_at(d))
        } else {
            (l, T::ONE)
        }
    }

    /// The factor a visible point light's direct part is scaled by: `clamp01(vis)·A(d)`.
    #[inline(always)]
    pub(crate) fn point_weight<T: Float, A: Attenuation<T>>(vis: T, falloff: T) -> T {
        let vis = vis.clamp01();
        if A::NEEDS_DISTANCE {
            vis * falloff
        } else {
            vis
        }
    }

    /// A point light's part from its geometry: [`Shader::shade_scaled`] by `w` where the
    /// light is `visible`-weighted or has a falloff, else [`Shader::shade`].
    #[inline(always)]
    pub(crate) fn point_shade<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: Vec3<T>,
        w: T,
        visible: bool,
    ) -> Rgb<T> {
        let cos = Self::cosines(inc, n);
        Self::point_shade_cosines::<T, A>(m, light, inc, n, cos, w, visible, false)
    }

    /// [`Shader::point_shade`] given `cos`, [`Shader::cosines`] of the same `inc` and `n`;
    /// with `dark` (every lobe known to be `+0`) the same without the lobe.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn point_shade_cosines<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: Vec3<T>,
        cos: Cosines<T>,
        w: T,
        visible: bool,
        dark: bool,
    ) -> Rgb<T> {
        if visible || A::NEEDS_DISTANCE {
            Self::shade_scaled_cosines(m, light, inc, n, cos, w, !dark)
        } else {
            Self::shade_cosines(m, light, inc, n, cos, !dark)
        }
    }
}

/// What a pixel's colour under one light reads of its normal `n` (besides the near-mirror
/// tiers' lobes): `n·l`, and the cosine the lobe raises ([`Specular::lobe_cosine`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cosines<T> {
    /// `n·l`.
    pub(crate) n_dot_l: T,
    /// [`Specular::lobe_cosine`].
    pub(crate) lobe: T,
}

impl<T: Float> Cosines<T> {
    /// Whether the lobe may be other than `+0`: the light above the surface (`n·l > 0`) and
    /// the lobe's cosine at least `cut` ([`Specular::zero_cut`]). `&`, not `&&`: no branch. A
    /// batch chunk where no pixel may be lit is dark: its colours are the same without the
    /// lobe.
    #[inline(always)]
    pub(crate) fn may_be_lit(self, cut: T) -> bool {
        (self.n_dot_l > T::ZERO) & (self.lobe >= cut)
    }
}

/// Limits each channel of a sum of finite non-negative terms to `T::MAX` (an overflow to `+∞`
/// becomes `T::MAX`); a select per channel, so batch loops still vectorise.
#[inline]
pub(crate) fn saturate<T: Float>(i: Rgb<T>) -> Rgb<T> {
    i.map(saturate_channel)
}

/// [`saturate`] for one channel.
#[inline]
pub(crate) fn saturate_channel<T: Float>(c: T) -> T {
    if c <= T::MAX { c } else { T::MAX }
}

/// The full Phong model for one light, clamped diffuse, default tier
/// ([`Faithful`](crate::precision::Faithful): its `c^α` within
/// [`MAX_ULPS_F32`](crate::precision::Faithful::MAX_ULPS_F32) ulps in `f32`, `libm`'s `pow` in
/// `f64`):
/// `Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0, v·r)^α`, with no specular where `n·l ≤ 0`.
///
/// `Shader::<Clamped, Phong>::shade` for a single light; see [`Shader`] for the rules and
/// degenerate cases.
///
/// ```
/// use phong::{phong, Light, Material, Vec3};
/// let m = Material::<f64>::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
/// let light = Light::white(1.0).unwrap();
/// let n = Vec3::Z;
/// // Light and viewer both along the normal: Lambert 1, mirror direction, so 0.5 + 0.5.
/// assert_eq!(phong(&m, &light, n, n, n), phong::Rgb::splat(1.0));
/// ```
#[inline]
#[must_use]
pub fn phong<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    type M = Shader<Clamped, Phong>;
    M::shade(m, light, &M::prepare(l, v), n)
}

/// The full Blinn-Phong model for one light, clamped diffuse, default tier
/// ([`Faithful`](crate::precision::Faithful): its `c^α` within
/// [`MAX_ULPS_F32`](crate::precision::Faithful::MAX_ULPS_F32) ulps in `f32`, `libm`'s `pow` in
/// `f64`):
/// `Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0, n·h)^α`, with no specular where `n·l ≤ 0`.
///
/// `Shader::<Clamped, BlinnPhong>::shade` for a single light; the halfway vector is computed
/// on each call, so prefer [`Shader::prepare`] with many normals. See [`Shader`] for the rules.
///
/// ```
/// use phong::{blinn_phong, Light, Material, Rgb, Vec3};
/// let m = Material::<f32>::new([0.0; 3], [0.0; 3], [1.0; 3], 50.0).unwrap();
/// let light = Light::white(1.0).unwrap();
/// let below = Vec3::new(0.0, 0.6, -0.8);
/// assert_eq!(blinn_phong(&m, &light, Vec3::Z, below, below), Rgb::BLACK);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    type M = Shader<Clamped, BlinnPhong>;
    M::shade(m, light, &M::prepare(l, v), n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finish;

    /// The lobe chooses a finish's exponent: at normal incidence (`l = v = n` rotated by the
    /// viewing angle θ), Blinn-Phong at `Shader::finish` has its half-maximum at about the
    /// angle where Phong at the same finish has it. Reference half-widths from the formulas in
    /// `f64`: Phong `cos^α θ = 1/2` at `θ = acos(2^(−1/α))`; Blinn-Phong `cos^(4α)(θ/2) = 1/2`
    /// at `θ = 2·acos(2^(−1/(4α)))`. Also measured on the crate's shading, by bisection.
    #[test]
    fn finish_gives_the_same_highlight_under_both_lobes() {
        type P = Shader<NoDiffuse, Phong>;
        type B = Shader<NoDiffuse, BlinnPhong>;
        use crate::NoDiffuse;
        let light = Light::<f64>::white(1.0).unwrap();
        for f in Finish::ALL {
            let material = |exponent| Material {
                ambient: crate::Reflectance::ZERO,
                diffuse: crate::Reflectance::ZERO,
                specular: crate::Reflectance::ONE,
                lobe: exponent,
            };
            let (mp, mb) = (material(P::finish(f)), material(B::finish(f)));
            // Light along n, viewer tilted by θ: the specular falls from 1 at θ = 0.
            let at = |m: &Material<f64>, blinn: bool, t: f64| {
                let v = Vec3::new(t.sin(), 0.0, t.cos());
                if blinn {
                    B::shade(m, &light, &B::prepare(Vec3::Z, v), Vec3::Z).r
                } else {
                    P::shade(m, &light, &P::prepare(Vec3::Z, v), Vec3::Z).r
                }
            };
            let half_width = |m: &Material<f64>, blinn: bool| {
                let (mut lo, mut hi) = (0.0, core::f64::consts::FRAC_PI_2);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if at(m, blinn, mid) > 0.5 {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                lo
            };
            let a = f.exponent::<f64>().get();
            let phong_ref = libm::acos(libm::exp2(-1.0 / a));
            let blinn_ref = 2.0 * libm::acos(libm::exp2(-1.0 / (4.0 * a)));
            let (wp, wb) = (half_width(&mp, false), half_width(&mb, true));
            assert!((wp - phong_ref).abs() < 1e-9, "{f:?}: {wp} vs {phong_ref}");
            assert!((wb - blinn_ref).abs() < 1e-9, "{f:?}: {wb} vs {blinn_ref}");
            // Within 4 % of each other (the small-angle match of cos^(4α)(θ/2) ≈ cos^α θ).
            assert!((wb / wp - 1.0).abs() < 0.04, "{f:?}: {wb} vs {wp}");
            // The Phong exponent under Blinn-Phong gives a highlight about twice as wide
            // (4× the solid angle): what `Material::with_finish` gives that lobe.
            let wrong = half_width(&material(f.exponent()), true);
            assert!(wrong / wp > 1.9, "{f:?}: {wrong} vs {wp}");
        }
    }

    /// Regression: valid intensities of `MAX` made `Ia + Id` overflow to `∞`.
    #[test]
    fn huge_intensities_saturate_instead_of_overflowing() {
        let m = Material::<f32>::with_finish([1.0; 3], [1.0; 3], [1.0; 3], Finish::Shiny).unwrap();
        let light = Light::new([f32::MAX; 3], [f32::MAX; 3], [f32::MAX; 3]).unwrap();
        let n = Vec3::Z;
        assert_eq!(phong(&m, &light, n, n, n), Rgb::splat(f32::MAX));
        assert_eq!(blinn_phong(&m, &light, n, n, n), Rgb::splat(f32::MAX));
        let sun = DirectionalLight::new(light, n).unwrap();
        let i = Shader::<Clamped, Phong>::shade_directional(&m, &[sun, sun], n, n);
        assert_eq!(i, Rgb::splat(f32::MAX));
        let lamp = PointLight::new(light, [0.0, 0.0, 1.0]).unwrap();
        let i = Shader::<Clamped, Phong>::shade_point(&m, &[lamp, lamp], n, Vec3::ZERO, n);
        assert_eq!(i, Rgb::splat(f32::MAX));
    }
}
