//! The crate's one error type, returned by constructors that validate their input.

use crate::math::Float;
use core::fmt;

/// Why a material, light or direction could not be built.
///
/// Returned only by constructors; evaluation functions never fail. Every variant names the
/// field and carries the offending value (a vector error: all three components) in the type it
/// was given in ([`ErrorValue`]), and its [`Display`](fmt::Display) message says both, each
/// number in its shortest round-trip form (`1.1`, not the `1.100000023841858` of an `f32`
/// widened to `f64`).
///
/// ```
/// use phong::{Error, ErrorValue, Material};
/// let err = Material::<f32>::new([0.1; 3], [1.1, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
/// assert_eq!(err, Error::ReflectanceOutOfRange { field: "diffuse reflectance (r)", value: ErrorValue::F32(1.1) });
/// assert_eq!(err.to_string(), "diffuse reflectance (r) is 1.1, outside [0, 1]");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A reflectance channel is outside `[0, 1]` or NaN.
    ReflectanceOutOfRange {
        /// Which reflectance and channel, e.g. `"diffuse reflectance (g)"`.
        field: &'static str,
        /// The rejected value.
        value: ErrorValue,
    },
    /// A light intensity channel is negative.
    NegativeIntensity {
        /// Which intensity and channel, e.g. `"specular intensity (b)"`, or
        /// `"white light intensity"` for [`Light::white`](crate::Light::white).
        field: &'static str,
        /// The rejected value.
        value: ErrorValue,
    },
    /// A light intensity channel is infinite or NaN.
    NonFiniteIntensity {
        /// Which intensity and channel.
        field: &'static str,
        /// The rejected value.
        value: ErrorValue,
    },
    /// The specular exponent is negative.
    NegativeExponent {
        /// The rejected value.
        value: ErrorValue,
    },
    /// The specular exponent is infinite or NaN.
    NonFiniteExponent {
        /// The rejected value.
        value: ErrorValue,
    },
    /// An attenuation coefficient is negative, infinite or NaN.
    InvalidAttenuation {
        /// Which coefficient, e.g. `"attenuation (linear)"`.
        field: &'static str,
        /// The rejected value.
        value: ErrorValue,
    },
    /// A spot light's cone angles are not `0 ≤ inner ≤ outer ≤ π` (or NaN).
    InvalidCone {
        /// The rejected inner angle, in radians.
        inner: ErrorValue,
        /// The rejected outer angle, in radians.
        outer: ErrorValue,
    },
    /// A material's `Rd + Rs` exceeds 1 in a channel, so its normalised BRDF would reflect more
    /// energy than it receives.
    EnergyNotConserved {
        /// Which channel, e.g. `"diffuse + specular reflectance (g)"`.
        field: &'static str,
        /// The sum `Rd + Rs`.
        value: ErrorValue,
    },
    /// A direction was the zero vector (`(±0, ±0, ±0)`), so it has no direction.
    ZeroVector {
        /// Which vector: `"direction towards the directional light"`, or `"vector"` from
        /// [`Vec3::try_normalize`](crate::Vec3::try_normalize).
        field: &'static str,
        /// The rejected vector's components `x`, `y`, `z`.
        vector: [ErrorValue; 3],
    },
    /// A direction or position had an infinite or NaN component.
    NonFiniteVector {
        /// Which vector: `"direction towards the directional light"`, `"position of the point
        /// light"`, or `"vector"` from [`Vec3::try_normalize`](crate::Vec3::try_normalize).
        field: &'static str,
        /// The rejected vector's components `x`, `y`, `z`.
        vector: [ErrorValue; 3],
    },
}

impl Error {
    /// The same error about another field (a constructor saying which vector it was given).
    pub(crate) fn for_field(self, name: &'static str) -> Self {
        match self {
            Error::ZeroVector { vector, .. } => Error::ZeroVector {
                field: name,
                vector,
            },
            Error::NonFiniteVector { vector, .. } => Error::NonFiniteVector {
                field: name,
                vector,
            },
            other => other,
        }
    }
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
            Error::InvalidAttenuation { field, value } => {
                write!(f, "{field} is {value}, but must be finite and at least 0")
            }
            Error::InvalidCone { inner, outer } => write!(
                f,
                "spot cone angles are {inner} and {outer} rad, but must satisfy 0 ≤ inner ≤ outer ≤ π"
            ),
            Error::EnergyNotConserved { field, value } => {
                write!(
                    f,
                    "{field} is {value}, above 1: the material would create energy"
                )
            }
            Error::ZeroVector {
                field,
                vector: [x, y, z],
            } => write!(
                f,
                "{field} is ({x}, {y}, {z}), the zero vector, which has no direction"
            ),
            Error::NonFiniteVector {
                field,
                vector: [x, y, z],
            } => write!(f, "{field} is ({x}, {y}, {z}), but must be finite"),
        }
    }
}

impl core::error::Error for Error {}

/// A number an [`Error`] rejected, in the float type it was given in.
///
/// [`Display`](fmt::Display) prints it in its own type's shortest round-trip form (the fewest
/// digits that read back as the same `f32` or `f64`: an `f32` `1.1` prints `1.1`), in
/// scientific notation for magnitudes below `1e-5` (every subnormal: the smallest `f64` prints
/// `5e-324`) or at least `1e16` (`f32::MAX` prints `3.4028235e38`); `0`, `-0`, `inf`, `-inf`
/// and `NaN` as such.
///
/// ```
/// use phong::ErrorValue;
/// assert_eq!(ErrorValue::F32(1.1).to_string(), "1.1");
/// assert_eq!(ErrorValue::F64(f64::from_bits(1)).to_string(), "5e-324");
/// assert_eq!(ErrorValue::F32(1.1).to_f64(), f64::from(1.1f32));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ErrorValue {
    /// An `f32` value.
    F32(f32),
    /// An `f64` value.
    F64(f64),
}

impl ErrorValue {
    /// The value in `T`'s own variant (`T` is `f32` or `f64`).
    pub(crate) fn of<T: Float>(x: T) -> Self {
        if T::EPSILON.to_f64() == f64::from(f32::EPSILON) {
            // Exact: `x` is an `f32`, widened and narrowed back.
            Self::F32(x.to_f64() as f32)
        } else {
            Self::F64(x.to_f64())
        }
    }

    /// The three components of a vector.
    pub(crate) fn of3<T: Float>(v: crate::Vec3<T>) -> [Self; 3] {
        v.to_array().map(Self::of)
    }

    /// The value widened to `f64` (exact).
    #[must_use]
    pub fn to_f64(self) -> f64 {
        match self {
            Self::F32(x) => f64::from(x),
            Self::F64(x) => x,
        }
    }
}

impl fmt::Display for ErrorValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let wide = self.to_f64().abs();
        let scientific = wide != 0.0 && wide.is_finite() && !(1e-5..1e16).contains(&wide);
        match (*self, scientific) {
            (Self::F32(x), true) => write!(f, "{x:e}"),
            (Self::F32(x), false) => write!(f, "{x}"),
            (Self::F64(x), true) => write!(f, "{x:e}"),
            (Self::F64(x), false) => write!(f, "{x}"),
        }
    }
}
