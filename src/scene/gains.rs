//! The classic model's coefficients above one (gains, as ported renderers have them), and
//! materials varied per hit without validating anything per hit.

use crate::math::Float;
use crate::scene::channels::{channel_names, check_channels};
use crate::scene::light::intensity_check;
use crate::{Error, Exponent, Material, Reflectance, Rgb};

const AMBIENT: [&str; 3] = channel_names!("ambient gain");
const DIFFUSE: [&str; 3] = channel_names!("diffuse gain");
const SPECULAR: [&str; 3] = channel_names!("specular gain");
const GAIN: [&str; 3] = channel_names!("gain");

/// `rgb` as a coefficient of the classic model if every channel is finite and `≥ 0`, `−0`
/// stored as `+0`.
fn gain<T: Float>(rgb: Rgb<T>, fields: &[&'static str; 3]) -> Result<Reflectance<T>, Error> {
    // A gain channel follows an intensity's rule (finite, `≥ 0`) and gives its errors.
    check_channels(rgb, fields, intensity_check)?;
    Ok(Reflectance::__checked_at_compile_time(
        rgb.map(|c| c + T::ZERO),
    ))
}

impl<T: Float> Reflectance<T> {
    /// A coefficient of the classic (not normalised) model that may exceed 1: every channel
    /// finite and `≥ 0`, `−0` stored as `+0`. For [`Material::with_gains`] materials varied
    /// per hit ([`Material::with_diffuse`]); a material holding one is refused by
    /// [`Material::energy_conserving`] wherever its `Rd + Rs` exceeds 1.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] (a gain is checked as an
    /// intensity is) naming the channel, field `"gain (r)"` etc.
    ///
    /// ```
    /// use phong::Reflectance;
    /// assert_eq!(Reflectance::gain([10.0f32, 0.0, 1.5])?.rgb().r, 10.0);
    /// assert!(Reflectance::gain([-1.0f32, 0.0, 0.0]).is_err());
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn gain(rgb: impl Into<Rgb<T>>) -> Result<Self, Error> {
        gain(rgb.into(), &GAIN)
    }
}

impl<T: Float> Material<T> {
    /// The classic model's coefficients as a renderer ported from classic code has them:
    /// `ka`, `kd`, `ks` per channel, each finite and `≥ 0` **and allowed above 1** (a mirror
    /// whose specular coefficient is 10, an emissive-looking ambient gain), and the exponent
    /// `α`. The shading is the same formula, `Ia + Id + Is` with `Id = kd·Ld·max(0, n·l)` and
    /// `Is = ks·Ls·S^α`: no rescaling by hand, and the same bits as [`Material::new`] where
    /// every coefficient is in `[0, 1]`.
    ///
    /// Where energy conservation is promised, gains are refused: the normalised and physically
    /// based forms ([`Shader::radiance`](crate::Shader::radiance),
    /// [`normalized`](crate::normalized)) take a material through
    /// [`Material::energy_conserving`], which fails wherever `Rd + Rs > 1` (so for every gain
    /// above 1). A physically based renderer builds its materials with [`Material::new`] and
    /// `energy_conserving`; a port of classic code with `with_gains`.
    ///
    /// Totality: each term is still finite and `≥ 0`, saturating at `T::MAX` (the bound of
    /// [`Shader`](crate::Shader) becomes `ka·La + kd·Ld + ks·Ls` per channel and light).
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] / [`Error::NegativeIntensity`] naming the gain and channel
    /// (`"specular gain (g)"`), or [`Error::NegativeExponent`] / [`Error::NonFiniteExponent`].
    ///
    /// ```
    /// use phong::{Clamped, Light, Material, Phong, Shader, Vec3};
    /// // A mirror from a classic ray tracer: diffuse 0, specular coefficient 10, α = 1425.
    /// let mirror = Material::<f32>::with_gains([0.0; 3], [0.0; 3], [10.0; 3], 1425.0)?;
    /// let light = Light::white(1.5)?;
    /// let c = Shader::<Clamped, Phong>::shade(&mirror, &light, &Shader::<Clamped, Phong>::prepare(Vec3::Z, Vec3::Z), Vec3::Z);
    /// assert_eq!(c.r, 15.0); // ks·Ls·1
    /// assert!(mirror.energy_conserving().is_err()); // not for the physically based forms
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn with_gains(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
        exponent: T,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: gain(ambient.into(), &AMBIENT)?,
            diffuse: gain(diffuse.into(), &DIFFUSE)?,
            specular: gain(specular.into(), &SPECULAR)?,
            lobe: Exponent::new(exponent)?,
        })
    }
}

impl<T: Float, L> Material<T, L> {
    /// The same material with diffuse coefficient `rd`, already validated (a reflectance
    /// built once, [`Reflectance::saturating`] of a texture sample, or a [`Reflectance::gain`]):
    /// a copy, no check, so a per-hit colour (a checkerboard, a texture) costs nothing to put
    /// into a material. Exact.
    ///
    /// ```
    /// use phong::{Material, Reflectance};
    /// let base = Material::<f32>::new([0.0; 3], [0.5; 3], [0.3; 3], 50.0)?;
    /// let (dark, light) = (Reflectance::new([0.3, 0.2, 0.1])?, Reflectance::new([0.9; 3])?); // once
    /// let odd = true; // per hit
    /// let m = base.with_diffuse(if odd { dark } else { light });
    /// assert_eq!(m.diffuse, dark);
    /// # Ok::<(), phong::Error>(())
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn with_diffuse(self, rd: Reflectance<T>) -> Self {
        Self {
            diffuse: rd,
            ..self
        }
    }

