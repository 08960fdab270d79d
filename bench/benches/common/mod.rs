//! What `bench/benches/compose.rs` (criterion) and `examples/compose_table.rs` (a plain best-of-N
//! table) both measure: the scene, the buffers, and the ONE list of compositions, [`cases`].
//!
//! Every case has three forms: the scalar loop a user writes with [`Shader::shade`] (geometry
//! prepared once per light, pixel-outer), the array-of-structs batch entry point and the
//! struct-of-arrays one.
#![allow(dead_code)] // each includer uses part of it

use phong::batch::{Channels, Components};
use phong::precision::Fast;
use phong::{
    BlinnPhong, Clamped, Diffuse, DirectionalLight, Exact, Light, Material, NoDiffuse, NoSpecular,
    Phong, PointLight, Rgb, Shader, Specular, TwoSided, Vec3,
};
use std::hint::black_box;

/// Sides of the two images: 1024² sphere normals (12 MiB per buffer, beyond the caches) and a
/// 64×64 tile (48 KiB per buffer, in L2).
pub const BIG: usize = 1024;
pub const TILE: usize = 64;

pub struct Scene {
    pub m: Material<f32>,
    pub suns: [DirectionalLight<f32>; 4],
    pub bulbs: [PointLight<f32>; 4],
    pub v: Vec3<f32>,
    /// For the glam loop: the first sun's `l`, `h` and colours.
    pub glam: GlamScene,
}

pub struct GlamScene {
    pub l: glam::Vec3,
    pub h: glam::Vec3,
    pub ia: glam::Vec3,
    pub kd: glam::Vec3,
    pub ks: glam::Vec3,
    pub alpha: f32,
}

pub fn scene() -> Scene {
    let m = Material::new([0.1; 3], [0.8, 0.3, 0.2], [0.5; 3], 40.0).unwrap();
    let light = |a: f32, d: f32| Light::new([a; 3], [d; 3], [d; 3]).unwrap();
    let sun = |l: [f32; 3]| DirectionalLight::new(light(0.05, 0.8), l).unwrap();
    let bulb = |p: [f32; 3]| PointLight::new(light(0.05, 0.8), p).unwrap();
    let suns = [
        sun([-1.0, 1.0, 1.0]),
        sun([1.0, 0.5, 0.8]),
        sun([0.0, -1.0, 0.3]),
        sun([0.3, 0.2, 1.0]),
    ];
    let bulbs = [
        bulb([-2.0, 2.0, 3.0]),
        bulb([2.0, 1.0, 2.0]),
        bulb([0.0, -3.0, 1.0]),
        bulb([0.5, 0.5, 4.0]),
    ];
    let v = Vec3::Z;
    let g = |u: Vec3<f32>| glam::Vec3::new(u.x, u.y, u.z);
    let g3 = |c: Rgb<f32>| glam::Vec3::new(c.r, c.g, c.b);
    let (l0, li) = (g(suns[0].l()), suns[0].light);
    let glam = GlamScene {
        l: l0,
        h: (l0 + g(v)).normalize(),
        ia: g3(m.ambient.rgb() * li.ambient.rgb()),
        kd: g3(m.diffuse.rgb() * li.diffuse.rgb()),
        ks: g3(m.specular.rgb() * li.specular.rgb()),
        alpha: m.lobe.get(),
    };
    Scene {
        m,
        suns,
        bulbs,
        v,
        glam,
    }
}

/// Input and output buffers for one image: sphere normals in every layout, the unit-sphere
/// surface points as positions, and outputs.
pub struct Bufs {
    pub n: Vec<Vec3<f32>>,
    pub p: Vec<Vec3<f32>>,
    pub nx: Vec<f32>,
    pub ny: Vec<f32>,
    pub nz: Vec<f32>,
    pub px: Vec<f32>,
    pub py: Vec<f32>,
    pub pz: Vec<f32>,
    pub gn: Vec<glam::Vec3>,
    pub out: Vec<Rgb<f32>>,
    pub r: Vec<f32>,
    pub g: Vec<f32>,
    pub b: Vec<f32>,
    pub gout: Vec<glam::Vec3>,
}

