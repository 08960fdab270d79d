//! Validated material values: reflectances, the specular exponent, and the material itself
//! (with its lobe's parameters).

use crate::math::Float;
use crate::{Error, ErrorValue, LobeParams, Rgb, Specular};

use crate::scene::channels::{channel_names, check_channels, validated_rgb};

const AMBIENT: [&str; 3] = channel_names!("ambient reflectance");
const DIFFUSE: [&str; 3] = channel_names!("diffuse reflectance");
const SPECULAR: [&str; 3] = channel_names!("specular reflectance");
const REFLECTANCE: [&str; 3] = channel_names!("reflectance");

/// A reflectance: an [`Rgb`] with every channel in `[0, 1]`, checked at construction.
///
/// ```
/// use phong::Reflectance;
/// let r = Reflectance::new([0.8f32, 0.2, 0.1]).unwrap();
/// assert_eq!(r.rgb().g, 0.2);
/// assert!(Reflectance::new([0.5f32, -0.1, 0.0]).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reflectance<T>(Rgb<T>);

impl<T: Float> Reflectance<T> {
    /// A reflectance that reflects nothing.
    pub const ZERO: Self = Self(Rgb::BLACK);
    /// A reflectance that reflects everything.
    pub const ONE: Self = Self(Rgb::WHITE);

    /// Checks that every channel lies in `[0, 1]`. `-0.0` is accepted and stored as `+0.0`, so
    /// no term built from a reflectance is ever `−0`.
    ///
    /// # Errors
    /// [`Error::ReflectanceOutOfRange`] naming the first bad channel, for a value below 0,
    /// above 1, or NaN.
    #[inline]
    pub fn new(rgb: impl Into<Rgb<T>>) -> Result<Self, Error> {
        Self::named(rgb.into(), &REFLECTANCE)
    }

    /// A reflectance for a texture sample or any computed colour that may stray outside
    /// `[0, 1]`: each channel clamped, `min(max(c, 0), 1)`, with NaN mapped to 0 (no light
    /// reflected rather than an error: a bad texel shades black). `−0` becomes `+0`.
    ///
    /// Exact (a clamp rounds nothing): channels already in `[0, 1]` are kept bit for bit, so
    /// `saturating(c) == new(c).unwrap()` wherever `new` accepts `c`.
    ///
    /// ```
    /// use phong::{Reflectance, Rgb};
    /// let r = Reflectance::saturating([1.2f32, -0.3, f32::NAN]);
    /// assert_eq!(r.rgb(), Rgb::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn saturating(rgb: impl Into<Rgb<T>>) -> Self {
        // `c > 0` is false for NaN, so NaN takes the 0 branch; `+ 0` turns −0 into +0.
        Self(rgb.into().map(|c| {
            let c = if c > T::ZERO { c } else { T::ZERO };
            (if c < T::ONE { c } else { T::ONE }) + T::ZERO
        }))
    }
}

validated_rgb!(Reflectance, reflectance_check, "reflectance");

/// `Ok` for a reflectance channel in `[0, 1]` (not NaN).
fn reflectance_check<T: Float>(value: T, field: &'static str) -> Result<(), Error> {
    if value >= T::ZERO && value <= T::ONE {
        Ok(())
    } else {
        Err(Error::ReflectanceOutOfRange {
            field,
            value: ErrorValue::of(value),
        })
    }
}

/// The specular exponent `α` (shininess): finite and `≥ 0`, checked at construction.
///
/// Typical values follow the usual guide, available as [`Finish`] presets: about 10 eggshell,
/// 100 shiny, 1000 glossy, 10000 mirror-like; 5–10 plastic, 100–200 metal. Blinn-Phong needs a
/// larger exponent than Phong for the same highlight (see [`Finish::blinn_phong_exponent`]).
///
/// `α = 0` gives a lobe of 1 wherever the cosine is positive and 0 where it clamps to 0; there is
/// no `pow(0, 0) = 1` artefact.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct Exponent<T>(T);

