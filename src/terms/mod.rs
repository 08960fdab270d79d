//! The terms without a lobe: [`ambient`](crate::ambient) and Lambert's diffuse term, clamped
//! and two-sided, with the [`Diffuse`](crate::Diffuse) markers that compose them by type.

pub(crate) mod ambient;
pub(crate) mod lambert;
