//! What the two programs of this crate share: linear-radiance images of unit spheres, laid out in
//! captioned grids, and text drawn into the picture with a bundled font.
//!
//! - `spheres` (`src/bin/spheres.rs`): the README's pictures, each panel labelled.
//! - `tradeoff` (`src/bin/tradeoff.rs`): the speed against accuracy table, and the same trade
//!   as a plot.
//!
//! Text: plotters' bitmap backend draws into the 8-bit sRGB buffer, with `ab_glyph` rasterising
//! DejaVu Sans from the `dejavu` crate, so the output does not depend on the fonts a machine has.

use palette::{LinSrgb, Srgb};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::error::Error;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;
use std::sync::Once;

/// The family name the bundled font is registered under.
pub const FONT: &str = "sans-serif";

/// Registers DejaVu Sans (regular) as [`FONT`] for plotters, once per process.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular()).is_err()
        {
            panic!("the bundled DejaVu Sans is not a font ab_glyph reads");
        }
    });
}

/// Samples per pixel along each axis.
pub const SUPERSAMPLE: usize = 3;
/// Pixels between panels.
pub const GUTTER: usize = 4;
/// Background grey, between panels and around the spheres: linear 0.0137, which encodes to the
/// display grey 0.12 (31/255) in sRGB.
pub const BACKGROUND: [f64; 3] = [0.0137, 0.0137, 0.0137];
/// The colour of the captions (sRGB).
pub const TEXT: RGBColor = RGBColor(225, 225, 225);

/// A linear-radiance image, row-major.
#[derive(Clone)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Linear RGB per pixel.
    pub pixels: Vec<[f64; 3]>,
}

impl Image {
    /// A `width`×`height` image of colour `c`.
    #[must_use]
    pub fn filled(width: usize, height: usize, c: [f64; 3]) -> Self {
        Self {
            width,
            height,
            pixels: vec![c; width * height],
        }
    }

    fn blit(&mut self, src: &Image, x0: usize, y0: usize) {
        for y in 0..src.height {
            let dst = (y0 + y) * self.width + x0;
            self.pixels[dst..dst + src.width]
                .copy_from_slice(&src.pixels[y * src.width..(y + 1) * src.width]);
        }
    }

    /// The image as 8-bit sRGB: each linear channel clamped to `[0, 1]` and encoded with the
    /// sRGB transfer function by `palette`.
    #[must_use]
    pub fn to_srgb8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|&[r, g, b]| {
                let c = |x: f64| x.clamp(0.0, 1.0) as f32;
                let s: Srgb<u8> = Srgb::from_linear(LinSrgb::new(c(r), c(g), c(b)));
                [s.red, s.green, s.blue]
            })
            .collect()
    }
}

