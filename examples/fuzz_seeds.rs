//! Writes the fuzz seed corpus from `phong::edge` (the one edge-case list) into
//! `fuzz/corpus/<target>/` for every fuzz target, in the byte layout of
//! `fuzz/src/codec.rs`, so CI never needs committed seed files.
//!
//! Run with `cargo run --example fuzz_seeds` (from the repository root).

#[path = "../fuzz/src/codec.rs"]
#[allow(dead_code)]
mod codec;

use std::{fs, path::Path};

fn main() -> std::io::Result<()> {
    let mut blobs: Vec<Vec<u8>> = codec::seeds::<f32>().iter().map(codec::encode).collect();
    blobs.extend(codec::seeds::<f64>().iter().map(codec::encode));
    for target in ["directions", "terms", "models", "tiers"] {
        let dir = Path::new("fuzz/corpus").join(target);
        fs::create_dir_all(&dir)?;
        for (k, b) in blobs.iter().enumerate() {
            fs::write(dir.join(format!("edge-{k:04}")), b)?;
        }
    }
    println!(
        "wrote {} seeds for each of 4 targets under fuzz/corpus/",
        blobs.len()
    );
    Ok(())
}
