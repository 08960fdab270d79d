//! # phong
//!
//! Pure, `no_std`, allocation-free functions for the Phong family of reflection models:
//! Lambert, Phong and Blinn-Phong, generic over `f32` and `f64`.
//!
//! ## Conventions
//! Every direction points **away from the surface point** and is unit length unless a function
//! says otherwise: `n` the surface normal, `l` towards the light, `v` towards the viewer,
//! `r = 2(n·l)n − l` the mirror direction of `l` ([`reflect`]), `h = (l + v)/|l + v|` the halfway
//! vector ([`halfway`]). Unit inputs are not renormalised on the hot path;
//! [`Vec3::try_normalize`] is the robust normalisation.
//!
//! Every model is applied to each colour channel ([`Rgb`]) independently:
//!
//! | term | formula | function |
//! |---|---|---|
//! | clamped Lambert | `max(0, n·l)` | [`lambert`] |
//! | two-sided Lambert | `\|n·l\|` | [`lambert_two_sided`] |
//! | ambient | `Ra·La` | [`ambient`] |
//! | diffuse | `Rd·Ld·max(0, n·l)` | [`diffuse`] |
//! | Phong specular | `Rs·Ls·max(0, v·r)^α` | [`phong_specular`] |
//! | Blinn-Phong specular | `Rs·Ls·max(0, n·h)^α` | [`blinn_phong_specular`] |
//! | full model | `I = Ia + Id + Is` | [`phong()`], [`blinn_phong()`], [`Shader`] |
//!
//! ## Where things are
//! - **Precision tiers** ([`precision`]): the specular power `c^α` at a tier chosen by type —
//!   [`Faithful`] (the default: within 0.55 ulp in `f32`), [`Exact`] (`libm`), [`Fast`] (polynomials, bound [`Fast::MAX_REL_ERROR_F32`]),
//!   [`NearMirror`] (no cancellation near the peak), [`Integer`], [`SphericalGaussian`],
//!   [`SchlickPow`] — e.g. `Shader<Clamped, BlinnPhong<Fast>>`.
//! - **Composition and batches**: [`Shader`] names its terms by type ([`Clamped`],
//!   [`TwoSided`], [`NoDiffuse`]; [`Phong`], [`BlinnPhong`], [`NoSpecular`]); [`batch`] shades
//!   slices of normals (array-of-structs and struct-of-arrays).
//! - **Light loops** ([`Shader::ambient`], [`Shader::direct`], [`Shader::shade_scaled`]): scene
//!   ambient as its own input, each light's direct part on its own, a per-light visibility and
//!   falloff ([`Shader::shade_directional_visible`], [`Shader::shade_point_visible`], and
//!   their `_slice` batch forms);
//!   [`PointLight::incident_at`] gives `l` and the distance, [`Attenuation`] chooses the falloff by
//!   type ([`NoFalloff`], [`InverseSquare`], [`Gl`]), [`Spot`] adds a cone.
//! - **One call per hit** ([`hit`]): a [`Hit`] names the surface point, normal and viewer;
//!   [`Shader::shade_lights`] and [`Shader::shade_lights_visible`] (the renderer's shadow test
//!   as a closure) shade any mix of lights ([`SceneLight`], or a slice of one
//!   [`LightSource`] type), each light turned into one [`Incident`] value; vectors go in as
//!   [`IntoVec3`] (glam, nalgebra, mint with their features). Classic gains above 1:
//!   [`Material::with_gains`]; per-hit colours: [`Material::with_diffuse`].
//! - **Constant tables**: [`reflectance!`], [`intensity!`], [`exponent!`] check a `static`
//!   material at compile time, [`directional!`], [`point_light!`] (with [`gl!`]) and
//!   [`spot!`] a `static` light ([`constants`]).
//! - **Energy conservation**: [`normalized`] BRDF factors, [`albedo`] quadrature,
//!   [`phong_to_blinn_phong`].
//! - **Testing**: [`invariants`] (named physical invariants), [`tolerance`] (the float
//!   comparison), [`edge`] (the edge-case inputs); with the `proptest` feature, `strategies`
//!   and `kit` (run the invariants against your own shaders).
//! - **Interop features**: `glam` (glam 0.30) and `glam034` (glam 0.34): `From` both ways for
//!   glam's `Vec3`, `Vec3A`, `DVec3`; `nalgebra` (0.33): `Vector3`, `Point3`, `Unit<Vector3>`;
//!   `approx`: `AbsDiffEq`, `RelativeEq`, `UlpsEq` for [`Vec3`], [`Rgb`] and the value types;
//!   `mint` and `bytemuck`. Each is `no_std` and adds no dependency unless enabled.
//! - **On the GPU** (feature `wgsl`, no dependency): `wgsl`, the terms, tiers and models as WGSL
//!   chunks (GLSL through `naga`), run against this crate on a Vulkan adapter (`doc/gpu.md`).
//!
//! ## Totality
//! Materials and lights are validated when built ([`Material::new`], [`Light::new`], returning
//! [`Error`]); evaluation never panics, never checks, and never returns a negative or non-finite
//! energy: every cosine is clamped to `[0, 1]` (NaN to 0), so each term lies in `[0, R·L]`.
//!
//! ```
//! use phong::{blinn_phong, Light, Material, Vec3};
//!
//! let material = Material::<f32>::new([0.05; 3], [0.8, 0.1, 0.1], [0.5; 3], 200.0)?;
//! let light = Light::new([1.0; 3], [1.0; 3], [1.0; 3])?;
//! let n = Vec3::new(0.0, 0.0, 1.0);
//! let l = Vec3::new(0.0, 0.6, 0.8);
//! let v = Vec3::new(0.0, 0.0, 1.0);
//! let rgb = blinn_phong(&material, &light, n, l, v);
//! assert!(rgb.r > rgb.g && rgb.g >= 0.0);
//! # Ok::<(), phong::Error>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
// docs.rs (`--cfg docsrs`, nightly): badges naming the Cargo feature of each gated item.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![warn(missing_docs)]

