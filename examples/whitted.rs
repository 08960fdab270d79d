//! A Whitted-style ray tracer on glam: four spheres (ivory, glass, red rubber, a mirror whose
//! specular coefficient is 10, as classic renderers have it) over a checkerboard whose colour
//! varies per hit, three point lights, hard shadows, reflection and refraction to depth 4,
//! Phong specular. Its local lighting is written twice, selectable in the same binary:
//!
//! - `hand`: glam + `f32::powf`, as the classic code writes it (diffuse and specular summed
//!   over the lights, a shadow ray per light that faces the surface);
//! - `phong` / `phong-fast`: the crate's one call per hit, [`Shader::shade_lights_visible`],
//!   with the tracer's shadow ray as its closure, the classic gains as they are
//!   ([`Material::with_gains`]) and the checkerboard's colour swapped in per hit
//!   ([`Material::with_diffuse`] of two colours validated once).
//!
//! ```sh
//! cargo run --release --features glam --example whitted                 # 640×480, 5 rounds
//! cargo run --release --features glam --example whitted -- 320 3 out.png  # width, rounds, picture
//! cargo run --release --features glam --example whitted -- count phong 320  # one render (callgrind)
//! ```
//!
//! Every run renders the picture with each lighting, prints the largest channel difference
//! after sRGB encoding (in 1/255), then times the renders in alternating rounds and prints
//! the median of each and their ratio, with `uptime` before and after.

use glam::Vec3 as G;
use palette::{LinSrgb, Srgb};
use phong::hit::{Along, At, Normal};
use phong::precision::Fast;
use phong::{Clamped, Hit, Light, Material, Phong, PointLight, Reflectance, Shader, Specular};
use std::hint::black_box;
use std::time::Instant;

/// The classic material: refractive index, the four albedo weights (diffuse, specular,
/// reflection, refraction), diffuse colour and Phong exponent.
#[derive(Clone, Copy)]
struct Mat {
    refractive_index: f32,
    albedo: [f32; 4],
    diffuse: G,
    exponent: f32,
    /// The same as the crate's material (gains: `kd = albedo[0]·diffuse`, `ks = albedo[1]`).
    phong: Material<f32>,
}

impl Mat {
    fn new(refractive_index: f32, albedo: [f32; 4], diffuse: G, exponent: f32) -> Self {
        let kd = diffuse * albedo[0];
        let phong = Material::with_gains([0.0; 3], kd.to_array(), [albedo[1]; 3], exponent)
            .expect("finite, non-negative gains");
        Self {
            refractive_index,
            albedo,
            diffuse,
            exponent,
            phong,
        }
    }
}

struct Sphere {
    centre: G,
    radius: f32,
    mat: Mat,
}

struct Scene {
    spheres: Vec<Sphere>,
    lights: Vec<(G, f32)>,
    phong_lights: Vec<PointLight<f32>>,
    board: Mat,
    /// The checkerboard's two diffuse gains, validated once.
    board_colours: [Reflectance<f32>; 2],
}

/// The point, normal and material of the nearest hit along a ray.
struct Hit3 {
    p: G,
    n: G,
    mat: Mat,
    /// Which checkerboard colour, if the board was hit.
    square: Option<usize>,
}

fn board_colour(k: usize) -> G {
    [G::new(0.3, 0.3, 0.3), G::new(0.3, 0.2, 0.1)][k]
}

impl Scene {
    fn new() -> Self {
        let ivory = Mat::new(1.0, [0.6, 0.3, 0.1, 0.0], G::new(0.4, 0.4, 0.3), 50.0);
        let glass = Mat::new(1.5, [0.0, 0.5, 0.1, 0.8], G::new(0.6, 0.7, 0.8), 125.0);
        let rubber = Mat::new(1.0, [0.9, 0.1, 0.0, 0.0], G::new(0.3, 0.1, 0.1), 10.0);
        let mirror = Mat::new(1.0, [0.0, 10.0, 0.8, 0.0], G::new(1.0, 1.0, 1.0), 1425.0);
        let sphere = |x, y, z, radius, mat| Sphere {
            centre: G::new(x, y, z),
            radius,
            mat,
        };
        let lights = vec![
            (G::new(-20.0, 20.0, 20.0), 1.5),
            (G::new(30.0, 50.0, -25.0), 1.8),
            (G::new(30.0, 20.0, 30.0), 1.7),
        ];
        let phong_lights = lights
            .iter()
            .map(|&(p, i)| PointLight::new(Light::white(i).unwrap(), p).unwrap())
            .collect();
        Self {
            spheres: vec![
                sphere(-3.0, 0.0, -16.0, 2.0, ivory),
                sphere(-1.0, -1.5, -12.0, 2.0, glass),
                sphere(1.5, -0.5, -18.0, 3.0, rubber),
                sphere(7.0, 5.0, -18.0, 4.0, mirror),
            ],
            lights,
            phong_lights,
            board: Mat::new(1.0, [1.0, 0.0, 0.0, 0.0], board_colour(0), 1.0),
            board_colours: [0, 1].map(|k| Reflectance::gain(board_colour(k).to_array()).unwrap()),
        }
    }

