//! Batch forms of the light loops with a visibility (shadow) factor per light and pixel.

use crate::lobes::specular::Specular;
use crate::math::Float;
use crate::scene::attenuation::Attenuation;
use crate::shading::gbuffer::{self, PixelMajor, Visibility};
use crate::shading::lanes::{self, Unread};
use crate::terms::lambert::Diffuse;
use crate::{DirectionalLight, Material, PointLight, Rgb, Shader, Vec3};

impl<D: Diffuse, S: Specular> Shader<D, S> {
    /// [`Shader::shade_directional_visible`] for every normal: `out[i]` shades `normals[i]`
    /// with the visibility factors `visibility[i·k .. (i + 1)·k]`, `k = lights.len()` (pixel
    /// by pixel, each pixel's factors in light order, as a shadow pass writes them).
    ///
    /// Processes `len = min(normals.len(), out.len(), visibility.len() / k)` pixels (all of
    /// `min(normals.len(), out.len())` when there are no lights), leaves the rest of `out`
    /// untouched and returns `len`; never panics. Bit-equal to
    /// [`Shader::shade_directional_visible`] per pixel.
    ///
    /// ```
    /// use phong::{Clamped, DirectionalLight, Light, Material, NoSpecular, Rgb, Shader, Vec3};
    /// type Matte = Shader<Clamped, NoSpecular>;
    /// let m = Material::<f32>::new([0.0; 3], [1.0; 3], [0.0; 3], 1.0)?;
    /// let sun = DirectionalLight::new(Light::white(1.0)?, [0.0, 0.0, 1.0])?;
    /// let mut out = [Rgb::BLACK; 2];
    /// // The first pixel lit, the second in shadow.
    /// Matte::shade_directional_visible_slice(&m, &[sun], Vec3::Z, &[Vec3::Z; 2], &[1.0, 0.0], &mut out);
    /// assert_eq!(out, [Rgb::WHITE, Rgb::BLACK]);
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn shade_directional_visible_slice<T: Float>(
        m: &Material<T, S::Params<T>>,
        lights: &[DirectionalLight<T>],
        v: Vec3<T>,
        normals: &[Vec3<T>],
        visibility: &[T],
        out: &mut [Rgb<T>],
    ) -> usize {
        let vis = PixelMajor {
            vis: visibility,
            k: lights.len(),
        };
        let len = normals.len().min(out.len()).min(vis.len(lights.len()));
        let mut out = lanes::AosOut(&mut out[..len]);
        let kernel = gbuffer::directional::<T, D, S, _>(m, v, vis);
        lanes::run(
            &kernel,
            lights,
            &lanes::Aos(normals),
            &Unread,
            &mut out,
            len,
        );
        len
    }

    /// [`Shader::shade_point_visible`] for every surface point: `out[i]` shades
    /// `positions[i]`, `normals[i]` with the factors `visibility[i·k .. (i + 1)·k]`,
    /// `k = lights.len()`. Processes `len = min(positions.len(), normals.len(), out.len(),
    /// visibility.len() / k)` (no visibility limit without lights), leaves the rest of `out`
    /// untouched, returns `len`; never panics. Bit-equal to [`Shader::shade_point_visible`]
    /// per point.
    pub fn shade_point_visible_slice<T: Float, A: Attenuation<T>>(
        m: &Material<T, S::Params<T>>,
        lights: &[PointLight<T, A>],
        v: Vec3<T>,
        positions: &[Vec3<T>],
        normals: &[Vec3<T>],
        visibility: &[T],
        out: &mut [Rgb<T>],
    ) -> usize {
        let vis = PixelMajor {
            vis: visibility,
            k: lights.len(),
        };
        let len = positions.len().min(normals.len()).min(out.len());
        let len = len.min(vis.len(lights.len()));
        let mut out = lanes::AosOut(&mut out[..len]);
        let kernel = gbuffer::point::<T, A, D, S, _>(m, v, vis);
        lanes::run(
            &kernel,
            lights,
            &lanes::Aos(normals),
            &lanes::Aos(positions),
            &mut out,
            len,
        );
        len
    }
}

#[cfg(test)]
mod tests {
    use crate::{
        BlinnPhong, Clamped, DirectionalLight, InverseSquare, Light, Material, PointLight, Rgb,
        Shader, Vec3,
    };

    #[test]
    fn bit_equal_to_the_scalar_visible_forms() {
        type M = Shader<Clamped, BlinnPhong>;
        let m = Material::<f32>::new([0.1; 3], [0.6, 0.4, 0.2], [0.3; 3], 50.0).unwrap();
        let l = Light::new([0.05; 3], [1.0; 3], [1.0; 3]).unwrap();
        let dirs = [
            DirectionalLight::new(l, [0.2, 0.1, 1.0]).unwrap(),
            DirectionalLight::new(l, [-1.0, 0.3, 0.5]).unwrap(),
        ];
        let pts = [
            PointLight::new(l, [0.5, 1.0, 2.0])
                .unwrap()
                .with_attenuation(InverseSquare),
            PointLight::new(l, [-1.0, 0.0, 1.0])
                .unwrap()
                .with_attenuation(InverseSquare),
        ];
        let mut ns = [Vec3::ZERO; 16];
        for (i, n) in ns.iter_mut().enumerate() {
            let t = i as f64 * 0.4;
            *n = Vec3::new((t.sin() * 0.6) as f32, (t.cos() * 0.6) as f32, 0.8);
        }
        let ps = ns.map(|n| n * 0.3);
        let mut vis = [0.0f32; 32];
        for (i, w) in vis.iter_mut().enumerate() {
            *w = [1.0, 0.0, 0.5, 0.25][i % 4];
        }
        let v = Vec3::Z;
        let bits = |c: Rgb<f32>| c.to_array().map(f32::to_bits);
        let mut out = [Rgb::BLACK; 16];
        assert_eq!(
            M::shade_directional_visible_slice(&m, &dirs, v, &ns, &vis, &mut out),
            16
        );
        for i in 0..16 {
            let want = M::shade_directional_visible(&m, &dirs, v, ns[i], &vis[2 * i..2 * i + 2]);
            assert_eq!(bits(out[i]), bits(want));
        }
        assert_eq!(
            M::shade_point_visible_slice(&m, &pts, v, &ps, &ns, &vis, &mut out),
            16
        );
        for i in 0..16 {
            let want = M::shade_point_visible(&m, &pts, v, ps[i], ns[i], &vis[2 * i..2 * i + 2]);
            assert_eq!(bits(out[i]), bits(want));
        }
        // Too few factors: only the pixels that have all of theirs are shaded.
        assert_eq!(
            M::shade_directional_visible_slice(&m, &dirs, v, &ns, &vis[..5], &mut out),
            2
        );
        assert_eq!(
            M::shade_point_visible_slice(&m, &[] as &[PointLight<f32>], v, &ps, &ns, &[], &mut out),
            16
        );
        assert_eq!(out[0], Rgb::BLACK);
    }
}
