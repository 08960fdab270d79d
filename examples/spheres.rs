//! Renders unit spheres under one directional light and writes the pictures as PNG files:
//!
//! - `terms.png`: ambient, diffuse, specular (Phong) and their sum, side by side;
//! - `phong_vs_blinn.png`: Phong at `α`, Blinn-Phong at the same `α`, Blinn-Phong at `4α`
//!   ([`Finish::blinn_phong_exponent`]), which matches Phong's highlight;
//! - `exponents.png`: Phong at the exponent series 10, 100, 1000, 10000 ([`Finish`] presets);
//! - `two_sided.png`: clamped and two-sided Lambert with the light behind the sphere;
//! - `tiers.png`: every precision tier of [`registry`] in `f32` (top row) and each one's
//!   difference from the `f64` exact reference at the exponent the tier raises to (bottom row,
//!   log scale: black is an exact match, white a difference of 0.1 or more, each step of 1/8 of
//!   the range a factor of 10).
//!
//! ```sh
//! cargo run --release --example spheres              # into target/phong-out/, 256 px panels
//! cargo run --release --example spheres -- doc/img 128   # the README's pictures
//! ```
//!
//! The viewer looks down `−z` (so `v = +z` everywhere, orthographic); the light is directional,
//! so each panel builds its `Incidence` once with [`Shader::prepare`] and shades every pixel with
//! [`Shader::shade`]. Each pixel averages 3×3 samples; values are linear radiance clamped to
//! `[0, 1]` and written as 8-bit sRGB (the transfer function from the `palette` crate).

use palette::{LinSrgb, Srgb};
use phong::registry::{self, TierVisitor};
use phong::{
    BlinnPhong, Clamped, Diffuse, DirectionalLight, Exact, Exponent, Finish, Float, Light,
    Material, NoDiffuse, NoSpecular, Phong, Pow, Reflectance, Rgb, Shader, Specular, TwoSided,
    Vec3,
};
use phong_support::tiers::label;
use std::error::Error;
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// One panel of `tiers.png`: a registered tier's name, its `f32` evaluation of the full Phong
/// model and the exponent its `f64` reference is taken at ([`Pow::effective_exponent`]).
struct TierPanel {
    name: String,
    eval: TierFn,
    exponent: fn(f64) -> f64,
}

/// Every tier of [`registry`], in its order.
struct TierPanels(Vec<TierPanel>);

impl TierVisitor for TierPanels {
    fn visit<P: Pow>(&mut self) {
        self.0.push(TierPanel {
            name: label::<P>().to_string(),
            eval: shade_tier::<P, f32>,
            exponent: P::effective_exponent,
        });
    }
}

/// One tier's `f32` evaluation at a unit normal.
type TierFn = fn(&Scene<f32>, Vec3<f32>) -> Rgb<f32>;

/// Samples per pixel along each axis.
const SUPERSAMPLE: usize = 3;
/// Pixels between panels.
const GUTTER: usize = 4;
/// Background grey, between panels and around the spheres: linear 0.0137, which encodes to the
/// display grey 0.12 (31/255) in sRGB.
const BACKGROUND: [f64; 3] = [0.0137, 0.0137, 0.0137];

/// A linear-radiance image, row-major.
struct Image {
    width: usize,
    height: usize,
    pixels: Vec<[f64; 3]>,
}

impl Image {
    fn filled(width: usize, height: usize, c: [f64; 3]) -> Self {
        Self {
            width,
            height,
            pixels: vec![c; width * height],
        }
    }

    /// Panels left to right, `GUTTER` pixels apart and around.
    fn row(panels: &[Image]) -> Self {
        let h = panels.iter().map(|p| p.height).max().unwrap_or(0);
        let w = panels.iter().map(|p| p.width + GUTTER).sum::<usize>() + GUTTER;
        let mut out = Image::filled(w, h + 2 * GUTTER, BACKGROUND);
        let mut x0 = GUTTER;
        for p in panels {
            out.blit(p, x0, GUTTER);
            x0 += p.width + GUTTER;
        }
        out
    }

