//! The crate's one error type, returned by constructors that validate their input.

use core::fmt;

/// Why a material, light or direction could not be built.
///
/// Returned only by constructors; evaluation functions never fail. Every variant that concerns
/// a value names the field and carries the offending value (widened to `f64`), and its
/// [`Display`](fmt::Display) message says both.
///
/// ```
/// use phong::{Error, Material};
/// let err = Material::<f32>::new([0.1; 3], [1.5, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
/// assert_eq!(err, Error::ReflectanceOutOfRange { field: "diffuse reflectance (r)", value: 1.5 });
/// assert_eq!(err.to_string(), "diffuse reflectance (r) is 1.5, outside [0, 1]");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A reflectance channel is outside `[0, 1]` or NaN.
    ReflectanceOutOfRange {
        /// Which reflectance and channel, e.g. `"diffuse reflectance (g)"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A light intensity channel is negative.
    NegativeIntensity {
        /// Which intensity and channel, e.g. `"specular intensity (b)"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A light intensity channel is infinite or NaN.
    NonFiniteIntensity {
        /// Which intensity and channel.
        field: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// The specular exponent is negative.
    NegativeExponent {
        /// The rejected value.
        value: f64,
    },
    /// The specular exponent is infinite or NaN.
    NonFiniteExponent {
        /// The rejected value.
        value: f64,
    },
    /// A direction was the zero vector, so it has no direction.
    ZeroVector,
    /// A direction or position had an infinite or NaN component.
    NonFiniteVector,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::ReflectanceOutOfRange { field, value } => {
                write!(f, "{field} is {value}, outside [0, 1]")
            }
            Error::NegativeIntensity { field, value } => {
                write!(f, "{field} is {value}, but must be at least 0")
            }
            Error::NonFiniteIntensity { field, value } => {
                write!(f, "{field} is {value}, but must be finite")
            }
            Error::NegativeExponent { value } => {
                write!(f, "specular exponent is {value}, but must be at least 0")
            }
            Error::NonFiniteExponent { value } => {
                write!(f, "specular exponent is {value}, but must be finite")
            }
            Error::ZeroVector => f.write_str("direction is the zero vector"),
            Error::NonFiniteVector => f.write_str("vector has an infinite or NaN component"),
        }
    }
}

impl core::error::Error for Error {}