impl<T: Float> Exponent<T> {
    /// Checks that `alpha` is finite and `≥ 0`. `-0.0` is accepted and stored as `+0.0`.
    ///
    /// # Errors
    /// [`Error::NonFiniteExponent`] for ±∞ or NaN, [`Error::NegativeExponent`] below 0.
    ///
    /// ```
    /// use phong::{Error, ErrorValue, Exponent};
    /// assert_eq!(Exponent::new(100.0f32).unwrap().get(), 100.0);
    /// let e = Exponent::new(-1.0f32);
    /// assert_eq!(e, Err(Error::NegativeExponent { value: ErrorValue::F32(-1.0) }));
    /// ```
    #[inline]
    pub fn new(alpha: T) -> Result<Self, Error> {
        if !alpha.is_finite() {
            Err(Error::NonFiniteExponent {
                value: ErrorValue::of(alpha),
            })
        } else if alpha < T::ZERO {
            Err(Error::NegativeExponent {
                value: ErrorValue::of(alpha),
            })
        } else {
            Ok(Self(alpha + T::ZERO))
        }
    }

    /// An exponent for a per-pixel value that may be out of range (a texture sample): `α`
    /// limited to `[0, T::MAX]`, NaN and negative values giving 0 (a bad texel gets the
    /// broadest lobe rather than an error), `+∞` giving `T::MAX`, `−0` giving `+0`.
    ///
    /// Exact (a limit rounds nothing): values [`Exponent::new`] accepts are kept bit for bit.
    ///
    /// ```
    /// use phong::Exponent;
    /// assert_eq!(Exponent::saturating(64.0f32).get(), 64.0);
    /// assert_eq!(Exponent::saturating(f32::NAN).get(), 0.0);
    /// assert_eq!(Exponent::saturating(f32::INFINITY).get(), f32::MAX);
    /// ```
    #[inline]
    #[must_use]
    pub fn saturating(alpha: T) -> Self {
        let a = if alpha > T::ZERO { alpha } else { T::ZERO };
        Self((if a < T::MAX { a } else { T::MAX }) + T::ZERO)
    }

    /// The exponent's value.
    #[inline]
    #[must_use]
    pub fn get(self) -> T {
        self.0
    }

    /// For [`exponent!`](crate::exponent!), which has checked the value at compile time. Not
    /// part of the API.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    pub const fn __checked_at_compile_time(alpha: T) -> Self {
        Self(alpha)
    }
}

/// The usual exponent guide, as named presets for Phong's `α`.
///
/// | finish | Phong `α` | [`Finish::exponent`] |
/// |---|---|---|
/// | eggshell | about 10 | 10 |
/// | shiny | about 100 | 100 |
/// | glossy | about 1000 | 1000 |
/// | mirror-like | about 10000 | 10000 |
/// | plastic | 5–10 | 7.5 (midpoint) |
/// | metal | 100–200 | 150 (midpoint) |
///
/// ```
/// use phong::Finish;
/// assert_eq!(Finish::Metal.range(), (100.0, 200.0));
/// assert_eq!(Finish::Glossy.exponent::<f32>().get(), 1000.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Finish {
    /// About 10.
    Eggshell,
    /// About 100.
    Shiny,
    /// About 1000.
    Glossy,
    /// About 10000.
    MirrorLike,
    /// 5 to 10.
    Plastic,
    /// 100 to 200.
    Metal,
}

impl Finish {
    /// Every preset, in the order of the table above.
    pub const ALL: [Finish; 6] = [
        Finish::Eggshell,
        Finish::Shiny,
        Finish::Glossy,
        Finish::MirrorLike,
        Finish::Plastic,
        Finish::Metal,
    ];

