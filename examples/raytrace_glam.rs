//! A small CPU ray tracer on glam: three spheres on a checker plane, lit by a sun (directional)
//! and two lamps (point lights, one with inverse-square falloff, one with OpenGL's
//! constant/linear/quadratic), with hard shadows. Three panels, side by side:
//!
//! 1. the classic Phong model;
//! 2. the classic Blinn-Phong model (the same [`Finish`] presets, whose exponent the lobe
//!    chooses: [`Shader::finish`] gives Blinn-Phong four times Phong's);
//! 3. the physically based mode: normalised Blinn-Phong BRDF × irradiance × `n·l`
//!    ([`Shader::radiance`]), materials with `Rd + Rs ≤ 1` ([`Material::energy_conserving`]).
//!
//! ```sh
//! cargo run --release --features glam --example raytrace_glam            # target/phong-out/
//! cargo run --release --features glam --example raytrace_glam -- DIR 160 # DIR, 160 px high
//! ```
//!
//! The classic panels' light loop is one call per hit: the sky, the sun and both lamps in one
//! slice of [`SceneLight`]s, the hit's point, normal and viewer named ([`phong::Hit`]), and
//! the shadow ray as the closure of [`Shader::shade_lights_visible`], which gets each light's
//! `l` and distance once and shades with the same. glam values go into phong directly
//! (feature `glam`). Pixels are linear radiance, clamped to `[0, 1]` and encoded to sRGB with
//! `palette`.

use glam::Vec3 as G;
use palette::{LinSrgb, Srgb};
use phong::hit::{At, Normal, ToViewer};
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Finish, Gl, Intensity, InverseSquare, Light, Material,
    Phong, PointLight, Reflectance, Rgb, SceneLight, Shader, Specular, reflectance,
};
use std::error::Error;
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::PathBuf;
use std::time::Instant;

/// A sphere's centre, radius and base colour.
struct Sphere {
    centre: G,
    radius: f32,
    colour: [f32; 3],
    finish: Finish,
}

/// Everything a ray can hit, and the lights.
struct Scene {
    spheres: Vec<Sphere>,
    sun: DirectionalLight<f32>,
    lamp: PointLight<f32, InverseSquare>,
    lamp_gl: PointLight<f32, Gl<f32>>,
    sky: Intensity<f32>,
    /// The sky, the sun and both lamps, for the one call per hit.
    lights: [SceneLight<f32>; 4],
}

/// A hit: point, unit normal, base colour and finish.
struct Hit {
    p: G,
    n: G,
    colour: [f32; 3],
    finish: Finish,
}

/// Offset of shadow-ray origins along the normal, against self-intersection.
const EPS: f32 = 1e-3;

impl Scene {
    fn new() -> Result<Self, Box<dyn Error>> {
        let sphere = |x, y, z, r, colour, finish| Sphere {
            centre: G::new(x, y, z),
            radius: r,
            colour,
            finish,
        };
        let sun = DirectionalLight::new(
            Light::new([0.0; 3], [0.9, 0.85, 0.8], [0.9, 0.85, 0.8])?,
            // glam vectors straight into phong's constructors.
            G::new(-0.4, 1.0, 0.6),
        )?;
        let lamp = PointLight::new(Light::white(3.0)?, G::new(1.5, 2.2, 2.0))?
            .with_attenuation(InverseSquare);
        let lamp_gl = PointLight::new(
            Light::new([0.0; 3], [1.5, 0.9, 0.5], [1.5, 0.9, 0.5])?,
            G::new(-2.5, 1.2, 1.5),
        )?
        .with_attenuation(Gl::new(1.0, 0.35, 0.44)?);
        let sky = Intensity::new([0.08, 0.09, 0.12])?;
        Ok(Self {
            spheres: vec![
                sphere(-1.3, 0.6, 0.0, 0.6, [0.8, 0.15, 0.1], Finish::Plastic),
                sphere(0.0, 0.8, -0.6, 0.8, [0.2, 0.5, 0.8], Finish::Shiny),
                sphere(1.4, 0.5, 0.3, 0.5, [0.9, 0.8, 0.3], Finish::Metal),
            ],
            sun,
            lamp,
            lamp_gl,
            sky,
            lights: [sky.into(), sun.into(), lamp.into(), lamp_gl.into()],
        })
    }