#[cfg(any(test, feature = "proptest"))]
extern crate std;

mod energy;
// Always compiled (its files are each behind their feature), so the docs' feature badges read
// "crate feature mint" rather than "(mint or bytemuck) and mint".
mod features;
mod geometry;
mod lobes;
mod math;
pub mod precision;
mod scene;
mod shading;
mod terms;
mod testing;
#[cfg(feature = "wgsl")]
pub mod wgsl;

pub use crate::energy::conversion::{blinn_phong_to_phong, phong_to_blinn_phong};
pub use crate::energy::{albedo, normalized};
pub use crate::geometry::halfway::halfway;
pub use crate::geometry::into::IntoVec3;
pub use crate::geometry::reflect::{reflect, reflect_incident};
pub use crate::geometry::rgb::Rgb;
pub use crate::geometry::vec3::Vec3;
pub use crate::lobes::blinn_phong::{BlinnPhong, blinn_phong_lobe, blinn_phong_specular};
pub use crate::lobes::phong::{Phong, phong_lobe, phong_specular};
pub use crate::lobes::specular::{
    Geometry, Incidence, LobeParams, NoSpecular, Specular, WithHalfway, WithoutHalfway,
};
pub use crate::math::Float;
pub use crate::precision::{
    Exact, Faithful, Fast, Integer, NearMirror, Pow, SchlickPow, SphericalGaussian,
};
pub use crate::scene::attenuation::{Attenuation, Gl, InverseSquare, NoFalloff};
pub use crate::scene::constants;
pub use crate::scene::error::{Error, ErrorValue};
pub use crate::scene::light::{DirectionalLight, Intensity, Light, PointLight};
pub use crate::scene::lights::{Incident, LightSource, SceneLight};
pub use crate::scene::material::{Exponent, Finish, Material, Reflectance};
pub use crate::shading::batch;
pub use crate::shading::hit;
pub use crate::shading::hit::Hit;
pub use crate::shading::lighting::Spot;
pub use crate::shading::model::{Shader, blinn_phong, phong};
pub use crate::terms::ambient::ambient;
pub use crate::terms::lambert::{
    Clamped, Diffuse, NoDiffuse, TwoSided, diffuse, diffuse_two_sided, lambert, lambert_two_sided,
};
pub use crate::testing::{edge, invariants, registry, tolerance};
#[cfg(feature = "proptest")]
pub use crate::testing::{kit, strategies};

/// The README's examples, compiled and run as doctests (its glam example needs the `glam`
/// feature and its test-kit example the `proptest` feature, so they run where both are on, as
/// under the README's test command, `--all-features`).
#[cfg(all(doctest, feature = "glam", feature = "proptest"))]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
