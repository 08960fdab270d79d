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
//!   [`Exact`] (`libm`), [`Fast`] (polynomials, bound [`Fast::MAX_REL_ERROR_F32`]),
//!   [`NearMirror`] (no cancellation near the peak), [`Integer`], [`SphericalGaussian`],
//!   [`Schlick`] — e.g. `Shader<Clamped, BlinnPhong<Fast>>`.
//! - **Composition and batches**: [`Shader`] names its terms by type ([`Clamped`],
//!   [`TwoSided`], [`NoDiffuse`]; [`Phong`], [`BlinnPhong`], [`NoSpecular`]); [`batch`] shades
//!   slices of normals (array-of-structs and struct-of-arrays).
//! - **Energy conservation**: [`normalized`] BRDF factors, [`albedo`] quadrature,
//!   [`phong_to_blinn_phong`].
//! - **Testing**: [`invariants`] (named physical invariants), [`tolerance`] (the float
//!   comparison), [`edge`] (the edge-case inputs); with the `proptest` feature, `strategies`
//!   and `kit` (run the invariants against your own shaders).
//! - **Interop features**: `mint` and `bytemuck`.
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
#![warn(missing_docs)]

#[cfg(feature = "proptest")]
extern crate std;

pub mod albedo;
mod ambient;
pub mod batch;
mod blinn_phong;
mod conversion;
pub mod edge;
mod error;
#[cfg(any(feature = "mint", feature = "bytemuck"))]
mod features;
mod halfway;
pub mod invariants;
#[cfg(feature = "proptest")]
pub mod kit;
mod lambert;
mod light;
mod material;
mod math;
mod model;
pub mod normalized;
mod phong;
pub mod precision;
mod reflect;
mod rgb;
mod specular;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod tolerance;
mod triple;
mod vec3;

pub use crate::ambient::ambient;
pub use crate::blinn_phong::{blinn_phong_lobe, blinn_phong_specular, BlinnPhong};
pub use crate::conversion::{blinn_phong_to_phong, phong_to_blinn_phong};
pub use crate::error::Error;
pub use crate::halfway::halfway;
pub use crate::lambert::{
    diffuse, diffuse_two_sided, lambert, lambert_two_sided, Clamped, Diffuse, NoDiffuse, TwoSided,
};
pub use crate::light::{Directional, Intensity, Light, Point};
pub use crate::material::{Exponent, Finish, Material, Reflectance};
pub use crate::math::Float;
pub use crate::model::{blinn_phong, phong, Shader};
pub use crate::phong::{phong_lobe, phong_specular, Phong};
pub use crate::precision::{Exact, Fast, Integer, NearMirror, Pow, Schlick, SphericalGaussian};
pub use crate::reflect::{reflect, reflect_incident};
pub use crate::rgb::Rgb;
pub use crate::specular::{Incidence, NoSpecular, Specular};
pub use crate::vec3::Vec3;

/// The README's examples, compiled and run as doctests (its test-kit example needs the
/// `proptest` feature, so they run under the README's test command, `--all-features`).
#[cfg(all(doctest, feature = "proptest"))]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
