//! What a scene is made of, validated when built: materials and their values
//! ([`Material`](crate::Material), [`Reflectance`](crate::Reflectance),
//! [`Exponent`](crate::Exponent), [`Finish`](crate::Finish)), lights
//! ([`Light`](crate::Light), [`Intensity`](crate::Intensity) and the light kinds), and the one
//! [`Error`](crate::Error) their constructors return; the point lights' falloff
//! ([`Attenuation`](crate::Attenuation)); the
//! compile-time checked constants ([`constants`](crate::constants)).

pub(crate) mod attenuation;
mod channels;
pub mod constants;
pub(crate) mod error;
mod gains;
pub(crate) mod light;
pub(crate) mod lights;
pub(crate) mod material;