    /// The nearest hit along `o + t·d` with `t_min < t < t_max` (unit `d`).
    fn trace(&self, o: G, d: G, t_min: f32, t_max: f32) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut t_best = t_max;
        for s in &self.spheres {
            let oc = o - s.centre;
            let b = oc.dot(d);
            let disc = b * b - (oc.length_squared() - s.radius * s.radius);
            if disc < 0.0 {
                continue;
            }
            let sq = disc.sqrt();
            for t in [-b - sq, -b + sq] {
                if t > t_min && t < t_best {
                    let p = o + d * t;
                    t_best = t;
                    best = Some(Hit {
                        p,
                        n: (p - s.centre) / s.radius,
                        colour: s.colour,
                        finish: s.finish,
                    });
                    break;
                }
            }
        }
        // The plane y = 0, a checker of two greys.
        if d.y < 0.0 {
            let t = -o.y / d.y;
            if t > t_min && t < t_best {
                let p = o + d * t;
                let odd = ((p.x.floor() + p.z.floor()) as i32).rem_euclid(2) == 1;
                let g = if odd { 0.75 } else { 0.2 };
                best = Some(Hit {
                    p,
                    n: G::Y,
                    colour: [g, g, g * 0.95],
                    finish: Finish::Eggshell,
                });
            }
        }
        best
    }

    /// 1 if nothing lies between `p` and a light `dist` away along unit `l`, else 0.
    fn visibility(&self, p: G, n: G, l: G, dist: f32) -> f32 {
        match self.trace(p + n * EPS, l, 0.0, dist) {
            Some(_) => 0.0,
            None => 1.0,
        }
    }
}

/// Which of the three panels.
#[derive(Clone, Copy)]
enum Mode {
    Classic(fn(&Scene, &Hit, G) -> Rgb<f32>),
    Physical,
}

/// The classic model with lobe `S`: one call per hit for every light, the sky's ambient
/// once, the shadow ray as the closure (asked only about lights that face the surface).
fn classic<S: Specular>(scene: &Scene, hit: &Hit, v: G) -> Rgb<f32> {
    type M<S> = Shader<Clamped, S>;
    // A texture-like colour: `saturating` accepts any sample (here always in range).
    let base = Reflectance::saturating(hit.colour);
    let m = Material {
        ambient: base,
        diffuse: Reflectance::saturating(base.rgb() * 0.8),
        specular: reflectance!(0.5),
        lobe: M::<S>::finish(hit.finish),
    }
    .for_lobe::<S>();
    let at = phong::Hit::new(At(hit.p), Normal(hit.n), ToViewer(v));
    M::<S>::shade_lights_visible(&m, &scene.lights, &at, |l, d| {
        scene.visibility(hit.p, hit.n, l.into(), d) > 0.0
    })
}

/// The physically based mode: `Σ f · E · max(0, n·l) · visibility`, with each light's
/// irradiance `E = π·Ld` (so a white Lambert surface facing the sun shows `Ld`, as in the
/// classic panels) times its falloff; no ambient term but a dim constant sky `Ra·La` so that
/// shadows are not black.
fn physical(scene: &Scene, hit: &Hit, v: G) -> Result<Rgb<f32>, Box<dyn Error>> {
    type M = Shader<Clamped, BlinnPhong>;
    const KS: f32 = 0.25;
    let base = Reflectance::saturating(Rgb::from(hit.colour) * (1.0 - KS));
    let m = Material {
        ambient: base,
        diffuse: base,
        specular: reflectance!(KS),
        lobe: M::finish(hit.finish),
    }
    .energy_conserving()?;
    let pi = core::f32::consts::PI;
    let (n, v) = (hit.n, v);
    let mut c = M::ambient(&m, scene.sky);
    let l = scene.sun.l();
    let vis = scene.visibility(hit.p, hit.n, l.into(), f32::INFINITY);
    let e = Intensity::new(scene.sun.light.diffuse.rgb() * pi)?;
    c += M::radiance(&m, e, &M::prepare(l, v), n) * vis;
    // Each lamp's colours, (l, d) at the hit, and falloff at d.
    let lamps = [
        {
            let (l, d) = scene.lamp.incident_at(hit.p);
            (scene.lamp.light, (l, d), scene.lamp.attenuation_at(d))
        },
        {
            let (l, d) = scene.lamp_gl.incident_at(hit.p);
            (scene.lamp_gl.light, (l, d), scene.lamp_gl.attenuation_at(d))
        },
    ];
    for (light, (l, d), falloff) in lamps {
        let light: Light<f32> = light;
        let vis = scene.visibility(hit.p, hit.n, l.into(), d);
        // A point light's E is its intensity times π (as for the sun) times its falloff.
        let e = Intensity::new(light.diffuse.rgb() * (pi * falloff))?;
        c += M::radiance(&m, e, &M::prepare(l, v), n) * vis;
    }
    Ok(c)
}