    /// The guide's range of Phong exponents, `(low, high)`; equal ends for a single value.
    #[must_use]
    pub const fn range(self) -> (f64, f64) {
        match self {
            Finish::Eggshell => (10.0, 10.0),
            Finish::Shiny => (100.0, 100.0),
            Finish::Glossy => (1000.0, 1000.0),
            Finish::MirrorLike => (10000.0, 10000.0),
            Finish::Plastic => (5.0, 10.0),
            Finish::Metal => (100.0, 200.0),
        }
    }

    /// The preset's Phong exponent: the midpoint of [`Finish::range`].
    #[must_use]
    pub fn exponent<T: Float>(self) -> Exponent<T> {
        let (lo, hi) = self.range();
        Exponent(T::from_f64(0.5 * (lo + hi)))
    }

    /// The Blinn-Phong exponent that gives about the same highlight near normal incidence:
    /// [`phong_to_blinn_phong`](crate::phong_to_blinn_phong) of [`Finish::exponent`], i.e.
    /// four times it (the half-angle between `n` and `h` is half the angle between `v` and `r`
    /// at normal incidence, so `cos^(4α)(θ/2) ≈ cos^α(θ)` for small angles). See that function
    /// for how the match degrades at oblique incidence.
    #[must_use]
    pub fn blinn_phong_exponent<T: Float>(self) -> Exponent<T> {
        crate::phong_to_blinn_phong(self.exponent::<T>())
    }
}

/// A material: ambient, diffuse and specular reflectances (`Ra`, `Rd`, `Rs`, each channel in
/// `[0, 1]`) and the parameters of the specular lobe, `lobe: L`.
///
/// `L` is the lobe's [`Specular::Params`](crate::Specular::Params): a
/// [`Shader<D, S>`](crate::Shader) takes a `Material<T, S::Params<T>>`. The default,
/// `Material<T>`, carries the exponent `α` of [`Phong`](crate::Phong),
/// [`BlinnPhong`](crate::BlinnPhong) and [`NoSpecular`](crate::NoSpecular), and is built by
/// [`Material::new`]; a material for a lobe with parameters of its own is built by
/// [`Material::with_lobe`].
///
/// ```
/// use phong::{Finish, Material};
/// let m = Material::<f32>::new([0.1, 0.1, 0.1], [0.7, 0.2, 0.2], [0.3; 3], 100.0).unwrap();
/// assert_eq!(m.lobe.get(), 100.0);
/// let plastic = Material::<f32>::with_finish([0.1; 3], [0.6, 0.1, 0.1], [0.4; 3], Finish::Plastic);
/// assert!(plastic.is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Material<T, L = Exponent<T>> {
    /// `Ra`.
    pub ambient: Reflectance<T>,
    /// `Rd`.
    pub diffuse: Reflectance<T>,
    /// `Rs`.
    pub specular: Reflectance<T>,
    /// The specular lobe's parameters (validated when they were built): for `Material<T>`,
    /// the exponent `α`.
    pub lobe: L,
}

impl<T: Float> Material<T> {
    /// Checks and builds a material from `Ra`, `Rd`, `Rs` and `α`.
    ///
    /// # Errors
    /// [`Error::ReflectanceOutOfRange`] naming the reflectance and channel, or
    /// [`Error::NegativeExponent`] / [`Error::NonFiniteExponent`].
    pub fn new(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
        exponent: T,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: Reflectance::named(ambient.into(), &AMBIENT)?,
            diffuse: Reflectance::named(diffuse.into(), &DIFFUSE)?,
            specular: Reflectance::named(specular.into(), &SPECULAR)?,
            lobe: Exponent::new(exponent)?,
        })
    }

    /// [`Material::new`] with the exponent of a [`Finish`] preset: its **Phong** exponent.
    ///
    /// For a Blinn-Phong shader (the default lobe of [`Shader`](crate::Shader)) that gives a
    /// highlight about 4× too wide; let the lobe choose instead, with
    /// [`Shader::finish`](crate::Shader::finish) in a named-field construction:
    /// `Material { lobe: Model::finish(Finish::Plastic), .. }`.
    ///
    /// # Errors
    /// As [`Material::new`], for the reflectances.
    pub fn with_finish(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
        finish: Finish,
    ) -> Result<Self, Error> {
        Self::new(ambient, diffuse, specular, finish.exponent::<T>().get())
    }

    /// This material for the lobe `S`: the same reflectances, and the exponent as `S`'s
    /// parameters ([`LobeParams::from_exponent`]: the exponent itself for the exponent lobes,
    /// bit for bit; a lobe with more parameters takes the others at their defaults). What code
    /// generic over the lobe (the [`registry`](crate::registry)'s visitors) shades with.
    ///
    /// ```
    /// use phong::{BlinnPhong, Material};
    /// let m = Material::<f32>::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
    /// assert_eq!(m.for_lobe::<BlinnPhong>(), m);
    /// ```
    #[inline]
    #[must_use]
    pub fn for_lobe<S: Specular>(self) -> Material<T, S::Params<T>> {
        self.map_lobe(S::Params::<T>::from_exponent)
    }
}

