//! Validated light values: intensities, a light's three colours, and where the light is.

use crate::math::Float;
use crate::{Error, Rgb, Vec3};

const AMBIENT: [&str; 3] = [
    "ambient intensity (r)",
    "ambient intensity (g)",
    "ambient intensity (b)",
];
const DIFFUSE: [&str; 3] = [
    "diffuse intensity (r)",
    "diffuse intensity (g)",
    "diffuse intensity (b)",
];
const SPECULAR: [&str; 3] = [
    "specular intensity (r)",
    "specular intensity (g)",
    "specular intensity (b)",
];
const INTENSITY: [&str; 3] = ["intensity (r)", "intensity (g)", "intensity (b)"];

/// A light intensity: an [`Rgb`] with every channel finite and `≥ 0` (it may exceed 1),
/// checked at construction.
///
/// ```
/// use phong::Intensity;
/// assert!(Intensity::new([2.0f32, 1.0, 0.0]).is_ok());
/// assert!(Intensity::new([f32::INFINITY, 1.0, 0.0]).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Intensity<T>(Rgb<T>);

impl<T: Float> Intensity<T> {
    /// No light.
    pub const ZERO: Self = Self(Rgb::BLACK);

    /// Checks that every channel is finite and `≥ 0`. `-0.0` is stored as `+0.0`.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] naming the first bad channel.
    #[inline]
    pub fn new(rgb: impl Into<Rgb<T>>) -> Result<Self, Error> {
        Self::named(rgb.into(), &INTENSITY)
    }

    fn named(rgb: Rgb<T>, fields: &[&'static str; 3]) -> Result<Self, Error> {
        for (value, field) in rgb.to_array().into_iter().zip(fields) {
            if !value.is_finite() {
                return Err(Error::NonFiniteIntensity {
                    field,
                    value: value.to_f64(),
                });
            }
            if value < T::ZERO {
                return Err(Error::NegativeIntensity {
                    field,
                    value: value.to_f64(),
                });
            }
        }
        Ok(Self(rgb.map(|c| c + T::ZERO)))
    }

    /// The channels.
    #[inline]
    #[must_use]
    pub fn rgb(self) -> Rgb<T> {
        self.0
    }
}

impl<T: Float> From<Intensity<T>> for Rgb<T> {
    #[inline]
    fn from(i: Intensity<T>) -> Self {
        i.0
    }
}

/// A light's three colours: ambient `La`, diffuse `Ld` and specular `Ls` intensities.
///
/// Where it is comes separately: [`Directional`] or [`Point`], or an explicit `l` given to
/// the evaluation functions.
///
/// ```
/// use phong::Light;
/// let sun = Light::<f32>::new([0.1; 3], [1.0, 0.95, 0.9], [1.0; 3]).unwrap();
/// let white = Light::<f32>::white(1.0).unwrap();
/// assert_eq!(white.ambient.rgb().r, 0.0);
/// # let _ = sun;
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Light<T> {
    /// `La`.
    pub ambient: Intensity<T>,
    /// `Ld`.
    pub diffuse: Intensity<T>,
    /// `Ls`.
    pub specular: Intensity<T>,
}

impl<T: Float> Light<T> {
    /// Checks and builds a light from `La`, `Ld` and `Ls`.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] naming the field and channel.
    pub fn new(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: Intensity::named(ambient.into(), &AMBIENT)?,
            diffuse: Intensity::named(diffuse.into(), &DIFFUSE)?,
            specular: Intensity::named(specular.into(), &SPECULAR)?,
        })
    }

    /// A white light of diffuse and specular intensity `i` and no ambient part.
    ///
    /// # Errors
    /// As [`Light::new`].
    pub fn white(i: T) -> Result<Self, Error> {
        Self::new(Rgb::BLACK, Rgb::splat(i), Rgb::splat(i))
    }
}

/// A directional light: its colours and the unit direction `l` towards it, the same at every
/// surface point.
///
/// With a fixed viewer, everything that depends only on `l` and `v` (the halfway vector `h`) is
/// computed once per light, not per pixel: see [`Shader::prepare`](crate::Shader::prepare).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Directional<T> {
    /// The light's colours.
    pub light: Light<T>,
    l: Vec3<T>,
}

