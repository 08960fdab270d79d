//! A composition chosen by type, shaded once: what the tests and harnesses that go through every
//! composition call, with the full models' signature.

use phong::{Diffuse, Float, Light, Material, Rgb, Shader, Specular, Vec3};

/// `Shader<D, S>` for one light at one point: [`Shader::prepare`]`(l, v)`, then
/// [`Shader::shade`]. The signature of [`phong::phong`] (which is this for
/// `Shader<Clamped, Phong>`), for any composition: the material's exponent becomes the lobe's
/// parameters ([`Material::for_lobe`]).
///
/// ```
/// use phong::{Clamped, Light, Material, Phong, Vec3};
/// let m = Material::<f64>::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
/// let light = Light::white(1.0).unwrap();
/// let n = Vec3::Z;
/// let once = phong_support::shade::shade_once::<Clamped, Phong, f64>;
/// assert_eq!(once(&m, &light, n, n, n), phong::phong(&m, &light, n, n, n));
/// ```
#[must_use]
pub fn shade_once<D: Diffuse, S: Specular, T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    Shader::<D, S>::shade(&m.for_lobe::<S>(), light, &Shader::<D, S>::prepare(l, v), n)
}
