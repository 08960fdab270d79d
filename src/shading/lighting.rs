//! The pieces of a renderer's light loop: ambient as its own input, each light's direct
//! contribution (diffuse + specular) on its own, and a per-light scale for shadows and
//! distance falloff.
//!
//! A ray tracer's loop, with a scene-wide ambient `La` and lights that may be shadowed:
//!
//! ```
//! use phong::{BlinnPhong, Clamped, InverseSquare, Intensity, Light, Material, PointLight, Rgb, Shader, Vec3};
//! type Model = Shader<Clamped, BlinnPhong>;
//! let m = Material::<f32>::new([0.2; 3], [0.6, 0.2, 0.2], [0.3; 3], 200.0)?;
//! let sky = Intensity::new([0.1; 3])?;
//! let lamps = [
//!     PointLight::new(Light::white(4.0)?, [0.0, 0.0, 2.0])?.with_attenuation(InverseSquare),
//!     PointLight::new(Light::white(4.0)?, [2.0, 0.0, 0.0])?.with_attenuation(InverseSquare),
//! ];
//! let (p, n, v) = (Vec3::ZERO, Vec3::Z, Vec3::Z);
//! let occluded = |_p: Vec3<f32>, _l: Vec3<f32>, _d: f32| false; // the tracer's shadow ray
//! let mut c = Model::ambient(&m, sky); // once, not per light
//! for lamp in &lamps {
//!     let (l, d) = lamp.incident_at(p);
//!     if occluded(p, l, d) {
//!         continue; // a shadowed light drops its direct part only
//!     }
//!     c += Model::direct(&m, &lamp.light, &Model::prepare(l, v), n) * lamp.attenuation_at(d);
//! }
//! // Ra·La + the first lamp straight overhead at d = 2 (1/4 of 4): Rd + Rs; the second grazes.
//! assert!((c.r - (0.2 * 0.1 + 0.6 + 0.3)).abs() < 1e-5);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! The same with the sum forms: [`Shader::shade_directional_visible`] and
//! [`Shader::shade_point_visible`] take one visibility factor per light.
//!
//! **Spot lights** ([`Spot`]) are a point light times a cone factor of `l`, so they use the
//! same loop with `lamp.incident_at(p)` and [`Spot::factor_at`]; see there for why the cone is
//! a factor and not a new lobe.