    /// Rows top to bottom (each already framed by [`Image::row`]), sharing the gutters.
    fn column(rows: &[Image]) -> Self {
        let w = rows.iter().map(|r| r.width).max().unwrap_or(0);
        let h = rows.iter().map(|r| r.height - GUTTER).sum::<usize>() + GUTTER;
        let mut out = Image::filled(w, h, BACKGROUND);
        let mut y0 = 0;
        for r in rows {
            out.blit(r, 0, y0);
            y0 += r.height - GUTTER;
        }
        out
    }

    fn blit(&mut self, src: &Image, x0: usize, y0: usize) {
        for y in 0..src.height {
            let dst = (y0 + y) * self.width + x0;
            self.pixels[dst..dst + src.width]
                .copy_from_slice(&src.pixels[y * src.width..(y + 1) * src.width]);
        }
    }

    /// Writes the image as 8-bit sRGB PNG: each linear channel clamped to `[0, 1]` and encoded
    /// with the sRGB transfer function by `palette`.
    fn write_png(&self, path: &Path) -> Result<(), Box<dyn Error>> {
        let bytes: Vec<u8> = self
            .pixels
            .iter()
            .flat_map(|&[r, g, b]| {
                let c = |x: f64| x.clamp(0.0, 1.0) as f32;
                let s: Srgb<u8> = Srgb::from_linear(LinSrgb::new(c(r), c(g), c(b)));
                [s.red, s.green, s.blue]
            })
            .collect();
        let mut encoder = png::Encoder::new(
            BufWriter::new(File::create(path)?),
            u32::try_from(self.width)?,
            u32::try_from(self.height)?,
        );
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::High);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&bytes)?;
        writer.finish()?;
        Ok(())
    }
}

/// A `px`×`px` panel of a unit sphere filling most of it: `f` gets the unit normal at each
/// sample (computed in `f64`, rounded to `f32` so every float type sees the same normal) and
/// returns its colour; samples off the sphere are background. Each pixel averages the samples.
fn sphere(px: usize, mut f: impl FnMut(Vec3<f32>) -> [f64; 3]) -> Image {
    let mut img = Image::filled(px, px, BACKGROUND);
    let scale = 2.0 / (px * SUPERSAMPLE) as f64 / 0.92; // the sphere spans 92% of the panel
    let per_pixel = (SUPERSAMPLE * SUPERSAMPLE) as f64;
    for row in 0..px {
        for col in 0..px {
            let mut sum = [0.0; 3];
            for sy in 0..SUPERSAMPLE {
                for sx in 0..SUPERSAMPLE {
                    let half = (px * SUPERSAMPLE) as f64 / 2.0;
                    let x = ((col * SUPERSAMPLE + sx) as f64 + 0.5 - half) * scale;
                    let y = (half - (row * SUPERSAMPLE + sy) as f64 - 0.5) * scale;
                    let r2 = x * x + y * y;
                    let c = if r2 < 1.0 {
                        let z = (1.0 - r2).sqrt();
                        f(Vec3::new(x as f32, y as f32, z as f32))
                    } else {
                        BACKGROUND
                    };
                    for k in 0..3 {
                        sum[k] += c[k];
                    }
                }
            }
            img.pixels[row * px + col] = sum.map(|s| s / per_pixel);
        }
    }
    img
}

/// The scene shared by every panel: one material, one directional light, the viewer on `+z`.
#[derive(Clone, Copy)]
struct Scene<T> {
    material: Material<T>,
    sun: DirectionalLight<T>,
    v: Vec3<T>,
}

