//! The shading behind the JavaScript classes, in plain Rust: the run-time choice of model and
//! precision tier, the light set, and the per-pixel and whole-buffer calls.
//!
//! Nothing here touches JavaScript, so the native case generator (`src/bin/cases.rs`) runs the
//! very same code that the `.wasm` module runs, and the JavaScript tests compare bit patterns.
//!
//! The precision tiers are listed once, in the [`tiers!`] invocation below: it defines
//! [`Tier`], its names, its TypeScript type and the one `match` that turns a run-time tier into
//! the crate's type parameter. Adding a tier of the crate is one line there.
//!
//! A point light's falloff ([`Falloff`]) is chosen at run time too; each light is shaded by the
//! crate's point-light entry points as a [`Gl`] falloff, whose `(1, 0, 0)` and `(0, 0, 1)`
//! give the bits of no falloff and of `1/d²`, and the lights' colours are added in the order
//! they were added, as the crate adds them.

use core::fmt;
use phong::batch::{Channels, Components};
use phong::precision::{Exact, Faithful, Fast};
#[cfg(feature = "full")]
use phong::precision::{Integer, NearMirror, SchlickPow, SphericalGaussian};
use phong::{
    Attenuation, BlinnPhong, Clamped, DirectionalLight, Gl, InverseSquare, Light, Material, Phong,
    Pow, Rgb, Shader, Specular, Vec3,
};

/// Why a call was refused: the crate's own [`phong::Error`] (its `Display` message is the
/// message of the JavaScript `Error`), or input the crate never sees (a wrong array length, an
/// unknown model or tier name).
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// A material, light or direction the crate rejected.
    Phong(phong::Error),
    /// An argument of the wrong shape or an unknown name, with the message to show.
    Input(String),
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Phong(e) => fmt::Display::fmt(e, f),
            Failure::Input(s) => f.write_str(s),
        }
    }
}

impl From<phong::Error> for Failure {
    fn from(e: phong::Error) -> Self {
        Failure::Phong(e)
    }
}

/// Reads an `(x, y, z)` or `(r, g, b)` triple from a slice of exactly three numbers.
///
/// # Errors
/// [`Failure::Input`] naming `what` for any other length.
pub fn triple(what: &str, xs: &[f32]) -> Result<[f32; 3], Failure> {
    match xs {
        &[a, b, c] => Ok([a, b, c]),
        _ => Err(Failure::Input(format!(
            "{what} needs 3 numbers, got {}",
            xs.len()
        ))),
    }
}

/// The specular lobe: the classic Phong model's `max(0, v·r)^α` or Blinn-Phong's
/// `max(0, n·h)^α`. Diffuse is always the clamped Lambert term `max(0, n·l)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// The classic Phong model, [`phong::Phong`].
    Phong,
    /// Blinn-Phong, [`phong::BlinnPhong`].
    BlinnPhong,
}

impl Model {
    /// Every model, in the order the TypeScript type lists them.
    pub const ALL: &'static [Model] = &[Model::Phong, Model::BlinnPhong];

    /// The name JavaScript passes: `"phong"` or `"blinn-phong"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Model::Phong => "phong",
            Model::BlinnPhong => "blinn-phong",
        }
    }

    /// The model of a name.
    ///
    /// # Errors
    /// [`Failure::Input`] listing the names for an unknown one.
    pub fn parse(s: &str) -> Result<Self, Failure> {
        Self::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| unknown("model", s, Self::ALL.iter().map(|m| m.name())))
    }

    /// Calls `v` with this model's lobe at tier `P`.
    fn visit<P: Pow + 'static, V: Visit>(self, v: V) -> V::Out {
        match self {
            Model::Phong => v.visit::<Phong<P>>(),
            Model::BlinnPhong => v.visit::<BlinnPhong<P>>(),
        }
    }
}

/// The TypeScript type of [`Model`] names.
pub const MODEL_TS: &str = "export type Model = \"phong\" | \"blinn-phong\";";

fn unknown<'a>(what: &str, got: &str, names: impl Iterator<Item = &'a str>) -> Failure {
    let names: Vec<&str> = names.collect();
    Failure::Input(format!(
        "unknown {what} \"{got}\"; one of: {}",
        names.join(", ")
    ))
}

/// Code generic over the specular lobe, run for a run-time [`Model`] and [`Tier`].
trait Visit {
    type Out;
    fn visit<S: Specular + 'static>(self) -> Self::Out;
}

/// Whether a frame under directional lights is shaded by the crate's struct-of-arrays loop
/// (the fast tier, where it measured faster in wasm) rather than its array-of-structs one.
/// Known at compile time, so each lobe's code holds one of the two.
fn split<S: 'static>() -> bool {
    use core::any::TypeId;
    let s = TypeId::of::<S>();
    s == TypeId::of::<Phong<Fast>>() || s == TypeId::of::<BlinnPhong<Fast>>()
}