use crate::ErrorValue;
use crate::lobes::specular::{Incidence, Specular};
use crate::math::Float;
use crate::scene::attenuation::Attenuation;
use crate::shading::model::{Cosines, saturate};
use crate::terms::lambert::Diffuse;
use crate::{
    DirectionalLight, Error, Intensity, IntoVec3, Light, Material, NoFalloff, PointLight, Rgb,
    Shader, Vec3,
};

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The ambient term `Ia = Ra·La` for a scene-wide ambient intensity `La`: add it once per
    /// surface point, not per light. Exact per channel up to one rounding (half an ulp).
    #[inline]
    #[must_use]
    pub fn ambient<T: Float>(m: &Material<T, S::Params<T>>, la: Intensity<T>) -> Rgb<T> {
        m.ambient.rgb() * la.rgb()
    }

    /// One light's direct contribution `Id + Is = Rd·Ld·D(n·l) + Rs·Ls·S(n, l, v)^α`, no
    /// ambient, with no specular where `n·l ≤ 0` (as [`Shader::shade`]).
    ///
    /// Scale it by the light's visibility and falloff and add the [`Shader::ambient`] term
    /// once. `Shader::shade` is `Ia + Id + Is` added as `(Ia + Id) + Is`; `Ia + direct` adds
    /// `Ia + (Id + Is)`. Every term is non-negative, so each order is within two roundings of
    /// the exact sum of the three computed terms (each rounding at most half an ulp of a partial
    /// sum no larger than the whole): each within one ulp of it, so the two agree to within two
    /// floats (2 measured, e.g. `0.88839376` against `0.88839388`), and exactly where `Ia = 0`. Total: finite, in `[0, Rd·Ld + Rs·Ls]` per channel, saturating at
    /// `T::MAX`; same preconditions and degenerate cases as [`Shader::shade`].
    #[inline(always)]
    #[must_use]
    pub fn direct<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let n = n.into_vec3();
        let cos = Self::cosines(inc, n);
        let id = D::diffuse(m.diffuse, light.diffuse, cos.n_dot_l);
        saturate(if S::PRESENT {
            id + Self::specular_part(m, light, inc, n, cos)
        } else {
            id
        })
    }

    /// [`Shader::shade`] with the light's direct part scaled by `w` (visibility × falloff):
    /// `Ia + w·Id + w·Is`. `w` is limited to `[0, T::MAX]` (NaN to 0); `w = 1` gives exactly
    /// [`Shader::shade`] (multiplying by 1 is exact), `w = 0` exactly `Ia`. Saturates at
    /// `T::MAX` like `shade`.
    #[inline(always)]
    #[must_use]
    pub fn shade_scaled<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: impl IntoVec3<T>,
        w: T,
    ) -> Rgb<T> {
        let n = n.into_vec3();
        Self::shade_scaled_cosines(m, light, inc, n, Self::cosines(inc, n), w, true)
    }

    /// [`Shader::shade_scaled`] given `cos`, [`Shader::cosines`] of the same `inc` and `n`,
    /// with the lobe only if `lobe`, as [`Shader::shade_cosines`] (`+0·w = +0` for the
    /// limited `w`).
    #[inline(always)]
    pub(crate) fn shade_scaled_cosines<T: Float>(
        m: &Material<T, S::Params<T>>,
        light: &Light<T>,
        inc: &Incidence<T, S::Geometry>,
        n: Vec3<T>,
        cos: Cosines<T>,
        w: T,
        lobe: bool,
    ) -> Rgb<T> {
        let w = if w >= T::ZERO { w } else { T::ZERO };
        let w = if w <= T::MAX { w } else { T::MAX };
        let ia = m.ambient.rgb() * light.ambient.rgb();
        let id = D::diffuse(m.diffuse, light.diffuse, cos.n_dot_l) * w;
        saturate(if S::PRESENT && lobe {
            ia + id + Self::specular_part(m, light, inc, n, cos) * w
        } else {
            ia + id
        })
    }

    /// [`Shader::shade_directional`] with a visibility factor per light: light `k`'s direct
    /// part is scaled by `visibility[k]`, limited to `[0, 1]` (NaN to 0; 0 is in shadow, 1 is
    /// lit, between for soft shadows); lights beyond `visibility.len()` are fully visible. Each
    /// light's own ambient part is not shadowed. With every factor 1 the result is bit-equal to
    /// [`Shader::shade_directional`].
    #[inline(always)]
    #[must_use]
    pub fn shade_directional_visible<T: Float>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        v: impl IntoVec3<T>,
        n: impl IntoVec3<T>,
        visibility: &[T],
    ) -> Rgb<T> {
        let v = v.into_vec3();
        let n = n.into_vec3();
        let mut acc = Rgb::BLACK;
        for (k, d) in lights.iter().enumerate() {
            let w = visibility.get(k).map_or(T::ONE, |&w| w.clamp01());
            acc = saturate(acc + Self::shade_scaled(m, &d.light, &Self::prepare(d.l(), v), n, w));
        }
        acc
    }

    /// [`Shader::shade_point`] with a visibility factor per light (as in
    /// [`Shader::shade_directional_visible`]): light `k`'s direct part is scaled by
    /// `visibility[k]` (limited to `[0, 1]`) times its falloff. With every factor 1 the result
    /// is bit-equal to [`Shader::shade_point`].
    #[inline(always)]
    #[must_use]
    pub fn shade_point_visible<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        v: impl IntoVec3<T>,
        p: impl IntoVec3<T>,
        n: impl IntoVec3<T>,
        visibility: &[T],
    ) -> Rgb<T> {
        let v = v.into_vec3();
        let p = p.into_vec3();
        let n = n.into_vec3();
        let mut acc = Rgb::BLACK;
        for (k, pl) in lights.iter().enumerate() {
            let vis = visibility.get(k).map_or(T::ONE, |&w| w);
            acc = saturate(acc + Self::point_part_visible(m, pl, v, p, n, vis));
        }
        acc
    }
}