impl<T: Float, L> Material<T, L> {
    /// Checks and builds a material from `Ra`, `Rd`, `Rs` and the lobe's parameters `lobe`
    /// (which its own type validated when built, as [`Exponent::new`] does).
    ///
    /// # Errors
    /// [`Error::ReflectanceOutOfRange`] naming the reflectance and channel.
    ///
    /// ```
    /// use phong::{Exponent, Material};
    /// let alpha = Exponent::new(64.0f32)?;
    /// let m = Material::with_lobe([0.0; 3], [0.5; 3], [0.5; 3], alpha)?;
    /// assert_eq!(m, Material::new([0.0; 3], [0.5; 3], [0.5; 3], 64.0)?);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn with_lobe(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
        lobe: L,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: Reflectance::named(ambient.into(), &AMBIENT)?,
            diffuse: Reflectance::named(diffuse.into(), &DIFFUSE)?,
            specular: Reflectance::named(specular.into(), &SPECULAR)?,
            lobe,
        })
    }

    /// The same reflectances with the lobe's parameters mapped by `f` (for another lobe's
    /// parameters, or changed ones).
    #[inline]
    #[must_use]
    pub fn map_lobe<M>(self, f: impl FnOnce(L) -> M) -> Material<T, M> {
        Material {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            lobe: f(self.lobe),
        }
    }

    /// This material if `Rd + Rs ≤ 1` in every channel (the rule under which the normalised
    /// BRDFs of [`Shader::radiance`](crate::Shader::radiance) conserve energy; see
    /// [`normalized`](crate::normalized)). The sum is rounded once (half an ulp), so a sum
    /// within half an ulp above 1 may pass: a bound on energy, not on rounding.
    ///
    /// # Errors
    /// [`Error::EnergyNotConserved`] naming the first channel whose `Rd + Rs` exceeds 1.
    ///
    /// ```
    /// use phong::{Error, Material};
    /// let m = Material::<f32>::new([0.0; 3], [0.35; 3], [0.9; 3], 10.0)?;
    /// assert!(matches!(m.energy_conserving(), Err(Error::EnergyNotConserved { .. })));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn energy_conserving(self) -> Result<Self, Error> {
        let sum = self.diffuse.rgb() + self.specular.rgb();
        let fields = channel_names!("diffuse + specular reflectance");
        check_channels(sum, &fields, |value, field| {
            if value > T::ONE {
                Err(Error::EnergyNotConserved {
                    field,
                    value: ErrorValue::of(value),
                })
            } else {
                Ok(())
            }
        })?;
        Ok(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflectance_bounds() {
        assert!(Reflectance::new([0.0f32, 1.0, 0.5]).is_ok());
        for bad in [-1e-30f32, 1.000_000_1, f32::NAN, f32::INFINITY] {
            let e = Reflectance::new([0.5f32, bad, 0.5]).unwrap_err();
            match e {
                Error::ReflectanceOutOfRange { field, value } => {
                    assert_eq!(field, "reflectance (g)");
                    assert!(
                        value.to_f64().is_nan() && bad.is_nan() || value == ErrorValue::F32(bad)
                    );
                }
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn saturating_clamps_and_maps_nan_to_zero() {
        let bits = |r: Reflectance<f32>| r.rgb().to_array().map(f32::to_bits);
        for c in [0.0f32, 1e-45, 0.3, 1.0 - f32::EPSILON / 2.0, 1.0] {
            let r = Reflectance::saturating([c, c, c]);
            assert_eq!(bits(r), bits(Reflectance::new([c; 3]).unwrap()), "{c}");
        }
        for (c, want) in [
            (-0.0f32, 0.0f32),
            (-1e-30, 0.0),
            (f32::NEG_INFINITY, 0.0),
            (f32::NAN, 0.0),
            (-f32::NAN, 0.0),
            (1.000_000_1, 1.0),
            (f32::INFINITY, 1.0),
        ] {
            let r = Reflectance::saturating([c, 0.5, c]);
            assert_eq!(r.rgb().r.to_bits(), want.to_bits(), "{c}");
            assert_eq!(r.rgb().g, 0.5);
            // Whatever goes in, the result is a valid reflectance.
            assert!(Reflectance::new(r.rgb()).is_ok());
        }
    }

    #[test]
    fn exponent_validation() {
        assert_eq!(Exponent::new(0.0f64).unwrap().get(), 0.0);
        assert!(Exponent::new(-0.0f64).unwrap().get().is_sign_positive());
        assert_eq!(Exponent::new(1e6f32).unwrap().get(), 1e6);
        assert_eq!(Exponent::new(f32::MAX).unwrap().get(), f32::MAX);
        assert!(matches!(
            Exponent::new(f32::NAN),
            Err(Error::NonFiniteExponent { .. })
        ));
        assert!(matches!(
            Exponent::new(f64::INFINITY),
            Err(Error::NonFiniteExponent { .. })
        ));
        assert!(matches!(
            Exponent::new(f64::NEG_INFINITY),
            Err(Error::NonFiniteExponent { .. })
        ));
        assert_eq!(
            Exponent::new(-2.5f64),
            Err(Error::NegativeExponent {
                value: ErrorValue::F64(-2.5)
            })
        );
    }

    #[test]
    fn material_names_the_field() {
        let e = Material::<f64>::new([0.0; 3], [0.0; 3], [0.0, 0.0, 2.0], 1.0).unwrap_err();
        assert_eq!(
            e,
            Error::ReflectanceOutOfRange {
                field: "specular reflectance (b)",
                value: ErrorValue::F64(2.0)
            }
        );
        let e = Material::<f64>::new([0.0, -0.5, 0.0], [0.0; 3], [0.0; 3], 1.0).unwrap_err();
        assert_eq!(
            e,
            Error::ReflectanceOutOfRange {
                field: "ambient reflectance (g)",
                value: ErrorValue::F64(-0.5)
            }
        );
    }

    #[test]
    fn finish_guide() {
        assert_eq!(Finish::Eggshell.exponent::<f64>().get(), 10.0);
        assert_eq!(Finish::Shiny.exponent::<f64>().get(), 100.0);
        assert_eq!(Finish::Glossy.exponent::<f64>().get(), 1000.0);
        assert_eq!(Finish::MirrorLike.exponent::<f64>().get(), 10000.0);
        let p = Finish::Plastic.exponent::<f64>().get();
        assert!((5.0..=10.0).contains(&p));
        let m = Finish::Metal.exponent::<f64>().get();
        assert!((100.0..=200.0).contains(&m));
        for f in Finish::ALL {
            let (lo, hi) = f.range();
            assert!(lo <= hi && lo >= 1.0);
            assert_eq!(
                f.blinn_phong_exponent::<f64>().get(),
                4.0 * f.exponent::<f64>().get()
            );
        }
    }
}
