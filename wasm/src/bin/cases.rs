//! Native half of the wasm harness: builds the case table (phong's edge-case lists, the unit
//! configurations at every edge exponent, and pseudo-random inputs from `phong-support`'s
//! `Rng`), evaluates every case natively through the same wrapper functions the wasm module
//! exports, and prints the table as JSON for `check.mjs`. Two entries run `phong-support`'s
//! hand-derived cases inside the module (`hand_passed`, `hand_failed`: the native counts,
//! the failures 0, as `f32`):
//!
//! `{"fn": name, "args": [f32 bits…], "i": component (vector results only), "expected": f32 bits}`
//!
//! Bit patterns keep every value exact, NaN and `-0.0` included.

use phong::{edge, Vec3};
use phong_support::Rng;
use phong_wasm as w;
use std::fmt::Write as _;

/// One case: the export's name, its `f32` arguments, and the component index for vector results.
struct Case {
    name: &'static str,
    args: Vec<f32>,
    i: Option<u32>,
}

fn a3(v: Vec3<f32>) -> [f32; 3] {
    v.to_array()
}

fn cat(parts: &[&[f32]]) -> Vec<f32> {
    parts.concat()
}

fn eval(c: &Case) -> f32 {
    let a = &c.args;
    let i = c.i.unwrap_or(0);
    match c.name {
        "lambert" => w::lambert(a[0], a[1], a[2], a[3], a[4], a[5]),
        "lambert_two_sided" => w::lambert_two_sided(a[0], a[1], a[2], a[3], a[4], a[5]),
        "reflect" => w::reflect(a[0], a[1], a[2], a[3], a[4], a[5], i),
        "halfway" => w::halfway(a[0], a[1], a[2], a[3], a[4], a[5], i),
        "try_normalize" => w::try_normalize(a[0], a[1], a[2], i),
        "phong_lobe" => w::phong_lobe(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9]),
        "blinn_phong_lobe" => w::blinn_phong_lobe(a[0], a[1], a[2], a[3], a[4], a[5], a[6]),
        "phong" => w::phong(
            a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12], a[13],
            a[14], a[15],
        ),
        "blinn_phong" => w::blinn_phong(
            a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12], a[13],
            a[14], a[15],
        ),
        // Counts, exact as `f32`.
        "hand_passed" => w::hand_passed() as f32,
        "hand_failed" => w::hand_failed() as f32,
        other => panic!("no export named {other}"),
    }
}

fn cases() -> Vec<Case> {
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    let mut out = Vec::new();
    let mut push = |name, args, i| out.push(Case { name, args, i });

    // The hand-derived cases, run inside the module: as many hold as natively, none fails.
    assert_eq!(w::hand_failed(), 0, "hand-derived cases fail natively");
    push("hand_passed", Vec::new(), None);
    push("hand_failed", Vec::new(), None);

    // Directions: the edge vectors (extreme magnitudes, ±0, subnormal, ∞, NaN) and random units.
    let mut dirs: Vec<Vec3<f32>> = edge::vectors::<f32>().collect();
    dirs.extend((0..24).map(|_| rng.unit_vector::<f32>()));
    let exponents: Vec<f32> = edge::exponents::<f32>().collect();

    for &n in &dirs {
        for &l in &dirs {
            let nl = cat(&[&a3(n), &a3(l)]);
            push("lambert", nl.clone(), None);
            push("lambert_two_sided", nl, None);
            for i in 0..3 {
                push("reflect", cat(&[&a3(l), &a3(n)]), Some(i));
                push("halfway", cat(&[&a3(n), &a3(l)]), Some(i));
            }
        }
    }
    let mut to_normalize: Vec<[f32; 3]> = dirs.iter().map(|&d| a3(d)).collect();
    for s in edge::scalars::<f32>() {
        to_normalize.push([s, 1.0, 0.0]);
        to_normalize.push([s, s, -s]);
    }
    for v in to_normalize {
        for i in 0..3 {
            push("try_normalize", v.to_vec(), Some(i));
        }
    }

    // Lobes: every edge vector triple at three exponents, the unit configurations at every
    // edge exponent, random unit triples at random exponents, and two invalid exponents.
    let edge_dirs: Vec<Vec3<f32>> = edge::vectors::<f32>().collect();
    let mut lobe = |n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>, a: f32| {
        push("phong_lobe", cat(&[&a3(n), &a3(l), &a3(v), &[a]]), None);
        let h = phong::halfway(l, v);
        push("blinn_phong_lobe", cat(&[&a3(n), &a3(h), &[a]]), None);
    };
    for &n in &edge_dirs {
        for &l in &edge_dirs {
            for &v in &edge_dirs {
                for a in [0.0, 10.0, 1e6] {
                    lobe(n, l, v, a);
                }
            }
        }
    }
    for c in edge::configs::<f32>() {
        for &a in &exponents {
            lobe(c.n, c.l, c.v, a);
        }
    }
    for _ in 0..2000 {
        let (n, l, v) = (
            rng.unit_vector::<f32>(),
            rng.unit_vector::<f32>(),
            rng.unit_vector::<f32>(),
        );
        let a = rng.uniform(0.0, 2000.0);
        lobe(n, l, v, a);
    }
    lobe(Vec3::Z, Vec3::Z, Vec3::Z, -1.0);
    lobe(Vec3::Z, Vec3::Z, Vec3::Z, f32::NAN);

    // Full models: unit configurations at every edge exponent, then random geometry, material
    // and light, then one invalid material.
    let mut model = |n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>, mat: [f32; 7]| {
        let args = cat(&[&a3(n), &a3(l), &a3(v), &mat]);
        push("phong", args.clone(), None);
        push("blinn_phong", args, None);
    };
    for c in edge::configs::<f32>() {
        for &a in &exponents {
            model(c.n, c.l, c.v, [0.1, 0.6, 0.3, a, 0.2, 1.0, 1.5]);
        }
    }
    for _ in 0..2000 {
        let (n, l, v) = (
            rng.unit_vector::<f32>(),
            rng.unit_vector::<f32>(),
            rng.unit_vector::<f32>(),
        );
        let mat = [
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 2000.0),
            rng.uniform(0.0, 2.0),
            rng.uniform(0.0, 2.0),
            rng.uniform(0.0, 2.0),
        ];
        model(n, l, v, mat);
    }
    model(
        Vec3::Z,
        Vec3::Z,
        Vec3::Z,
        [1.5, 0.5, 0.5, 10.0, 1.0, 1.0, 1.0],
    );
    out
}

fn main() {
    let cases = cases();
    let mut json = String::from("[\n");
    for (k, c) in cases.iter().enumerate() {
        let bits: Vec<String> = c.args.iter().map(|a| a.to_bits().to_string()).collect();
        let i = c.i.map(|i| format!(",\"i\":{i}")).unwrap_or_default();
        let sep = if k + 1 < cases.len() { "," } else { "" };
        writeln!(
            json,
            "{{\"fn\":\"{}\",\"args\":[{}]{i},\"expected\":{}}}{sep}",
            c.name,
            bits.join(","),
            eval(c).to_bits()
        )
        .expect("writing to a String");
    }
    json.push_str("]\n");
    print!("{json}");
    eprintln!("{} cases", cases.len());
}
