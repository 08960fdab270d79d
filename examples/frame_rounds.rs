//! The loops of `bench/benches/frame/mod.rs` timed in interleaved rounds, best round kept: the
//! figure least moved by a shared machine's load (a neighbour's burst slows some rounds of
//! every loop alike instead of all of one loop's samples), beside criterion's medians of
//! `cargo bench -p phong-bench --bench frame`.
//!
//! ```sh
//! cargo run --release --example frame_rounds            # 1024², 15 rounds
//! cargo run --release --example frame_rounds -- 30 big  # 30 rounds, 3840×2160 too
//! RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native \
//!   cargo run --release --example frame_rounds
//! ```

#[path = "../bench/benches/frame/mod.rs"]
mod frame;

use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rounds: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(15);
    let sizes: &[(usize, usize)] = if args.iter().any(|a| a == "big") {
        &[(1024, 1024), (3840, 2160)]
    } else {
        &[(1024, 1024)]
    };
    let s = frame::scene();
    for &(w, h) in sizes {
        let mut f = frame::frame(w, h);
        let loops: Vec<_> = frame::loops()
            .into_iter()
            .filter(|(name, _)| w == 1024 || frame::BIG.contains(name))
            .collect();
        let mut best = vec![f64::INFINITY; loops.len()];
        for _ in 0..rounds {
            for (b, (_, run)) in best.iter_mut().zip(&loops) {
                let t = Instant::now();
                run(&s, &mut f);
                *b = b.min(t.elapsed().as_secs_f64() * 1e9 / f.len() as f64);
            }
        }
        let of = |name: &str| loops.iter().position(|(n, _)| *n == name).map(|i| best[i]);
        let roof = of("roof").unwrap_or(f64::NAN);
        println!("frame/{w}x{h} (best of {rounds} interleaved rounds)\n");
        println!("| loop | ns/px | / roof | glam loop / this |");
        println!("|---|---:|---:|---:|");
        for ((name, _), ns) in loops.iter().zip(&best) {
            let glam = of(if name.contains("point") {
                "glam-point"
            } else {
                "glam-dir"
            });
            let g = match glam {
                Some(g) if !name.starts_with("glam") && *name != "roof" => format!("{:.2}", g / ns),
                _ => "-".into(),
            };
            println!("| {name} | {ns:.2} | {:.2} | {g} |", ns / roof);
        }
        println!();
    }
}
