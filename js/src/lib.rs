//! `phong` for JavaScript: the crate's Lambert, Phong and Blinn-Phong shading as JavaScript
//! classes (`Material`, `DirectionalLight`, `PointLight`, `Lights`, `Shader`), built for
//! `wasm32-unknown-unknown` and turned into an npm package with TypeScript types by
//! `wasm-bindgen` (see `build.sh` and `README.md`).
//!
//! [`engine`] is the plain-Rust half (run natively by the case generator, so the JavaScript
//! tests can compare bit patterns); `bindings` holds the wasm-bindgen wrappers. This crate is
//! separate from `phong`, which forbids `unsafe` code and uses no `std`.

mod bindings;
pub mod engine;
