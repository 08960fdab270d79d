//! The README's sphere pictures `exponents.png` (Phong at α = 10, 100, 1000, 10000) and
//! `phong_vs_blinn.png` (Phong α = 10, Blinn-Phong α = 10 and 40) rendered twice: by the crate on
//! the CPU and by `phong::wgsl` in a `wgpu` compute shader on the adapter present (lavapipe in
//! CI), from the same `f32` normals, averaged and sRGB-encoded the same way. Writes each as
//! `NAME.png` (CPU) and `NAME_gpu.png` (GPU) and prints the largest difference of an 8-bit
//! channel, at the hardware `pow` tier (against the crate's default `Faithful`) and at the fast
//! tier (against `Fast`).
//!
//! ```sh
//! cargo run --release --example spheres -- [out-dir (target/phong-out)] [panel px (128)]
//! ```

use palette::{LinSrgb, Srgb};
use phong::precision::{Faithful, Fast, Pow};
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Finish, Light, Material, Phong, Rgb, Shader, Specular,
    Vec3, wgsl,
};
use std::error::Error;
use std::path::{Path, PathBuf};

/// Samples per pixel along each axis, as the CPU example.
const SUPERSAMPLE: usize = 3;
/// Pixels between and around panels.
const GUTTER: usize = 4;
/// Background: linear 0.0137 (sRGB grey 31/255), as the CPU example.
const BACKGROUND: f64 = 0.0137;

/// The unit normals of a `px`×`px` panel's samples (`None` off the sphere), row-major, each
/// pixel's `SUPERSAMPLE²` samples together: computed in `f64` and rounded to `f32`.
fn normals(px: usize) -> Vec<Option<Vec3<f32>>> {
    let mut out = Vec::with_capacity(px * px * SUPERSAMPLE * SUPERSAMPLE);
    let scale = 2.0 / (px * SUPERSAMPLE) as f64 / 0.92;
    let half = (px * SUPERSAMPLE) as f64 / 2.0;
    for row in 0..px {
        for col in 0..px {
            for sy in 0..SUPERSAMPLE {
                for sx in 0..SUPERSAMPLE {
                    let x = ((col * SUPERSAMPLE + sx) as f64 + 0.5 - half) * scale;
                    let y = (half - (row * SUPERSAMPLE + sy) as f64 - 0.5) * scale;
                    let r2 = x * x + y * y;
                    out.push(
                        (r2 < 1.0).then(|| Vec3::new(x as f32, y as f32, (1.0 - r2).sqrt() as f32)),
                    );
                }
            }
        }
    }
    out
}

/// One panel's settings: the lobe, the exponent.
#[derive(Clone, Copy)]
struct Panel {
    blinn: bool,
    alpha: f32,
}

/// The red plastic sphere of the CPU example under its light from the upper left.
fn scene(alpha: f32) -> Result<(Material<f32>, DirectionalLight<f32>), phong::Error> {
    let m = Material::new([0.8, 0.15, 0.1], [0.8, 0.15, 0.1], [0.6, 0.6, 0.6], alpha)?;
    let light = Light::new([0.25; 3], [1.0; 3], [1.0; 3])?;
    Ok((m, DirectionalLight::new(light, [-1.0f32, 1.0, 1.0])?))
}

fn cpu_sample<S: Specular<Params<f32> = phong::Exponent<f32>>>(
    alpha: f32,
    n: Vec3<f32>,
) -> Rgb<f32> {
    let (m, sun) = scene(alpha).unwrap();
    let inc = Shader::<Clamped, S>::prepare(sun.l(), Vec3::Z);
    Shader::<Clamped, S>::shade(&m, &sun.light, &inc, n)
}

/// Every sample of a panel on the CPU at tier `P`.
fn cpu_panel<P: Pow>(panel: Panel, ns: &[Option<Vec3<f32>>]) -> Vec<[f32; 3]> {
    ns.iter()
        .map(|n| match n {
            Some(n) => {
                let c = if panel.blinn {
                    cpu_sample::<BlinnPhong<P>>(panel.alpha, *n)
                } else {
                    cpu_sample::<Phong<P>>(panel.alpha, *n)
                };
                [c.r, c.g, c.b]
            }
            None => [f32::NAN; 3],
        })
        .collect()
}