/// A spot light: a [`PointLight`] light (with its falloff `A`) that shines along `axis` in a cone,
/// with a smooth edge between an inner and an outer half-angle.
///
/// The cone factor of a surface point whose direction towards the light is `l` is
/// `smoothstep(cos θ_outer, cos θ_inner, −l·axis)`: 1 inside the inner cone, 0 outside the
/// outer one, and `t²(3 − 2t)` between, with `t = (−l·axis − cos θ_outer)/(cos θ_inner −
/// cos θ_outer)` (the falloff of Direct3D 9 and glTF's `KHR_lights_punctual` uses a linear `t`
/// instead; the smoothstep has no kink at either edge). Equal angles give a hard edge.
///
/// **Why a factor, not a new light in the sums:** the cone depends only on `l`, which the
/// point light already gives, so the spot reuses [`PointLight::incident_at`] and the same
/// visibility × falloff scale ([`Shader::shade_scaled`]); no lobe or sum changes, and a scene
/// without spots pays nothing.
///
/// ```
/// use phong::{Light, PointLight, Spot, Vec3};
/// let bulb = PointLight::new(Light::<f64>::white(1.0)?, [0.0, 0.0, 1.0])?;
/// let spot = Spot::new(bulb, [0.0, 0.0, -1.0], 0.2, 0.4)?; // shining down
/// assert_eq!(spot.factor_at(Vec3::ZERO), 1.0); // on the axis
/// assert_eq!(spot.factor_at(Vec3::new(1.0, 0.0, 0.0)), 0.0); // 45°: outside
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot<T, A = NoFalloff> {
    /// The point light the cone restricts: colours, position, falloff.
    pub point: PointLight<T, A>,
    axis: Vec3<T>,
    cos_inner: T,
    cos_outer: T,
}

impl<T, A> Spot<T, A> {
    /// For [`spot!`](crate::spot!), which has checked the cone and normalised the axis at
    /// compile time. Not part of the API.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    pub const fn __checked_at_compile_time(
        point: PointLight<T, A>,
        axis: Vec3<T>,
        cos_inner: T,
        cos_outer: T,
    ) -> Self {
        Self {
            point,
            axis,
            cos_inner,
            cos_outer,
        }
    }
}

impl<T: Float, A: Attenuation<T>> Spot<T, A> {
    /// A spot at `point` shining along `axis` (any finite non-zero vector, normalised with
    /// [`Vec3::try_normalize`]), fully lit within `inner` radians of the axis and dark beyond
    /// `outer`, `0 ≤ inner ≤ outer ≤ π`.
    ///
    /// `π` here is `T`'s own value of it (`f32::consts::PI`, `f64::consts::PI`), the one rule
    /// for both types: each type's `PI` is accepted as `outer`. The two values differ (the
    /// `f32` one, `0x40490fdb`, lies `8.7·10⁻⁸` above π, the `f64` one `1.2·10⁻¹⁶` below it),
    /// so the `f32` value of π widened to `f64` is an angle above `f64`'s π and is rejected.
    ///
    /// For a `static` or `const`, checked at compile time: [`spot!`](crate::spot!).
    ///
    /// # Errors
    /// [`Error::ZeroVector`] / [`Error::NonFiniteVector`] for the axis; [`Error::InvalidCone`]
    /// for angles outside `0 ≤ inner ≤ outer ≤ π` or NaN.
    pub fn new(
        point: PointLight<T, A>,
        axis: impl IntoVec3<T>,
        inner: T,
        outer: T,
    ) -> Result<Self, Error> {
        let axis = axis.into_vec3().try_normalize()?;
        let pi = T::from_f64(core::f64::consts::PI);
        if !(T::ZERO <= inner && inner <= outer && outer <= pi) {
            return Err(Error::InvalidCone {
                inner: ErrorValue::of(inner),
                outer: ErrorValue::of(outer),
            });
        }
        Ok(Self {
            point,
            axis,
            cos_inner: inner.cos(),
            cos_outer: outer.cos(),
        })
    }

