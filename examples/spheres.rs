//! Shades a unit sphere under one directional light with the full Blinn-Phong model and writes
//! it as a binary PPM image, `target/phong-out/sphere.ppm`.
//!
//! Run with `cargo run --release --example spheres`.

use phong::{BlinnPhong, Clamped, Directional, Light, Material, Shader, Vec3};
use std::{fs, io::Write, path::PathBuf, time::Instant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    const SIZE: usize = 256;
    type Model = Shader<Clamped, BlinnPhong>;
    let material = Material::<f32>::new([0.1, 0.1, 0.1], [0.8, 0.2, 0.2], [0.5; 3], 200.0)?;
    let sun = Directional::new(Light::new([0.2; 3], [1.0; 3], [1.0; 3])?, [-1.0, 1.0, 1.0])?;
    let v = Vec3::Z;
    let inc = Model::prepare(sun.l(), v); // once per light: h does not depend on n

    let start = Instant::now();
    let mut pixels = Vec::with_capacity(SIZE * SIZE * 3);
    for row in 0..SIZE {
        for col in 0..SIZE {
            let x = (col as f32 + 0.5) / SIZE as f32 * 2.0 - 1.0;
            let y = 1.0 - (row as f32 + 0.5) / SIZE as f32 * 2.0;
            let r2 = x * x + y * y;
            let rgb = if r2 <= 1.0 {
                let n = Vec3::new(x, y, (1.0 - r2).sqrt());
                Model::shade(&material, &sun.light, &inc, n)
            } else {
                phong::Rgb::BLACK
            };
            for c in rgb.to_array() {
                pixels.push((c.min(1.0) * 255.0 + 0.5) as u8);
            }
        }
    }
    let elapsed = start.elapsed();

    let dir = PathBuf::from("target/phong-out");
    fs::create_dir_all(&dir)?;
    let path = dir.join("sphere.ppm");
    let mut file = fs::File::create(&path)?;
    write!(file, "P6\n{SIZE} {SIZE}\n255\n")?;
    file.write_all(&pixels)?;
    println!("wrote {} ({SIZE}x{SIZE}) in {elapsed:?}", path.display());
    Ok(())
}