/// Every sample of a panel on the GPU with `library` (a whole `phong::wgsl` module).
fn gpu_panel(library: &str, panel: Panel, ns: &[Option<Vec3<f32>>]) -> Vec<[f32; 3]> {
    let (m, sun) = scene(panel.alpha).unwrap();
    let (l, light) = (sun.l(), sun.light);
    let mut input = Vec::with_capacity(ns.len() * 3);
    for n in ns {
        let n = n.unwrap_or(Vec3::Z);
        input.extend([n.x, n.y, n.z]);
    }
    let arr = |c: Rgb<f32>| format!("vec3f({:e}, {:e}, {:e})", c.r, c.g, c.b);
    let model = if panel.blinn { "blinn_phong" } else { "phong" };
    // The material, light and direction as literals: each `f32` printed exactly (`{:e}` is the
    // shortest representation that reads back to the same bits).
    let body = format!(
        "fn body(k: u32) {{
            let m = PhongMaterial({}, {}, {}, {:e});
            let light = PhongLight({}, {}, {});
            put3(k * 3u, {model}(m, light, v3(k * 3u), vec3f({:e}, {:e}, {:e}), vec3f(0.0, 0.0, 1.0)));
        }}",
        arr(m.ambient.rgb()),
        arr(m.diffuse.rgb()),
        arr(m.specular.rgb()),
        m.lobe.get(),
        arr(light.ambient.rgb()),
        arr(light.diffuse.rgb()),
        arr(light.specular.rgb()),
        l.x,
        l.y,
        l.z,
    );
    let out = phong_gpu::gpu().run(library, &body, &input, 3, 3);
    out.chunks_exact(3)
        .zip(ns)
        .map(|(c, n)| {
            if n.is_some() {
                [c[0], c[1], c[2]]
            } else {
                [f32::NAN; 3]
            }
        })
        .collect()
}

/// A panel's 8-bit sRGB pixels from its samples: each pixel the mean of its samples in `f64`
/// (background off the sphere), clamped to [0, 1], encoded by `palette`.
fn encode(px: usize, samples: &[[f32; 3]]) -> Vec<[u8; 3]> {
    let per = SUPERSAMPLE * SUPERSAMPLE;
    (0..px * px)
        .map(|p| {
            let mut sum = [0.0f64; 3];
            for s in &samples[p * per..(p + 1) * per] {
                for k in 0..3 {
                    sum[k] += if s[k].is_nan() {
                        BACKGROUND
                    } else {
                        f64::from(s[k])
                    };
                }
            }
            let c = |k: usize| (sum[k] / per as f64).clamp(0.0, 1.0) as f32;
            let s: Srgb<u8> = Srgb::from_linear(LinSrgb::new(c(0), c(1), c(2)));
            [s.red, s.green, s.blue]
        })
        .collect()
}

/// Panels side by side with gutters, written as an RGB PNG.
fn write_row(path: &Path, px: usize, panels: &[Vec<[u8; 3]>]) -> Result<(), Box<dyn Error>> {
    let w = panels.len() * (px + GUTTER) + GUTTER;
    let h = px + 2 * GUTTER;
    let bg: Srgb<u8> = Srgb::from_linear(LinSrgb::new(
        BACKGROUND as f32,
        BACKGROUND as f32,
        BACKGROUND as f32,
    ));
    let mut bytes = vec![0u8; w * h * 3];
    for p in bytes.chunks_exact_mut(3) {
        p.copy_from_slice(&[bg.red, bg.green, bg.blue]);
    }
    for (i, panel) in panels.iter().enumerate() {
        let x0 = GUTTER + i * (px + GUTTER);
        for y in 0..px {
            for x in 0..px {
                let o = ((GUTTER + y) * w + x0 + x) * 3;
                bytes[o..o + 3].copy_from_slice(&panel[y * px + x]);
            }
        }
    }
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, u32::try_from(w)?, u32::try_from(h)?);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&bytes)?;
    writer.finish()?;
    Ok(())
}