impl Bufs {
    pub fn len(&self) -> usize {
        self.n.len()
    }
}

/// The normals of a unit sphere seen along `z`, one per pixel of a `side × side` image; pixels
/// outside the disc get the rim normal in their direction, so every normal is unit length.
pub fn sphere(side: usize) -> Bufs {
    let mut n = Vec::with_capacity(side * side);
    for row in 0..side {
        for col in 0..side {
            let x = (col as f32 + 0.5) / side as f32 * 2.0 - 1.0;
            let y = 1.0 - (row as f32 + 0.5) / side as f32 * 2.0;
            let r2 = x * x + y * y;
            let u = if r2 < 1.0 {
                Vec3::new(x, y, (1.0 - r2).sqrt())
            } else {
                Vec3::new(x, y, 0.0).normalize_or(Vec3::Z)
            };
            n.push(u);
        }
    }
    let p = n.clone();
    let len = n.len();
    Bufs {
        nx: n.iter().map(|u| u.x).collect(),
        ny: n.iter().map(|u| u.y).collect(),
        nz: n.iter().map(|u| u.z).collect(),
        px: p.iter().map(|u| u.x).collect(),
        py: p.iter().map(|u| u.y).collect(),
        pz: p.iter().map(|u| u.z).collect(),
        gn: n.iter().map(|u| glam::Vec3::new(u.x, u.y, u.z)).collect(),
        out: vec![Rgb::BLACK; len],
        r: vec![0.0; len],
        g: vec![0.0; len],
        b: vec![0.0; len],
        gout: vec![glam::Vec3::ZERO; len],
        n,
        p,
    }
}

/// One pass over a buffer.
pub type Run = fn(&Scene, &mut Bufs);

pub struct Case {
    pub name: &'static str,
    pub scalar: Run,
    pub aos: Run,
    pub soa: Run,
}

/// The compositions measured, in table order: the ONE list. A new tier is a new line, e.g.
/// `dir::<Clamped, BlinnPhong<Fast>, 1>("ambient + Lambert + Blinn-Phong (fast), 1 sun")`.
pub fn cases() -> Vec<Case> {
    vec![
        dir::<NoDiffuse, NoSpecular, 1>("ambient only, 1 sun"),
        dir::<Clamped, NoSpecular, 1>("ambient + Lambert, 1 sun"),
        dir::<TwoSided, NoSpecular, 1>("ambient + two-sided Lambert, 1 sun"),
        dir::<Clamped, BlinnPhong<Exact>, 1>("ambient + Lambert + Blinn-Phong (exact), 1 sun"),
        dir::<Clamped, BlinnPhong<Fast>, 1>("ambient + Lambert + Blinn-Phong (fast), 1 sun"),
        dir::<Clamped, Phong<Exact>, 1>("ambient + Lambert + Phong (exact), 1 sun"),
        dir::<Clamped, Phong<Fast>, 1>("ambient + Lambert + Phong (fast), 1 sun"),
        dir::<Clamped, NoSpecular, 4>("ambient + Lambert, 4 suns"),
        dir::<Clamped, BlinnPhong<Exact>, 4>("ambient + Lambert + Blinn-Phong (exact), 4 suns"),
        dir::<Clamped, BlinnPhong<Fast>, 4>("ambient + Lambert + Blinn-Phong (fast), 4 suns"),
        point::<Clamped, NoSpecular, 1>("ambient + Lambert, 1 point light"),
        point::<Clamped, BlinnPhong<Exact>, 1>("ambient + Lambert + Blinn-Phong (exact), 1 point"),
        point::<Clamped, BlinnPhong<Fast>, 1>("ambient + Lambert + Blinn-Phong (fast), 1 point"),
    ]
}

