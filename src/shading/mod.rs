//! Shading: the full model composed by type, the light loop (ambient apart, a visibility
//! factor per light, spot cones: `lighting`), the physically based form (`physical`) ([`Shader`](crate::Shader), [`phong()`](crate::phong()),
//! [`blinn_phong()`](crate::blinn_phong())) and its batch forms over slices ([`batch`](crate::batch)).

pub mod batch;
mod batch_visible;
mod gbuffer;
mod gbuffer_scene;
pub mod hit;
mod lanes;
pub(crate) mod lighting;
pub(crate) mod model;
mod physical;
