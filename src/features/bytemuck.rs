//! `bytemuck` interop (feature `bytemuck`): [`Vec3<T>`](crate::Vec3) and [`Rgb<T>`](crate::Rgb)
//! derive `bytemuck::Zeroable` and `bytemuck::AnyBitPattern` for every `T` that has them
//! (`f32`, `f64`), so a byte buffer (a mesh's normals, a GPU read-back) can be viewed as a slice
//! of them without copying: `bytemuck::cast_slice::<u8, Vec3<f32>>(bytes)`.
//!
//! Both types are `#[repr(C)]` with three fields of one type, so they have no padding and any
//! bit pattern is a valid value (a NaN component is a value, handled by every function as its
//! doc says).
//!
//! **Not `Pod`.** The crate is `#![forbid(unsafe_code)]`, and `bytemuck`'s `Pod` (and `NoUninit`)
//! derive refuses generic structs that are not `repr(transparent)`, since it cannot check their
//! padding; a hand-written `unsafe impl` is forbidden. So `Vec3`/`Rgb` cannot yet be cast *to*
//! bytes; see the crate's README for the choice this leaves.
//!
//! ```
//! # #[cfg(feature = "bytemuck")] {
//! use phong::Vec3;
//! let bytes: [u8; 12] = bytemuck::cast([0.0f32, 0.6, 0.8]);
//! let normals: &[Vec3<f32>] = bytemuck::cast_slice(&bytes);
//! assert_eq!(normals, &[Vec3::new(0.0, 0.6, 0.8)]);
//! # }
//! ```