/// The largest channel difference between two RGB PNG files of the same size, if both read.
fn png_diff(a: &Path, b: &Path) -> Option<u8> {
    let read = |p: &Path| -> Option<(u32, u32, Vec<u8>)> {
        let mut decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(p).ok()?));
        decoder.set_transformations(png::Transformations::EXPAND);
        let mut reader = decoder.read_info().ok()?;
        let mut buf = vec![0; reader.output_buffer_size()?];
        let info = reader.next_frame(&mut buf).ok()?;
        buf.truncate(info.buffer_size());
        (info.color_type == png::ColorType::Rgb).then_some((info.width, info.height, buf))
    };
    let (a, b) = (read(a)?, read(b)?);
    (a.0 == b.0 && a.1 == b.1).then(|| {
        a.2.iter()
            .zip(&b.2)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0)
    })
}

fn max_diff(a: &[Vec<[u8; 3]>], b: &[Vec<[u8; 3]>]) -> u8 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .flat_map(|(x, y)| (0..3).map(move |k| x[k].abs_diff(y[k])))
        .max()
        .unwrap_or(0)
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(args.next().unwrap_or_else(|| "target/phong-out".into()));
    let px: usize = args.next().map_or(Ok(128), |s| s.parse())?;
    std::fs::create_dir_all(&out)?;
    println!("adapter: {}", phong_gpu::gpu().name);
    let ns = normals(px);
    let phong = |f: Finish| Panel {
        blinn: false,
        alpha: f.exponent::<f32>().get(),
    };
    let eggshell = Finish::Eggshell.exponent::<f32>().get();
    let matched = Finish::Eggshell.blinn_phong_exponent::<f32>().get();
    let pictures = [
        (
            "exponents",
            vec![
                phong(Finish::Eggshell),
                phong(Finish::Shiny),
                phong(Finish::Glossy),
                phong(Finish::MirrorLike),
            ],
        ),
        (
            "phong_vs_blinn",
            vec![
                Panel {
                    blinn: false,
                    alpha: eggshell,
                },
                Panel {
                    blinn: true,
                    alpha: eggshell,
                },
                Panel {
                    blinn: true,
                    alpha: matched,
                },
            ],
        ),
    ];
    let mut worst = 0;
    for (name, panels) in &pictures {
        let cpu: Vec<_> = panels
            .iter()
            .map(|&p| encode(px, &cpu_panel::<Faithful>(p, &ns)))
            .collect();
        let gpu: Vec<_> = panels
            .iter()
            .map(|&p| encode(px, &gpu_panel(wgsl::HARDWARE, p, &ns)))
            .collect();
        let cpu_fast: Vec<_> = panels
            .iter()
            .map(|&p| encode(px, &cpu_panel::<Fast>(p, &ns)))
            .collect();
        let gpu_fast: Vec<_> = panels
            .iter()
            .map(|&p| encode(px, &gpu_panel(wgsl::FAST, p, &ns)))
            .collect();
        write_row(&out.join(format!("{name}.png")), px, &cpu)?;
        write_row(&out.join(format!("{name}_gpu.png")), px, &gpu)?;
        let (d, d_fast) = (max_diff(&cpu, &gpu), max_diff(&cpu_fast, &gpu_fast));
        worst = worst.max(d).max(d_fast);
        // The README's picture of the same name (128 px panels), where this runs in the repository.
        let readme = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../doc/img/{name}.png"));
        if let Some(r) = png_diff(&out.join(format!("{name}_gpu.png")), &readme) {
            println!("{name}: the GPU picture against the README's doc/img/{name}.png: {r}/255");
            worst = worst.max(r);
        }
        println!(
            "{name}: largest 8-bit sRGB difference, GPU hardware pow vs CPU Faithful: {d}/255; GPU fast vs CPU Fast: {d_fast}/255 (wrote {name}.png and {name}_gpu.png in {})",
            out.display()
        );
    }
    if worst > 1 {
        return Err(
            format!("the GPU and CPU pictures differ by {worst}/255 (more than 1/255)").into(),
        );
    }
    Ok(())
}
