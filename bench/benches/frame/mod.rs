//! What `bench/benches/frame.rs` (criterion) and `examples/pow_count.rs` (instructions per pixel
//! under callgrind) both run: a frame of sphere normals and positions, one scene, and the ONE
//! list of loops, [`loops`]: the memory roof, the glam hand loops and the crate's batches.
#![allow(dead_code)] // each includer uses part of it

use phong::batch::{Channels, ColourChannel, Colours, Components, GBuffer, Perspective};
use phong::precision::{Fast, Pow};
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Light, Material, PointLight, Rgb, Shader, Vec3,
};
use std::hint::black_box;

/// The most lights a loop uses.
pub const MAX_LIGHTS: usize = 16;
/// The Blinn-Phong exponent.
pub const ALPHA: f32 = 100.0;

/// The loops also run on the 3840×2160 frame (by `bench/benches/frame.rs` and
/// `examples/frame_rounds.rs`): the roof, the glam loops and the main batches.
pub const BIG: [&str; 9] = [
    "roof",
    "glam-dir",
    "glam-point",
    "soa-dir-fast",
    "aos-dir-fast",
    "soa-dir-default",
    "soa-point-fast",
    "soa-point-default",
    "soa-dir-fast-16",
];

/// Per-pixel inputs in every layout, and outputs.
pub struct Frame {
    pub width: usize,
    pub height: usize,
    pub nx: Vec<f32>,
    pub ny: Vec<f32>,
    pub nz: Vec<f32>,
    pub px: Vec<f32>,
    pub py: Vec<f32>,
    pub pz: Vec<f32>,
    pub n: Vec<Vec3<f32>>,
    pub p: Vec<Vec3<f32>>,
    pub gn: Vec<glam::Vec3>,
    pub gp: Vec<glam::Vec3>,
    /// A diffuse texture (a checkerboard of two colours, 8 pixels a square).
    pub tr: Vec<f32>,
    pub tg: Vec<f32>,
    pub tb: Vec<f32>,
    pub r: Vec<f32>,
    pub g: Vec<f32>,
    pub b: Vec<f32>,
    pub out: Vec<Rgb<f32>>,
    pub gout: Vec<glam::Vec3>,
}

impl Frame {
    pub fn len(&self) -> usize {
        self.nx.len()
    }
}

/// A unit sphere filling the shorter side of a `width × height` frame, seen along `z`: its
/// normal per pixel (outside the disc the silhouette's horizontal normal: grazing, no
/// highlight) and its surface point (the normal, on the unit sphere).
pub fn frame(width: usize, height: usize) -> Frame {
    let side = width.min(height) as f64;
    let mut n = Vec::with_capacity(width * height);
    for row in 0..height {
        for col in 0..width {
            let x = (col as f64 + 0.5 - width as f64 / 2.0) / side * 2.0;
            let y = (height as f64 / 2.0 - row as f64 - 0.5) / side * 2.0;
            let r2 = x * x + y * y;
            let u = if r2 < 1.0 {
                [x, y, (1.0 - r2).sqrt()]
            } else {
                let r = r2.sqrt();
                [x / r, y / r, 0.0]
            };
            n.push(Vec3::new(u[0] as f32, u[1] as f32, u[2] as f32));
        }
    }
    let p = n.clone();
    let len = n.len();
    let texture = |a: f32, b: f32| {
        (0..len)
            .map(|i| {
                if ((i % width) / 8 + (i / width) / 8) % 2 == 0 {
                    a
                } else {
                    b
                }
            })
            .collect::<Vec<_>>()
    };
    let comp = |a: &[Vec3<f32>], k: usize| a.iter().map(|u| u.to_array()[k]).collect::<Vec<_>>();
    Frame {
        width,
        height,
        nx: comp(&n, 0),
        ny: comp(&n, 1),
        nz: comp(&n, 2),
        px: comp(&p, 0),
        py: comp(&p, 1),
        pz: comp(&p, 2),
        gn: n.iter().map(|u| glam::Vec3::from(u.to_array())).collect(),
        gp: p.iter().map(|u| glam::Vec3::from(u.to_array())).collect(),
        tr: texture(0.7, 0.2),
        tg: texture(0.1, 0.5),
        tb: texture(0.1, 0.2),
        r: vec![0.0; len],
        g: vec![0.0; len],
        b: vec![0.0; len],
        out: vec![Rgb::BLACK; len],
        gout: vec![glam::Vec3::ZERO; len],
        n,
        p,
    }
}

pub struct Scene {
    pub m: Material<f32>,
    pub suns: Vec<DirectionalLight<f32>>,
    pub bulbs: Vec<PointLight<f32>>,
    pub v: Vec3<f32>,
    /// For the glam loops: the first light's `l` (sun) or position (bulb), `h` for the sun,
    /// and the products of reflectance and intensity.
    pub gl: glam::Vec3,
    pub gh: glam::Vec3,
    pub gpos: glam::Vec3,
    pub ka: glam::Vec3,
    pub kd: glam::Vec3,
    pub ks: glam::Vec3,
}

