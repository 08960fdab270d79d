//! The check of a colour's three channels, written once for reflectances, intensities and the
//! energy rule: each channel in order r, g, b, the first failure named by quantity and channel.

use crate::math::Float;
use crate::{Error, Rgb};

/// `["<what> (r)", "<what> (g)", "<what> (b)"]`: the field names of one colour's channels, so
/// that an error names both the quantity and the channel.
macro_rules! channel_names {
    ($what:literal) => {
        [
            concat!($what, " (r)"),
            concat!($what, " (g)"),
            concat!($what, " (b)"),
        ]
    };
}
pub(crate) use channel_names;

/// `Ok` if `check` accepts every channel of `rgb` (called with the value and its field name,
/// in order r, g, b); the first error otherwise.
pub(crate) fn check_channels<T: Float>(
    rgb: Rgb<T>,
    fields: &[&'static str; 3],
    check: impl Fn(T, &'static str) -> Result<(), Error>,
) -> Result<(), Error> {
    for (value, &field) in rgb.to_array().into_iter().zip(fields) {
        check(value, field)?;
    }
    Ok(())
}
