//! A ray tracer's or a forward renderer's hit: the surface point's facts in one named value
//! ([`Hit`]), and one call that shades it under any mix of lights, with the renderer's shadow
//! test asked once per light ([`Shader::shade_lights_visible`]).
//!
//! ```
//! use phong::hit::{At, Normal, ToViewer};
//! use phong::{BlinnPhong, Clamped, DirectionalLight, Hit, Intensity, InverseSquare, Light, Material, PointLight, SceneLight, Shader, Vec3};
//! type Model = Shader<Clamped, BlinnPhong>;
//! let m = Material::<f32>::new([0.2; 3], [0.6, 0.2, 0.2], [0.3; 3], 200.0)?;
//! let lights: [SceneLight<f32>; 3] = [
//!     Intensity::new([0.1; 3])?.into(), // the sky: Ra·La, once
//!     DirectionalLight::new(Light::white(1.0)?, [0.0, -1.0, 0.0])?.into(), // below: no test
//!     PointLight::new(Light::white(4.0)?, [0.0, 0.0, 2.0])?.with_attenuation(InverseSquare).into(),
//! ];
//! let hit = Hit::new(At(Vec3::ZERO), Normal(Vec3::Z), ToViewer(Vec3::Z));
//! let mut asked = 0;
//! let c = Model::shade_lights_visible(&m, &lights, &hit, |l, d| {
//!     asked += 1; // the tracer's shadow ray from the hit along `l`, `d` long
//!     assert_eq!((l, d), (Vec3::Z, 2.0));
//!     true
//! });
//! assert_eq!(asked, 1);
//! // Ra·La + the lamp straight overhead at d = 2 (1/4 of 4): Rd + Rs.
//! assert!((c.r - (0.2 * 0.1 + 0.6 + 0.3)).abs() < 1e-5);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! The surface point, the normal and the viewer direction cannot be swapped: they are named
//! fields of [`Hit`], and [`Hit::new`] takes each in a label of its own, so a positional
//! mistake does not compile:
//!
//! ```compile_fail
//! use phong::hit::{At, Normal, ToViewer};
//! use phong::{Hit, Vec3};
//! let (p, n, v) = (Vec3::<f32>::ZERO, Vec3::Z, Vec3::Z);
//! let hit = Hit::new(Normal(n), At(p), ToViewer(v)); // expected `At<_>`, found `Normal<_>`
//! ```

use crate::lobes::specular::{Incidence, Specular};
use crate::math::Float;
use crate::scene::lights::{Incident, LightSource};
use crate::shading::model::{Cosines, saturate};
use crate::terms::lambert::Diffuse;
use crate::{IntoVec3, Material, Rgb, Shader, Vec3};

/// The surface point, labelled for [`Hit::new`]: `At(p)`, any [`IntoVec3`] (a glam or
/// nalgebra point goes in as it is).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct At<V>(pub V);

/// The unit surface normal, labelled for [`Hit::new`]: `Normal(n)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Normal<V>(pub V);

/// The unit direction from the surface point towards the viewer, labelled for [`Hit::new`]:
/// `ToViewer(v)` (for a ray tracer's primary or reflected ray `d`, `v = −d`: see
/// [`Along`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ToViewer<V>(pub V);

/// The unit direction of the ray that hit the surface (from the viewer towards the point),
/// labelled for [`Hit::along`]: `Along(d)`, so that `v = −d`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Along<V>(pub V);

/// The camera position, labelled for [`Hit::seen_from`]: `Eye(e)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Eye<V>(pub V);

/// What the shading needs of a surface point, each fact named (three.js's
/// `GeometricContext { position, normal, viewDir }`, pbrt's `SurfaceInteraction`): the point
/// `p`, the unit normal `n` and the unit direction `v` towards the viewer, all pointing away
/// from the surface.
///
/// **Why a named struct and labels, not distinct vector types:** the three facts are all
/// `Vec3` for the crate's arithmetic (a point minus a point is a direction, a normal is a
/// direction), so distinct point, normal and direction types (pbrt-v4's `Point3f`,
/// `Normal3f`, `Vector3f`) would need conversions inside every function of the crate and
/// three conversions per interop type. Named fields put the name at every construction
/// (`Hit { point, normal, view }`), and the constructors take each fact in a label of its
/// own (`Hit::new(At(p), Normal(n), ToViewer(v))`), which is a compile error when two are
/// exchanged (see the module's `compile_fail` example) and takes glam, nalgebra and mint
/// vectors as they are ([`IntoVec3`]).
///
/// Preconditions: `normal` and `view` unit length (not checked; a zero vector shades as no
/// light and no specular). A non-finite `point` gives every point and spot light the zero `l`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hit<T> {
    /// The surface point `p`.
    pub point: Vec3<T>,
    /// The unit surface normal `n`.
    pub normal: Vec3<T>,
    /// The unit direction `v` from `p` towards the viewer.
    pub view: Vec3<T>,
}