    /// The nearest hit along `o + t·d` (unit `d`), `t` below `t_max`.
    fn intersect(&self, o: G, d: G, t_max: f32) -> Option<Hit3> {
        let mut best = t_max;
        let mut hit = None;
        for s in &self.spheres {
            let l = s.centre - o;
            let tca = l.dot(d);
            let d2 = l.dot(l) - tca * tca;
            let r2 = s.radius * s.radius;
            if d2 > r2 {
                continue;
            }
            let thc = (r2 - d2).sqrt();
            let t = if tca - thc > 1e-3 {
                tca - thc
            } else {
                tca + thc
            };
            if t > 1e-3 && t < best {
                best = t;
                let p = o + d * t;
                hit = Some(Hit3 {
                    p,
                    n: (p - s.centre).normalize(),
                    mat: s.mat,
                    square: None,
                });
            }
        }
        if d.y.abs() > 1e-3 {
            let t = -(o.y + 4.0) / d.y;
            let p = o + d * t;
            if t > 1e-3 && t < best && p.x.abs() < 10.0 && p.z < -10.0 && p.z > -30.0 {
                let k = (((0.5 * p.x + 1000.0) as i32 + (0.5 * p.z) as i32) & 1) as usize;
                let mut mat = self.board;
                mat.diffuse = board_colour(k);
                hit = Some(Hit3 {
                    p,
                    n: G::Y,
                    mat,
                    square: Some(k),
                });
            }
        }
        hit
    }

    /// Whether something lies between `p` and a light `dist` away along unit `l`.
    fn occluded(&self, p: G, l: G, dist: f32) -> bool {
        self.intersect(p, l, dist).is_some()
    }
}

/// Which local lighting.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Lighting {
    Hand,
    Phong,
    PhongFast,
}

/// The classic loop, by hand: `Σ I·max(0, n·l)` and `Σ I·max(0, v·r)^α` over the lights that
/// face the surface and are not in shadow.
fn hand(scene: &Scene, hit: &Hit3, d: G) -> G {
    let (mut diffuse, mut specular) = (0.0f32, 0.0f32);
    for &(pos, intensity) in &scene.lights {
        let to = pos - hit.p;
        let dist = to.length();
        let l = to / dist;
        let nl = l.dot(hit.n);
        if nl <= 0.0 {
            continue;
        }
        if scene.occluded(hit.p + hit.n * 1e-3, l, dist) {
            continue;
        }
        diffuse += intensity * nl;
        let r = hit.n * (2.0 * nl) - l;
        specular += (-d).dot(r).max(0.0).powf(hit.mat.exponent) * intensity;
    }
    hit.mat.diffuse * (diffuse * hit.mat.albedo[0]) + G::splat(specular * hit.mat.albedo[1])
}

/// The crate's one call per hit, shadow ray as the closure.
fn crate_lighting<S: Specular<Params<f32> = phong::Exponent<f32>>>(
    scene: &Scene,
    hit: &Hit3,
    d: G,
) -> G {
    let m = match hit.square {
        Some(k) => hit.mat.phong.with_diffuse(scene.board_colours[k]),
        None => hit.mat.phong,
    };
    let h = Hit::along(At(hit.p), Normal(hit.n), Along(d));
    let origin = hit.p + hit.n * 1e-3;
    let c = Shader::<Clamped, S>::shade_lights_visible(&m, &scene.phong_lights, &h, |l, dist| {
        !scene.occluded(origin, l.into(), dist)
    });
    c.into()
}

fn refract(i: G, n: G, eta_t: f32) -> G {
    // Snell's law, from the classic code (`eta_i = 1`, the ray flipped when it leaves).
    let cosi = -i.dot(n).clamp(-1.0, 1.0);
    if cosi < 0.0 {
        return refract_with(i, -n, -cosi, eta_t, 1.0);
    }
    refract_with(i, n, cosi, 1.0, eta_t)
}

fn refract_with(i: G, n: G, cosi: f32, eta_i: f32, eta_t: f32) -> G {
    let eta = eta_i / eta_t;
    let k = 1.0 - eta * eta * (1.0 - cosi * cosi);
    if k < 0.0 {
        G::new(1.0, 0.0, 0.0)
    } else {
        i * eta + n * (eta * cosi - k.sqrt())
    }
}

