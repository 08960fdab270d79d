//! `f64 ⇄ T` for scalars, vectors and colours: `to_f64` is exact, `from_f64` rounds to nearest.

use phong::{Float, Rgb, Vec3};

/// `(x, y, z)` rounded to `T`.
#[must_use]
pub fn v3<T: Float>(x: f64, y: f64, z: f64) -> Vec3<T> {
    Vec3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z))
}

/// `(r, g, b)` rounded to `T`.
#[must_use]
pub fn rgb<T: Float>(r: f64, g: f64, b: f64) -> Rgb<T> {
    Rgb::new(T::from_f64(r), T::from_f64(g), T::from_f64(b))
}

/// A vector rounded to `T`.
#[must_use]
pub fn vec_from_f64<T: Float>(v: Vec3<f64>) -> Vec3<T> {
    v3(v.x, v.y, v.z)
}

/// A vector widened to `f64` (exact).
#[must_use]
pub fn vec_to_f64<T: Float>(v: Vec3<T>) -> Vec3<f64> {
    Vec3::new(v.x.to_f64(), v.y.to_f64(), v.z.to_f64())
}

/// A colour widened to `f64` (exact).
#[must_use]
pub fn rgb_to_f64<T: Float>(c: Rgb<T>) -> Rgb<f64> {
    Rgb::new(c.r.to_f64(), c.g.to_f64(), c.b.to_f64())
}

/// A colour rounded to `T`.
#[must_use]
pub fn rgb_from_f64<T: Float>(c: Rgb<f64>) -> Rgb<T> {
    rgb(c.r, c.g, c.b)
}
