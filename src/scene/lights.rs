//! One body per light kind: each light turns a surface point into one [`Incident`] value
//! (direction, distance, colours and the weight of falloff and cone), which the one shading
//! function ([`Shader::shade_incident`](crate::Shader::shade_incident)) consumes without
//! knowing the kind; [`SceneLight`] holds any mix of kinds in one slice.

use crate::math::Float;
use crate::scene::attenuation::{Attenuation, Gl, InverseSquare, NoFalloff};
use crate::{DirectionalLight, Intensity, Light, PointLight, Spot, Vec3};

/// What one light gives a surface point `p`: three.js's `IncidentLight`, the only thing the
/// shading reads of a light.
///
/// - `l`: the unit direction from `p` towards the light (the zero vector where there is none:
///   an ambient light, `p` at a point light's own position, a non-finite `p`);
/// - `distance`: how far along `l` the light is, for a shadow ray (`+∞` for a directional
///   light, `0` for an ambient one);
/// - `light`: the light's colours `La`, `Ld`, `Ls`, unscaled;
/// - `weight`: the factor of the direct (diffuse and specular) part, falloff × cone, in
///   `[0, T::MAX]` (0 for an ambient light, or outside a spot's cone). The colours after
///   falloff and cone are `Ld·weight` and `Ls·weight`; the ambient part `La` is not weighted.
///
/// Kept as colours plus a weight, not as pre-multiplied colours, so that the shading rounds as
/// [`Shader::shade_scaled`](crate::Shader::shade_scaled) does (`(Rd·Ld·cos)·w`): bit-equal to
/// the per-kind sums.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Incident<T> {
    /// Unit direction towards the light, or the zero vector.
    pub l: Vec3<T>,
    /// The distance to the light along `l` (`+∞` for a directional light).
    pub distance: T,
    /// The light's colours.
    pub light: Light<T>,
    /// Falloff × cone, the scale of the direct part.
    pub weight: T,
}

/// A light kind: how a light turns a surface point into its [`Incident`] value (three.js's
/// `getPointLightInfo` and its siblings). Implemented by [`DirectionalLight`],
/// [`PointLight`] (every falloff), [`Spot`] (every falloff), [`Intensity`] (an ambient light)
/// and [`SceneLight`] (any of them); the shading takes `&[L]` of any one of these types.
///
/// A new light kind is this trait's one function for its type (and, to mix it with the others
/// in one slice, a variant of [`SceneLight`] and its line in the registry's
/// [`SCENE_LIGHTS`](crate::registry::SCENE_LIGHTS)).
pub trait LightSource<T: Float> {
    /// The light's [`Incident`] value at surface point `p`. Total: for every `p` the weight is
    /// in `[0, T::MAX]` and `l` unit length or zero.
    fn incident(&self, p: Vec3<T>) -> Incident<T>;
}

impl<T: Float> LightSource<T> for DirectionalLight<T> {
    /// `l` = [`DirectionalLight::l`], `distance = +∞`, weight 1.
    #[inline(always)]
    fn incident(&self, _: Vec3<T>) -> Incident<T> {
        Incident {
            l: self.l(),
            distance: T::INFINITY,
            light: self.light,
            weight: T::ONE,
        }
    }
}

impl<T: Float, A: Attenuation<T>> LightSource<T> for PointLight<T, A> {
    /// `(l, distance)` = [`PointLight::incident_at`] (its bound: `l` within `3u` per
    /// component, `d` within 2 ulps), weight `A(d)` ([`PointLight::attenuation_at`]; exactly 1
    /// for [`NoFalloff`]).
    #[inline(always)]
    fn incident(&self, p: Vec3<T>) -> Incident<T> {
        let (l, distance) = self.incident_at(p);
        let weight = if A::NEEDS_DISTANCE {
            self.attenuation_at(distance)
        } else {
            T::ONE
        };
        Incident {
            l,
            distance,
            light: self.light,
            weight,
        }
    }
}

impl<T: Float, A: Attenuation<T>> LightSource<T> for Spot<T, A> {
    /// `(l, distance)` = [`Spot::incident_at`], weight `cone(l)·A(d)`, the same product as
    /// [`Spot::factor_at`] (its bounds: [`Spot::cone`] and the falloff's).
    #[inline(always)]
    fn incident(&self, p: Vec3<T>) -> Incident<T> {
        let (l, distance) = self.incident_at(p);
        let cone = self.cone(l);
        let weight = if A::NEEDS_DISTANCE {
            cone * self.point.attenuation_at(distance)
        } else {
            cone
        };
        Incident {
            l,
            distance,
            light: self.point.light,
            weight,
        }
    }
}

