//! The per-hit workloads shared by `bench/benches/hit.rs` (criterion) and `examples/hit_count.rs`
//! (callgrind instruction counts and interleaved timing rounds): points of the unit sphere
//! seen from a camera at (0, 0, 3), `v` per hit, Blinn-Phong α = 100 in `f32`, under
//! - `2`: one sun and one inverse-square lamp (and a sky ambient, once);
//! - `10`: one sun, 8 inverse-square lamps and one spot (inverse-square, smoothstep cone);
//!
//! each shaded by a glam hand loop (glam + `f32::powf`, written as a user would) and by the
//! crate's one call per hit ([`Shader::shade_lights`]) at the default and the `Fast` tier;
//! `old-2` is the same hits with the per-kind calls (`shade_directional` + `shade_point`);
//! `gbuffer-2` (and `-fast`) the same hits as one G-buffer (struct of arrays, the positions
//! as normals) shaded by the one call ([`Shader::shade_lights_gbuffer`]), `gbuffer-2-passes`
//! as the per-kind passes overwriting their own buffers and an add loop (the sky's ambient
//! added there too).
#![allow(dead_code)]

use glam::Vec3 as G;
use phong::batch::{Channels, Components, GBuffer, Mode, Perspective};
use phong::hit::{At, Eye, Normal};
use phong::precision::Fast;
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Hit, Intensity, InverseSquare, Light, Material,
    PointLight, Reflectance, Rgb, SceneLight, Shader, Spot,
};
use std::cell::RefCell;
use std::hint::black_box;

/// Hits per pass.
pub const HITS: usize = 4096;
/// The camera.
pub const EYE: G = G::new(0.0, 0.0, 3.0);
/// The exponent.
pub const ALPHA: f32 = 100.0;

/// A lamp as the hand loop holds it.
#[derive(Clone, Copy)]
pub struct Lamp {
    pub pos: G,
    pub colour: G,
}

/// Everything both sides shade with.
pub struct Scene {
    pub points: Vec<G>,
    pub ka: G,
    pub kd: G,
    pub ks: G,
    pub sky: G,
    pub sun_dir: G,
    pub sun: G,
    pub lamps: Vec<Lamp>,
    pub spot: Lamp,
    pub spot_axis: G,
    pub spot_cos: (f32, f32),
    pub material: Material<f32>,
    pub lights2: Vec<SceneLight<f32>>,
    pub lights10: Vec<SceneLight<f32>>,
    pub suns: [DirectionalLight<f32>; 1],
    pub lamp1: [PointLight<f32, InverseSquare>; 1],
    pub checker: [Reflectance<f32>; 2],
    /// The hits' positions (and normals) as components, for the G-buffer workloads.
    pub soa: [Vec<f32>; 3],
    /// The G-buffer workloads' outputs (two sets, for the per-kind passes).
    pub out: RefCell<[Vec<f32>; 6]>,
}

/// The scene: `HITS` points of the front half of the unit sphere (a spiral), the lights.
pub fn scene() -> Scene {
    let points: Vec<G> = (0..HITS)
        .map(|i| {
            let t = (i as f32 + 0.5) / HITS as f32;
            let z = 1.0 - t; // the half facing the camera
            let r = (1.0 - z * z).sqrt();
            let a = i as f32 * 2.399_963;
            G::new(r * a.cos(), r * a.sin(), z)
        })
        .collect();
    let (ka, kd, ks) = (G::splat(0.2), G::new(0.7, 0.3, 0.2), G::splat(0.4));
    let sky = G::splat(0.1);
    let sun_dir = G::new(0.3, 0.5, 1.0).normalize();
    let sun = G::new(1.0, 0.95, 0.9);
    let lamps: Vec<Lamp> = (0..8)
        .map(|k| {
            let a = k as f32 * core::f32::consts::FRAC_PI_4;
            Lamp {
                pos: G::new(2.0 * a.cos(), 2.0 * a.sin(), 1.5 + 0.1 * k as f32),
                colour: G::new(2.0, 1.5 + 0.1 * k as f32, 1.0),
            }
        })
        .collect();
    let spot = Lamp {
        pos: G::new(0.0, 0.0, 2.5),
        colour: G::splat(3.0),
    };
    let spot_axis = G::new(0.0, 0.0, -1.0);
    let (inner, outer) = (0.3f32, 0.6f32);
    let material = Material::new(ka.to_array(), kd.to_array(), ks.to_array(), ALPHA).unwrap();
    let dark = |c: G| Light::new([0.0; 3], c.to_array(), c.to_array()).unwrap();
    let phong_sun = DirectionalLight::new(dark(sun), sun_dir).unwrap();
    let lamp = |l: &Lamp| {
        PointLight::new(dark(l.colour), l.pos)
            .unwrap()
            .with_attenuation(InverseSquare)
    };
    let ambient: SceneLight<f32> = Intensity::new(sky.to_array()).unwrap().into();
    let lights2 = vec![ambient, phong_sun.into(), lamp(&lamps[0]).into()];
    let mut lights10 = vec![ambient, phong_sun.into()];
    lights10.extend(lamps.iter().map(|l| SceneLight::from(lamp(l))));
    lights10.push(
        Spot::new(lamp(&spot), spot_axis, inner, outer)
            .unwrap()
            .into(),
    );
    Scene {
        ka,
        kd,
        ks,
        sky,
        sun_dir,
        sun,
        lamp1: [lamp(&lamps[0])],
        lamps,
        spot,
        spot_axis,
        spot_cos: (inner.cos(), outer.cos()),
        material,
        lights2,
        lights10,
        suns: [phong_sun],
        checker: [
            Reflectance::new([0.7, 0.3, 0.2]).unwrap(),
            Reflectance::new([0.2, 0.2, 0.6]).unwrap(),
        ],
        soa: [0, 1, 2].map(|c| points.iter().map(|p: &G| p[c]).collect()),
        out: RefCell::new([0; 6].map(|_| vec![0.0; HITS])),
        points,
    }
}