    /// The same material with ambient coefficient `ra` (validated), as
    /// [`Material::with_diffuse`].
    #[inline(always)]
    #[must_use]
    pub fn with_ambient(self, ra: Reflectance<T>) -> Self {
        Self {
            ambient: ra,
            ..self
        }
    }

    /// The same material with specular coefficient `rs` (validated), as
    /// [`Material::with_diffuse`].
    #[inline(always)]
    #[must_use]
    pub fn with_specular(self, rs: Reflectance<T>) -> Self {
        Self {
            specular: rs,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BlinnPhong, Clamped, ErrorValue, Light, Phong, Shader, Vec3};

    /// Gains above one are accepted by the classic constructor and shade to the formula
    /// (a reference in `f64` from the formula, not the crate's code), and refused where
    /// energy conservation is promised; bad gains are refused with their field.
    #[test]
    fn gains_above_one_classic_only() {
        type M = Shader<Clamped, Phong>;
        let m =
            Material::<f32>::with_gains([0.5, 0.0, 2.0], [1.5, 0.2, 0.0], [10.0; 3], 50.0).unwrap();
        assert_eq!(m.specular.rgb().r, 10.0);
        let light = Light::new([0.1; 3], [1.5; 3], [1.7; 3]).unwrap();
        let (l, v, n) = (
            Vec3::new(0.6f32, 0.0, 0.8),
            Vec3::new(-0.6f32, 0.0, 0.8),
            Vec3::Z,
        );
        let c = M::shade(&m, &light, &M::prepare(l, v), n);
        // v·r = 1 (v is l's mirror image), n·l = 0.8 exactly in f64 of the f32 inputs.
        let lf = f64::from(0.8f32);
        let want = |ka: f64, kd: f64, ks: f64| {
            ka * f64::from(0.1f32) + kd * 1.5 * lf + ks * f64::from(1.7f32) * 1.0
        };
        for (got, w) in c.to_array().into_iter().zip([
            want(0.5, 1.5, 10.0),
            want(0.0, f64::from(0.2f32), 10.0),
            want(2.0, 0.0, 10.0),
        ]) {
            assert!(
                (f64::from(got) / w - 1.0).abs() < 4.0 * f64::from(f32::EPSILON),
                "{got} {w}"
            );
        }
        assert!(matches!(
            m.energy_conserving(),
            Err(Error::EnergyNotConserved { .. })
        ));
        // The reflectance constructor still refuses them.
        assert!(matches!(
            Material::<f32>::new([0.0; 3], [0.0; 3], [10.0; 3], 50.0),
            Err(Error::ReflectanceOutOfRange { .. })
        ));
        assert_eq!(
            Material::<f64>::with_gains([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], 1.0),
            Err(Error::NegativeIntensity {
                field: "diffuse gain (g)",
                value: ErrorValue::F64(-1.0)
            })
        );
        assert!(matches!(
            Material::<f32>::with_gains([0.0; 3], [0.0; 3], [f32::INFINITY, 0.0, 0.0], 1.0),
            Err(Error::NonFiniteIntensity {
                field: "specular gain (r)",
                ..
            })
        ));
        assert!(Reflectance::gain([f32::NAN, 0.0, 0.0]).is_err());
        // In [0, 1] the gains are the reflectances, bit for bit.
        let a = Material::<f32>::with_gains([0.1; 3], [-0.0, 0.5, 1.0], [0.3; 3], 8.0).unwrap();
        let b = Material::<f32>::new([0.1; 3], [0.0, 0.5, 1.0], [0.3; 3], 8.0).unwrap();
        assert_eq!(a, b);
        assert!(a.diffuse.rgb().r.is_sign_positive());
    }

    /// A hidden light is not shaded at all: with gains whose specular product `Rs·Ls`
    /// overflows, shading the light saturates to `T::MAX`, and so would shading it with
    /// weight 0 (`∞·0 = NaN`, saturated to `T::MAX`); the hidden light gives its ambient part
    /// alone.
    #[test]
    fn a_hidden_light_is_not_shaded() {
        use crate::hit::{At, Normal, ToViewer};
        use crate::{DirectionalLight, Hit};
        type M = Shader<Clamped, BlinnPhong>;
        let m = Material::<f32>::with_gains([0.5; 3], [0.0; 3], [4.0; 3], 10.0).unwrap();
        let light = Light::new([0.25; 3], [0.0; 3], [f32::MAX; 3]).unwrap();
        let sun = DirectionalLight::new(light, [0.0, 0.0, 1.0]).unwrap();
        let hit = Hit::new(At(Vec3::ZERO), Normal(Vec3::Z), ToViewer(Vec3::Z));
        let shaded = M::shade_lights(&m, &[sun], &hit);
        assert_eq!(shaded.r, f32::MAX);
        let hidden = M::shade_lights_visible(&m, &[sun], &hit, |_, _| false);
        assert_eq!(hidden, Rgb::splat(0.125));
    }
}
