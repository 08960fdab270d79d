//! The exhaustive release-mode check behind `Fast::MAX_REL_ERROR_F32` (the debug-mode test in
//! `tests/it/precision.rs` covers a subset):
//!
//! ```sh
//! cargo run --release --example fast_sweep -- --full   # about 5 minutes
//! cargo run --release --example fast_sweep             # every 3rd point of each part (CI)
//! ```
//!
//! 1. every `f32` in `(0, 1)`, each with an exponent aimed so that `α·log2 c` is spread over
//!    `[−33, 0]` (the high-|y| end is where the error peaks; `−32` is the flush threshold);
//! 2. every 17th `f32` in `[0, 1]` times α ∈ {1, 2, 5, 10, 100, 1000, 10⁴, 10⁵, 10⁶};
//! 3. every `f32` in `[1 − 2⁻¹⁰, 1]` times 3000 exponents log-spaced in `[10⁻³, 10⁶]`;
//! 4. the near-mirror form `(1 − x)^α` on every 5th `f32` `x ∈ [0, 1]` with aimed exponents.
//!
//! Prints the maximum relative error of each part where the exact result is at least `2⁻³²`,
//! and counts results that break the flush rule or the range; exits with status 1 if any part
//! exceeds `Fast::MAX_REL_ERROR_F32` or breaks a rule (CI runs it: `.ci/steps/30-tiers.sh`).

use phong::Exponent;
use phong::precision::{Fast, Pow};

#[derive(Default)]
struct Stat {
    worst: f64,
    at: (f32, f32),
    bad: u64,
    n: u64,
}

impl Stat {
    fn add(&mut self, c: f32, a: f32, got: f32, exact: f64) {
        self.n += 1;
        let thr = Fast::FLUSH_BELOW_F32;
        let in_range = got.is_finite() && (0.0..=1.0).contains(&got);
        let subnormal = got != 0.0 && got < f32::MIN_POSITIVE;
        if !in_range || subnormal {
            self.bad += 1;
            return;
        }
        if exact < thr * (1.0 - 1e-5) {
            if got != 0.0 {
                self.bad += 1;
            }
            return;
        }
        if got == 0.0 && exact < thr * (1.0 + 1e-5) {
            return;
        }
        let e = (f64::from(got) - exact).abs() / exact;
        if e > self.worst {
            self.worst = e;
            self.at = (c, a);
        }
    }
    fn show(&self, what: &str, ok: &mut bool) {
        *ok &= self.bad == 0 && self.worst <= Fast::MAX_REL_ERROR_F32;
        println!(
            "{what}: {} points, max rel error {:.3e} at c = {:e}, a = {:e}; rule breaks {}",
            self.n, self.worst, self.at.0, self.at.1, self.bad
        );
    }
}

fn hash(x: u32) -> f64 {
    let mut h = u64::from(x).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    h ^= h >> 29;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 32;
    (h >> 11) as f64 / (1u64 << 53) as f64
}

fn main() {
    let k: usize = if std::env::args().any(|a| a == "--full") {
        1
    } else {
        3
    };
    let mut ok = true;
    let pow = |c: f32, a: f32| Fast::pow(c, Exponent::new(a).unwrap());
    let mut s = Stat::default();
    for bits in (1..1.0f32.to_bits()).step_by(k) {
        let c = f32::from_bits(bits);
        let l = f64::from(c).log2();
        let a = ((-33.0 * hash(bits)) / l).min(1e6) as f32;
        s.add(c, a, pow(c, a), f64::from(c).powf(f64::from(a)));
    }
    s.show("1. every f32 in (0,1), aimed a", &mut ok);

    let mut s = Stat::default();
    for a in [1.0f32, 2.0, 5.0, 10.0, 100.0, 1000.0, 1e4, 1e5, 1e6] {
        for bits in (0..=1.0f32.to_bits()).step_by(17 * k) {
            let c = f32::from_bits(bits);
            let exact = if c > 0.0 {
                f64::from(c).powf(f64::from(a))
            } else {
                0.0
            };
            s.add(c, a, pow(c, a), exact);
        }
    }
    s.show("2. every 17th f32 in [0,1] x a grid", &mut ok);

    let mut s = Stat::default();
    let lo = (1.0f32 - 1.0 / 1024.0).to_bits();
    for i in (0..3000).step_by(k) {
        let a = (1e-3f64 * 1e9f64.powf(f64::from(i) / 2999.0)) as f32;
        for bits in lo..=1.0f32.to_bits() {
            let c = f32::from_bits(bits);
            s.add(c, a, pow(c, a), f64::from(c).powf(f64::from(a)));
        }
    }
    s.show("3. every f32 in [1-2^-10, 1] x 3000 a", &mut ok);

    let mut s = Stat::default();
    for bits in (1..1.0f32.to_bits()).step_by(5 * k) {
        let x = f32::from_bits(bits);
        let l = (-f64::from(x)).ln_1p() / core::f64::consts::LN_2;
        let a = ((-33.0 * hash(bits)) / l).min(1e6) as f32;
        let got = Fast::pow_one_minus(x, Exponent::new(a).unwrap());
        let exact = (f64::from(a) * (-f64::from(x)).ln_1p()).exp();
        s.add(x, a, got, exact);
    }
    s.show("4. (1-x)^a, every 5th f32 x in (0,1), aimed a", &mut ok);
    println!(
        "bound Fast::MAX_REL_ERROR_F32 = {:e}: {}",
        Fast::MAX_REL_ERROR_F32,
        if ok { "holds" } else { "VIOLATED" }
    );
    if !ok {
        std::process::exit(1);
    }
}