    /// The unit axis the spot shines along (away from the light).
    #[inline]
    #[must_use]
    pub const fn axis(&self) -> Vec3<T> {
        self.axis
    }

    /// `(l, d)` at surface point `p`: [`PointLight::incident_at`].
    #[inline]
    #[must_use]
    pub fn incident_at(&self, p: impl Into<Vec3<T>>) -> (Vec3<T>, T) {
        self.point.incident_at(p)
    }

    /// The cone factor for the unit direction `l` from a surface point towards the light
    /// (see [`Spot`]), in `[0, 1]` for every input. NaN gives 0, and so does the zero `l` (the
    /// surface point at the spot's own position, where [`PointLight::incident_at`] gives no
    /// direction), whatever the cone, also one wider than a hemisphere (`outer > π/2`, where
    /// the cosine 0 of the zero `l` would otherwise lie inside it).
    ///
    /// Error, against the smoothstep of the exact cosine between the given `l` and the unit
    /// axis, with the exact cosines of the angles: the cosine `−l·axis` is within `3u`
    /// (`u = ε/2`), the angles' cosines within 1 ulp (`libm`, at most `u`), so `t` is within
    /// `8u/w + 2u` with `w = cos θ_inner − cos θ_outer`, and the smoothstep (slope at most 1.5,
    /// four roundings) within `(3.5 + 6/w)·ε` absolute: a narrow soft edge amplifies the
    /// rounding of the cosine. A hard edge (`w = 0`) is exact except where the exact cosine
    /// lies within `4u` of `cos θ_inner`, where the step may fall on either side.
    #[inline]
    #[must_use]
    pub fn cone(&self, l: Vec3<T>) -> T {
        let some = (l.x != T::ZERO) | (l.y != T::ZERO) | (l.z != T::ZERO);
        let c = -l.dot(self.axis);
        let width = self.cos_inner - self.cos_outer;
        let t = if width > T::ZERO {
            ((c - self.cos_outer) / width).clamp01()
        } else if c >= self.cos_inner {
            T::ONE
        } else {
            T::ZERO
        };
        let f = t * t * (T::from_f64(3.0) - T::TWO * t);
        if some { f } else { T::ZERO }
    }