fn cast(scene: &Scene, o: G, d: G, depth: u32, lighting: Lighting) -> G {
    let Some(hit) = (if depth > 4 {
        None
    } else {
        scene.intersect(o, d, f32::INFINITY)
    }) else {
        return G::new(0.2, 0.7, 0.8);
    };
    let reflect_dir = (d - hit.n * (2.0 * d.dot(hit.n))).normalize();
    let refract_dir = refract(d, hit.n, hit.mat.refractive_index).normalize();
    let reflected = cast(scene, hit.p, reflect_dir, depth + 1, lighting);
    let refracted = cast(scene, hit.p, refract_dir, depth + 1, lighting);
    let local = match lighting {
        Lighting::Hand => hand(scene, &hit, d),
        Lighting::Phong => crate_lighting::<Phong>(scene, &hit, d),
        Lighting::PhongFast => crate_lighting::<Phong<Fast>>(scene, &hit, d),
    };
    local + reflected * hit.mat.albedo[2] + refracted * hit.mat.albedo[3]
}

/// The picture, `w × h`, as sRGB bytes (each pixel scaled down by its largest channel where
/// that exceeds 1, as the classic code does).
fn render(scene: &Scene, w: usize, h: usize, lighting: Lighting) -> Vec<u8> {
    let fov = 1.05f32;
    let mut out = Vec::with_capacity(w * h * 3);
    for j in 0..h {
        for i in 0..w {
            let x = (i as f32 + 0.5) - w as f32 / 2.0;
            let y = -(j as f32 + 0.5) + h as f32 / 2.0;
            let z = -(h as f32) / (2.0 * (fov / 2.0).tan());
            let c = cast(scene, G::ZERO, G::new(x, y, z).normalize(), 0, lighting);
            let c = c / c.max_element().max(1.0);
            let s: Srgb<u8> = Srgb::from_linear(LinSrgb::new(c.x, c.y, c.z));
            out.extend([s.red, s.green, s.blue]);
        }
    }
    out
}

fn uptime() -> String {
    std::process::Command::new("uptime")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|_| "uptime unavailable".into())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scene = Scene::new();
    let pick = |s: &str| match s {
        "hand" => Lighting::Hand,
        "phong" => Lighting::Phong,
        "phong-fast" => Lighting::PhongFast,
        other => panic!("no lighting {other}: hand, phong or phong-fast"),
    };
    if args.first().map(String::as_str) == Some("count") {
        let lighting = pick(args.get(1).map_or("phong", String::as_str));
        let w: usize = args.get(2).map_or(Ok(320), |s| s.parse())?;
        black_box(render(&scene, w, w * 3 / 4, lighting));
        println!("{lighting:?}: one {w}×{} render", w * 3 / 4);
        return Ok(());
    }
    let w: usize = args.first().map_or(Ok(640), |s| s.parse())?;
    let rounds: usize = args.get(1).map_or(Ok(5), |s| s.parse())?;
    let h = w * 3 / 4;
    let modes = [Lighting::Hand, Lighting::Phong, Lighting::PhongFast];
    let pictures: Vec<Vec<u8>> = modes.iter().map(|&m| render(&scene, w, h, m)).collect();
    for (k, m) in modes.iter().enumerate().skip(1) {
        let diff = pictures[0]
            .iter()
            .zip(&pictures[k])
            .map(|(a, b)| a.abs_diff(*b))
            .max()
            .unwrap_or(0);
        let differing = pictures[0]
            .chunks(3)
            .zip(pictures[k].chunks(3))
            .filter(|(a, b)| a != b)
            .count();
        println!(
            "{m:?} against Hand: largest channel difference after sRGB {diff}/255, {differing} of {} pixels differ",
            w * h
        );
        assert!(diff <= 1, "{m:?}: the pictures differ by {diff}/255");
    }
    if let Some(path) = args.get(2) {
        let file = std::io::BufWriter::new(std::fs::File::create(path)?);
        let mut enc = png::Encoder::new(file, u32::try_from(w)?, u32::try_from(h)?);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.write_header()?.write_image_data(&pictures[1])?;
        println!("wrote {path}");
    }
    println!("before: {}", uptime());
    let mut times = vec![Vec::new(); modes.len()];
    for _ in 0..rounds {
        for (k, &m) in modes.iter().enumerate() {
            let t = Instant::now();
            black_box(render(&scene, w, h, m));
            times[k].push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let med: Vec<f64> = times.iter_mut().map(median).collect();
    for (k, m) in modes.iter().enumerate() {
        println!(
            "{m:?}: median {:.1} ms of {rounds} alternating rounds ({w}×{h}), {:.3}× Hand",
            med[k],
            med[k] / med[0]
        );
    }
    println!("after: {}", uptime());
    Ok(())
}
