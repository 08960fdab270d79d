//! The ambient term.

use crate::math::Float;
use crate::{Intensity, Reflectance, Rgb};

/// The ambient term `Ia = Ra·La`, per channel.
///
/// Independent of every direction. Always finite and in `[0, La]` per channel, since `Ra` is
/// validated to `[0, 1]` and `La` to finite `≥ 0` (a product of two huge intensities cannot
/// arise: `Ra ≤ 1`). Exact up to one rounding per channel.
///
/// ```
/// use phong::{ambient, Intensity, Reflectance, Rgb};
/// let ra = Reflectance::new([0.5f32, 0.25, 0.0]).unwrap();
/// let la = Intensity::new([0.2f32, 0.2, 0.2]).unwrap();
/// assert_eq!(ambient(ra, la), Rgb::new(0.1, 0.05, 0.0));
/// ```
#[inline]
#[must_use]
pub fn ambient<T: Float>(ra: Reflectance<T>, la: Intensity<T>) -> Rgb<T> {
    ra.rgb() * la.rgb()
}
