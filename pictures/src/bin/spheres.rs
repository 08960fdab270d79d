//! Renders unit spheres under one directional light and writes the pictures as PNG files, each
//! panel labelled under it (the term, the model and `α`, the tier and its measured error):
//!
//! - `terms.png`: ambient, diffuse, specular (Phong) and their sum, side by side;
//! - `phong_vs_blinn.png`: Phong at `α`, Blinn-Phong at the same `α`, Blinn-Phong at `4α`
//!   ([`Finish::blinn_phong_exponent`]), which matches Phong's highlight;
//! - `exponents.png`: Phong at the exponent series 10, 100, 1000, 10000 ([`Finish`] presets);
//! - `two_sided.png`: clamped and two-sided Lambert with the light behind the sphere;
//! - `tiers.png`: every precision tier of [`registry`] in `f32` (top row) and each one's
//!   difference from an `f64` reference of the model written out here (not the crate's code), at
//!   the exponent the tier raises to (bottom row, log scale: black is an exact match, white a
//!   difference of 0.1 or more, each step of 1/8 of the range a factor of 10), with the largest
//!   difference of each panel measured in the run under it.
//!
//! ```sh
//! cargo run --release -p phong-pictures --bin spheres                # target/phong-out/, 256 px
//! cargo run --release -p phong-pictures --bin spheres -- doc/img 128 # the README's pictures
//! ```
//!
//! The viewer looks down `−z` (so `v = +z` everywhere, orthographic); the light is directional,
//! so each panel builds its `Incidence` once with [`Shader::prepare`] and shades every pixel with
//! [`Shader::shade`]. Each pixel averages 3×3 samples; values are linear radiance clamped to
//! `[0, 1]` and written as 8-bit sRGB (the transfer function from the `palette` crate); the
//! captions are drawn by `phong_pictures::grid`.

use palette::{LinSrgb, Srgb};
use phong::registry::{self, TierVisitor};
use phong::{
    BlinnPhong, Clamped, Diffuse, DirectionalLight, Finish, Float, Light, Material, NoDiffuse,
    NoSpecular, Phong, Pow, Reflectance, Rgb, Shader, Specular, TwoSided, Vec3,
};
use phong_pictures::{Cell, Image, Picture, grid};
use phong_support::tiers::label;
use std::error::Error;
use std::fs;
use std::path::PathBuf;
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

/// A unit sphere's panel whose normals (`f32`) `f` shades.
fn sphere(px: usize, mut f: impl FnMut(Vec3<f32>) -> [f64; 3]) -> Image {
    phong_pictures::sphere(px, |n| f(Vec3::from(n)))
}

/// The material's reflectances (ambient, diffuse, specular) and the light's intensities
/// (ambient, diffuse, specular): a red plastic-like sphere under a white light. The `f32` and
/// `f64` scenes and the reference hold these same numbers.
const REFLECTANCE: [[f32; 3]; 3] = [[0.8, 0.15, 0.1], [0.8, 0.15, 0.1], [0.6, 0.6, 0.6]];
const INTENSITY: [[f32; 3]; 3] = [[0.25, 0.25, 0.25], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]];

/// The scene shared by every panel: one material, one directional light, the viewer on `+z`.
#[derive(Clone, Copy)]
struct Scene<T> {
    material: Material<T>,
    sun: DirectionalLight<T>,
    v: Vec3<T>,
}