impl<T: Float> Directional<T> {
    /// A directional light shining from `towards_light` (any finite non-zero vector; it is
    /// normalised with [`Vec3::try_normalize`]).
    ///
    /// # Errors
    /// [`Error::ZeroVector`] or [`Error::NonFiniteVector`] for a direction that has none.
    pub fn new(light: Light<T>, towards_light: impl Into<Vec3<T>>) -> Result<Self, Error> {
        Ok(Self {
            light,
            l: towards_light.into().try_normalize()?,
        })
    }

    /// The unit direction `l` from any surface point towards the light.
    #[inline]
    #[must_use]
    pub fn l(&self) -> Vec3<T> {
        self.l
    }
}

/// A point light: its colours and its position. The direction `l` is computed per surface
/// point, `l = normalize(position − p)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point<T> {
    /// The light's colours.
    pub light: Light<T>,
    position: Vec3<T>,
}

impl<T: Float> Point<T> {
    /// A point light at `position` (finite).
    ///
    /// # Errors
    /// [`Error::NonFiniteVector`] for a position with an infinite or NaN component.
    pub fn new(light: Light<T>, position: impl Into<Vec3<T>>) -> Result<Self, Error> {
        let position = position.into();
        if position.is_finite() {
            Ok(Self { light, position })
        } else {
            Err(Error::NonFiniteVector)
        }
    }

    /// The light's position.
    #[inline]
    #[must_use]
    pub fn position(&self) -> Vec3<T> {
        self.position
    }

    /// The unit direction from surface point `p` towards the light, robustly normalised.
    /// At the light's own position (or for a non-finite `p`) there is no direction: the result
    /// is the zero vector, which makes every cosine, and so every diffuse and specular term, 0.
    /// For any other finite `p` the result is unit length, also where `position − p` overflows
    /// (both near `±T::MAX`): the difference is then taken of the halved points.
    #[inline]
    #[must_use]
    pub fn l_at(&self, p: Vec3<T>) -> Vec3<T> {
        let d = self.position - p;
        let d = if d.is_finite() {
            d
        } else {
            // Halving is exact for the huge components that overflowed.
            self.position * T::HALF - p * T::HALF
        };
        d.normalize_or(Vec3::ZERO)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intensity_validation() {
        assert_eq!(
            Light::<f32>::new([0.0; 3], [1.0, -1.0, 0.0], [0.0; 3]),
            Err(Error::NegativeIntensity {
                field: "diffuse intensity (g)",
                value: -1.0
            })
        );
        let e = Light::<f64>::new([0.0; 3], [0.0; 3], [0.0, 0.0, f64::NAN]).unwrap_err();
        assert!(matches!(
            e,
            Error::NonFiniteIntensity {
                field: "specular intensity (b)",
                ..
            }
        ));
        assert!(Intensity::new([f32::MAX, 0.0, 1e-45]).is_ok());
        assert!(Intensity::new([-0.0f32, 0.0, 0.0])
            .unwrap()
            .rgb()
            .r
            .is_sign_positive());
    }

    #[test]
    fn directional_normalises_and_rejects_zero() {
        let d = Directional::new(Light::<f32>::default(), [0.0, 0.0, 5.0]).unwrap();
        assert_eq!(d.l(), Vec3::Z);
        assert_eq!(
            Directional::new(Light::<f32>::default(), [0.0; 3]),
            Err(Error::ZeroVector)
        );
    }

    #[test]
    fn point_light_direction() {
        let p = Point::new(Light::<f64>::default(), [0.0, 0.0, 10.0]).unwrap();
        assert_eq!(p.l_at(Vec3::ZERO), Vec3::Z);
        assert_eq!(p.l_at(Vec3::new(0.0, 0.0, 10.0)), Vec3::ZERO);
        assert!(Point::new(Light::<f64>::default(), [f64::NAN, 0.0, 0.0]).is_err());
    }
}
