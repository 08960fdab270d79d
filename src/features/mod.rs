//! Optional integrations with other crates, one file per Cargo feature (glam's layout).

#[cfg(feature = "bytemuck")]
mod bytemuck;
#[cfg(feature = "mint")]
mod mint;