    /// The whole scale at surface point `p`: cone × falloff, `cone(l)·A(d)` with
    /// `(l, d) = incident_at(p)`; multiply a [`Shader::direct`] by it (and by the visibility),
    /// or pass it as the `w` of [`Shader::shade_scaled`].
    #[inline]
    #[must_use]
    pub fn factor_at(&self, p: impl Into<Vec3<T>>) -> T {
        let (l, d) = self.incident_at(p);
        let cone = self.cone(l);
        if A::NEEDS_DISTANCE {
            cone * self.point.attenuation_at(d)
        } else {
            cone
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BlinnPhong, Clamped, InverseSquare, Phong, TwoSided};

    type Scene = (
        Material<f64>,
        [DirectionalLight<f64>; 3],
        [PointLight<f64, InverseSquare>; 2],
    );

    fn scene() -> Scene {
        let m = Material::new([0.1, 0.2, 0.3], [0.7, 0.5, 0.2], [0.4; 3], 60.0).unwrap();
        let light = |a: f64, d: f64| Light::new([a; 3], [d, d, 0.5 * d], [d; 3]).unwrap();
        let dirs = [
            DirectionalLight::new(light(0.1, 1.0), [0.3, 0.2, 1.0]).unwrap(),
            DirectionalLight::new(light(0.0, 0.5), [-1.0, 0.0, 0.4]).unwrap(),
            DirectionalLight::new(light(0.2, 2.0), [0.0, -0.5, -1.0]).unwrap(),
        ];
        let points = [
            PointLight::new(light(0.05, 3.0), [1.0, 2.0, 3.0])
                .unwrap()
                .with_attenuation(InverseSquare),
            PointLight::new(light(0.0, 9.0), [-2.0, 0.5, 1.0])
                .unwrap()
                .with_attenuation(InverseSquare),
        ];
        (m, dirs, points)
    }

    fn normals() -> impl Iterator<Item = Vec3<f64>> {
        (0..24).map(|i| {
            let (t, p) = (f64::from(i) * 0.7, f64::from(i) * 0.29);
            Vec3::new(t.cos() * p.sin(), t.sin() * p.sin(), p.cos())
        })
    }

    fn bits(c: Rgb<f64>) -> [u64; 3] {
        c.to_array().map(f64::to_bits)
    }

    #[test]
    fn full_visibility_is_bit_equal_to_the_plain_sums() {
        fn each<D: Diffuse, S: Specular>() {
            let (m, dirs, points) = scene();
            let m = m.for_lobe::<S>();
            let v = Vec3::new(0.1, 0.2, 1.0).try_normalize().unwrap();
            let plain_points = points.map(|p| PointLight::new(p.light, p.position()).unwrap());
            for n in normals() {
                let p = n * 0.5;
                assert_eq!(
                    bits(Shader::<D, S>::shade_directional_visible(
                        &m, &dirs, v, n, &[1.0; 3]
                    )),
                    bits(Shader::<D, S>::shade_directional(&m, &dirs, v, n))
                );
                assert_eq!(
                    bits(Shader::<D, S>::shade_point_visible(
                        &m,
                        &plain_points,
                        v,
                        p,
                        n,
                        &[]
                    )),
                    bits(Shader::<D, S>::shade_point(&m, &plain_points, v, p, n))
                );
                assert_eq!(
                    bits(Shader::<D, S>::shade_point_visible(
                        &m,
                        &points,
                        v,
                        p,
                        n,
                        &[1.0, 1.0]
                    )),
                    bits(Shader::<D, S>::shade_point(&m, &points, v, p, n))
                );
            }
        }
        each::<Clamped, BlinnPhong>();
        each::<TwoSided, Phong>();
        each::<Clamped, crate::NoSpecular>();
    }

    /// The batch forms with attenuated lights stay bit-equal to the scalar sum.
    #[test]
    fn attenuated_batch_is_bit_equal() {
        type M = Shader<Clamped, BlinnPhong>;
        let (m, _, points) = scene();
        let ns: [Vec3<f64>; 24] = {
            let mut a = [Vec3::ZERO; 24];
            for (o, n) in a.iter_mut().zip(normals()) {
                *o = n;
            }
            a
        };
        let ps = ns.map(|n| n * 1.5 - Vec3::Y);
        let mut out = [Rgb::BLACK; 24];
        M::shade_point_slice(&m, &points, Vec3::Z, &ps, &ns, &mut out);
        for i in 0..24 {
            assert_eq!(
                bits(out[i]),
                bits(M::shade_point(&m, &points, Vec3::Z, ps[i], ns[i]))
            );
        }
    }

    /// A shadowed light keeps its ambient part; `direct` + `ambient` is the light's `shade`.
    #[test]
    fn shadow_drops_only_the_direct_part() {
        type M = Shader<Clamped, BlinnPhong>;
        let (m, dirs, _) = scene();
        let v = Vec3::Z;
        for n in normals() {
            let all = M::shade_directional(&m, &dirs, v, n);
            let shadowed = M::shade_directional_visible(&m, &dirs, v, n, &[0.0, 1.0, f64::NAN]);
            let inc0 = M::prepare(dirs[0].l(), v);
            let inc2 = M::prepare(dirs[2].l(), v);
            let drop =
                M::direct(&m, &dirs[0].light, &inc0, n) + M::direct(&m, &dirs[2].light, &inc2, n);
            let want = all - drop;
            for (g, w) in shadowed.to_array().into_iter().zip(want.to_array()) {
                assert!(
                    (g - w).abs() <= 8.0 * f64::EPSILON * (1.0 + w.abs()),
                    "{g} vs {w}"
                );
            }
            // shade = ambient + direct to one rounding.
            for d in &dirs {
                let inc = M::prepare(d.l(), v);
                let whole = M::shade(&m, &d.light, &inc, n);
                let parts = M::ambient(&m, d.light.ambient) + M::direct(&m, &d.light, &inc, n);
                for (a, b) in whole.to_array().into_iter().zip(parts.to_array()) {
                    assert!((a - b).abs() <= f64::EPSILON * a, "{a} vs {b}");
                }
                assert_eq!(
                    M::shade_scaled(&m, &d.light, &inc, n, 0.0),
                    M::ambient(&m, d.light.ambient)
                );
            }
        }
    }

    /// Inverse-square falloff against the physics: a lamp of intensity I at distance d over a
    /// white Lambert surface facing it gives I/d².
    #[test]
    fn falloff_scales_the_direct_part() {
        type M = Shader<Clamped, crate::NoSpecular>;
        let m = Material::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0).unwrap();
        for d in [0.5, 1.0, 3.0, 1e3] {
            let lamp = PointLight::new(Light::white(5.0).unwrap(), [0.0, 0.0, d])
                .unwrap()
                .with_attenuation(InverseSquare);
            let c = M::shade_point(&m, &[lamp], Vec3::Z, Vec3::ZERO, Vec3::Z);
            assert!(
                (c.r - 5.0 / (d * d)).abs() <= 4.0 * f64::EPSILON * c.r,
                "{d}: {c:?}"
            );
        }
    }