/// Blinn-Phong of one light by hand: `kd·c·(n·l) + ks·c·(n·h)^α` where `n·l > 0`.
#[inline(always)]
fn glam_light(s: &Scene, n: G, v: G, l: G, colour: G) -> G {
    let nl = n.dot(l);
    if nl > 0.0 {
        let h = (l + v).normalize();
        let spec = n.dot(h).max(0.0).powf(ALPHA);
        colour * (s.kd * nl + s.ks * spec)
    } else {
        G::ZERO
    }
}

/// A point light by hand: `l`, `1/d²`.
#[inline(always)]
fn glam_lamp(s: &Scene, p: G, n: G, v: G, lamp: &Lamp) -> G {
    let to = lamp.pos - p;
    let d2 = to.length_squared();
    let l = to / d2.sqrt();
    glam_light(s, n, v, l, lamp.colour / d2)
}

/// The hand loop's hit, sun + one lamp.
#[inline(always)]
pub fn glam_hit2(s: &Scene, p: G) -> G {
    let (n, v) = (p, (EYE - p).normalize());
    s.ka * s.sky + glam_light(s, n, v, s.sun_dir, s.sun) + glam_lamp(s, p, n, v, &s.lamps[0])
}

/// The hand loop's hit, sun + 8 lamps + spot.
#[inline(always)]
pub fn glam_hit10(s: &Scene, p: G) -> G {
    let (n, v) = (p, (EYE - p).normalize());
    let mut c = s.ka * s.sky + glam_light(s, n, v, s.sun_dir, s.sun);
    for lamp in &s.lamps {
        c += glam_lamp(s, p, n, v, lamp);
    }
    let to = s.spot.pos - p;
    let d2 = to.length_squared();
    let l = to / d2.sqrt();
    let (ci, co) = s.spot_cos;
    let t = ((-l.dot(s.spot_axis) - co) / (ci - co)).clamp(0.0, 1.0);
    let cone = t * t * (3.0 - 2.0 * t);
    c + glam_light(s, n, v, l, s.spot.colour * (cone / d2))
}

/// The crate's hit: one call for the whole slice of lights, at tier `S`.
#[inline(always)]
pub fn phong_hit<S: phong::Specular<Params<f32> = phong::Exponent<f32>>>(
    m: &Material<f32>,
    lights: &[SceneLight<f32>],
    p: G,
) -> Rgb<f32> {
    let hit = Hit::seen_from(At(p), Normal(p), Eye(EYE));
    Shader::<Clamped, S>::shade_lights(m, lights, &hit)
}

/// The same two lights with the per-kind calls the crate had before the one call.
#[inline(always)]
pub fn old_hit2(s: &Scene, p: G) -> Rgb<f32> {
    type M = Shader<Clamped, BlinnPhong>;
    let v = (phong::Vec3::from(EYE) - phong::Vec3::from(p)).normalize_or_zero();
    let m = &s.material;
    let ambient = M::ambient(m, Intensity::new(s.sky.to_array()).unwrap());
    ambient + M::shade_directional(m, &s.suns, v, p) + M::shade_point(m, &s.lamp1, v, p, p)
}

/// A per-hit material built with `Material::new` from the hit's checker colour.
#[inline(always)]
pub fn material_new(s: &Scene, k: usize) -> Material<f32> {
    let c = s.checker[k & 1].rgb();
    Material::new(s.ka.to_array(), c, s.ks.to_array(), ALPHA).unwrap()
}