/// Ambient, diffuse and specular reflectances, Blinn-Phong `α = 100`; lights of ambient 0.02,
/// diffuse and specular 1; the first sun and bulb up-left in front.
pub fn scene() -> Scene {
    let m = Material::new([0.05, 0.02, 0.02], [0.7, 0.1, 0.1], [0.5; 3], ALPHA).unwrap();
    let light = Light::new([0.02; 3], [1.0; 3], [1.0; 3]).unwrap();
    let dirs: Vec<[f32; 3]> = (0..MAX_LIGHTS)
        .map(|k| {
            let t = k as f32 * 0.9;
            [-0.4 + 0.3 * t.sin(), 0.5 - 0.2 * t.cos(), 0.768_115]
        })
        .collect();
    let suns: Vec<_> = dirs
        .iter()
        .map(|&l| DirectionalLight::new(light, l).unwrap())
        .collect();
    let bulbs: Vec<_> = dirs
        .iter()
        .map(|&l| PointLight::new(light, [l[0] * 5.0, l[1] * 5.0, l[2] * 5.0]).unwrap())
        .collect();
    let v = Vec3::Z;
    let g = |u: Vec3<f32>| glam::Vec3::from(u.to_array());
    let c = |x: Rgb<f32>| glam::Vec3::from(x.to_array());
    let l0 = g(suns[0].l());
    Scene {
        gl: l0,
        gh: (l0 + g(v)).normalize(),
        gpos: g(bulbs[0].position()),
        ka: c(m.ambient.rgb() * light.ambient.rgb()),
        kd: c(m.diffuse.rgb() * light.diffuse.rgb()),
        ks: c(m.specular.rgb() * light.specular.rgb()),
        m,
        suns,
        bulbs,
        v,
    }
}

/// One pass over a frame.
pub type Run = fn(&Scene, &mut Frame);

/// Every loop measured, by name (the names `examples/pow_count.rs` takes).
pub fn loops() -> Vec<(&'static str, Run)> {
    vec![
        ("roof", roof),
        ("glam-dir", glam_dir),
        ("glam-point", glam_point),
        ("soa-dir-fast", dir_soa::<Fast, 1>),
        ("aos-dir-fast", dir_aos::<Fast, 1>),
        ("soa-dir-default", dir_soa::<phong::Faithful, 1>),
        ("aos-dir-default", dir_aos::<phong::Faithful, 1>),
        ("soa-point-fast", point_soa::<Fast, 1>),
        ("aos-point-fast", point_aos::<Fast, 1>),
        ("soa-point-default", point_soa::<phong::Faithful, 1>),
        (
            "gbuffer-point-fast-perspective",
            gbuffer_point_perspective::<Fast>,
        ),
        (
            "gbuffer-point-fast-textured",
            gbuffer_point_textured::<Fast>,
        ),
        (
            "gbuffer-dir-fast-perspective",
            gbuffer_dir_perspective::<Fast>,
        ),
        ("scalar-dir-fast", dir_scalar::<Fast, 1>),
        ("scalar-dir-fast-4", dir_scalar::<Fast, 4>),
        ("scalar-point-fast", point_scalar::<Fast, 1>),
        ("scalar-point-fast-4", point_scalar::<Fast, 4>),
        ("soa-dir-fast-4", dir_soa::<Fast, 4>),
        ("soa-dir-fast-16", dir_soa::<Fast, 16>),
        ("soa-point-fast-4", point_soa::<Fast, 4>),
        ("soa-point-fast-16", point_soa::<Fast, 16>),
    ]
}

/// The roof: three `memcpy`s of the normals' bytes to the outputs (12 bytes read and 12
/// written per pixel, as a directional pass).
#[inline(never)]
pub fn roof(_: &Scene, f: &mut Frame) {
    f.r.copy_from_slice(black_box(&f.nx));
    f.g.copy_from_slice(&f.ny);
    f.b.copy_from_slice(&f.nz);
    black_box(&mut f.r);
}

/// What a user writes with glam and `f32::powf`: one sun, `h` prepared once.
#[inline(never)]
pub fn glam_dir(s: &Scene, f: &mut Frame) {
    let s = black_box(s);
    for (o, &n) in f.gout.iter_mut().zip(black_box(&f.gn)) {
        let d = n.dot(s.gl).max(0.0);
        let spec = if d > 0.0 {
            n.dot(s.gh).max(0.0).powf(ALPHA)
        } else {
            0.0
        };
        *o = s.ka + s.kd * d + s.ks * spec;
    }
    black_box(&mut f.gout);
}

