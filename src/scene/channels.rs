//! The check of a colour's three channels, written once for reflectances, intensities and the
//! energy rule: each channel in order r, g, b, the first failure named by quantity and channel;
//! and the items the validated colours ([`Reflectance`](crate::Reflectance),
//! [`Intensity`](crate::Intensity)) share.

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

/// The items a validated colour `$name<T>(Rgb<T>)` shares: `named` (the check of
/// [`check_channels`] by `$check`, with `−0` stored as `+0`), the accessor `rgb`, the
/// constructor behind the compile-time checked macro `$mac`, and the conversion to [`Rgb`].
macro_rules! validated_rgb {
    ($name:ident, $check:expr, $mac:literal) => {
        impl<T: Float> $name<T> {
            fn named(rgb: Rgb<T>, fields: &[&'static str; 3]) -> Result<Self, Error> {
                crate::scene::channels::check_channels(rgb, fields, $check)?;
                Ok(Self(rgb.map(|c| c + T::ZERO)))
            }

            /// The channels.
            #[inline]
            #[must_use]
            pub fn rgb(self) -> Rgb<T> {
                self.0
            }

            #[doc = concat!("For [`", $mac, "!`](crate::", $mac, "!), which has checked the")]
            /// channels at compile time. Not part of the API: the type is built through a checking
            /// constructor.
            #[doc(hidden)]
            #[inline]
            #[must_use]
            pub const fn __checked_at_compile_time(rgb: Rgb<T>) -> Self {
                Self(rgb)
            }
        }

        impl<T: Float> From<$name<T>> for Rgb<T> {
            #[inline]
            fn from(x: $name<T>) -> Self {
                x.0
            }
        }
    };
}
pub(crate) use validated_rgb;
