//! Kernels shared by `bench/benches/tiers.rs` and `pictures/src/bin/tradeoff.rs`, so the benchmark and the
//! table time the same loops.
#![allow(dead_code)]

use micromath::F32Ext;
use phong::precision::Pow;
use phong::{BlinnPhong, Exponent, Rgb, Vec3, halfway, lambert};

pub const LEN: usize = 4096;

/// Cosines with `c^α` uniform in (0, 1]: `c = u^(1/α)`.
pub fn cosines(alpha: f32) -> Vec<f32> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..LEN)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let u = ((s >> 40) as f64 + 1.0) / (1u64 << 24) as f64;
            u.powf(1.0 / f64::from(alpha)) as f32
        })
        .collect()
}

#[inline(never)]
pub fn tier<P: Pow>(c: &[f32], alpha: Exponent<f32>, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = P::pow(c, alpha);
    }
}

#[inline(never)]
pub fn std_powf(c: &[f32], alpha: f32, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = c.powf(alpha);
    }
}

#[inline(never)]
pub fn libm_powf(c: &[f32], alpha: f32, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = libm::powf(c, alpha);
    }
}

#[inline(never)]
pub fn micromath_powf(c: &[f32], alpha: f32, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = F32Ext::powf(c, alpha);
    }
}

pub const SIDE: usize = 1024;

/// Unit normals of a sphere filling a 1024² buffer; outside the disc, the silhouette's
/// horizontal normal (grazing: no highlight).
pub fn sphere_normals() -> Vec<[f32; 3]> {
    let mut v = Vec::with_capacity(SIDE * SIDE);
    for j in 0..SIDE {
        for i in 0..SIDE {
            let x = (i as f64 + 0.5) / SIDE as f64 * 2.0 - 1.0;
            let y = 1.0 - (j as f64 + 0.5) / SIDE as f64 * 2.0;
            let r2 = x * x + y * y;
            let n = if r2 < 1.0 {
                [x, y, (1.0 - r2).sqrt()]
            } else {
                let r = r2.sqrt();
                [x / r, y / r, 0.0]
            };
            v.push([n[0] as f32, n[1] as f32, n[2] as f32]);
        }
    }
    v
}

/// The scene: ambient, diffuse and specular colours (reflectance × light), `l`, `v`, `h`.
pub struct Scene {
    pub ambient: [f32; 3],
    pub diffuse: [f32; 3],
    pub specular: [f32; 3],
    pub l: [f32; 3],
    pub h: [f32; 3],
    pub alpha: f32,
}

pub fn scene() -> Scene {
    let l = Vec3::new(-0.4f32, 0.5, 0.768_115).normalize_or(Vec3::Z);
    let v = Vec3::Z;
    let h = halfway(l, v);
    Scene {
        ambient: [0.05, 0.02, 0.02],
        diffuse: [0.7, 0.1, 0.1],
        specular: [0.5, 0.5, 0.5],
        l: l.to_array(),
        h: h.to_array(),
        alpha: 100.0,
    }
}

/// One pixel's diffuse cosine and specular lobe (0 where the light is below the surface).
#[inline(always)]
pub fn pixel<P: Pow>(n: Vec3<f32>, l: Vec3<f32>, h: Vec3<f32>, alpha: Exponent<f32>) -> (f32, f32) {
    let d = lambert(n, l);
    let spec = BlinnPhong::<P>::lobe(n, h, alpha);
    (d, if d > 0.0 { spec } else { 0.0 })
}