/// The same for one point light: `l` and `h` per pixel.
#[inline(never)]
pub fn glam_point(s: &Scene, f: &mut Frame) {
    let s = black_box(s);
    let v = glam::Vec3::Z;
    for ((o, &n), &p) in f.gout.iter_mut().zip(black_box(&f.gn)).zip(&f.gp) {
        let l = (s.gpos - p).normalize_or_zero();
        let h = (l + v).normalize_or_zero();
        let d = n.dot(l).max(0.0);
        let spec = if d > 0.0 {
            n.dot(h).max(0.0).powf(ALPHA)
        } else {
            0.0
        };
        *o = s.ka + s.kd * d + s.ks * spec;
    }
    black_box(&mut f.gout);
}

type M<P> = Shader<Clamped, BlinnPhong<P>>;

#[inline(never)]
pub fn dir_soa<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.suns[..K]);
    let n = Components::new(black_box(&f.nx), &f.ny, &f.nz);
    M::<P>::shade_directional_soa(
        &s.m,
        lights,
        s.v,
        n,
        Channels::new(&mut f.r, &mut f.g, &mut f.b),
    );
    black_box(&mut f.r);
}

#[inline(never)]
pub fn dir_aos<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.suns[..K]);
    M::<P>::shade_directional_slice(&s.m, lights, s.v, black_box(&f.n), &mut f.out);
    black_box(&mut f.out);
}

#[inline(never)]
pub fn point_soa<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.bulbs[..K]);
    let p = Components::new(black_box(&f.px), &f.py, &f.pz);
    let n = Components::new(&f.nx, &f.ny, &f.nz);
    M::<P>::shade_point_soa(
        &s.m,
        lights,
        s.v,
        p,
        n,
        Channels::new(&mut f.r, &mut f.g, &mut f.b),
    );
    black_box(&mut f.r);
}

#[inline(never)]
pub fn point_aos<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.bulbs[..K]);
    M::<P>::shade_point_slice(&s.m, lights, s.v, black_box(&f.p), &f.n, &mut f.out);
    black_box(&mut f.out);
}

/// The G-buffer pass, one point light, a camera at `(0, 0, 5)` (`v` per pixel).
#[inline(never)]
pub fn gbuffer_point_perspective<P: Pow>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.bulbs[..1]);
    let g = GBuffer::new(
        Components::new(black_box(&f.px), &f.py, &f.pz),
        Components::new(&f.nx, &f.ny, &f.nz),
    );
    perspective_point_pass::<P, _>(s, lights, &g, Channels::new(&mut f.r, &mut f.g, &mut f.b));
    black_box(&mut f.r);
}

/// The same with a diffuse colour per pixel (`GBuffer::with_diffuse`).
#[inline(never)]
pub fn gbuffer_point_textured<P: Pow>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.bulbs[..1]);
    let g = GBuffer::new(
        Components::new(black_box(&f.px), &f.py, &f.pz),
        Components::new(&f.nx, &f.ny, &f.nz),
    )
    .with_diffuse(Colours::new(black_box(&f.tr), &f.tg, &f.tb));
    perspective_point_pass::<P, _>(s, lights, &g, Channels::new(&mut f.r, &mut f.g, &mut f.b));
    black_box(&mut f.r);
}

/// The G-buffer pass, one sun, a camera at `(0, 0, 5)` (`v` and `h` per pixel).
#[inline(never)]
pub fn gbuffer_dir_perspective<P: Pow>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.suns[..1]);
    let g = GBuffer::new(
        Components::new(black_box(&f.px), &f.py, &f.pz),
        Components::new(&f.nx, &f.ny, &f.nz),
    );
    let eye = Perspective::new(Vec3::new(0.0, 0.0, 5.0));
    let out = Channels::new(&mut f.r, &mut f.g, &mut f.b);
    M::<P>::shade_directional_gbuffer(&s.m, lights, eye, &g, out);
    black_box(&mut f.r);
}

/// The point pass of the G-buffer loops, seen from `(0, 0, 5)`.
#[inline(always)]
fn perspective_point_pass<P: Pow, Rd: ColourChannel<f32>>(
    s: &Scene,
    lights: &[PointLight<f32>],
    g: &GBuffer<'_, f32, Rd>,
    out: Channels<'_, f32>,
) {
    let eye = Perspective::new(Vec3::new(0.0, 0.0, 5.0));
    M::<P>::shade_point_gbuffer(&s.m, lights, eye, g, out);
}

/// The per-pixel path a ray tracer calls: `Shader::shade_directional` per normal.
#[inline(never)]
pub fn dir_scalar<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.suns[..K]);
    for (o, &n) in f.out.iter_mut().zip(black_box(&f.n)) {
        *o = M::<P>::shade_directional(&s.m, lights, s.v, n);
    }
    black_box(&mut f.out);
}

/// `Shader::shade_point` per pixel.
#[inline(never)]
pub fn point_scalar<P: Pow, const K: usize>(s: &Scene, f: &mut Frame) {
    let lights = black_box(&s.bulbs[..K]);
    for ((o, &p), &n) in f.out.iter_mut().zip(black_box(&f.p)).zip(&f.n) {
        *o = M::<P>::shade_point(&s.m, lights, s.v, p, n);
    }
    black_box(&mut f.out);
}
