//! The physically based composition of a [`Shader`]: normalised BRDF × irradiance × `n·l`.
//! The rules (what a light's value means, where π goes, `Rd + Rs ≤ 1`) and a worked light loop
//! are in [`normalized`](crate::normalized).

use crate::lobes::specular::{Incidence, Specular};
use crate::math::Float;
use crate::normalized::lambert_normalization;
use crate::shading::model::saturate;
use crate::terms::lambert::Diffuse;
use crate::{Intensity, IntoVec3, Material, Rgb, Shader};

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// The normalised BRDF `f(l, v) = Rd/π + Rs·N(α)·S(n, l, v)^α` per channel, with the lobe's
    /// own factor `N` ([`Specular::normalization`]); the diffuse part is present unless
    /// `D` is [`NoDiffuse`](crate::NoDiffuse). No cosine and no cut: the BRDF itself,
    /// reciprocal in `l` and `v`.
    ///
    /// Finite and `≥ 0` for every input, at most `Rd/π + Rs·N(α)`. Preconditions: unit `n`
    /// and unit directions in `inc`.
    #[inline]
    #[must_use]
    pub fn brdf<T: Float>(
        m: &Material<T, S::Params<T>>,
        inc: &Incidence<T, S::Geometry>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let n = n.into_vec3();
        let fd = if D::PRESENT {
            m.diffuse.rgb() * lambert_normalization::<T>()
        } else {
            Rgb::BLACK
        };
        if S::PRESENT {
            let fs = S::normalization(m.lobe) * S::lobe_at(inc, n, m.lobe);
            saturate(fd + m.specular.rgb() * fs)
        } else {
            fd
        }
    }

    /// The radiance reflected towards `v` from one light of irradiance `e` (see
    /// [`normalized`](crate::normalized) for what `e` means and where π goes):
    /// `L_o = Rd/π·E·D(n·l) + Rs·N(α)·S(n, l, v)^α·E·max(0, n·l)`, that is `f · E · max(0, n·l)`
    /// for [`Clamped`](crate::Clamped) diffuse, with no light at all where `n·l ≤ 0` or NaN
    /// (two-sided diffuse keeps its `|n·l|` there, as in [`Shader::shade`]).
    ///
    /// Scale it by the light's visibility (and falloff, for a point light whose `e` is its
    /// intensity at distance 1) and sum over lights. Total: finite and `≥ 0`, saturating at
    /// `T::MAX`; per channel at most `(Rd/π + Rs·N(α))·E·(1 + 8u) + (E + 1)·η` (`u = ε/2`,
    /// `η = 2⁻¹⁴⁹` for `f32`, `2⁻¹⁰⁷⁴` for `f64`, the smallest subnormal): the formula's maximum
    /// plus the roundings of the products and the sum (eight of at most `u` each, with `N(α)`'s
    /// own), and where a product before the multiplication by `E` is subnormal its rounding of
    /// up to `η/2` absolute, which `E` scales (`Rs = 6·2⁻¹⁴⁹`, `α = 1`, `E = 10³⁰` reaches
    /// `1.047×` the formula's maximum), plus `η/2` where the result itself is subnormal
    /// (`E = 2⁻¹⁴⁹`: the result `2⁻¹⁴⁹` is above `(Rd/π + Rs·N(α))·E`, which no `f32` can
    /// represent).
    #[inline]
    #[must_use]
    pub fn radiance<T: Float>(
        m: &Material<T, S::Params<T>>,
        e: Intensity<T>,
        inc: &Incidence<T, S::Geometry>,
        n: impl IntoVec3<T>,
    ) -> Rgb<T> {
        let n = n.into_vec3();
        let n_dot_l = n.dot(inc.l());
        let e = e.rgb();
        let kd = if D::PRESENT {
            m.diffuse.rgb() * (lambert_normalization::<T>() * D::cosine(n_dot_l))
        } else {
            Rgb::BLACK
        };
        saturate(if S::PRESENT {
            let cos = n_dot_l.clamp01();
            let lobe = S::lobe_at(inc, n, m.lobe);
            let fs = S::normalization(m.lobe) * lobe * cos;
            let fs = if n_dot_l > T::ZERO { fs } else { T::ZERO };
            (kd + m.specular.rgb() * fs) * e
        } else {
            kd * e
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::albedo::{Frame, GaussLegendre, directional_albedo};
    use crate::{BlinnPhong, Clamped, Error, Intensity, Material, Phong, Shader, Specular, Vec3};

    /// The white furnace on the composed shader: with `Rd + Rs = 1` and `E = 1`, the reflected
    /// energy `∫ L_o(v) (n·v) dω_v / (n·l)` (the directional albedo) is at most 1, and exactly 1
    /// at normal incidence; computed by the crate's quadrature, which does not share the
    /// shader's code.
    #[test]
    #[cfg_attr(
        miri,
        ignore = "a quadrature sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn furnace_at_most_one_with_rd_plus_rs_one() {
        fn each<S: Specular>() {
            let gl = GaussLegendre::<48>::new();
            let n = Vec3::Z;
            for alpha in [1.0, 10.0, 100.0, 1000.0] {
                let m = Material::new([0.0; 3], [0.3; 3], [0.7; 3], alpha).unwrap();
                let m = m.energy_conserving().unwrap();
                let ms = m.for_lobe::<S>();
                let e = Intensity::new([1.0; 3]).unwrap();
                for theta in [0.0f64, 0.5, 1.0, 1.4] {
                    let l = Vec3::new(theta.sin(), 0.0, theta.cos());
                    // Diffuse and specular separately, each in its own frame.
                    let rho_d =
                        directional_albedo(&gl, n, l, Frame::Mirror { exponent: 0.0 }, |v| {
                            let inc = Shader::<Clamped, crate::NoSpecular>::prepare(l, v);
                            Shader::<Clamped, crate::NoSpecular>::radiance(&m, e, &inc, n).r / l.z
                        });
                    // The lobe's own frame (`Specular::albedo_frame`).
                    let rho_s = directional_albedo(&gl, n, l, S::albedo_frame(ms.lobe), |v| {
                        let inc = Shader::<crate::NoDiffuse, S>::prepare(l, v);
                        Shader::<crate::NoDiffuse, S>::radiance(&ms, e, &inc, n).r / l.z
                    });
                    let rho = rho_d + rho_s;
                    assert!(rho <= 1.0 + 1e-9, "α = {alpha}, θ = {theta}: {rho}");
                    assert!((rho_d - 0.3).abs() < 1e-9, "Lambert albedo is Rd: {rho_d}");
                    if theta == 0.0 {
                        assert!((rho - 1.0).abs() < 1e-9, "α = {alpha}: {rho}");
                    }
                }
            }
        }
        each::<Phong>();
        each::<BlinnPhong>();
    }

    #[test]
    fn brdf_and_radiance_agree_and_cut() {
        type M = Shader<Clamped, BlinnPhong>;
        let m = Material::<f64>::new([0.0; 3], [0.5; 3], [0.5; 3], 20.0).unwrap();
        let e = Intensity::new([2.0; 3]).unwrap();
        let n = Vec3::Z;
        let l = Vec3::new(0.6, 0.0, 0.8);
        let v = Vec3::new(-0.3, 0.1, 0.9).try_normalize().unwrap();
        let inc = M::prepare(l, v);
        let lo = M::radiance(&m, e, &inc, n).r;
        let want = M::brdf(&m, &inc, n).r * 2.0 * 0.8;
        assert!(
            (lo - want).abs() <= 4.0 * f64::EPSILON * want,
            "{lo} vs {want}"
        );
        let below = Vec3::new(0.6, 0.0, -0.8);
        assert_eq!(
            M::radiance(&m, e, &M::prepare(below, v), n),
            crate::Rgb::BLACK
        );
    }

    #[test]
    fn energy_rule_refuses_the_sum_above_one() {
        let bad = Material::<f64>::new([0.0; 3], [0.35; 3], [0.9; 3], 1.0).unwrap();
        assert_eq!(
            bad.energy_conserving(),
            Err(Error::EnergyNotConserved {
                field: "diffuse + specular reflectance (r)",
                value: crate::ErrorValue::F64(0.35 + 0.9)
            })
        );
        let ok = Material::<f32>::new([1.0; 3], [0.25, 0.5, 0.0], [0.75, 0.5, 1.0], 1.0).unwrap();
        assert!(ok.energy_conserving().is_ok());
    }
}
