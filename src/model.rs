//! The full models `I = Ia + Id + Is`, composed by type.

use crate::lambert::{Clamped, Diffuse};
use crate::math::Float;
use crate::specular::{Incidence, Specular};
use crate::{BlinnPhong, Directional, Light, Material, Phong, Point, Rgb, Vec3};
use core::marker::PhantomData;

/// A full shading model, `I = Ia + Id + Is` per colour channel, composed by type from a
/// diffuse term `D` ([`Clamped`], [`TwoSided`](crate::TwoSided) or
/// [`NoDiffuse`](crate::NoDiffuse)) and a specular lobe `S` ([`Phong`], [`BlinnPhong`], each at a
/// precision tier, or [`NoSpecular`](crate::NoSpecular)).
///
/// For one light, with `n·l` from the given geometry:
/// - `Ia = Ra·La`;
/// - `Id = Rd·Ld·D(n·l)`;
/// - `Is = Rs·Ls·S(n, l, v)^α` where `n·l > 0`, and 0 where the light is below the surface
///   (`n·l ≤ 0`, or NaN) — also with two-sided diffuse.
///
/// **Several lights**: the intensities add, ambient included: `I = Σ_k (Ra·La_k + Id_k + Is_k)`.
/// Each light's ambient part counts once, independent of `n`; a scene-wide ambient is a light
/// with zero diffuse and specular intensity.
///
/// A term that is absent costs no evaluation and links no code: `Shader<Clamped, NoSpecular>`
/// evaluates no `pow` and no halfway vector. Over slices of normals, use the
/// [`batch`](crate::batch) entry points (`Shader::shade_directional_slice` and friends).
///
/// Preconditions: `n` and the directions in the [`Incidence`] unit length (not checked).
/// Total: for every input the result is finite, non-negative and at most
/// `Ra·La + Rd·Ld + Rs·Ls` per channel and light (the cosines are clamped to `[0, 1]`). A sum
/// that would exceed `T::MAX` (valid intensities near `T::MAX`, or many bright lights)
/// saturates at `T::MAX` instead of overflowing to `∞`.
///
/// Degenerate input: `n·l ≤ 0` or NaN (light below the surface, NaN or infinite directions)
/// gives `Ia` plus, for [`TwoSided`](crate::TwoSided), `Rd·Ld·|n·l|`; `l = −v` gives no
/// Blinn-Phong specular (zero `h`); at grazing the diffuse part is continuous, while the
/// specular cut at `n·l = 0` is a step of height `Rs·Ls·S(n, l, v)^α` (the bare lobe there,
/// which is 0 unless the viewer is near the grazing mirror direction); `α = 0` gives `Rs·Ls`
/// wherever `n·l > 0` and the lobe's cosine is positive.
///
/// ```
/// use phong::{BlinnPhong, Clamped, Light, Material, Shader, Vec3};
/// type Model = Shader<Clamped, BlinnPhong>;
/// let m = Material::<f32>::new([0.1; 3], [0.6, 0.2, 0.2], [0.3; 3], 400.0).unwrap();
/// let light = Light::new([0.2; 3], [1.0; 3], [1.0; 3]).unwrap();
/// let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8));
/// let inc = Model::prepare(l, v); // once per light: h does not depend on n
/// let i = Model::shade(&m, &light, &inc, Vec3::Z);
/// // Ia + Id + Is for the red channel: 0.1·0.2 + 0.6·0.8 + 0.3·1.
/// assert!((i.r - (0.02 + 0.48 + 0.3)).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct Shader<D = Clamped, S = BlinnPhong>(PhantomData<(D, S)>);

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The model as a value, for code that prefers `model.shade(…)` to `Model::shade(…)`.
    #[inline]
    #[must_use]
    pub const fn new() -> Self {
        Self(PhantomData)
    }

    /// The per-light geometry this model needs for unit `l` and `v`: with the halfway vector
    /// only if `S` reads it. For a directional light and a fixed viewer call it once per light.
    #[inline]
    #[must_use]
    pub fn prepare<T: Float>(l: Vec3<T>, v: Vec3<T>) -> Incidence<T> {
        Incidence::for_lobe::<S>(l, v)
    }

    /// `Ia + Id + Is` for one light with precomputed geometry, at unit normal `n`.
    ///
    /// Always inlined: it is the per-pixel body of every loop, and with the fast tier's
    /// polynomials it is large enough that the inliner would otherwise leave a call per pixel
    /// in the batch loops (measured: 25–70 ns per pixel instead of 6–7).
    #[inline(always)]
    #[must_use]
    pub fn shade<T: Float>(
        m: &Material<T>,
        light: &Light<T>,
        inc: &Incidence<T>,
        n: Vec3<T>,
    ) -> Rgb<T> {
        let n_dot_l = n.dot(inc.l());
        let ia = m.ambient.rgb() * light.ambient.rgb();
        let id = D::diffuse(m.diffuse, light.diffuse, n_dot_l);
        let sum = if S::PRESENT {
            let lobe = S::lobe_at(inc, n, m.exponent);
            // A select: no specular where the light is below the surface.
            let lobe = if n_dot_l > T::ZERO { lobe } else { T::ZERO };
            ia + id + m.specular.rgb() * light.specular.rgb() * lobe
        } else {
            ia + id
        };
        saturate(sum)
    }

    /// The sum over directional lights seen from a fixed viewer `v`, at unit normal `n`.
    ///
    /// Builds each light's [`Incidence`] on the call; to shade many normals, call
    /// [`Shader::prepare`] once per light and [`Shader::shade`] per normal instead.
    #[inline]
    #[must_use]
    pub fn shade_directional<T: Float>(
        m: &Material<T>,
        lights: &[Directional<T>],
        n: Vec3<T>,
        v: Vec3<T>,
    ) -> Rgb<T> {
        lights.iter().fold(Rgb::BLACK, |acc, d| {
            saturate(acc + Self::shade(m, &d.light, &Self::prepare(d.l(), v), n))
        })
    }

    /// The sum over point lights at surface point `p`, with unit normal `n` and unit `v`; each
    /// light's `l` (and `h`, if needed) is computed here. A light at `p` itself contributes only
    /// its ambient part.
    ///
    /// A plain loop, always inlined: the batch entry points call it per pixel, where an
    /// iterator `fold` stayed an out-of-line call (measured about 4× slower).
    #[inline(always)]
    #[must_use]
    pub fn shade_point<T: Float>(
        m: &Material<T>,
        lights: &[Point<T>],
        p: Vec3<T>,
        n: Vec3<T>,
        v: Vec3<T>,
    ) -> Rgb<T> {
        let mut acc = Rgb::BLACK;
        for pl in lights {
            acc = saturate(acc + Self::shade(m, &pl.light, &Self::prepare(pl.l_at(p), v), n));
        }
        acc
    }
}