    #[test]
    fn spot_cone_edges() {
        let bulb = PointLight::new(Light::<f64>::white(1.0).unwrap(), [0.0, 0.0, 0.0]).unwrap();
        let (inner, outer) = (0.3f64, 0.6f64);
        let spot = Spot::new(bulb, [0.0, 0.0, -2.0], inner, outer).unwrap();
        // A point at angle θ from the axis, below the light: l points up towards the light.
        let at = |t: f64| spot.factor_at(Vec3::new(t.sin(), 0.0, -t.cos()));
        assert_eq!(at(0.0), 1.0);
        assert_eq!(at(inner - 1e-9), 1.0);
        assert_eq!(at(outer + 1e-9), 0.0);
        assert_eq!(at(2.0), 0.0);
        // Mid-way in cosine: smoothstep(0.5) = 0.5; reference cosine from libm.
        let mid = libm::acos(0.5 * (libm::cos(inner) + libm::cos(outer)));
        assert!((at(mid) - 0.5).abs() < 1e-12, "{}", at(mid));
        // Monotone from inner to outer.
        let mut last = 1.0;
        for i in 0..=100 {
            let f = at(inner + (outer - inner) * f64::from(i) / 100.0);
            assert!(f <= last && (0.0..=1.0).contains(&f));
            last = f;
        }
        // A hard edge with equal angles; invalid cones are refused.
        let hard = Spot::new(bulb, [0.0, 0.0, -1.0], 0.5, 0.5).unwrap();
        assert_eq!(hard.factor_at(Vec3::new(0.0, 0.0, -1.0)), 1.0);
        assert_eq!(hard.factor_at(Vec3::new(1.0, 0.0, -1.0)), 0.0);
        assert!(Spot::new(bulb, [0.0, 0.0, -1.0], 0.6, 0.5).is_err());
        assert!(Spot::new(bulb, [0.0, 0.0, -1.0], f64::NAN, 0.5).is_err());
        assert!(Spot::new(bulb, [0.0, 0.0, -1.0], 0.1, 4.0).is_err());
        assert_eq!(spot.cone(Vec3::ZERO), 0.0);
        assert_eq!(spot.cone(Vec3::new(f64::NAN, 0.0, 0.0)), 0.0);
    }
}