impl<T: Float> Scene<T> {
    /// A red plastic-like sphere lit from the upper left, in front, with the given Phong `α`.
    /// Built from `f32` values so the `f32` and `f64` scenes hold the same numbers.
    fn new(alpha: Finish, towards_light: [f32; 3]) -> Result<Self, phong::Error> {
        let t = |x: f32| T::from_f64(f64::from(x));
        let rgb = |c: [f32; 3]| Rgb::new(t(c[0]), t(c[1]), t(c[2]));
        let material = Material::new(
            rgb([0.8, 0.15, 0.1]),
            rgb([0.8, 0.15, 0.1]),
            rgb([0.6, 0.6, 0.6]),
            alpha.exponent::<T>().get(),
        )?;
        let light = Light::new(
            rgb([0.25, 0.25, 0.25]),
            rgb([1.0, 1.0, 1.0]),
            rgb([1.0, 1.0, 1.0]),
        )?;
        let l = towards_light.map(t);
        Ok(Self {
            material,
            sun: DirectionalLight::new(light, l)?,
            v: Vec3::Z,
        })
    }

    /// The same scene with the specular exponent replaced.
    fn with_exponent(mut self, alpha: phong::Exponent<T>) -> Self {
        self.material.lobe = alpha;
        self
    }

    /// The same scene without the ambient reflectance (for the single-term panels).
    fn without_ambient(mut self) -> Self {
        self.material.ambient = Reflectance::ZERO;
        self
    }
}

/// Light from the upper left, in front of the sphere.
const FRONT_LIGHT: [f32; 3] = [-1.0, 1.0, 1.0];
/// Light from the right, behind the sphere (`l·v < 0`).
const BACK_LIGHT: [f32; 3] = [1.0, 0.3, -0.8];

fn rgb_f64<T: Float>(c: Rgb<T>) -> [f64; 3] {
    c.to_array().map(Float::to_f64)
}

/// A panel shaded with `Shader<D, S>`: `Incidence` once for the panel, `shade` per sample.
fn shaded<D: Diffuse, S: Specular>(px: usize, scene: &Scene<f32>) -> Image {
    let inc = Shader::<D, S>::prepare(scene.sun.l(), scene.v);
    let m = scene.material.for_lobe::<S>();
    sphere(px, |n| {
        rgb_f64(Shader::<D, S>::shade(&m, &scene.sun.light, &inc, n))
    })
}

/// The full Phong model at tier `P` (a [`TierPanel`] in `f32`; the reference in `f64`).
fn shade_tier<P: Pow, T: Float>(scene: &Scene<T>, n: Vec3<T>) -> Rgb<T> {
    type M<P> = Shader<Clamped, Phong<P>>;
    let inc = M::<P>::prepare(scene.sun.l(), scene.v);
    M::<P>::shade(&scene.material, &scene.sun.light, &inc, n)
}

/// `d ≥ 0` on a log scale: 0 is black, `1e-9` just above it, `0.1` and above white. The scale
/// is in display (sRGB-encoded) grey, equal steps per decade on screen; returned as the linear
/// value that [`Image::write_png`]'s encoding turns back into that grey.
fn log_grey(d: f64) -> [f64; 3] {
    let g = if d > 0.0 {
        ((d.log10() + 9.0) / 8.0).clamp(1.0 / 255.0, 1.0)
    } else {
        0.0
    };
    let lin: LinSrgb<f64> = Srgb::new(g, g, g).into_linear();
    [lin.red; 3]
}