/// A `px`×`px` panel of a unit sphere filling most of it: `f` gets the unit normal at each
/// sample (computed in `f64`, rounded to `f32` so every float type sees the same normal) and
/// returns its colour; samples off the sphere are background. Each pixel averages the samples.
pub fn sphere(px: usize, mut f: impl FnMut([f32; 3]) -> [f64; 3]) -> Image {
    let mut img = Image::filled(px, px, BACKGROUND);
    let scale = 2.0 / (px * SUPERSAMPLE) as f64 / 0.92; // the sphere spans 92% of the panel
    let per_pixel = (SUPERSAMPLE * SUPERSAMPLE) as f64;
    let half = (px * SUPERSAMPLE) as f64 / 2.0;
    for row in 0..px {
        for col in 0..px {
            let mut sum = [0.0; 3];
            for sy in 0..SUPERSAMPLE {
                for sx in 0..SUPERSAMPLE {
                    let x = ((col * SUPERSAMPLE + sx) as f64 + 0.5 - half) * scale;
                    let y = (half - (row * SUPERSAMPLE + sy) as f64 - 0.5) * scale;
                    let r2 = x * x + y * y;
                    let c = if r2 < 1.0 {
                        let z = (1.0 - r2).sqrt();
                        f([x as f32, y as f32, z as f32])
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

/// One panel of a grid and the caption lines under it.
pub struct Cell {
    /// The panel.
    pub image: Image,
    /// Lines of text under the panel, centred, each shrunk to fit its width.
    pub caption: Vec<String>,
}

impl Cell {
    /// A panel with its caption lines.
    #[must_use]
    pub fn new(image: Image, caption: &[&str]) -> Self {
        Self {
            image,
            caption: caption.iter().map(|s| (*s).to_string()).collect(),
        }
    }
}

/// An 8-bit sRGB picture with text drawn into it.
pub struct Picture {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// RGB bytes, row-major.
    pub rgb: Vec<u8>,
}

/// The caption font size for panels `px` wide: 12 px at the README's 128 px panels.
#[must_use]
pub fn font_size(px: usize) -> f64 {
    (px as f64 * 0.094).max(11.0)
}

/// Rows of captioned panels, `GUTTER` pixels apart and around; under each row a strip as tall as
/// its longest caption, each line centred under its panel in [`TEXT`] at [`font_size`] of the
/// panel's width (smaller where a line would not fit).
///
/// # Errors
/// Where plotters cannot draw the text.
pub fn grid(rows: &[Vec<Cell>]) -> Result<Picture, Box<dyn Error>> {
    register_font();
    let px = rows
        .iter()
        .flatten()
        .map(|c| c.image.width)
        .max()
        .unwrap_or(0);
    let size = font_size(px);
    let line = (size * 1.3).ceil() as usize;
    let strip = |r: &Vec<Cell>| r.iter().map(|c| c.caption.len()).max().unwrap_or(0) * line;
    let width = rows
        .iter()
        .map(|r| r.iter().map(|c| c.image.width + GUTTER).sum::<usize>() + GUTTER)
        .max()
        .unwrap_or(0);
    let height = rows
        .iter()
        .map(|r| r.iter().map(|c| c.image.height).max().unwrap_or(0) + strip(r) + GUTTER)
        .sum::<usize>()
        + GUTTER;
    let mut canvas = Image::filled(width, height, BACKGROUND);
    // (text, centre x, top y, room) for every caption line.
    let mut texts = Vec::new();
    let mut y0 = GUTTER;
    for r in rows {
        let h = r.iter().map(|c| c.image.height).max().unwrap_or(0);
        let mut x0 = GUTTER;
        for c in r {
            canvas.blit(&c.image, x0, y0);
            for (i, t) in c.caption.iter().enumerate() {
                texts.push((
                    t.clone(),
                    x0 + c.image.width / 2,
                    y0 + h + i * line + 2,
                    c.image.width,
                ));
            }
            x0 += c.image.width + GUTTER;
        }
        y0 += h + strip(r) + GUTTER;
    }
    let mut rgb = canvas.to_srgb8();
    {
        let root =
            BitMapBackend::with_buffer(&mut rgb, (u32::try_from(width)?, u32::try_from(height)?))
                .into_drawing_area();
        for (t, cx, top, room) in texts {
            let mut s = size;
            let mut font = (FONT, s).into_font();
            while font.box_size(&t)?.0 as usize > room.saturating_sub(2) && s > 6.0 {
                s -= 0.5;
                font = (FONT, s).into_font();
            }
            let w = font.box_size(&t)?.0 as i32;
            let style = font.color(&TEXT);
            root.draw_text(&t, &style, (cx as i32 - w / 2, top as i32))?;
        }
        root.present()?;
    }
    Ok(Picture { width, height, rgb })
}

impl Picture {
    /// Writes the picture as an 8-bit RGB PNG.
    ///
    /// # Errors
    /// Where the file cannot be written.
    pub fn write_png(&self, path: &Path) -> Result<(), Box<dyn Error>> {
        write_png(path, self.width, self.height, &self.rgb)
    }
}

/// Writes 8-bit RGB bytes as a PNG (the `png` crate, high compression).
///
/// # Errors
/// Where the file cannot be written.
pub fn write_png(
    path: &Path,
    width: usize,
    height: usize,
    rgb: &[u8],
) -> Result<(), Box<dyn Error>> {
    let mut encoder = png::Encoder::new(
        BufWriter::new(File::create(path)?),
        u32::try_from(width)?,
        u32::try_from(height)?,
    );
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(())
}
