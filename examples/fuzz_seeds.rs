//! Writes the fuzz seed corpus from `phong::edge` (the one edge-case list) into
//! `fuzz/corpus/<target>/` for every fuzz target, in the byte layout of
//! `phong_support::codec` (crates/support), so CI never needs committed seed files; also the
//! crafted regression inputs of `codec::regressions`.
//!
//! Run with `cargo run --example fuzz_seeds` (from the repository root).

#[allow(dead_code)]
use phong_support::codec;

use std::{fs, path::Path};

fn main() -> std::io::Result<()> {
    let mut blobs: Vec<Vec<u8>> = codec::seeds::<f32>().iter().map(codec::encode).collect();
    blobs.extend(codec::seeds::<f64>().iter().map(codec::encode));
    let regressions = codec::regressions();
    for target in ["directions", "terms", "models", "tiers"] {
        let dir = Path::new("fuzz/corpus").join(target);
        fs::create_dir_all(&dir)?;
        for (k, b) in blobs.iter().enumerate() {
            fs::write(dir.join(format!("edge-{k:04}")), b)?;
        }
        for (k, b) in regressions.iter().enumerate() {
            fs::write(dir.join(format!("regression-{k:02}")), b)?;
        }
    }
    println!(
        "wrote {} seeds and {} regression inputs for each of 4 targets under fuzz/corpus/",
        blobs.len(),
        regressions.len()
    );
    Ok(())
}