fn tiers(px: usize, alpha: Finish) -> Result<(Image, Vec<String>), Box<dyn Error>> {
    let s32 = Scene::<f32>::new(alpha, FRONT_LIGHT)?;
    let s64 = Scene::<f64>::new(alpha, FRONT_LIGHT)?;
    let mut panels = TierPanels(Vec::new());
    registry::for_each_tier(&mut panels);
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    let mut notes = Vec::new();
    for TierPanel {
        name,
        eval,
        exponent,
    } in panels.0
    {
        let power = exponent(s64.material.lobe.get());
        let s64 = s64.with_exponent(Exponent::new(power)?);
        let reference = |n: Vec3<f32>| {
            let n = Vec3::new(f64::from(n.x), f64::from(n.y), f64::from(n.z));
            shade_tier::<Exact, f64>(&s64, n)
        };
        top.push(sphere(px, |n| rgb_f64(eval(&s32, n))));
        let mut max_diff = 0.0f64;
        bottom.push(sphere(px, |n| {
            let got = rgb_f64(eval(&s32, n));
            let want = rgb_f64(reference(n));
            let d = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
            max_diff = max_diff.max(d);
            log_grey(d)
        }));
        notes.push(format!(
            "{name}: max |f32 - f64 reference| = {max_diff:.3e}"
        ));
    }
    Ok((
        Image::column(&[Image::row(&top), Image::row(&bottom)]),
        notes,
    ))
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "target/phong-out".into()));
    let px: usize = match args.next() {
        Some(s) => s.parse()?,
        None => 256,
    };
    fs::create_dir_all(&dir)?;
    println!(
        "writing {px} px panels into {} ({SUPERSAMPLE}x{SUPERSAMPLE} samples per pixel)",
        dir.display()
    );
    let total = Instant::now();

    let write = |name: &str,
                 what: &str,
                 render: &dyn Fn() -> Result<(Image, Vec<String>), Box<dyn Error>>|
     -> Result<(), Box<dyn Error>> {
        let start = Instant::now();
        let (img, notes) = render()?;
        let path = dir.join(name);
        img.write_png(&path)?;
        let kb = fs::metadata(&path)?.len().div_ceil(1024);
        println!(
            "wrote {} ({}x{}, {kb} KiB) in {:.1} ms: {what}",
            path.display(),
            img.width,
            img.height,
            start.elapsed().as_secs_f64() * 1e3
        );
        for note in notes {
            println!("    {note}");
        }
        Ok(())
    };

    let eggshell = Scene::<f32>::new(Finish::Eggshell, FRONT_LIGHT)?;

    write(
        "terms.png",
        "ambient, diffuse, specular (Phong, α = 10), sum",
        &|| {
            let bare = eggshell.without_ambient();
            let panels = [
                shaded::<NoDiffuse, NoSpecular>(px, &eggshell),
                shaded::<Clamped, NoSpecular>(px, &bare),
                shaded::<NoDiffuse, Phong>(px, &bare),
                shaded::<Clamped, Phong>(px, &eggshell),
            ];
            Ok((Image::row(&panels), vec![]))
        },
    )?;

    write(
        "phong_vs_blinn.png",
        "Phong α = 10, Blinn-Phong α = 10, Blinn-Phong α = 40 (matched)",
        &|| {
            let matched = eggshell.with_exponent(Finish::Eggshell.blinn_phong_exponent());
            let panels = [
                shaded::<Clamped, Phong>(px, &eggshell),
                shaded::<Clamped, BlinnPhong>(px, &eggshell),
                shaded::<Clamped, BlinnPhong>(px, &matched),
            ];
            Ok((Image::row(&panels), vec![]))
        },
    )?;

    write(
        "exponents.png",
        "Phong at α = 10, 100, 1000, 10000",
        &|| {
            let panels = [
                Finish::Eggshell,
                Finish::Shiny,
                Finish::Glossy,
                Finish::MirrorLike,
            ]
            .map(|f| shaded::<Clamped, Phong>(px, &eggshell.with_exponent(f.exponent())));
            Ok((Image::row(&panels), vec![]))
        },
    )?;

    write(
        "two_sided.png",
        "clamped and two-sided Lambert, light behind the sphere (right)",
        &|| {
            let behind = Scene::<f32>::new(Finish::Eggshell, BACK_LIGHT)?;
            let panels = [
                shaded::<Clamped, NoSpecular>(px, &behind),
                shaded::<TwoSided, NoSpecular>(px, &behind),
            ];
            Ok((Image::row(&panels), vec![]))
        },
    )?;

    write(
        "tiers.png",
        "precision tiers (Phong α = 100): f32 result, log |f32 − f64 exact|",
        &|| tiers(px, Finish::Shiny),
    )?;

    println!("done in {:.1} ms", total.elapsed().as_secs_f64() * 1e3);
    Ok(())
}