impl<T: Float> Hit<T> {
    /// The hit at `p` with normal `n`, seen from direction `v` (each unchanged, bit for bit).
    ///
    /// ```
    /// use phong::hit::{At, Normal, ToViewer};
    /// use phong::{Hit, Vec3};
    /// let hit = Hit::new(At([1.0f32, 2.0, 3.0]), Normal(Vec3::Z), ToViewer((0.0, 0.6, 0.8)));
    /// assert_eq!(hit.view, Vec3::new(0.0, 0.6, 0.8));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn new(
        point: At<impl IntoVec3<T>>,
        normal: Normal<impl IntoVec3<T>>,
        view: ToViewer<impl IntoVec3<T>>,
    ) -> Self {
        Self {
            point: point.0.into_vec3(),
            normal: normal.0.into_vec3(),
            view: view.0.into_vec3(),
        }
    }

    /// The hit of a ray of unit direction `d`: `v = −d` (exact).
    ///
    /// ```
    /// use phong::hit::{Along, At, Normal};
    /// use phong::{Hit, Vec3};
    /// let hit = Hit::along(At(Vec3::<f64>::ZERO), Normal(Vec3::Z), Along(Vec3::NEG_Z));
    /// assert_eq!(hit.view, Vec3::Z);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn along(
        point: At<impl IntoVec3<T>>,
        normal: Normal<impl IntoVec3<T>>,
        ray: Along<impl IntoVec3<T>>,
    ) -> Self {
        Self {
            point: point.0.into_vec3(),
            normal: normal.0.into_vec3(),
            view: -ray.0.into_vec3(),
        }
    }

    /// The hit seen from a camera at `eye`: `v = (eye − p)/|eye − p|` by
    /// [`Vec3::normalize_or_zero`] (its bound per component; the zero `v` where `p` is the
    /// eye or a component is not finite, which shades without specular).
    ///
    /// ```
    /// use phong::hit::{At, Eye, Normal};
    /// use phong::{Hit, Vec3};
    /// let hit = Hit::seen_from(At(Vec3::<f32>::ZERO), Normal(Vec3::Z), Eye([0.0, 0.0, 3.0]));
    /// assert_eq!(hit.view, Vec3::Z);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn seen_from(
        point: At<impl IntoVec3<T>>,
        normal: Normal<impl IntoVec3<T>>,
        eye: Eye<impl IntoVec3<T>>,
    ) -> Self {
        let point = point.0.into_vec3();
        Self {
            point,
            normal: normal.0.into_vec3(),
            view: (eye.0.into_vec3() - point).normalize_or_zero(),
        }
    }
}

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// One light's part at a hit from its [`Incident`] value, whatever the light's kind:
    /// `Ia + w·Id + w·Is` with `Ia = Ra·La`, `Id = Rd·Ld·D(n·l)`, `Is = Rs·Ls·S(n, l, v)^α`
    /// (no specular where `n·l ≤ 0`) and `w = incident.weight`: exactly
    /// [`Shader::shade_scaled`] of [`Shader::prepare`]`(l, v)`, so `w = 1` gives the bits of
    /// [`Shader::shade`] and `w = 0` exactly `Ia`.
    ///
    /// Total (as [`Shader::shade`]): finite, non-negative, saturating at `T::MAX`. The zero
    /// `l` (an ambient light, a point at the light) gives `Ia` plus nothing.
    #[inline(always)]
    #[must_use]
    pub fn shade_incident<T: Float>(
        m: &Material<T, S::Params<T>>,
        incident: &Incident<T>,
        hit: &Hit<T>,
    ) -> Rgb<T> {
        Self::shade_scaled(
            m,
            &incident.light,
            &Self::prepare(incident.l, hit.view),
            hit.normal,
            incident.weight,
        )
    }

    /// The sum over every light of `lights` at `hit`, each light's part
    /// [`Shader::shade_incident`] of its [`LightSource::incident`] at `hit.point`:
    /// `I = Σ_k (Ia_k + w_k·(Id_k + Is_k))`, added in slice order and saturated after each
    /// light (as [`Shader::shade_directional`] and [`Shader::shade_point`] add). Each light's
    /// ambient part counts once; a scene-wide ambient is an [`Intensity`](crate::Intensity)
    /// (or [`SceneLight::Ambient`](crate::SceneLight::Ambient)) in the slice.
    ///
    /// Bit-equal, light by light, to the per-kind calls where they run the same operations:
    /// a [`DirectionalLight`](crate::DirectionalLight)'s part to
    /// [`Shader::shade_directional`] of it, a [`PointLight`](crate::PointLight)'s (every
    /// falloff) to [`Shader::shade_point`] of it at every tier without
    /// [`Pow::FAST_GEOMETRY`](crate::precision::Pow::FAST_GEOMETRY), and a
    /// [`Spot`](crate::Spot)'s to [`Shader::shade_scaled`] by [`Spot::factor_at`](crate::Spot::factor_at).
    /// At every tier a point light's `l` here is that of
    /// [`PointLight::incident_at`](crate::PointLight::incident_at), so the `l` a shadow test
    /// gets is always the one shaded with.
    ///
    /// A light whose direct part is exactly 0 adds its ambient part `Ia` without being shaded
    /// (no halfway vector, no power), the same bits: a weight that is not positive (an ambient
    /// light, outside a spot's cone) or, for the diffuse terms that are `+0` facing away
    /// ([`Diffuse::ZERO_FACING_AWAY`]), `n·l ≤ 0` (see [`Shader::shade_lights_visible`]).
    /// Likewise, the same bits: a lit light's power is left out where the tier's `c^α` is
    /// known to be `+0` from the lobe's cosine `c` alone: `c = +0` (`v·r ≤ 0`, `n·h ≤ 0`;
    /// [`Pow::ZERO_AT_ZERO`](crate::precision::Pow::ZERO_AT_ZERO)) or `α·(1 − c)` so large
    /// that `c^α` lies two binades below what the tier rounds or flushes to `+0`
    /// ([`Pow::ZERO_BEYOND_F32`](crate::precision::Pow::ZERO_BEYOND_F32): 106 for the default
    /// tier in `f32`, so at `α = 1000` every `c < 0.894`; stated by the tiers whose result is
    /// within a relative bound of `c^α`: [`Faithful`](crate::precision::Faithful),
    /// [`Exact`](crate::precision::Exact), [`Fast`](crate::precision::Fast),
    /// [`Integer`](crate::precision::Integer)), never at the near-mirror forms (whose lobe is
    /// not raised from that cosine); with a material whose
    /// `Rs` is 0 no halfway vector and no power is computed; and with a material whose `Ra` is
    /// 0 every `Ia` is left out, so a light that is not lit costs no arithmetic.
    /// These skips give the bits of the full shading wherever `Rs·Ls` and `Rd·Ld` are finite,
    /// as for reflectances in `[0, 1]`; with gains whose products overflow, a skipped term
    /// gives what it would without the overflow where shading it would saturate to `T::MAX`
    /// (`∞·0`).
    ///
    /// Preconditions and degenerate input: those of [`Hit`] and [`Shader::shade`].
    #[inline(always)]
    #[must_use]
    pub fn shade_lights<T: Float, L: LightSource<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[L],
        hit: &Hit<T>,
    ) -> Rgb<T> {
        Self::shade_lights_visible(m, lights, hit, |_, _| true)
    }

    /// [`Shader::shade_lights`] with the renderer's shadow test: `visible(l, d)` is asked
    /// once for each light that could light the hit, with exactly the `l` and `d` of the
    /// light's [`Incident`] value that the shading then uses (at every tier), and a light it
    /// calls hidden (`false`) adds its ambient part `Ia` alone, without any shading (no
    /// halfway vector, no power).
    ///
    /// A light is not asked about, and adds `Ia` alone, where its direct part is exactly 0
    /// anyway: a weight that is not positive (an ambient light, outside a spot's cone, a
    /// falloff of 0, NaN) or, for the diffuse terms that are `+0` facing away
    /// ([`Diffuse::ZERO_FACING_AWAY`]: [`Clamped`](crate::Clamped),
    /// [`NoDiffuse`](crate::NoDiffuse)), `n·l ≤ 0` or NaN; and, for a material without
    /// diffuse (`Rd = 0`, or [`NoDiffuse`](crate::NoDiffuse)), where its specular part is
    /// known to be 0 (`Rs = 0`, or the lobe `+0` from its cosine, see
    /// [`Shader::shade_lights`]: a mirror-like material's sharp lobe asks about few lights).
    /// So a ray tracer casts no shadow ray towards a light behind the surface, nor towards
    /// one that could not show on it. A light skipped so gives the bits its full
    /// shading would (`Ia + (+0)·w + (+0)`), wherever `Rs·Ls` and `Rd·Ld` are finite, as for
    /// reflectances in `[0, 1]`; with gains whose products overflow, the skipped light gives
    /// `Ia` where shading it would saturate to `T::MAX` (`∞·0`). With every test `true` this is
    /// [`Shader::shade_lights`].
    ///
    /// `visible` is an `FnMut`: it may count, cache or record the rays it casts.
    #[inline(always)]
    #[must_use]
    pub fn shade_lights_visible<T: Float, L: LightSource<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[L],
        hit: &Hit<T>,
        mut visible: impl FnMut(Vec3<T>, T) -> bool,
    ) -> Rgb<T> {
        // `Ia = Ra·La` is `+0` for every light where `Ra` is (`La` finite): then it is left
        // out (the same bits: `+0 + x = x` for the non-negative `x` of the direct part, and
        // `acc + 0 = acc`). Tested once per call; a test per light of its `La` costs more
        // than the product it would save.
        let no_ambient = is_black(m.ambient.rgb());
        // Likewise a material without specular (`Rs = +0`) shades no halfway vector and no
        // power.
        let no_specular = is_black(m.specular.rgb());
        // And without diffuse (`Rd = +0`, or no diffuse term) a light's direct part is its
        // specular part alone: where that is known to be `+0` the shadow test is not asked.
        let no_diffuse = !D::PRESENT || is_black(m.diffuse.rgb());
        let mut acc = Rgb::BLACK;
        for light in lights {
            let incident = light.incident(hit.point);
            let facing = !D::ZERO_FACING_AWAY || hit.normal.dot(incident.l) > T::ZERO;
            let lit = if !(incident.weight > T::ZERO && facing) {
                None
            } else if no_diffuse {
                Self::specular_only(m, &incident, hit, no_ambient, no_specular, &mut visible)
            } else if visible(incident.l, incident.distance) {
                Some(Self::lit_part(m, &incident, hit, no_ambient, no_specular))
            } else {
                None
            };
            let part = match lit {
                Some(part) => part,
                None if no_ambient => continue,
                None => m.ambient.rgb() * incident.light.ambient.rgb(),
            };
            // One saturation per light: a part that overflowed (`∞`, or NaN from `∞·0` with
            // gains) saturates here as it would have on its own, to `T::MAX`.
            acc = saturate(acc + part);
        }
        acc
    }

    /// A light's incidence at `hit` ([`Shader::prepare`]) and its [`Cosines`] there (as
    /// [`Shader::cosines`]): what the specular part reads.
    #[inline(always)]
    fn lobe_geometry<T: Float>(
        incident: &Incident<T>,
        hit: &Hit<T>,
    ) -> (Incidence<T, S::Geometry>, Cosines<T>) {
        let inc = Self::prepare(incident.l, hit.view);
        let cos = Self::cosines(&inc, hit.normal);
        (inc, cos)
    }

    /// [`Shader::lit_part`] for a material without diffuse, asking `visible` only where the
    /// specular part may be other than `+0`: `None` (the light adds `Ia` alone) where `Rs = +0`,
    /// where the lobe is known to be `+0` ([`Specular::lobe_is_zero`]) or where the light is
    /// hidden. The same bits as `lit_part` where it is visible: `Id = (+0)·Ld·cos·w = +0`, and
    /// `Ia + (+0) = Ia`.
    #[inline(always)]
    fn specular_only<T: Float>(
        m: &Material<T, S::Params<T>>,
        incident: &Incident<T>,
        hit: &Hit<T>,
        no_ambient: bool,
        no_specular: bool,
        visible: &mut impl FnMut(Vec3<T>, T) -> bool,
    ) -> Option<Rgb<T>> {
        if !S::PRESENT || no_specular {
            return None;
        }
        let (inc, cos) = Self::lobe_geometry(incident, hit);
        if S::lobe_is_zero(cos.lobe, m.lobe) || !visible(incident.l, incident.distance) {
            return None;
        }
        let is = Self::specular_part(m, &incident.light, &inc, hit.normal, cos);
        Some(plus_ambient(
            m,
            incident,
            no_ambient,
            is * limited(incident.weight),
        ))
    }

    /// A lit light's part at `hit`, unsaturated: [`Shader::shade_incident`]'s sum before its
    /// saturation, bit for bit, with `Ia` left out where `no_ambient` (it is `+0` there), and
    /// the specular part (its halfway vector and power) left out where it is `+0`: a material
    /// without specular (`no_specular`: `Rs = +0`) or a lobe known to be `+0` from its cosine
    /// ([`Specular::lobe_is_zero`]); `Rs·Ls·(+0)·w` and `(+0)·Ls·lobe·w` are `+0` for finite
    /// `Rs·Ls` and `Ls`.
    #[inline(always)]
    fn lit_part<T: Float>(
        m: &Material<T, S::Params<T>>,
        incident: &Incident<T>,
        hit: &Hit<T>,
        no_ambient: bool,
        no_specular: bool,
    ) -> Rgb<T> {
        let n_dot_l = hit.normal.dot(incident.l);
        let w = limited(incident.weight);
        let id = D::diffuse(m.diffuse, incident.light.diffuse, n_dot_l) * w;
        let ia_id = plus_ambient(m, incident, no_ambient, id);
        if !S::PRESENT || no_specular {
            return ia_id;
        }
        let (inc, cos) = Self::lobe_geometry(incident, hit);
        if S::lobe_is_zero(cos.lobe, m.lobe) {
            ia_id
        } else {
            ia_id + Self::specular_part(m, &incident.light, &inc, hit.normal, cos) * w
        }
    }
}

