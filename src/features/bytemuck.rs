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

#[cfg(test)]
mod tests {
    use crate::{Rgb, Vec3};

    #[test]
    fn zeroed_is_zero() {
        assert_eq!(<Vec3<f64> as bytemuck::Zeroable>::zeroed(), Vec3::ZERO);
        assert_eq!(<Rgb<f32> as bytemuck::Zeroable>::zeroed(), Rgb::BLACK);
    }

    #[test]
    fn casts_from_floats_keep_component_order() {
        let floats = [1.0f32, 2.0, 3.0, -0.0, f32::NAN, f32::INFINITY];
        let vs: &[Vec3<f32>] = bytemuck::cast_slice(&floats);
        assert_eq!(vs.len(), 2);
        assert_eq!(vs[0], Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(vs[1].x.to_bits(), (-0.0f32).to_bits());
        assert!(vs[1].y.is_nan() && vs[1].z == f32::INFINITY);
        let cs: &[Rgb<f64>] = bytemuck::cast_slice(&[0.5f64, 0.25, 0.125]);
        assert_eq!(cs, &[Rgb::new(0.5, 0.25, 0.125)]);
        // A length that is not a multiple of the element size is an error, not a panic.
        let bytes = [0u8; 13];
        assert!(bytemuck::try_cast_slice::<u8, Vec3<f32>>(&bytes).is_err());
    }
}