impl<T: Float> LightSource<T> for Intensity<T> {
    /// An ambient light of intensity `La`: the zero `l`, distance 0, weight 0, so it adds
    /// `Ra·La` and nothing else, and no shadow test is asked about it.
    #[inline(always)]
    fn incident(&self, _: Vec3<T>) -> Incident<T> {
        Incident {
            l: Vec3::ZERO,
            distance: T::ZERO,
            light: Light {
                ambient: *self,
                diffuse: Intensity::ZERO,
                specular: Intensity::ZERO,
            },
            weight: T::ZERO,
        }
    }
}

/// Any light of a scene, so that one slice holds every kind and one call shades them all
/// ([`Shader::shade_lights`](crate::Shader::shade_lights)): no allocation, no trait object.
/// Build each with `From` (`sun.into()`, `lamp.into()`).
///
/// A match per light picks the kind's [`LightSource::incident`]; the shading that follows is
/// the same for every kind. A slice of one kind only (`&[PointLight<T, InverseSquare>]`) goes
/// to the same calls without the match.
///
/// ```
/// use phong::{DirectionalLight, InverseSquare, Intensity, Light, PointLight, SceneLight, Spot};
/// let sun = DirectionalLight::new(Light::white(1.0f32)?, [0.0, 1.0, 1.0])?;
/// let lamp = PointLight::new(Light::white(4.0)?, [0.0, 2.0, 1.0])?.with_attenuation(InverseSquare);
/// let spot = Spot::new(PointLight::new(Light::white(2.0)?, [0.0, 3.0, 0.0])?, [0.0, -1.0, 0.0], 0.3, 0.5)?;
/// let lights: [SceneLight<f32>; 4] =
///     [Intensity::new([0.05; 3])?.into(), sun.into(), lamp.into(), spot.into()];
/// assert_eq!(lights[2].name(), "PointInverseSquare");
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SceneLight<T> {
    /// An ambient light `La` (three.js's `AmbientLight`): `Ra·La`, once.
    Ambient(Intensity<T>),
    /// A directional light.
    Directional(DirectionalLight<T>),
    /// A point light without falloff.
    Point(PointLight<T, NoFalloff>),
    /// A point light with `1/d²` falloff.
    PointInverseSquare(PointLight<T, InverseSquare>),
    /// A point light with OpenGL's constant/linear/quadratic falloff.
    PointGl(PointLight<T, Gl<T>>),
    /// A spot light without falloff.
    Spot(Spot<T, NoFalloff>),
    /// A spot light with `1/d²` falloff.
    SpotInverseSquare(Spot<T, InverseSquare>),
    /// A spot light with OpenGL's falloff.
    SpotGl(Spot<T, Gl<T>>),
}

impl<T: Float> SceneLight<T> {
    /// The variant's name, as listed in [`SCENE_LIGHTS`](crate::registry::SCENE_LIGHTS).
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Ambient(_) => "Ambient",
            Self::Directional(_) => "Directional",
            Self::Point(_) => "Point",
            Self::PointInverseSquare(_) => "PointInverseSquare",
            Self::PointGl(_) => "PointGl",
            Self::Spot(_) => "Spot",
            Self::SpotInverseSquare(_) => "SpotInverseSquare",
            Self::SpotGl(_) => "SpotGl",
        }
    }
}

impl<T: Float> LightSource<T> for SceneLight<T> {
    /// The variant's own [`LightSource::incident`], bit for bit.
    #[inline(always)]
    fn incident(&self, p: Vec3<T>) -> Incident<T> {
        match self {
            Self::Ambient(x) => x.incident(p),
            Self::Directional(x) => x.incident(p),
            Self::Point(x) => x.incident(p),
            Self::PointInverseSquare(x) => x.incident(p),
            Self::PointGl(x) => x.incident(p),
            Self::Spot(x) => x.incident(p),
            Self::SpotInverseSquare(x) => x.incident(p),
            Self::SpotGl(x) => x.incident(p),
        }
    }
}

/// `From<$ty> for SceneLight<T>` as the variant `$v`.
macro_rules! scene_light_from {
    ($($v:ident($ty:ty)),* $(,)?) => {
        $(
            impl<T: Float> From<$ty> for SceneLight<T> {
                #[inline]
                fn from(x: $ty) -> Self {
                    Self::$v(x)
                }
            }
        )*
    };
}

scene_light_from!(
    Ambient(Intensity<T>),
    Directional(DirectionalLight<T>),
    Point(PointLight<T, NoFalloff>),
    PointInverseSquare(PointLight<T, InverseSquare>),
    PointGl(PointLight<T, Gl<T>>),
    Spot(Spot<T, NoFalloff>),
    SpotInverseSquare(Spot<T, InverseSquare>),
    SpotGl(Spot<T, Gl<T>>),
);
