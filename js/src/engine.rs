//! The shading behind the JavaScript classes, in plain Rust: the run-time choice of model and
//! precision tier, the light set, and the per-pixel and whole-buffer calls.
//!
//! Nothing here touches JavaScript, so the native case generator (`src/bin/cases.rs`) runs the
//! very same code that the `.wasm` module runs, and the JavaScript tests compare bit patterns.
//!
//! The precision tiers are listed once, in the [`tiers!`] invocation below: it defines
//! [`Tier`], its names, its TypeScript type and the one `match` that turns a run-time tier into
//! the crate's type parameter. Adding a tier of the crate is one line there.

use core::fmt;
use phong::precision::{Exact, Faithful, Fast, NearMirror, SchlickPow, SphericalGaussian};
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Light, Material, Phong, Pow, Rgb, Shader, Specular, Vec3,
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
    fn visit<P: Pow, V: Visit>(self, v: V) -> V::Out {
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
    fn visit<S: Specular>(self) -> Self::Out;
}

/// Defines [`Tier`] from one list of `Variant = "js-name" => CrateType` lines.
macro_rules! tiers {
    ($($(#[$doc:meta])* $variant:ident = $name:literal => $ty:ty,)*) => {
        /// The precision tier of the specular power `c^α` (the crate's [`phong::precision`]).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Tier {
            $($(#[$doc])* $variant,)*
        }

        impl Tier {
            /// Every tier, in the order the TypeScript type lists them.
            pub const ALL: &'static [Tier] = &[$(Tier::$variant),*];

            /// The name JavaScript passes.
            #[must_use]
            pub const fn name(self) -> &'static str {
                match self {
                    $(Tier::$variant => $name,)*
                }
            }

            /// The crate's own name of the tier ([`Pow::NAME`]).
            #[must_use]
            pub const fn method(self) -> &'static str {
                match self {
                    $(Tier::$variant => <$ty as Pow>::NAME,)*
                }
            }

            /// The one `match` from a run-time tier to the crate's type.
            fn visit<V: Visit>(self, model: Model, v: V) -> V::Out {
                match self {
                    $(Tier::$variant => model.visit::<$ty, V>(v),)*
                }
            }
        }

        /// The TypeScript type of [`Tier`] names (a leading `|` is valid TypeScript).
        pub const TIER_TS: &str = concat!("export type Tier =", $(" | \"", $name, "\"",)* ";");
    };
}

tiers! {
    /// The crate's default: `c^α` in `f64`, rounded once (within 0.55 ulp): [`phong::Faithful`].
    Faithful = "faithful" => Faithful,
    /// `libm` `pow`: [`phong::Exact`].
    Exact = "exact" => Exact,
    /// The crate's `exp2`/`log2` polynomials: [`phong::Fast`].
    Fast = "fast" => Fast,
    /// `1 − cos` without cancellation, then `libm`: [`phong::NearMirror`]`<Exact>`.
    NearMirror = "near-mirror" => NearMirror<Exact>,
    /// `1 − cos` without cancellation, then the polynomials: [`phong::NearMirror`]`<Fast>`.
    NearMirrorFast = "near-mirror-fast" => NearMirror<Fast>,
    /// `exp(−α(1 − c))`: [`phong::SphericalGaussian`].
    SphericalGaussian = "spherical-gaussian" => SphericalGaussian,
    /// `c/(α(1 − c) + c)`: [`phong::SchlickPow`].
    Schlick = "schlick" => SchlickPow,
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
            .ok_or_else(|| unknown("tier", s, Self::ALL.iter().map(|t| t.name())))
    }
}

/// A point light: [`phong::PointLight`]. Its own type, so that the light's falloff can join it
/// without changing the JavaScript constructor's first four arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    /// The crate's light.
    pub point: phong::PointLight<f32>,
}