/// Whole-buffer Blinn-Phong with the crate's lobe at tier `P`, written for the vectoriser:
/// normals are taken 8 at a time into lane arrays (structure of arrays), each lane runs the
/// same straight-line code (selects, no early exits), and the colours are written back.
#[inline(never)]
pub fn shade_crate<P: Pow>(s: &Scene, normals: &[Vec3<f32>], out: &mut [Rgb<f32>]) {
    const W: usize = 8;
    let (ka, kd, ks) = (
        Rgb::from(s.ambient),
        Rgb::from(s.diffuse),
        Rgb::from(s.specular),
    );
    let (l, h) = (Vec3::from(s.l), Vec3::from(s.h));
    let alpha = Exponent::new(s.alpha).unwrap();
    let mut oc = out.chunks_exact_mut(W);
    let mut nc = normals.chunks_exact(W);
    for (o, n) in (&mut oc).zip(&mut nc) {
        let (mut x, mut y, mut z) = ([0.0f32; W], [0.0f32; W], [0.0f32; W]);
        for i in 0..W {
            (x[i], y[i], z[i]) = (n[i].x, n[i].y, n[i].z);
        }
        let (mut d, mut sp) = ([0.0f32; W], [0.0f32; W]);
        for i in 0..W {
            (d[i], sp[i]) = pixel::<P>(Vec3::new(x[i], y[i], z[i]), l, h, alpha);
        }
        for i in 0..W {
            o[i] = ka + kd * d[i] + ks * sp[i];
        }
    }
    for (o, &n) in oc.into_remainder().iter_mut().zip(nc.remainder()) {
        let (d, sp) = pixel::<P>(n, l, h, alpha);
        *o = ka + kd * d + ks * sp;
    }
}

/// The loop a user would write with glam and the platform's `powf`.
#[inline(never)]
pub fn shade_glam(s: &Scene, normals: &[glam::Vec3], out: &mut [glam::Vec3]) {
    let (ka, kd, ks) = (
        glam::Vec3::from(s.ambient),
        glam::Vec3::from(s.diffuse),
        glam::Vec3::from(s.specular),
    );
    let (l, h) = (glam::Vec3::from(s.l), glam::Vec3::from(s.h));
    for (o, &n) in out.iter_mut().zip(normals) {
        let d = n.dot(l).max(0.0);
        let spec = if d > 0.0 {
            n.dot(h).max(0.0).powf(s.alpha)
        } else {
            0.0
        };
        *o = ka + kd * d + ks * spec;
    }
}

#[inline(never)]
pub fn copy_roof(normals: &[glam::Vec3], out: &mut [glam::Vec3]) {
    out.copy_from_slice(normals);
}

/// `(1 − x)^α` over a slice, at tier `P` (the near-mirror form).
#[inline(never)]
pub fn one_minus<P: Pow>(x: &[f32], alpha: Exponent<f32>, out: &mut [f32]) {
    for (o, &x) in out.iter_mut().zip(x) {
        *o = P::pow_one_minus(x, alpha);
    }
}

/// The same scene for the crate's batch API: material, one directional light (intensities 1).
pub fn soa_scene(s: &Scene) -> (phong::Material<f32>, phong::DirectionalLight<f32>) {
    let m = phong::Material::new(s.ambient, s.diffuse, s.specular, s.alpha).unwrap();
    let light = phong::Light::new([1.0f32; 3], [1.0; 3], [1.0; 3]).unwrap();
    (m, phong::DirectionalLight::new(light, s.l).unwrap())
}

/// Whole-buffer Blinn-Phong through the crate's struct-of-arrays batch at the default tier:
/// `Shader<Clamped, BlinnPhong>::shade_directional_soa` (what a user gets without choosing).
#[inline(never)]
pub fn shade_soa_default(
    m: &phong::Material<f32>,
    d: &phong::DirectionalLight<f32>,
    n: [&[f32]; 3],
    out: [&mut [f32]; 3],
) {
    use phong::batch::{Channels, Components};
    let [r, g, b] = out;
    phong::Shader::<phong::Clamped, BlinnPhong>::shade_directional_soa(
        m,
        core::slice::from_ref(d),
        Vec3::Z,
        Components::new(n[0], n[1], n[2]),
        Channels::new(r, g, b),
    );
}