/// Renders one panel, `w × h`, 2×2 samples per pixel; linear RGB.
fn render(scene: &Scene, mode: Mode, w: usize, h: usize) -> Result<Vec<[f32; 3]>, Box<dyn Error>> {
    let eye = G::new(0.0, 1.6, 5.5);
    let forward = (G::new(0.0, 0.6, 0.0) - eye).normalize();
    let right = forward.cross(G::Y).normalize();
    let up = right.cross(forward);
    let fov = 0.55f32; // tan of half the vertical field of view
    let aspect = w as f32 / h as f32;
    let mut out = vec![[0.0; 3]; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut acc = Rgb::BLACK;
            for (sx, sy) in [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)] {
                let u = (2.0 * (x as f32 + sx) / w as f32 - 1.0) * fov * aspect;
                let t = (1.0 - 2.0 * (y as f32 + sy) / h as f32) * fov;
                let d = (forward + right * u + up * t).normalize();
                acc += match scene.trace(eye, d, 0.0, f32::INFINITY) {
                    Some(hit) => {
                        let v = -d;
                        match mode {
                            Mode::Classic(f) => f(scene, &hit, v),
                            Mode::Physical => physical(scene, &hit, v)?,
                        }
                    }
                    None => Rgb::new(0.25, 0.35, 0.55) * (0.6 + 0.4 * d.y.max(0.0)),
                };
            }
            out[y * w + x] = (acc * 0.25).to_array();
        }
    }
    Ok(out)
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "target/phong-out".into()));
    let h: usize = args.next().map_or(Ok(120), |s| s.parse())?;
    let w = h * 4 / 3;
    fs::create_dir_all(&dir)?;
    let scene = Scene::new()?;
    let start = Instant::now();
    let modes = [
        Mode::Classic(classic::<Phong>),
        Mode::Classic(classic::<BlinnPhong>),
        Mode::Physical,
    ];
    let gutter = 4;
    let total_w = modes.len() * w + (modes.len() - 1) * gutter;
    let mut bytes = vec![0u8; total_w * h * 3];
    for (k, mode) in modes.into_iter().enumerate() {
        let panel = render(&scene, mode, w, h)?;
        for y in 0..h {
            for x in 0..w {
                let [r, g, b] = panel[y * w + x].map(|c| c.clamp(0.0, 1.0));
                let s: Srgb<u8> = Srgb::from_linear(LinSrgb::new(r, g, b));
                let i = (y * total_w + k * (w + gutter) + x) * 3;
                bytes[i..i + 3].copy_from_slice(&[s.red, s.green, s.blue]);
            }
        }
    }
    let path = dir.join("raytrace.png");
    let mut encoder = png::Encoder::new(
        BufWriter::new(File::create(&path)?),
        u32::try_from(total_w)?,
        u32::try_from(h)?,
    );
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&bytes)?;
    writer.finish()?;
    println!(
        "wrote {} ({total_w}×{h}) in {:.1} ms",
        path.display(),
        start.elapsed().as_secs_f64() * 1e3
    );
    Ok(())
}
