//! Linear RGB colours: reflectances and light intensities.

use crate::geometry::triple::triple;
use crate::math::Float;

/// A linear RGB triple: a reflectance (each channel in `[0, 1]`), a light intensity (each
/// channel finite and `≥ 0`) or a shaded result.
///
/// Distinct from [`Vec3`](crate::Vec3): a colour is not a direction. Every model in the crate
/// is applied to each channel independently; the arithmetic here is channel-wise.
///
/// ```
/// use phong::Rgb;
/// let c: Rgb<f32> = [1.0, 0.5, 0.25].into();
/// assert_eq!(c * Rgb::splat(2.0), Rgb::new(2.0, 1.0, 0.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::AnyBitPattern))]
#[repr(C)]
pub struct Rgb<T> {
    /// Red.
    pub r: T,
    /// Green.
    pub g: T,
    /// Blue.
    pub b: T,
}

triple!(Rgb { r, g, b }, "colour");

impl<T: Float> Rgb<T> {
    /// Black: `(0, 0, 0)`.
    pub const BLACK: Self = Self::splat(T::ZERO);
    /// White: `(1, 1, 1)`.
    pub const WHITE: Self = Self::splat(T::ONE);

    /// The largest channel.
    #[inline]
    #[must_use]
    pub fn max_channel(self) -> T {
        self.r.max(self.g).max(self.b)
    }

    /// The smallest channel.
    #[inline]
    #[must_use]
    pub fn min_channel(self) -> T {
        self.r.min(self.g).min(self.b)
    }
}

/// Channel-wise product, as in `Rd·Ld`. (`+ - /`, scalar operators, `Neg` and `Sum` are
/// shared with [`Vec3`](crate::Vec3).)
impl<T: Float> core::ops::Mul for Rgb<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.zip_map(o, |p, q| p * q)
    }
}