impl PointLight {
    /// A point light of colours `La`, `Ld`, `Ls` at `position`.
    ///
    /// # Errors
    /// The crate's errors for an invalid intensity or a non-finite position.
    pub fn new(
        ambient: [f32; 3],
        diffuse: [f32; 3],
        specular: [f32; 3],
        position: [f32; 3],
    ) -> Result<Self, Failure> {
        let light = Light::new(ambient, diffuse, specular)?;
        Ok(Self {
            point: phong::PointLight::new(light, position)?,
        })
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

impl Lights {
    fn points(&self) -> Vec<phong::PointLight<f32>> {
        self.point.iter().map(|p| p.point).collect()
    }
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
    /// The colour at one surface point: [`Shader::shade_directional`] over the directional
    /// lights, plus [`Shader::shade_point`] at `p` over the point lights (added per channel,
    /// saturating). `n` and `v` unit (not checked, as in the crate). No light gives black.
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
        let points = lights.points();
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
            points: &'a [phong::PointLight<f32>],
            v: Vec3<f32>,
            n: Vec3<f32>,
            p: Vec3<f32>,
        }
        impl Visit for Pixel<'_> {
            type Out = Rgb<f32>;
            fn visit<S: Specular>(self) -> Rgb<f32> {
                type M<S> = Shader<Clamped, S>;
                match (self.dir.is_empty(), self.points.is_empty()) {
                    (_, true) => M::<S>::shade_directional(self.m, self.dir, self.v, self.n),
                    (true, false) => {
                        M::<S>::shade_point(self.m, self.points, self.v, self.p, self.n)
                    }
                    (false, false) => add(
                        M::<S>::shade_directional(self.m, self.dir, self.v, self.n),
                        M::<S>::shade_point(self.m, self.points, self.v, self.p, self.n),
                    ),
                }
            }
        }
        Ok(self.tier.visit(
            self.model,
            Pixel {
                m,
                dir: &lights.directional,
                points: &points,
                v,
                n,
                p,
            },
        ))
    }

    /// The colours of a whole buffer: `normals` holds `x, y, z` per pixel (unit, not
    /// checked), `positions` the same layout (needed only with point lights), `out` receives
    /// `r, g, b` per pixel. Bit-equal to [`Setup::shade_pixel`] per pixel: the crate's slice
    /// entry points ([`Shader::shade_directional_slice`], [`Shader::shade_point_slice`]) run
    /// over chunks of the buffer.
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
        let points = lights.points();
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
            points: &'a [phong::PointLight<f32>],
            v: Vec3<f32>,
            normals: &'a [f32],
            positions: Option<&'a [f32]>,
            out: &'a mut [f32],
        }
        impl Visit for Buffer<'_> {
            type Out = ();
            fn visit<S: Specular>(self) {
                type M<S> = Shader<Clamped, S>;
                const CHUNK: usize = 256;
                let mut n = [Vec3::ZERO; CHUNK];
                let mut p = [Vec3::ZERO; CHUNK];
                let mut c = [Rgb::BLACK; CHUNK];
                let mut cp = [Rgb::BLACK; CHUNK];
                for (k, (ns, os)) in self
                    .normals
                    .chunks(3 * CHUNK)
                    .zip(self.out.chunks_mut(3 * CHUNK))
                    .enumerate()
                {
                    let len = ns.len() / 3;
                    let (n, p, c, cp) =
                        (&mut n[..len], &mut p[..len], &mut c[..len], &mut cp[..len]);
                    for (n, xyz) in n.iter_mut().zip(ns.chunks_exact(3)) {
                        *n = Vec3::new(xyz[0], xyz[1], xyz[2]);
                    }
                    if let Some(ps) = self.positions {
                        let ps = &ps[3 * CHUNK * k..3 * CHUNK * k + 3 * len];
                        for (p, xyz) in p.iter_mut().zip(ps.chunks_exact(3)) {
                            *p = Vec3::new(xyz[0], xyz[1], xyz[2]);
                        }
                    }
                    if !self.dir.is_empty() || self.points.is_empty() {
                        M::<S>::shade_directional_slice(self.m, self.dir, self.v, n, c);
                    }
                    if !self.points.is_empty() {
                        M::<S>::shade_point_slice(self.m, self.points, self.v, p, n, cp);
                        if self.dir.is_empty() {
                            c.copy_from_slice(cp);
                        } else {
                            for (c, &cp) in c.iter_mut().zip(cp.iter()) {
                                *c = add(*c, cp);
                            }
                        }
                    }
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
                points: &points,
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
        let mut methods: Vec<&str> = Tier::ALL.iter().map(|t| t.method()).collect();
        methods.sort_unstable();
        // NearMirror's two forms share the crate's name "near-mirror"; every other is distinct.
        methods.dedup();
        assert_eq!(methods.len(), Tier::ALL.len() - 1);
        assert_eq!(MODEL_TS.matches('"').count(), 2 * Model::ALL.len());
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
        let bulb = PointLight::new([0.1; 3], [0.8; 3], [0.7; 3], [2.0, 1.0, 3.0]).unwrap();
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
        let bulb = PointLight::new([0.0; 3], [1.0; 3], [1.0; 3], [0.0, 0.0, 2.0]).unwrap();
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
}