/// Defines [`Tier`] from two lists of `Variant = "js-name" => CrateType` lines: the tiers of
/// the default package, and those only the `full` feature adds (see `build.sh`).
macro_rules! tiers {
    (
        default: { $($(#[$doc:meta])* $variant:ident = $name:literal => $ty:ty,)* }
        full: { $($(#[$fdoc:meta])* $fvariant:ident = $fname:literal => $fty:ty,)* }
    ) => {
        /// The precision tier of the specular power `c^α` (the crate's [`phong::precision`]).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Tier {
            $($(#[$doc])* $variant,)*
            $($(#[$fdoc])* #[cfg(feature = "full")] $fvariant,)*
        }

        impl Tier {
            /// Every tier the build offers, in the order the TypeScript type lists them.
            pub const ALL: &'static [Tier] = &[$(Tier::$variant,)* $(#[cfg(feature = "full")] Tier::$fvariant,)*];

            /// Every tier of the `full` build, offered by this build or not: the names.
            pub const FULL_NAMES: &'static [&'static str] = &[$($name,)* $($fname,)*];

            /// The name JavaScript passes.
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self {
                    $(Tier::$variant => $name,)*
                    $(#[cfg(feature = "full")] Tier::$fvariant => $fname,)*
                }
            }

            /// The crate's own name of the tier ([`Pow::NAME`]).
            #[must_use]
            pub const fn method(self) -> &'static str {
                match self {
                    $(Tier::$variant => <$ty as Pow>::NAME,)*
                    $(#[cfg(feature = "full")] Tier::$fvariant => <$fty as Pow>::NAME,)*
                }
            }

            /// The crate's type of the tier (`core::any::type_name`), e.g.
            /// `phong::precision::Integer<8>`.
            #[must_use]
            pub fn type_name(self) -> &'static str {
                match self {
                    $(Tier::$variant => core::any::type_name::<$ty>(),)*
                    $(#[cfg(feature = "full")] Tier::$fvariant => core::any::type_name::<$fty>(),)*
                }
            }

            /// Whether the tier reads the material's exponent `α` (the crate's
            /// [`phong::precision::Facts::uses_exponent`]): `false` for the `integer-N` tiers,
            /// which raise to the power `N` whatever `α` is.
            #[must_use]
            pub const fn uses_exponent(self) -> bool {
                match self {
                    $(Tier::$variant => <$ty as Pow>::FACTS.uses_exponent,)*
                    $(#[cfg(feature = "full")] Tier::$fvariant => <$fty as Pow>::FACTS.uses_exponent,)*
                }
            }

            /// The one `match` from a run-time tier to the crate's type.
            fn visit<V: Visit>(self, model: Model, v: V) -> V::Out {
                match self {
                    $(Tier::$variant => model.visit::<$ty, V>(v),)*
                    $(#[cfg(feature = "full")] Tier::$fvariant => model.visit::<$fty, V>(v),)*
                }
            }
        }

        /// The TypeScript type of [`Tier`] names (a leading `|` is valid TypeScript).
        #[cfg(not(feature = "full"))]
        pub const TIER_TS: &str = concat!("export type Tier =", $(" | \"", $name, "\"",)* ";");
        /// The TypeScript type of [`Tier`] names (a leading `|` is valid TypeScript).
        #[cfg(feature = "full")]
        pub const TIER_TS: &str =
            concat!("export type Tier =", $(" | \"", $name, "\"",)* $(" | \"", $fname, "\"",)* ";");
    };
}

tiers! {
    default: {
        /// The crate's default: `c^α` in `f64`, rounded once (within 0.55 ulp): [`phong::Faithful`].
        Faithful = "faithful" => Faithful,
        /// `libm` `pow`: [`phong::Exact`].
        Exact = "exact" => Exact,
        /// The crate's `exp2`/`log2` polynomials: [`phong::Fast`].
        Fast = "fast" => Fast,
    }
    full: {
        /// `1 − cos` without cancellation, then `libm`: [`phong::NearMirror`]`<Exact>`.
        NearMirror = "near-mirror" => NearMirror<Exact>,
        /// `1 − cos` without cancellation, then the polynomials: [`phong::NearMirror`]`<Fast>`.
        NearMirrorFast = "near-mirror-fast" => NearMirror<Fast>,
        /// `1 − cos` without cancellation, then the default tier's `pow`:
        /// [`phong::NearMirror`]`<Faithful>`.
        NearMirrorFaithful = "near-mirror-faithful" => NearMirror<Faithful>,
        /// `exp(−α(1 − c))`: [`phong::SphericalGaussian`].
        SphericalGaussian = "spherical-gaussian" => SphericalGaussian,
        /// `c/(α(1 − c) + c)`: [`phong::SchlickPow`].
        Schlick = "schlick" => SchlickPow,
        /// `c⁸` by repeated squaring, the material's `α` ignored: [`phong::precision::Integer`]`<8>`
        /// (the exponent of the crate's registered integer tier, `phong::registry::INTEGER_N`).
        Integer8 = "integer-8" => Integer<8>,
        /// `c¹⁶` by repeated squaring, `α` ignored: [`phong::precision::Integer`]`<16>`.
        Integer16 = "integer-16" => Integer<16>,
        /// `c⁶⁴` by repeated squaring, `α` ignored: [`phong::precision::Integer`]`<64>`.
        Integer64 = "integer-64" => Integer<64>,
        /// `c¹²⁸` by repeated squaring, `α` ignored: [`phong::precision::Integer`]`<128>`.
        Integer128 = "integer-128" => Integer<128>,
    }
}

impl Tier {
    /// The tier of a name.
    ///
    /// # Errors
    /// [`Failure::Input`] listing the names for an unknown one.
    pub fn parse(s: &str) -> Result<Self, Failure> {
        Self::ALL
            .iter()
            .copied()
            .find(|t| t.name() == s)
            .ok_or_else(|| {
                if Self::FULL_NAMES.contains(&s) {
                    Failure::Input(format!(
                        "tier \"{s}\" is in the full build of the package only \
                         (`FULL=1 bash build.sh`); this build offers: {}",
                        Self::ALL
                            .iter()
                            .map(|t| t.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                } else {
                    unknown("tier", s, Self::FULL_NAMES.iter().copied())
                }
            })
    }
}

/// A point light's falloff with the distance `d` to it: one of the crate's [`Attenuation`]
/// types, chosen at run time. It scales the light's diffuse and specular parts, not its
/// ambient part.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Falloff {
    /// No falloff (the default): [`phong::NoFalloff`]; no distance is computed.
    #[default]
    None,
    /// `1/d²`: [`phong::InverseSquare`].
    InverseSquare,
    /// OpenGL's `1/(k_c + k_l·d + k_q·d²)`: [`phong::Gl`].
    Gl(Gl<f32>),
}

impl Falloff {
    /// Every kind's name, in the order the TypeScript type lists them.
    pub const NAMES: &'static [&'static str] = &["none", "inverse-square", "gl"];

    /// The falloff of a name: `"none"` or `"inverse-square"` (a `"gl"` falloff needs its
    /// coefficients: [`Falloff::gl`]).
    ///
    /// # Errors
    /// [`Failure::Input`] for any other name.
    pub fn parse(s: &str) -> Result<Self, Failure> {
        match s {
            "none" => Ok(Falloff::None),
            "inverse-square" => Ok(Falloff::InverseSquare),
            "gl" => Err(Failure::Input(FALLOFF_SHAPE.into())),
            _ => Err(unknown(
                "falloff",
                s,
                ["none", "inverse-square"].into_iter(),
            )),
        }
    }

    /// The falloff `1/(k_c + k_l·d + k_q·d²)`.
    ///
    /// # Errors
    /// The crate's [`phong::Error::InvalidAttenuation`] for a negative, infinite or NaN
    /// coefficient.
    pub fn gl(constant: f32, linear: f32, quadratic: f32) -> Result<Self, Failure> {
        Ok(Self::Gl(Gl::new(constant, linear, quadratic)?))
    }

    /// The kind's name: `"none"`, `"inverse-square"` or `"gl"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Falloff::None => "none",
            Falloff::InverseSquare => "inverse-square",
            Falloff::Gl(_) => "gl",
        }
    }

    /// The coefficients `(k_c, k_l, k_q)` of a [`Falloff::Gl`], `None` for the other kinds.
    #[must_use]
    pub fn coefficients(self) -> Option<[f32; 3]> {
        match self {
            Falloff::Gl(g) => {
                let (c, l, q) = g.coefficients();
                Some([c, l, q])
            }
            _ => None,
        }
    }

    /// The factor at distance `d`: the crate's [`Attenuation::factor`] (1 for
    /// [`Falloff::None`]; in `[0, f32::MAX]` for every `d`, NaN giving 0 otherwise).
    #[must_use]
    pub fn factor(self, d: f32) -> f32 {
        match self {
            Falloff::None => Attenuation::<f32>::factor(&phong::NoFalloff, d),
            Falloff::InverseSquare => Attenuation::<f32>::factor(&InverseSquare, d),
            Falloff::Gl(g) => g.factor(d),
        }
    }
}

/// The TypeScript types of a falloff: `FalloffKind`, the names, and `Falloff`, what a point
/// light's constructor takes.
pub const FALLOFF_TS: &str = "export type FalloffKind = \"none\" | \"inverse-square\" | \"gl\";
/** OpenGL's falloff 1/(constant + linear·d + quadratic·d²); each coefficient finite and ≥ 0. */
export interface GlFalloff { constant: number; linear: number; quadratic: number; }
/** A point light's falloff with distance d: none, 1/d², or OpenGL's. */
export type Falloff = \"none\" | \"inverse-square\" | GlFalloff;";

/// What a falloff that is neither a name nor three coefficients is refused with.
pub const FALLOFF_SHAPE: &str =
    "a falloff is \"none\", \"inverse-square\" or { constant, linear, quadratic } (three numbers)";

/// A point light: [`phong::PointLight`] with a run-time [`Falloff`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    /// The crate's light, without falloff.
    pub point: phong::PointLight<f32>,
    /// Its falloff.
    pub falloff: Falloff,
}

impl PointLight {
    /// A point light of colours `La`, `Ld`, `Ls` at `position`, with `falloff`.
    ///
    /// # Errors
    /// The crate's errors for an invalid intensity or a non-finite position.
    pub fn new(
        ambient: [f32; 3],
        diffuse: [f32; 3],
        specular: [f32; 3],
        position: [f32; 3],
        falloff: Falloff,
    ) -> Result<Self, Failure> {
        let light = Light::new(ambient, diffuse, specular)?;
        Ok(Self {
            point: phong::PointLight::new(light, position)?,
            falloff,
        })
    }

    /// This light alone over a chunk of surface points: [`Shader::shade_point_slice`] over a
    /// one-light slice of the crate's `PointLight<f32, Gl<f32>>`, for every falloff: one
    /// falloff type, so one copy of the point-light loop per (model, tier) pair in the module.
    /// An inverse-square light is shaded as [`Gl`]`(0, 0, 1)`, whose factor
    /// `1/(0 + d·(0 + 1·d))` is `1/(d·d)` with the same roundings (each added 0 and each
    /// product by 1 is exact for a distance `d ≥ 0`, and NaN stays NaN), so the bits are
    /// [`InverseSquare`]'s; a light without falloff as `Gl(1, 0, 0)`, whose factor is exactly
    /// 1 at every finite or infinite `d` (and 0 at a NaN `d`, which only a non-finite point
    /// gives, where `l` is zero and every direct term 0 either way), so the bits are
    /// [`phong::NoFalloff`]'s, at the price of the distance and one division per pixel. The
    /// tests compare both with the crate's `PointLight<f32, InverseSquare>` and
    /// `PointLight<f32>`.
    fn shade_slice<S: Specular>(
        &self,
        m: &Material<f32, S::Params<f32>>,
        v: Vec3<f32>,
        positions: &[Vec3<f32>],
        normals: &[Vec3<f32>],
        out: &mut [Rgb<f32>],
    ) {
        let g = match self.falloff {
            Falloff::Gl(g) => g,
            Falloff::InverseSquare => Gl::new(0.0, 0.0, 1.0).unwrap_or_default(),
            Falloff::None => Gl::default(),
        };
        let l = [self.point.with_attenuation(g)];
        Shader::<Clamped, S>::shade_point_slice(m, &l, v, positions, normals, out);
    }
}

/// The colours of a chunk of surface points (positions `p`, unit normals `n`) into `c`:
/// [`Shader::shade_directional_slice`] over the directional lights, plus the point lights'
/// sum, each light by [`PointLight::shade_slice`], added in order, per channel, saturating at
/// `f32::MAX` (bit-equal to the crate's own sum over lights of one falloff type, which adds
/// them the same way). `cp` and `one` are scratch space as long as `c`. One copy per lobe
/// and tier, shared by [`Setup::shade_pixel`] (a chunk of one) and [`Setup::shade_buffer`].
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn chunk<S: Specular>(
    m: &Material<f32>,
    dir: &[DirectionalLight<f32>],
    points: &[PointLight],
    v: Vec3<f32>,
    p: &[Vec3<f32>],
    n: &[Vec3<f32>],
    c: &mut [Rgb<f32>],
    cp: &mut [Rgb<f32>],
    one: &mut [Rgb<f32>],
) {
    type M<S> = Shader<Clamped, S>;
    // The material's exponent as the lobe's parameters (the exponent itself for every lobe
    // offered).
    let m = &m.for_lobe::<S>();
    if !dir.is_empty() || points.is_empty() {
        M::<S>::shade_directional_slice(m, dir, v, n, c);
    }
    if !points.is_empty() {
        cp.fill(Rgb::BLACK);
        for pl in points {
            pl.shade_slice::<S>(m, v, p, n, one);
            for (cp, &one) in cp.iter_mut().zip(one.iter()) {
                *cp = add(*cp, one);
            }
        }
        if dir.is_empty() {
            c.copy_from_slice(cp);
        } else {
            for (c, &cp) in c.iter_mut().zip(cp.iter()) {
                *c = add(*c, cp);
            }
        }
    }
}

/// A set of lights: directional and point lights, whose intensities add.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Lights {
    /// The directional lights.
    pub directional: Vec<DirectionalLight<f32>>,
    /// The point lights.
    pub point: Vec<PointLight>,
}

/// A viewer direction from three numbers, robustly normalised.
///
/// # Errors
/// The crate's [`phong::Error::ZeroVector`] or [`phong::Error::NonFiniteVector`].
pub fn view(v: [f32; 3]) -> Result<Vec3<f32>, Failure> {
    Ok(Vec3::from(v).try_normalize()?)
}

/// Adds the point lights' sum to the directional lights' sum as the crate adds lights: per
/// channel, saturating at `f32::MAX`.
fn add(a: Rgb<f32>, b: Rgb<f32>) -> Rgb<f32> {
    let s = a + b;
    s.map(|c| if c <= f32::MAX { c } else { f32::MAX })
}

/// How to shade: a [`Model`] at a [`Tier`], clamped Lambert diffuse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Setup {
    /// The specular lobe.
    pub model: Model,
    /// Its precision tier.
    pub tier: Tier,
}

impl Setup {
    /// The colour at one surface point: the directional lights' sum (the crate's
    /// [`Shader::shade_directional`]) plus the point lights' sum at `p` (each light by
    /// [`Shader::shade_point`] with its falloff, added in order, per channel, saturating).
    /// Computed as [`Setup::shade_buffer`] computes a buffer of this one pixel, by the crate's
    /// slice entry points, which are bit-equal to those per-pixel functions. `n` and `v` unit
    /// (not checked, as in the crate). No light gives black.
    ///
    /// # Errors
    /// [`Failure::Input`] if there are point lights and no position.
    pub fn shade_pixel(
        self,
        m: &Material<f32>,
        lights: &Lights,
        v: Vec3<f32>,
        n: Vec3<f32>,
        p: Option<Vec3<f32>>,
    ) -> Result<Rgb<f32>, Failure> {
        let points = &lights.point[..];
        let p = match (points.is_empty(), p) {
            (true, _) => Vec3::ZERO,
            (false, Some(p)) => p,
            (false, None) => {
                return Err(Failure::Input(
                    "point lights need the surface point's position".into(),
                ))
            }
        };
        struct Pixel<'a> {
            m: &'a Material<f32>,
            dir: &'a [DirectionalLight<f32>],
            points: &'a [PointLight],
            v: Vec3<f32>,
            n: Vec3<f32>,
            p: Vec3<f32>,
        }
        impl Visit for Pixel<'_> {
            type Out = Rgb<f32>;
            fn visit<S: Specular + 'static>(self) -> Rgb<f32> {
                let (mut c, mut cp, mut one) = ([Rgb::BLACK], [Rgb::BLACK], [Rgb::BLACK]);
                chunk::<S>(
                    self.m,
                    self.dir,
                    self.points,
                    self.v,
                    &[self.p],
                    &[self.n],
                    &mut c,
                    &mut cp,
                    &mut one,
                );
                c[0]
            }
        }
        Ok(self.tier.visit(
            self.model,
            Pixel {
                m,
                dir: &lights.directional,
                points,
                v,
                n,
                p,
            },
        ))
    }

    /// The colours of a whole buffer: `normals` holds `x, y, z` per pixel (unit, not
    /// checked), `positions` the same layout (needed only with point lights), `out` receives
    /// `r, g, b` per pixel. Bit-equal to [`Setup::shade_pixel`] per pixel: the crate's slice
    /// entry points ([`Shader::shade_directional_slice`] over the directional lights,
    /// [`Shader::shade_point_slice`] per point light) run over chunks of 256 pixels of the
    /// buffer by the same code as for one pixel.
    ///
    /// # Errors
    /// [`Failure::Input`] if `normals` is not a whole number of triples, `out` (or, with point
    /// lights, `positions`) is not as long as `normals`.
    pub fn shade_buffer(
        self,
        m: &Material<f32>,
        lights: &Lights,
        v: Vec3<f32>,
        normals: &[f32],
        positions: Option<&[f32]>,
        out: &mut [f32],
    ) -> Result<(), Failure> {
        if !normals.len().is_multiple_of(3) {
            return Err(Failure::Input(format!(
                "normals hold x, y, z per pixel, so their length must be a multiple of 3, got {}",
                normals.len()
            )));
        }
        if out.len() != normals.len() {
            return Err(Failure::Input(format!(
                "the output holds r, g, b per pixel, so it must be as long as the normals ({}), got {}",
                normals.len(),
                out.len()
            )));
        }
        let points = &lights.point[..];
        let positions = match (points.is_empty(), positions) {
            (true, _) => None,
            (false, Some(p)) if p.len() == normals.len() => Some(p),
            (false, Some(p)) => {
                return Err(Failure::Input(format!(
                    "positions hold x, y, z per pixel, so they must be as long as the normals ({}), got {}",
                    normals.len(),
                    p.len()
                )))
            }
            (false, None) => {
                return Err(Failure::Input(
                    "point lights need the surface points' positions".into(),
                ))
            }
        };
        struct Buffer<'a> {
            m: &'a Material<f32>,
            dir: &'a [DirectionalLight<f32>],
            points: &'a [PointLight],
            v: Vec3<f32>,
            normals: &'a [f32],
            positions: Option<&'a [f32]>,
            out: &'a mut [f32],
        }
        impl Visit for Buffer<'_> {
            type Out = ();
            fn visit<S: Specular + 'static>(self) {
                const CHUNK: usize = 256;
                let mut n = [Vec3::ZERO; CHUNK];
                let mut p = [Vec3::ZERO; CHUNK];
                let mut c = [Rgb::BLACK; CHUNK];
                let mut cp = [Rgb::BLACK; CHUNK];
                let mut one = [Rgb::BLACK; CHUNK];
                for (k, (ns, os)) in self
                    .normals
                    .chunks(3 * CHUNK)
                    .zip(self.out.chunks_mut(3 * CHUNK))
                    .enumerate()
                {
                    let len = ns.len() / 3;
                    let (n, p, c, cp, one) = (
                        &mut n[..len],
                        &mut p[..len],
                        &mut c[..len],
                        &mut cp[..len],
                        &mut one[..len],
                    );
                    for (n, xyz) in n.iter_mut().zip(ns.chunks_exact(3)) {
                        *n = Vec3::new(xyz[0], xyz[1], xyz[2]);
                    }
                    if let Some(ps) = self.positions {
                        let ps = &ps[3 * CHUNK * k..3 * CHUNK * k + 3 * len];
                        for (p, xyz) in p.iter_mut().zip(ps.chunks_exact(3)) {
                            *p = Vec3::new(xyz[0], xyz[1], xyz[2]);
                        }
                    }
                    chunk::<S>(self.m, self.dir, self.points, self.v, p, n, c, cp, one);
                    for (o, c) in os.chunks_exact_mut(3).zip(c.iter()) {
                        o.copy_from_slice(&c.to_array());
                    }
                }
            }
        }
        self.tier.visit(
            self.model,
            Buffer {
                m,
                dir: &lights.directional,
                points,
                v,
                normals,
                positions,
                out,
            },
        );
        Ok(())
    }
}