/// The same, swapping a pre-validated reflectance in (`with_diffuse`).
#[inline(always)]
pub fn material_swap(s: &Scene, k: usize) -> Material<f32> {
    s.material.with_diffuse(s.checker[k & 1])
}

/// The sum of every colour of the first three output buffers.
fn out_sum(s: &Scene) -> G {
    let o = s.out.borrow();
    G::new(o[0].iter().sum(), o[1].iter().sum(), o[2].iter().sum())
}

/// The hits as one G-buffer under the sky, the sun and the lamp, in one call at tier `S`.
pub fn gbuffer2<S: phong::Specular<Params<f32> = phong::Exponent<f32>>>(s: &Scene) -> G {
    let p = Components::new(&s.soa[0], &s.soa[1], &s.soa[2]);
    let g = GBuffer::new(p, p);
    let eye = Perspective::new(EYE);
    {
        let mut o = s.out.borrow_mut();
        let [r, gr, b, ..] = &mut *o;
        let out = Channels::new(r, gr, b);
        let lights = black_box(&s.lights2[..]);
        Shader::<Clamped, S>::shade_lights_gbuffer(
            black_box(&s.material),
            lights,
            eye,
            &g,
            out,
            Mode::Overwrite,
        );
    }
    out_sum(s)
}

/// The same with the per-kind passes, each overwriting its own buffers, then an add loop
/// (with the sky's ambient, `Ra·La`).
pub fn gbuffer2_passes(s: &Scene) -> G {
    type M = Shader<Clamped, BlinnPhong>;
    let p = Components::new(&s.soa[0], &s.soa[1], &s.soa[2]);
    let g = GBuffer::new(p, p);
    let eye = Perspective::new(EYE);
    let m = black_box(&s.material);
    {
        let mut o = s.out.borrow_mut();
        let [r, gr, b, r2, g2, b2] = &mut *o;
        M::shade_directional_gbuffer(m, &s.suns, eye, &g, Channels::new(r, gr, b));
        M::shade_point_gbuffer(m, &s.lamp1, eye, &g, Channels::new(r2, g2, b2));
        let sky = (s.ka * s.sky).to_array();
        for (c, (x, y)) in [(r, r2), (gr, g2), (b, b2)].into_iter().enumerate() {
            for (x, y) in x.iter_mut().zip(y.iter()) {
                *x += *y + sky[c];
            }
        }
    }
    out_sum(s)
}

/// One pass of the workload `name` over every hit: the sum of the colours.
pub fn run(s: &Scene, name: &str) -> Option<G> {
    let pts = black_box(&s.points);
    let m = black_box(&s.material);
    fn over(pts: &[G], f: impl Fn(usize, G) -> G) -> G {
        let mut acc = G::ZERO;
        for (k, &p) in pts.iter().enumerate() {
            acc += f(k, p);
        }
        acc
    }

    let g = |c: Rgb<f32>| G::from(c);
    Some(match name {
        "none" => G::ZERO,
        "glam-2" => over(pts, |_, p| glam_hit2(s, p)),
        "phong-2" => over(pts, |_, p| g(phong_hit::<BlinnPhong>(m, &s.lights2, p))),
        "phong-2-fast" => over(pts, |_, p| {
            g(phong_hit::<BlinnPhong<Fast>>(m, &s.lights2, p))
        }),
        "old-2" => over(pts, |_, p| g(old_hit2(s, p))),
        "glam-10" => over(pts, |_, p| glam_hit10(s, p)),
        "phong-10" => over(pts, |_, p| g(phong_hit::<BlinnPhong>(m, &s.lights10, p))),
        "phong-10-fast" => over(pts, |_, p| {
            g(phong_hit::<BlinnPhong<Fast>>(m, &s.lights10, p))
        }),
        "material-new" => over(pts, |k, p| {
            g(phong_hit::<BlinnPhong>(&material_new(s, k), &s.lights2, p))
        }),
        "material-swap" => over(pts, |k, p| {
            g(phong_hit::<BlinnPhong>(&material_swap(s, k), &s.lights2, p))
        }),
        "gbuffer-2" => gbuffer2::<BlinnPhong>(s),
        "gbuffer-2-fast" => gbuffer2::<BlinnPhong<Fast>>(s),
        "gbuffer-2-passes" => gbuffer2_passes(s),
        _ => return None,
    })
}

/// Every workload but `none`, in the order the tables list them.
pub const WORKLOADS: &[&str] = &[
    "glam-2",
    "phong-2",
    "phong-2-fast",
    "old-2",
    "glam-10",
    "phong-10",
    "phong-10-fast",
    "material-new",
    "material-swap",
    "gbuffer-2",
    "gbuffer-2-fast",
    "gbuffer-2-passes",
];
