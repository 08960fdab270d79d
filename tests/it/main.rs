//! The integration tests, one binary (one link, and `cargo test` runs them all on every core
//! at once): one module per file. `cargo test --test it <module>::` runs one of them.

mod bounds;
mod claims;
mod conversion;
mod coverage;
mod edge_cases;
mod errors;
mod faithful;
mod features;
mod furnace;
mod gbuffer_scene;
mod geometry;
mod kernel_bits;
mod kit;
mod near_mirror;
mod near_mirror_f64;
mod precision;
// The property tests use the crate's strategies, behind its `proptest` feature.
#[cfg(feature = "proptest")]
mod properties;
mod reference;
mod regressions;
mod tight_bounds;