impl Setup {
    /// The colours of a whole buffer held as vectors (the layout of a JavaScript `Frame`,
    /// whose `Float32Array` views are these slices' memory): `normals` unit (not checked),
    /// `positions` as long (needed only with point lights), `out` as long. Bit-equal to
    /// [`Setup::shade_buffer`] over the same numbers: the same chunk function, over the whole
    /// frame at once with directional lights only and over chunks of 256 pixels with point
    /// lights, taken in place (no copy of the normals, positions or colours); except at the
    /// fast tier with directional lights only, where tiles of 256 pixels are split into
    /// component arrays on the stack for the crate's struct-of-arrays loop
    /// ([`Shader::shade_directional_soa`], bit-equal to its array-of-structs loop).
    ///
    /// # Errors
    /// [`Failure::Input`] if `out` (or, with point lights, `positions`) is not as long as
    /// `normals`.
    pub fn shade_vectors(
        self,
        m: &Material<f32>,
        lights: &Lights,
        v: Vec3<f32>,
        normals: &[Vec3<f32>],
        positions: Option<&[Vec3<f32>]>,
        out: &mut [Rgb<f32>],
    ) -> Result<(), Failure> {
        if out.len() != normals.len() {
            return Err(Failure::Input(format!(
                "the output must hold as many pixels as the normals ({}), got {}",
                normals.len(),
                out.len()
            )));
        }
        let points = &lights.point[..];
        let positions = match (points.is_empty(), positions) {
            (true, _) => normals,
            (false, Some(p)) if p.len() == normals.len() => p,
            (false, Some(p)) => {
                return Err(Failure::Input(format!(
                    "the positions must be as many as the normals ({}), got {}",
                    normals.len(),
                    p.len()
                )))
            }
            (false, None) => {
                return Err(Failure::Input(
                    "point lights need the surface points' positions".into(),
                ))
            }
        };
        struct Vectors<'a> {
            m: &'a Material<f32>,
            dir: &'a [DirectionalLight<f32>],
            points: &'a [PointLight],
            v: Vec3<f32>,
            normals: &'a [Vec3<f32>],
            positions: &'a [Vec3<f32>],
            out: &'a mut [Rgb<f32>],
        }
        impl Visit for Vectors<'_> {
            type Out = ();
            fn visit<S: Specular + 'static>(self) {
                if self.points.is_empty() && split::<S>() {
                    // At the fast tier the crate's struct-of-arrays loop, over tiles split
                    // into component arrays on the stack, measured faster in wasm than its
                    // array-of-structs loop, which gathers each chunk's lanes one by one (at
                    // the faithful tier it measured slower; doc/js.md).
                    const TILE: usize = 256;
                    let (mut x, mut y, mut z) = ([0.0; TILE], [0.0; TILE], [0.0; TILE]);
                    let (mut r, mut g, mut b) = ([0.0; TILE], [0.0; TILE], [0.0; TILE]);
                    let m = &self.m.for_lobe::<S>();
                    for (n, c) in self.normals.chunks(TILE).zip(self.out.chunks_mut(TILE)) {
                        let k = n.len();
                        for (i, n) in n.iter().enumerate() {
                            (x[i], y[i], z[i]) = (n.x, n.y, n.z);
                        }
                        Shader::<Clamped, S>::shade_directional_soa(
                            m,
                            self.dir,
                            self.v,
                            Components::new(&x[..k], &y[..k], &z[..k]),
                            Channels::new(&mut r[..k], &mut g[..k], &mut b[..k]),
                        );
                        for (i, c) in c.iter_mut().enumerate() {
                            *c = Rgb::new(r[i], g[i], b[i]);
                        }
                    }
                    return;
                }
                if self.points.is_empty() {
                    // Directional lights need no scratch space: the whole frame at once, so
                    // the crate prepares each light (its halfway vector) once per frame.
                    let (n, c) = (self.normals, self.out);
                    chunk::<S>(self.m, self.dir, &[], self.v, n, n, c, &mut [], &mut []);
                    return;
                }
                const CHUNK: usize = 256;
                let mut cp = [Rgb::BLACK; CHUNK];
                let mut one = [Rgb::BLACK; CHUNK];
                for ((n, p), c) in self
                    .normals
                    .chunks(CHUNK)
                    .zip(self.positions.chunks(CHUNK))
                    .zip(self.out.chunks_mut(CHUNK))
                {
                    let len = n.len();
                    chunk::<S>(
                        self.m,
                        self.dir,
                        self.points,
                        self.v,
                        p,
                        n,
                        c,
                        &mut cp[..len],
                        &mut one[..len],
                    );
                }
            }
        }
        self.tier.visit(
            self.model,
            Vectors {
                m,
                dir: &lights.directional,
                points,
                v,
                normals,
                positions,
                out,
            },
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_list_the_choices() {
        for &t in Tier::ALL {
            assert_eq!(Tier::parse(t.name()), Ok(t));
            assert!(TIER_TS.contains(&format!("\"{}\"", t.name())));
        }
        for &m in Model::ALL {
            assert_eq!(Model::parse(m.name()), Ok(m));
            assert!(MODEL_TS.contains(&format!("\"{}\"", m.name())));
        }
        let e = Tier::parse("slow").unwrap_err().to_string();
        assert!(
            e.starts_with("unknown tier \"slow\"; one of: faithful, exact, fast,"),
            "{e}"
        );
        assert!(Model::parse("Phong").is_err());
    }

    #[test]
    fn the_tier_list_has_every_tier_once_and_in_the_typescript_type() {
        // The TypeScript union has exactly one entry per tier, none repeated.
        assert_eq!(TIER_TS.matches(" | \"").count(), Tier::ALL.len());
        let mut names: Vec<&str> = Tier::ALL.iter().map(|t| t.name()).collect();
        let mut types: Vec<&str> = Tier::ALL.iter().map(|t| t.type_name()).collect();
        names.sort_unstable();
        names.dedup();
        types.sort_unstable();
        types.dedup();
        assert_eq!(names.len(), Tier::ALL.len());
        assert_eq!(types.len(), Tier::ALL.len());
        assert_eq!(MODEL_TS.matches('"').count(), 2 * Model::ALL.len());
    }

    #[test]
    fn every_tier_of_the_crates_registry_is_offered() {
        // A tier added to `phong::registry` and not here fails this test (in the full build,
        // which offers every tier; the default build offers a few of them).
        #[cfg(feature = "full")]
        for t in phong::registry::TIERS {
            let ty = (t.type_name)();
            assert!(
                Tier::ALL.iter().any(|j| j.type_name() == ty),
                "{ty} is not offered"
            );
        }
        // Each tier here is the crate's: its name and facts are those of a registered kind.
        for &j in Tier::ALL {
            assert!(
                phong::registry::TIERS.iter().any(|t| t.name == j.method()),
                "{}",
                j.name()
            );
        }
        assert_eq!(Tier::FULL_NAMES.len(), phong::registry::TIERS.len() + 3);
        for &t in Tier::ALL {
            assert!(Tier::FULL_NAMES.contains(&t.name()));
        }
        #[cfg(not(feature = "full"))]
        {
            assert_eq!(Tier::ALL, [Tier::Faithful, Tier::Exact, Tier::Fast]);
            let e = Tier::parse("schlick").unwrap_err().to_string();
            assert!(e.contains("full build"), "{e}");
            assert!(e.ends_with("offers: faithful, exact, fast"), "{e}");
        }
        #[cfg(feature = "full")]
        let n = phong::registry::INTEGER_N;
        #[cfg(feature = "full")]
        let integer = Tier::parse(&format!("integer-{n}")).expect("the registered integer tier");
        #[cfg(feature = "full")]
        assert!(!integer.uses_exponent());
        assert_eq!(
            Tier::ALL.iter().filter(|t| !t.uses_exponent()).count(),
            Tier::ALL
                .iter()
                .filter(|t| t.name().starts_with("integer-"))
                .count()
        );
    }

    #[test]
    #[cfg(feature = "full")]
    fn integer_tiers_raise_to_their_own_power_whatever_the_exponent() {
        // Phong with n = l = z: r = z exactly; v at 60° from z has v·r = v.z = 1/2, so the lobe
        // is 2^−N exactly, or 0 where that is below the smallest normal (the tier flushes).
        let v = view([0.75f32.sqrt(), 0.0, 0.5]).unwrap();
        assert_eq!(v.z, 0.5);
        let sun = DirectionalLight::new(Light::new([0.0; 3], [0.0; 3], [1.0; 3]).unwrap(), Vec3::Z)
            .unwrap();
        let lights = Lights {
            directional: vec![sun],
            point: vec![],
        };
        let mut seen = 0;
        for &tier in Tier::ALL.iter().filter(|t| !t.uses_exponent()) {
            let n: i32 = tier.name()["integer-".len()..].parse().unwrap();
            for alpha in [0.0, 3.0, 1000.0] {
                let m = Material::new([0.0; 3], [0.0; 3], [1.0; 3], alpha).unwrap();
                let s = Setup {
                    model: Model::Phong,
                    tier,
                };
                let c = s.shade_pixel(&m, &lights, v, Vec3::Z, None).unwrap();
                let want = if n <= 126 { 0.5f64.powi(n) as f32 } else { 0.0 };
                assert_eq!(c, Rgb::splat(want), "{}, α = {alpha}", tier.name());
            }
            seen += 1;
        }
        assert_eq!(seen, 4);
    }

    #[test]
    fn errors_carry_the_crates_message() {
        let crate_error =
            Material::<f32>::new([0.1; 3], [1.5, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
        let e = Failure::from(crate_error);
        assert_eq!(e.to_string(), crate_error.to_string());
        assert!(
            e.to_string().starts_with("diffuse reflectance (r) is 1.5"),
            "{e}"
        );
        assert_eq!(
            triple("position", &[1.0, 2.0]).unwrap_err().to_string(),
            "position needs 3 numbers, got 2"
        );
    }

    #[test]
    fn buffer_is_bit_equal_to_pixels_across_chunk_boundaries() {
        let m = Material::new([0.1; 3], [0.6, 0.3, 0.2], [0.5; 3], 37.0).unwrap();
        let sun = DirectionalLight::new(Light::white(1.0).unwrap(), [-1.0, 1.0, 1.0]).unwrap();
        let bulb =
            PointLight::new([0.1; 3], [0.8; 3], [0.7; 3], [2.0, 1.0, 3.0], Falloff::None).unwrap();
        let lamp = PointLight::new(
            [0.0; 3],
            [2.0; 3],
            [1.5; 3],
            [-1.0, 0.5, 1.2],
            Falloff::InverseSquare,
        )
        .unwrap();
        let gl = PointLight::new(
            [0.05; 3],
            [1.0; 3],
            [1.0; 3],
            [0.5, -2.0, 1.0],
            Falloff::gl(0.5, 0.2, 0.1).unwrap(),
        )
        .unwrap();
        let lights = [
            Lights {
                directional: vec![sun],
                point: vec![],
            },
            Lights {
                directional: vec![],
                point: vec![bulb],
            },
            Lights {
                directional: vec![sun, sun],
                point: vec![bulb],
            },
            Lights {
                directional: vec![],
                point: vec![lamp, gl],
            },
            Lights {
                directional: vec![sun],
                point: vec![gl, bulb, lamp, bulb],
            },
            Lights::default(),
        ];
        // 600 pixels: two whole chunks and a part.
        let count = 600;
        let normals: Vec<f32> = (0..count)
            .flat_map(|i| {
                let a = i as f32 * 0.01;
                Vec3::new(a.cos() * 0.6, a.sin() * 0.6, 0.8).to_array()
            })
            .collect();
        let positions: Vec<f32> = normals.iter().map(|x| x * 1.5).collect();
        let v = Vec3::Z;
        for lights in &lights {
            for &model in Model::ALL {
                for &tier in Tier::ALL {
                    let s = Setup { model, tier };
                    let mut out = vec![0.0; 3 * count];
                    s.shade_buffer(&m, lights, v, &normals, Some(&positions), &mut out)
                        .unwrap();
                    // The frame's path, over vectors in place, gives the same bits.
                    let vs = |b: &[f32]| -> Vec<Vec3<f32>> {
                        b.chunks_exact(3)
                            .map(|x| Vec3::new(x[0], x[1], x[2]))
                            .collect()
                    };
                    let mut colours = vec![Rgb::BLACK; count];
                    s.shade_vectors(
                        &m,
                        lights,
                        v,
                        &vs(&normals),
                        Some(&vs(&positions)),
                        &mut colours,
                    )
                    .unwrap();
                    let flat: Vec<u32> = colours
                        .iter()
                        .flat_map(|c| c.to_array())
                        .map(f32::to_bits)
                        .collect();
                    assert_eq!(flat, out.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
                    for i in 0..count {
                        let at = |b: &[f32]| Vec3::new(b[3 * i], b[3 * i + 1], b[3 * i + 2]);
                        let px = s
                            .shade_pixel(&m, lights, v, at(&normals), Some(at(&positions)))
                            .unwrap();
                        let got = [out[3 * i], out[3 * i + 1], out[3 * i + 2]];
                        assert_eq!(got.map(f32::to_bits), px.to_array().map(f32::to_bits));
                    }
                }
            }
        }
    }

    #[test]
    fn default_tier_equals_the_crates_free_functions() {
        // An independent route: `phong::phong` and `phong::blinn_phong` (the crate's default
        // tier, `Faithful`) are not reached through the tier `match`.
        let m = Material::new([0.2; 3], [0.6, 0.3, 0.2], [0.5; 3], 12.0).unwrap();
        let light = Light::new([0.3; 3], [1.0; 3], [0.9; 3]).unwrap();
        let l = [0.3f32, 0.4, 0.866];
        let sun = DirectionalLight::new(light, l).unwrap();
        let lights = Lights {
            directional: vec![sun],
            point: vec![],
        };
        let v = Vec3::new(-0.2f32, 0.1, 1.0).try_normalize().unwrap();
        for k in 0..50 {
            let a = k as f32 * 0.13;
            let n = Vec3::new(a.cos() * 0.5, a.sin() * 0.5, 0.75)
                .try_normalize()
                .unwrap();
            let run = |model| {
                Setup {
                    model,
                    tier: Tier::Faithful,
                }
                .shade_pixel(&m, &lights, v, n, None)
                .unwrap()
            };
            assert_eq!(run(Model::Phong), phong::phong(&m, &light, n, sun.l(), v));
            assert_eq!(
                run(Model::BlinnPhong),
                phong::blinn_phong(&m, &light, n, sun.l(), v)
            );
        }
    }

    #[test]
    fn length_errors() {
        let m = Material::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0).unwrap();
        let bulb =
            PointLight::new([0.0; 3], [1.0; 3], [1.0; 3], [0.0, 0.0, 2.0], Falloff::None).unwrap();
        let lights = Lights {
            directional: vec![],
            point: vec![bulb],
        };
        let s = Setup {
            model: Model::Phong,
            tier: Tier::Fast,
        };
        let mut out = [0.0; 6];
        let e = |r: Result<(), Failure>| r.unwrap_err().to_string();
        assert!(
            e(s.shade_buffer(&m, &lights, Vec3::Z, &[0.0; 5], None, &mut out))
                .contains("multiple of 3, got 5")
        );
        assert!(
            e(s.shade_buffer(&m, &lights, Vec3::Z, &[0.0; 6], None, &mut out[..3]))
                .contains("got 3")
        );
        assert!(
            e(s.shade_buffer(&m, &lights, Vec3::Z, &[0.0; 6], None, &mut out))
                .contains("positions")
        );
        assert!(
            e(s.shade_buffer(&m, &lights, Vec3::Z, &[0.0; 6], Some(&[0.0; 3]), &mut out))
                .contains("got 3")
        );
        assert!(s.shade_pixel(&m, &lights, Vec3::Z, Vec3::Z, None).is_err());
        let zero = view([0.0; 3]).unwrap_err();
        assert!(matches!(zero, Failure::Phong(_)), "{zero:?}");
        assert!(zero.to_string().contains("zero vector"), "{zero}");
    }

    #[test]
    fn falloff_names_coefficients_and_errors() {
        assert_eq!(Falloff::parse("none"), Ok(Falloff::None));
        assert_eq!(Falloff::parse("inverse-square"), Ok(Falloff::InverseSquare));
        assert_eq!(Falloff::parse("gl").unwrap_err().to_string(), FALLOFF_SHAPE);
        assert_eq!(
            Falloff::parse("linear").unwrap_err().to_string(),
            "unknown falloff \"linear\"; one of: none, inverse-square"
        );
        for name in Falloff::NAMES {
            assert!(FALLOFF_TS.contains(&format!("\"{name}\"")), "{name}");
        }
        for f in [
            Falloff::None,
            Falloff::InverseSquare,
            Falloff::gl(1.0, 0.0, 0.0).unwrap(),
        ] {
            assert!(Falloff::NAMES.contains(&f.name()));
        }
        assert_eq!(
            Falloff::gl(1.0, 0.09, 0.032).unwrap().coefficients(),
            Some([1.0, 0.09, 0.032])
        );
        assert_eq!(Falloff::InverseSquare.coefficients(), None);
        let crate_error = Gl::new(1.0f32, -0.5, 0.0).unwrap_err();
        let e = Falloff::gl(1.0, -0.5, 0.0).unwrap_err();
        assert_eq!(e, Failure::Phong(crate_error));
        assert_eq!(e.to_string(), crate_error.to_string());
        // The factors are the crate's: 1/d² at d = 2 is 1/4 exactly.
        assert_eq!(Falloff::InverseSquare.factor(2.0), 0.25);
        assert_eq!(Falloff::None.factor(f32::NAN), 1.0);
        assert_eq!(Falloff::gl(0.0, 0.0, 0.0).unwrap().factor(1.0), f32::MAX);
    }

    #[test]
    fn point_lights_of_one_falloff_sum_as_the_crate_sums_them() {
        // The engine shades each light alone and adds in order; the crate's own loop over a
        // slice of one attenuation type must give the same bits, at every tier and model.
        struct Crate<'a> {
            m: &'a Material<f32>,
            lights: &'a [PointLight],
            v: Vec3<f32>,
            p: Vec3<f32>,
            n: Vec3<f32>,
        }
        impl Visit for Crate<'_> {
            type Out = Rgb<f32>;
            fn visit<S: Specular + 'static>(self) -> Rgb<f32> {
                type M<S> = Shader<Clamped, S>;
                let m = &self.m.for_lobe::<S>();
                match self.lights[0].falloff {
                    Falloff::None => {
                        let ls: Vec<_> = self.lights.iter().map(|l| l.point).collect();
                        M::<S>::shade_point(m, &ls, self.v, self.p, self.n)
                    }
                    Falloff::InverseSquare => {
                        let ls: Vec<_> = self
                            .lights
                            .iter()
                            .map(|l| l.point.with_attenuation(InverseSquare))
                            .collect();
                        M::<S>::shade_point(m, &ls, self.v, self.p, self.n)
                    }
                    Falloff::Gl(g) => {
                        let ls: Vec<_> = self
                            .lights
                            .iter()
                            .map(|l| l.point.with_attenuation(g))
                            .collect();
                        M::<S>::shade_point(m, &ls, self.v, self.p, self.n)
                    }
                }
            }
        }
        let mut rng = phong_support::Rng::new(5);
        let m = Material::new([0.1; 3], [0.7, 0.4, 0.2], [0.6; 3], 40.0).unwrap();
        let gl = Falloff::gl(0.3, 0.4, 0.2).unwrap();
        for falloff in [Falloff::None, Falloff::InverseSquare, gl] {
            for _ in 0..200 {
                let lights: Vec<PointLight> = (0..3)
                    .map(|_| {
                        let at = rng.unit_vector::<f32>() * rng.uniform::<f32>(0.5, 3.0);
                        let i = [
                            rng.uniform(0.0, 3.0),
                            rng.uniform(0.0, 3.0),
                            rng.uniform(0.0, 3.0),
                        ];
                        PointLight::new([0.05; 3], i, i, at.to_array(), falloff).unwrap()
                    })
                    .collect();
                let (v, n) = (rng.unit_vector::<f32>(), rng.unit_vector::<f32>());
                let mut p = rng.unit_vector::<f32>() * rng.uniform::<f32>(0.0, 0.5);
                if rng.below(10) == 0 {
                    p = lights[0].point.position(); // no direction towards that light
                }
                let set = Lights {
                    directional: vec![],
                    point: lights.clone(),
                };
                for &tier in Tier::ALL {
                    for &model in Model::ALL {
                        let ours = Setup { model, tier }
                            .shade_pixel(&m, &set, v, n, Some(p))
                            .unwrap();
                        let theirs = tier.visit(
                            model,
                            Crate {
                                m: &m,
                                lights: &lights,
                                v,
                                p,
                                n,
                            },
                        );
                        assert_eq!(
                            ours.to_array().map(f32::to_bits),
                            theirs.to_array().map(f32::to_bits),
                            "{} {} {falloff:?}",
                            model.name(),
                            tier.name()
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn hand_derived_models_hold_through_the_engine() {
        // phong-support's hand-derived cases, shaded as the JavaScript classes shade them (a
        // directional light, the view normalised) at the default tier.
        let mut count = 0;
        for c in phong_support::hand::models::<f32>() {
            let model = match c.model {
                phong_support::hand::Model::Phong => Model::Phong,
                phong_support::hand::Model::BlinnPhong => Model::BlinnPhong,
                phong_support::hand::Model::TwoSidedPhong => continue,
            };
            let lights = Lights {
                directional: vec![DirectionalLight::new(c.light, c.l).unwrap()],
                point: vec![],
            };
            let s = Setup {
                model,
                tier: Tier::Faithful,
            };
            let got = s
                .shade_pixel(
                    &c.material,
                    &lights,
                    view(c.v.to_array()).unwrap(),
                    c.n,
                    None,
                )
                .unwrap();
            for (g, w) in got.to_array().into_iter().zip(c.want.to_array()) {
                phong::tolerance::check(g, w, c.tol)
                    .unwrap_or_else(|e| panic!("{}: {g} against {w}: {e:?}", c.name));
            }
            count += 1;
        }
        assert_eq!(count, 6);
    }
}
