//! phong's fuzz targets' checks: they live in the shared test support
//! (`phong_support::checks`), so the host tests run the same checks on crafted inputs.

pub use phong_support::checks::*;