fn dir<D: Diffuse, S: Specular, const K: usize>(name: &'static str) -> Case {
    Case {
        name,
        scalar: dir_scalar::<D, S, K>,
        aos: dir_aos::<D, S, K>,
        soa: dir_soa::<D, S, K>,
    }
}

fn point<D: Diffuse, S: Specular, const K: usize>(name: &'static str) -> Case {
    Case {
        name,
        scalar: point_scalar::<D, S, K>,
        aos: point_aos::<D, S, K>,
        soa: point_soa::<D, S, K>,
    }
}

/// The scalar loop: prepare each light once, then shade pixel by pixel.
#[inline(never)]
pub fn dir_scalar<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.suns[..K]);
    let incs: [_; K] = core::array::from_fn(|k| Shader::<D, S>::prepare(lights[k].l(), s.v));
    for (o, &n) in b.out.iter_mut().zip(black_box(&b.n)) {
        *o = lights.iter().zip(&incs).fold(Rgb::BLACK, |acc, (d, inc)| {
            acc + Shader::<D, S>::shade(&m, &d.light, inc, n)
        });
    }
    black_box(&mut b.out);
}

#[inline(never)]
pub fn dir_aos<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.suns[..K]);
    Shader::<D, S>::shade_directional_slice(&m, lights, s.v, black_box(&b.n), &mut b.out);
    black_box(&mut b.out);
}

#[inline(never)]
pub fn dir_soa<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.suns[..K]);
    let n = Components::new(black_box(&b.nx), &b.ny, &b.nz);
    let out = Channels::new(&mut b.r, &mut b.g, &mut b.b);
    Shader::<D, S>::shade_directional_soa(&m, lights, s.v, n, out);
    black_box(&mut b.r);
}

#[inline(never)]
pub fn point_scalar<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.bulbs[..K]);
    for ((o, &p), &n) in b.out.iter_mut().zip(black_box(&b.p)).zip(&b.n) {
        *o = Shader::<D, S>::shade_point(&m, lights, s.v, p, n);
    }
    black_box(&mut b.out);
}

#[inline(never)]
pub fn point_aos<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.bulbs[..K]);
    Shader::<D, S>::shade_point_slice(&m, lights, s.v, black_box(&b.p), &b.n, &mut b.out);
    black_box(&mut b.out);
}

#[inline(never)]
pub fn point_soa<D: Diffuse, S: Specular, const K: usize>(s: &Scene, b: &mut Bufs) {
    let m = s.m.for_lobe::<S>();
    let lights = black_box(&s.bulbs[..K]);
    let p = Components::new(black_box(&b.px), &b.py, &b.pz);
    let n = Components::new(&b.nx, &b.ny, &b.nz);
    let out = Channels::new(&mut b.r, &mut b.g, &mut b.b);
    Shader::<D, S>::shade_point_soa(&m, lights, s.v, p, n, out);
    black_box(&mut b.r);
}

/// What a user would write with glam: `Vec3` everywhere, `f32::powf`, one sun, `h` prepared
/// once, ambient + clamped Lambert + Blinn-Phong with no specular below the surface.
#[inline(never)]
pub fn glam_blinn_phong(s: &Scene, b: &mut Bufs) {
    let g = black_box(&s.glam);
    for (o, &n) in b.gout.iter_mut().zip(black_box(&b.gn)) {
        let n_dot_l = n.dot(g.l).max(0.0);
        let spec = if n_dot_l > 0.0 {
            n.dot(g.h).max(0.0).powf(g.alpha)
        } else {
            0.0
        };
        *o = g.ia + g.kd * n_dot_l + g.ks * spec;
    }
    black_box(&mut b.gout);
}

/// The roof: copying the normals (SoA, 12 bytes per pixel) to the outputs, the same bytes
/// read and written as a shading pass.
#[inline(never)]
pub fn copy(_: &Scene, b: &mut Bufs) {
    b.r.copy_from_slice(black_box(&b.nx));
    b.g.copy_from_slice(&b.ny);
    b.b.copy_from_slice(&b.nz);
    black_box(&mut b.r);
}