/// A positive weight limited to `T::MAX` (as [`Shader::shade_scaled`] limits it).
#[inline(always)]
fn limited<T: Float>(w: T) -> T {
    if w <= T::MAX { w } else { T::MAX }
}

/// `Ia + x` with `Ia = Ra·La` of the light, or `x` alone where `no_ambient` (`Ia = +0`).
#[inline(always)]
fn plus_ambient<T: Float, P>(
    m: &Material<T, P>,
    incident: &Incident<T>,
    no_ambient: bool,
    x: Rgb<T>,
) -> Rgb<T> {
    if no_ambient {
        x
    } else {
        m.ambient.rgb() * incident.light.ambient.rgb() + x
    }
}

/// Whether every channel of `c` is `+0` (bits 0).
#[inline(always)]
fn is_black<T: Float>(c: Rgb<T>) -> bool {
    (c.r.to_bits_u64() | c.g.to_bits_u64() | c.b.to_bits_u64()) == 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::{CompositionVisitor, for_each_composition};
    use crate::{
        Clamped, DirectionalLight, Gl, Intensity, InverseSquare, Light, PointLight, SceneLight,
        Spot, TwoSided,
    };
    use std::vec::Vec;

    /// One light of every [`SceneLight`] variant, placed around the unit sphere (the match
    /// fails to compile when a variant is added without a sample here).
    fn scene() -> Vec<SceneLight<f64>> {
        let light = |a: f64, d: f64| Light::new([a; 3], [d, 0.7 * d, 0.4 * d], [d; 3]).unwrap();
        let point = |a, d, p: [f64; 3]| PointLight::new(light(a, d), p).unwrap();
        let gl = Gl::new(1.0, 0.3, 0.2).unwrap();
        let spot = |p: [f64; 3]| {
            let at = point(0.02, 3.0, p);
            let axis = [-p[0], -p[1], -p[2]];
            Spot::new(at, axis, 0.3, 0.6).unwrap()
        };
        let s = spot([0.0, 0.0, 3.0]);
        let all: Vec<SceneLight<f64>> = Vec::from([
            Intensity::new([0.1, 0.2, 0.3]).unwrap().into(),
            DirectionalLight::new(light(0.05, 1.0), [0.3, 0.2, 1.0])
                .unwrap()
                .into(),
            point(0.0, 2.0, [1.0, 2.0, 3.0]).into(),
            point(0.1, 9.0, [-2.0, 0.5, 1.0])
                .with_attenuation(InverseSquare)
                .into(),
            point(0.0, 4.0, [0.5, -2.0, 1.5])
                .with_attenuation(gl)
                .into(),
            s.into(),
            Spot::new(
                s.point.with_attenuation(InverseSquare),
                [0.0, 0.0, -1.0],
                0.2,
                0.5,
            )
            .unwrap()
            .into(),
            Spot::new(
                point(0.0, 5.0, [2.0, 0.0, 2.0]).with_attenuation(gl),
                [-1.0, 0.0, -1.0],
                0.4,
                0.9,
            )
            .unwrap()
            .into(),
        ]);
        for l in &all {
            match l {
                SceneLight::Ambient(_)
                | SceneLight::Directional(_)
                | SceneLight::Point(_)
                | SceneLight::PointInverseSquare(_)
                | SceneLight::PointGl(_)
                | SceneLight::Spot(_)
                | SceneLight::SpotInverseSquare(_)
                | SceneLight::SpotGl(_) => {}
            }
        }
        let names: Vec<_> = all.iter().map(SceneLight::name).collect();
        assert_eq!(names, crate::registry::SCENE_LIGHTS);
        all
    }

    /// Points of the unit sphere seen from a camera at (0, 0, 3): the benchmark's hits.
    fn hits() -> impl Iterator<Item = Hit<f64>> {
        (0..64).map(|i| {
            let (t, p) = (f64::from(i) * 0.7, f64::from(i) * 0.049);
            let n = Vec3::new(t.cos() * p.sin(), t.sin() * p.sin(), p.cos());
            Hit::seen_from(At(n), Normal(n), Eye([0.0, 0.0, 3.0]))
        })
    }

    fn bits(c: Rgb<f64>) -> [u64; 3] {
        c.to_array().map(f64::to_bits)
    }

    /// Light `k`'s part by the per-kind calls the crate already had.
    fn per_kind<D: Diffuse, S: Specular>(
        m: &Material<f64, S::Params<f64>>,
        light: &SceneLight<f64>,
        hit: &Hit<f64>,
    ) -> Rgb<f64> {
        type M<D, S> = Shader<D, S>;
        let (p, n, v) = (hit.point, hit.normal, hit.view);
        let point =
            |pl: &PointLight<f64, _>| -> Rgb<f64> { M::<D, S>::shade_point(m, &[*pl], v, p, n) };
        // At a fast-geometry tier, the composition the new call documents.
        fn composed<D: Diffuse, S: Specular, A: crate::Attenuation<f64>>(
            m: &Material<f64, S::Params<f64>>,
            pl: &PointLight<f64, A>,
            hit: &Hit<f64>,
            w: f64,
        ) -> Rgb<f64> {
            let (l, _) = pl.incident_at(hit.point);
            M::<D, S>::shade_scaled(
                m,
                &pl.light,
                &M::<D, S>::prepare(l, hit.view),
                hit.normal,
                w,
            )
        }
        let fast = S::FAST_GEOMETRY;
        match light {
            SceneLight::Ambient(la) => M::<D, S>::ambient(m, *la),
            SceneLight::Directional(d) => M::<D, S>::shade_directional(m, &[*d], v, n),
            SceneLight::Point(pl) if !fast => point(pl),
            SceneLight::Point(pl) => composed::<D, S, _>(m, pl, hit, 1.0),
            SceneLight::PointInverseSquare(pl) if !fast => {
                M::<D, S>::shade_point(m, &[*pl], v, p, n)
            }
            SceneLight::PointInverseSquare(pl) => {
                composed::<D, S, _>(m, pl, hit, pl.attenuation_at(pl.incident_at(p).1))
            }
            SceneLight::PointGl(pl) if !fast => M::<D, S>::shade_point(m, &[*pl], v, p, n),
            SceneLight::PointGl(pl) => {
                composed::<D, S, _>(m, pl, hit, pl.attenuation_at(pl.incident_at(p).1))
            }
            SceneLight::Spot(s) => composed::<D, S, _>(m, &s.point, hit, s.factor_at(p)),
            SceneLight::SpotInverseSquare(s) => {
                composed::<D, S, _>(m, &s.point, hit, s.factor_at(p))
            }
            SceneLight::SpotGl(s) => composed::<D, S, _>(m, &s.point, hit, s.factor_at(p)),
        }
    }

    /// The one call agrees bit for bit, light by light and summed in the same order, with the
    /// per-kind calls (`shade_directional`, `shade_point` at every tier without fast geometry,
    /// the documented `incident_at` + `shade_scaled` composition at the others, and spots as
    /// `shade_scaled` by `factor_at`), for every composition of the registry, with an ambient
    /// reflectance and `α = 60`, without one at `α = 2000`, without specular, and without
    /// diffuse at `α = 2000` (the sum leaves out a zero `Ia`, powers known to be `+0`, a zero
    /// `Rs`'s whole specular part, and the lights a diffuse-free material's lobe cannot light);
    /// and the form with a shadow test that always says visible gives the same bits.
    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep over every composition: interpreted it takes minutes"
    )]
    fn one_call_is_bit_equal_to_the_per_kind_calls() {
        struct Check(usize);
        impl CompositionVisitor for Check {
            fn visit<D: Diffuse, S: Specular>(&mut self) {
                let lights = scene();
                // With an ambient reflectance and without one (the sum leaves `Ia` out).
                let m0 = Material::new([0.1, 0.2, 0.3], [0.7, 0.5, 0.2], [0.4; 3], 60.0)
                    .unwrap()
                    .for_lobe::<S>();
                // No ambient, and a sharp lobe: the power left out beyond `ZERO_BEYOND`.
                let m1 = Material {
                    ambient: crate::Reflectance::ZERO,
                    ..Material::new([0.1, 0.2, 0.3], [0.7, 0.5, 0.2], [0.4; 3], 2000.0)
                        .unwrap()
                        .for_lobe::<S>()
                };
                // No specular: no halfway vector, no power.
                let m2 = Material {
                    specular: crate::Reflectance::ZERO,
                    ..m0
                };
                // No diffuse and a sharp lobe: a mirror's specular alone.
                let m3 = Material {
                    diffuse: crate::Reflectance::ZERO,
                    ..m1
                };
                for (m, hit) in hits().flat_map(|h| [(m0, h), (m1, h), (m2, h), (m3, h)]) {
                    let mut want = Rgb::BLACK;
                    for light in &lights {
                        want = saturate(want + per_kind::<D, S>(&m, light, &hit));
                        let one =
                            Shader::<D, S>::shade_lights(&m, core::slice::from_ref(light), &hit);
                        assert_eq!(
                            bits(one),
                            bits(per_kind::<D, S>(&m, light, &hit)),
                            "{} {}",
                            light.name(),
                            core::any::type_name::<Shader<D, S>>()
                        );
                    }
                    let got = Shader::<D, S>::shade_lights(&m, &lights, &hit);
                    assert_eq!(bits(got), bits(want), "{hit:?}");
                    let seen = Shader::<D, S>::shade_lights_visible(&m, &lights, &hit, |_, _| true);
                    assert_eq!(bits(seen), bits(want), "{hit:?}");
                    self.0 += 1;
                }
            }
        }
        let mut c = Check(0);
        for_each_composition(&mut c);
        assert_eq!(c.0, 4 * 64 * crate::registry::composition_count());
    }

    /// The shadow test gets exactly the `l` and `d` of the light's [`Incident`] (at every tier,
    /// including the fast-geometry ones: `incident_at`'s bits), is asked only about lights that
    /// can light the hit (not the ambient light, not a light below a clamped surface, not
    /// outside a spot's cone, not one whose direct part is known to be `+0` for a material
    /// without diffuse), and a hidden light adds its ambient part alone.
    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep over every composition: interpreted it takes minutes"
    )]
    fn the_shadow_test_gets_the_shaded_l_and_hides_lights() {
        fn each<D: Diffuse, S: Specular>(rd: f64, alpha: f64) -> (usize, usize) {
            let lights = scene();
            let m = Material::new([0.1, 0.2, 0.3], [rd, 0.5 * rd, 0.2 * rd], [0.4; 3], alpha)
                .unwrap()
                .for_lobe::<S>();
            let (mut asked, mut facing_away) = (0, 0);
            for hit in hits() {
                for (k, light) in lights.iter().enumerate() {
                    let one = core::slice::from_ref(light);
                    let inc = light.incident(hit.point);
                    let mut calls = Vec::new();
                    let hidden = Shader::<D, S>::shade_lights_visible(&m, one, &hit, |l, d| {
                        calls.push((l, d));
                        false
                    });
                    let n_dot_l = hit.normal.dot(inc.l);
                    // Without diffuse, a light whose specular part is known to be +0 is not
                    // asked about either.
                    let p = Shader::<D, S>::prepare(inc.l, hit.view);
                    let dark = (!D::PRESENT || rd == 0.0)
                        && (!S::PRESENT || S::lobe_is_zero(S::lobe_cosine(&p, hit.normal), m.lobe));
                    let may = inc.weight > 0.0 && (!D::ZERO_FACING_AWAY || n_dot_l > 0.0) && !dark;
                    assert_eq!(calls.len(), usize::from(may), "{k} {}", light.name());
                    if let Some(&(l, d)) = calls.first() {
                        asked += 1;
                        facing_away += usize::from(n_dot_l <= 0.0);
                        let same = |a: Vec3<f64>, b: Vec3<f64>| {
                            a.to_array().map(f64::to_bits) == b.to_array().map(f64::to_bits)
                        };
                        assert!(same(l, inc.l) && d.to_bits() == inc.distance.to_bits());
                        if let SceneLight::Point(pl) = light {
                            assert!(same(l, pl.incident_at(hit.point).0));
                        }
                    }
                    let ia = saturate(m.ambient.rgb() * inc.light.ambient.rgb());
                    assert_eq!(bits(hidden), bits(ia), "{k}");
                }
            }
            (asked, facing_away)
        }
        let (asked, _) = each::<Clamped, crate::BlinnPhong>(0.7, 60.0);
        assert!(asked > 100, "{asked}");
        let (_, away) = each::<TwoSided, crate::Phong<crate::precision::Fast>>(0.7, 60.0);
        assert!(
            away > 10,
            "two-sided diffuse asks about lights behind: {away}"
        );
        each::<Clamped, crate::BlinnPhong<crate::precision::Fast>>(0.7, 60.0);
        assert_eq!(
            each::<crate::NoDiffuse, crate::NoSpecular>(0.7, 60.0),
            (0, 0)
        );
        // A mirror-like material (no diffuse, a sharp lobe): asked only where the lobe may
        // light the hit, far fewer times than with diffuse.
        let (sharp, _) = each::<Clamped, crate::Phong>(0.0, 2000.0);
        assert!(sharp > 0 && sharp * 4 < asked, "{sharp} {asked}");
    }

    /// `Hit`'s constructors keep the bits of what they are given; `along` negates exactly;
    /// `seen_from` is `normalize_or_zero` of `eye − p`.
    #[test]
    fn hit_constructors() {
        let p = Vec3::new(0.1f32, -0.2, 0.3);
        let h = Hit::new(At(p), Normal([0.0, 0.0, 1.0]), ToViewer((0.6, 0.0, 0.8)));
        assert_eq!(
            h,
            Hit {
                point: p,
                normal: Vec3::Z,
                view: Vec3::new(0.6, 0.0, 0.8)
            }
        );
        let a = Hit::along(At(p), Normal(Vec3::Z), Along(Vec3::new(-0.6, 0.0, -0.8)));
        assert_eq!(a.view, Vec3::new(0.6, 0.0, 0.8));
        let e = Vec3::new(0.0f32, 0.0, 3.0);
        let s = Hit::seen_from(At(p), Normal(Vec3::Z), Eye(e));
        assert_eq!(s.view, (e - p).normalize_or_zero());
        assert_eq!(
            Hit::seen_from(At(e), Normal(Vec3::Z), Eye(e)).view,
            Vec3::ZERO
        );
    }
}