/// Limits each channel of a sum of finite non-negative terms to `T::MAX` (an overflow to `+∞`
/// becomes `T::MAX`); a select per channel, so batch loops still vectorise.
#[inline]
pub(crate) fn saturate<T: Float>(i: Rgb<T>) -> Rgb<T> {
    i.map(saturate_channel)
}

/// [`saturate`] for one channel.
#[inline]
pub(crate) fn saturate_channel<T: Float>(c: T) -> T {
    if c <= T::MAX {
        c
    } else {
        T::MAX
    }
}

/// The full Phong model for one light, clamped diffuse, exact tier:
/// `Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0, v·r)^α`, with no specular where `n·l ≤ 0`.
///
/// `Shader::<Clamped, Phong>::shade` for a single light; see [`Shader`] for the rules and
/// degenerate cases.
///
/// ```
/// use phong::{phong, Light, Material, Vec3};
/// let m = Material::<f64>::new([0.0; 3], [0.5; 3], [0.5; 3], 10.0).unwrap();
/// let light = Light::white(1.0).unwrap();
/// let n = Vec3::Z;
/// // Light and viewer both along the normal: Lambert 1, mirror direction, so 0.5 + 0.5.
/// assert_eq!(phong(&m, &light, n, n, n), phong::Rgb::splat(1.0));
/// ```
#[inline]
#[must_use]
pub fn phong<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    type M = Shader<Clamped, Phong>;
    M::shade(m, light, &M::prepare(l, v), n)
}

/// The full Blinn-Phong model for one light, clamped diffuse, exact tier:
/// `Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0, n·h)^α`, with no specular where `n·l ≤ 0`.
///
/// `Shader::<Clamped, BlinnPhong>::shade` for a single light; the halfway vector is computed
/// on each call, so prefer [`Shader::prepare`] with many normals. See [`Shader`] for the rules.
///
/// ```
/// use phong::{blinn_phong, Light, Material, Rgb, Vec3};
/// let m = Material::<f32>::new([0.0; 3], [0.0; 3], [1.0; 3], 50.0).unwrap();
/// let light = Light::white(1.0).unwrap();
/// let below = Vec3::new(0.0, 0.6, -0.8);
/// assert_eq!(blinn_phong(&m, &light, Vec3::Z, below, below), Rgb::BLACK);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong<T: Float>(
    m: &Material<T>,
    light: &Light<T>,
    n: Vec3<T>,
    l: Vec3<T>,
    v: Vec3<T>,
) -> Rgb<T> {
    type M = Shader<Clamped, BlinnPhong>;
    M::shade(m, light, &M::prepare(l, v), n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Finish;

    /// Regression: valid intensities of `MAX` made `Ia + Id` overflow to `∞`.
    #[test]
    fn huge_intensities_saturate_instead_of_overflowing() {
        let m = Material::<f32>::with_finish([1.0; 3], [1.0; 3], [1.0; 3], Finish::Shiny).unwrap();
        let light = Light::new([f32::MAX; 3], [f32::MAX; 3], [f32::MAX; 3]).unwrap();
        let n = Vec3::Z;
        assert_eq!(phong(&m, &light, n, n, n), Rgb::splat(f32::MAX));
        assert_eq!(blinn_phong(&m, &light, n, n, n), Rgb::splat(f32::MAX));
        let sun = Directional::new(light, n).unwrap();
        let i = Shader::<Clamped, Phong>::shade_directional(&m, &[sun, sun], n, n);
        assert_eq!(i, Rgb::splat(f32::MAX));
        let lamp = Point::new(light, [0.0, 0.0, 1.0]).unwrap();
        let i = Shader::<Clamped, Phong>::shade_point(&m, &[lamp, lamp], Vec3::ZERO, n, n);
        assert_eq!(i, Rgb::splat(f32::MAX));
    }
}
