//! Test support shared by `phong`'s tests (`tests/`), fuzz targets (`fuzz/`), firmware
//! (`embedded/`) and wasm harness (`wasm/`), so that a case written once runs on the host, in
//! wasm and on the Cortex-M4F. Not published; `no_std`, no allocation.
//!
//! - [`Rng`]: the one seeded generator (SplitMix64).
//! - [`convert`]: `f64 ⇄ T` for scalars, vectors and colours.
//! - [`model`]: the rounding-error models the tests' tolerances are derived from.
//! - [`hand`]: the hand-derived reference cases, reported through [`hand::Report`].
//! - [`shade`]: a composition chosen by type, shaded once with the full models' signature.
//! - [`tiers`]: what the examples and benches that iterate the tier registry show of a tier.
//! - [`ulps`]: the spacing of `f32` at a real value, the measure of the faithful tier's bound.
//! - with the `std` feature, `checks` (what the fuzz targets assert), `codec` (the byte layout of a fuzz input and the seed corpus from
//!   `phong::edge`), `dd` (double-`f64` references: TwoSum, the length of a vector, `c^α`, `(1 − x)^α`) and
//!   `furnace` (the white-furnace models and their semi-analytic reference).
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
pub mod checks;
#[cfg(feature = "std")]
pub mod codec;
pub mod convert;
#[cfg(feature = "std")]
pub mod dd;
#[cfg(feature = "std")]
pub mod furnace;
pub mod hand;
pub mod model;
mod rng;
pub mod shade;
pub mod tiers;
pub mod ulps;

pub use rng::Rng;