impl<T: Float> Scene<T> {
    /// The sphere of [`REFLECTANCE`] under [`INTENSITY`] from `towards_light`, with the given
    /// Phong `α`.
    fn new(alpha: Finish, towards_light: [f32; 3]) -> Result<Self, phong::Error> {
        let t = |x: f32| T::from_f64(f64::from(x));
        let rgb = |c: [f32; 3]| Rgb::new(t(c[0]), t(c[1]), t(c[2]));
        let [ra, rd, rs] = REFLECTANCE.map(rgb);
        let [la, ld, ls] = INTENSITY.map(rgb);
        let material = Material::new(ra, rd, rs, alpha.exponent::<T>().get())?;
        let light = Light::new(la, ld, ls)?;
        Ok(Self {
            material,
            sun: DirectionalLight::new(light, towards_light.map(t))?,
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

/// The full Phong model at tier `P` in `f32`.
fn shade_tier<P: Pow, T: Float>(scene: &Scene<T>, n: Vec3<T>) -> Rgb<T> {
    type M<P> = Shader<Clamped, Phong<P>>;
    let inc = M::<P>::prepare(scene.sun.l(), scene.v);
    M::<P>::shade(&scene.material, &scene.sun.light, &inc, n)
}

/// The reference for `tiers.png`: the Phong model `Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0,
/// v·r)^α` (no specular where `n·l ≤ 0`) written out in `f64` from [`REFLECTANCE`],
/// [`INTENSITY`] and the unrounded direction [`FRONT_LIGHT`], `v = +z`, at the `f32` normal:
/// none of the crate's code or `f32` roundings.
fn reference(n: Vec3<f32>, alpha: f64) -> [f64; 3] {
    let n = [n.x, n.y, n.z].map(f64::from);
    let l = FRONT_LIGHT.map(f64::from);
    let len = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    let l = l.map(|c| c / len);
    let nl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
    let vr = 2.0 * nl * n[2] - l[2]; // v = +z: v·r is r's z
    let lobe = if nl > 0.0 && vr > 0.0 {
        vr.powf(alpha)
    } else {
        0.0
    };
    let w = |c: [f32; 3]| c.map(f64::from);
    let ([ra, rd, rs], [la, ld, ls]) = (REFLECTANCE.map(w), INTENSITY.map(w));
    [0, 1, 2].map(|k| ra[k] * la[k] + rd[k] * ld[k] * nl.max(0.0) + rs[k] * ls[k] * lobe)
}

/// `d ≥ 0` on a log scale: 0 is black, `1e-9` just above it, `0.1` and above white. The scale
/// is in display (sRGB-encoded) grey, equal steps per decade on screen; returned as the linear
/// value that the sRGB encoding turns back into that grey.
fn log_grey(d: f64) -> [f64; 3] {
    let g = if d > 0.0 {
        ((d.log10() + 9.0) / 8.0).clamp(1.0 / 255.0, 1.0)
    } else {
        0.0
    };
    let lin: LinSrgb<f64> = Srgb::new(g, g, g).into_linear();
    [lin.red; 3]
}

/// `α` as the captions write it: `α = 100`.
fn alpha_caption(a: f64) -> String {
    format!("α = {a}")
}

fn tiers(px: usize, alpha: Finish) -> Result<(Picture, Vec<String>), Box<dyn Error>> {
    let s32 = Scene::<f32>::new(alpha, FRONT_LIGHT)?;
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
        let power = exponent(f64::from(s32.material.lobe.get()));
        let image = sphere(px, |n| rgb_f64(eval(&s32, n)));
        top.push(Cell::new(image, &[&name, &alpha_caption(power)]));
        let mut max_diff = 0.0f64;
        let image = sphere(px, |n| {
            let got = rgb_f64(eval(&s32, n));
            let want = reference(n, power);
            let d = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
            max_diff = max_diff.max(d);
            log_grey(d)
        });
        bottom.push(Cell::new(image, &[&format!("max error {max_diff:.1e}")]));
        notes.push(format!(
            "{name}: max |f32 - f64 reference| = {max_diff:.3e}"
        ));
    }
    Ok((grid(&[top, bottom])?, notes))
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
        "writing {px} px panels into {} ({}x{} samples per pixel)",
        dir.display(),
        phong_pictures::SUPERSAMPLE,
        phong_pictures::SUPERSAMPLE
    );
    let total = Instant::now();

    let write = |name: &str,
                 what: &str,
                 render: &dyn Fn() -> Result<(Picture, Vec<String>), Box<dyn Error>>|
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
    let a10 = alpha_caption(f64::from(Finish::Eggshell.exponent::<f32>().get()));

    write(
        "terms.png",
        "ambient, diffuse, specular (Phong, α = 10), sum",
        &|| {
            let bare = eggshell.without_ambient();
            let row = vec![
                Cell::new(shaded::<NoDiffuse, NoSpecular>(px, &eggshell), &["ambient"]),
                Cell::new(shaded::<Clamped, NoSpecular>(px, &bare), &["diffuse"]),
                Cell::new(
                    shaded::<NoDiffuse, Phong>(px, &bare),
                    &[&format!("specular, {a10}")],
                ),
                Cell::new(shaded::<Clamped, Phong>(px, &eggshell), &["sum"]),
            ];
            Ok((grid(&[row])?, vec![]))
        },
    )?;

    write(
        "phong_vs_blinn.png",
        "Phong α = 10, Blinn-Phong α = 10, Blinn-Phong α = 40 (matched)",
        &|| {
            let matched_alpha = Finish::Eggshell.blinn_phong_exponent::<f32>();
            let matched = eggshell.with_exponent(matched_alpha);
            let row = vec![
                Cell::new(shaded::<Clamped, Phong>(px, &eggshell), &["Phong", &a10]),
                Cell::new(
                    shaded::<Clamped, BlinnPhong>(px, &eggshell),
                    &["Blinn-Phong", &a10],
                ),
                Cell::new(
                    shaded::<Clamped, BlinnPhong>(px, &matched),
                    &[
                        "Blinn-Phong",
                        &alpha_caption(f64::from(matched_alpha.get())),
                    ],
                ),
            ];
            Ok((grid(&[row])?, vec![]))
        },
    )?;

    write(
        "exponents.png",
        "Phong at α = 10, 100, 1000, 10000",
        &|| {
            let row = [
                Finish::Eggshell,
                Finish::Shiny,
                Finish::Glossy,
                Finish::MirrorLike,
            ]
            .map(|f| {
                let a = f.exponent::<f32>();
                Cell::new(
                    shaded::<Clamped, Phong>(px, &eggshell.with_exponent(a)),
                    &[&format!("{f:?}"), &alpha_caption(f64::from(a.get()))],
                )
            });
            Ok((grid(&[row.into()])?, vec![]))
        },
    )?;

    write(
        "two_sided.png",
        "clamped and two-sided Lambert, light behind the sphere (right)",
        &|| {
            let behind = Scene::<f32>::new(Finish::Eggshell, BACK_LIGHT)?;
            let row = vec![
                Cell::new(
                    shaded::<Clamped, NoSpecular>(px, &behind),
                    &["clamped", "max(0, n·l)"],
                ),
                Cell::new(
                    shaded::<TwoSided, NoSpecular>(px, &behind),
                    &["two-sided", "|n·l|"],
                ),
            ];
            Ok((grid(&[row])?, vec![]))
        },
    )?;

    write(
        "tiers.png",
        "precision tiers (Phong α = 100): f32 result, log |f32 − f64 reference|",
        &|| tiers(px, Finish::Shiny),
    )?;

    println!("done in {:.1} ms", total.elapsed().as_secs_f64() * 1e3);
    Ok(())
}
