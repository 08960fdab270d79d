//! The exhaustive check behind [`Faithful::MAX_ULPS_F32`]: every `f32` `c ∈ (0, 1]` for each
//! exponent in [`ALPHAS`], and for the near-mirror form `(1 − x)^α` ([`Pow::pow_one_minus`])
//! every 7th `f32` `x ∈ [2⁻²⁴, 1)` and every 4099th below (the `f32` are dense near 0, where
//! the form is the same code path as `c^α` near 1), on two threads:
//!
//! ```sh
//! cargo run --release --example faithful_sweep            # the CI step, .ci/steps/31-faithful.sh
//! cargo run --release --example faithful_sweep -- --worst # also print the worst points
//! cargo run --release --example faithful_sweep -- --worst | python3 tools/faithful_check.py
//! cargo run --release --example faithful_sweep -- --alpha 100   # one exponent only
//! RUSTFLAGS="--cfg phong_faithful_f32" CARGO_TARGET_DIR=target/faithful-f32 cargo run --release --example faithful_sweep # the f32-only kernel
//! ```
//!
//! The kernel checked is the one the build uses (`Faithful::F32_ARITHMETIC`, printed first):
//! on x86-64 the `f64` one, with the `phong_faithful_f32` cfg the `f32`-only one of the Cortex-M4F.
//!
//! Error measure: `|got − exact| / ulp(exact)`, with `ulp(v) = 2^(k − 23)` for
//! `v ∈ [2^k, 2^(k+1))` and `2⁻¹⁴⁹` below `2⁻¹²⁶` (the spacing of `f32` at the real value).
//!
//! Reference: `c^α` by the platform's `f64` `pow` (glibc on x86-64 Linux, whose `pow` is
//! documented within 0.52 `f64` ulp, `sysdeps/ieee754/dbl-64/e_pow.c`), so its own error is at
//! most `2⁻⁵²` relative, i.e. `2⁻²⁸` `f32` ulps, `4·10⁻⁹`: far below the 0.05 ulps this sweep
//! resolves. For `(1 − x)^α`: `exp(α·ln_1p(−x))` in `f64` (glibc `exp` and `log1p` within 1 ulp
//! each; the product rounds once, so the relative error is at most `(|y| + 3)·2⁻⁵²` for
//! `y = α·ln(1 − x)`; at the `|y| ≤ 105` where the result does not round to 0 that is below
//! `3·10⁻¹⁴` relative, `5·10⁻⁷` `f32` ulps). The worst points are then confirmed at 50 digits by
//! `tools/faithful_check.py` (mpmath), which does not share glibc's roundings.
//!
//! Where the exact result is below `2⁻¹⁵¹` (found per exponent by bisection on the reference,
//! whose monotonicity in `c` is the exact function's up to its own error), the correctly rounded
//! result is `+0` and the check is `got == 0` without calling the reference. The sweep also
//! counts monotonicity reversals: in `c` (a larger `c` giving a smaller result) and in `α` (the
//! next larger `f32` exponent giving a larger result), with their largest size in ulps.
//!
//! Exits non-zero if any error exceeds `Faithful::MAX_ULPS_F32` or a reversal exceeds one ulp.

use phong::Exponent;
use phong::precision::{Faithful, Pow};
use phong_support::ulps::f32_ulp_at;
use std::thread;

/// The exponents checked exhaustively (others with `--alpha A`, e.g. `--alpha 0.3`: every `α`
/// below 1 costs a full pass over the 1.07·10⁹ `f32` in `(0, 1]`, as `α = 1` does).
const ALPHAS: [f32; 14] = [
    1.0, 2.5, 5.0, 7.3, 10.0, 33.3, 100.0, 123.456, 1000.0, 2718.28, 1e4, 65_504.0, 3.3e5, 1e6,
];

#[derive(Clone, Copy, Default)]
struct Stats {
    checked: u64,
    zeros: u64,
    max_ulps: f64,
    worst: (u32, f32, f32),
    rev_c: u64,
    rev_c_ulps: f64,
    rev_a: u64,
    rev_a_ulps: f64,
}

impl Stats {
    fn merge(&mut self, o: &Self) {
        self.checked += o.checked;
        self.zeros += o.zeros;
        if o.max_ulps > self.max_ulps {
            self.max_ulps = o.max_ulps;
            self.worst = o.worst;
        }
        self.rev_c += o.rev_c;
        self.rev_c_ulps = self.rev_c_ulps.max(o.rev_c_ulps);
        self.rev_a += o.rev_a;
        self.rev_a_ulps = self.rev_a_ulps.max(o.rev_a_ulps);
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Form {
    /// `c^α` over `c ∈ (0, 1]`.
    Pow,
    /// `(1 − x)^α` over `x ∈ (0, 1)`.
    OneMinus,
}

fn eval(form: Form, u: f32, a: Exponent<f32>) -> f32 {
    match form {
        Form::Pow => Faithful::pow(u, a),
        Form::OneMinus => Faithful::pow_one_minus(u, a),
    }
}

fn reference(form: Form, u: f32, a: f64) -> f64 {
    match form {
        Form::Pow => f64::from(u).powf(a),
        Form::OneMinus => (a * (-f64::from(u)).ln_1p()).exp(),
    }
}

/// The bit range of inputs whose exact result is at least `2⁻¹⁵¹` (the others must give 0).
fn live_range(form: Form, a: f64) -> (u32, u32) {
    let tiny = 2f64.powi(-151);
    match form {
        Form::Pow => {
            // smallest c with c^a >= tiny
            let (mut lo, mut hi) = (1u32, 1.0f32.to_bits());
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if reference(form, f32::from_bits(mid), a) >= tiny {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            (lo, 1.0f32.to_bits())
        }
        Form::OneMinus => {
            // largest x < 1 with (1 − x)^a >= tiny
            let (mut lo, mut hi) = (1u32, 1.0f32.to_bits() - 1);
            while lo < hi {
                let mid = lo + (hi - lo).div_ceil(2);
                if reference(form, f32::from_bits(mid), a) >= tiny {
                    lo = mid;
                } else {
                    hi = mid - 1;
                }
            }
            (1, lo)
        }
    }
}

fn sweep(form: Form, alpha: f32, threads: u32) -> Stats {
    let a = Exponent::new(alpha).unwrap();
    let a_up = Exponent::new(f32::from_bits(alpha.to_bits() + 1)).unwrap();
    let a64 = f64::from(alpha);
    let (live_lo, live_hi) = live_range(form, a64);
    let (all_lo, all_hi) = match form {
        Form::Pow => (1u32, 1.0f32.to_bits()),
        Form::OneMinus => (1u32, 1.0f32.to_bits() - 1),
    };
    let span = u64::from(all_hi - all_lo) + 1;
    let handles: Vec<_> = (0..threads)
        .map(|k| {
            let lo = all_lo + (span * u64::from(k) / u64::from(threads)) as u32;
            let hi = all_lo + (span * u64::from(k + 1) / u64::from(threads)) as u32 - 1;
            thread::spawn(move || {
                let mut s = Stats::default();
                let small = (1.0f32 / 16_777_216.0).to_bits();
                let stride = |b: u32| match form {
                    Form::Pow => 1,
                    Form::OneMinus if b < small => 4099,
                    Form::OneMinus => 7,
                };
                // The part of [lo, hi] whose exact result is below 2^-151: must be exactly 0.
                // Checked in blocks by a loop that vectorises (the reference is not needed).
                let (zlo, zhi) = match form {
                    Form::Pow => (lo, hi.min(live_lo.saturating_sub(1))),
                    Form::OneMinus => (lo.max(live_hi + 1), hi),
                };
                let mut block = Vec::with_capacity(4096);
                let mut out = vec![0.0f32; 4096];
                let mut b = zlo;
                while b <= zhi && zlo <= zhi {
                    block.clear();
                    while block.len() < 4096 && b <= zhi {
                        block.push(f32::from_bits(b));
                        b += stride(b);
                    }
                    let n = block.len();
                    match form {
                        Form::Pow => {
                            for (o, &u) in out[..n].iter_mut().zip(&block) {
                                *o = Faithful::pow(u, a);
                            }
                        }
                        Form::OneMinus => {
                            for (o, &u) in out[..n].iter_mut().zip(&block) {
                                *o = Faithful::pow_one_minus(u, a);
                            }
                        }
                    }
                    let bad = out[..block.len()].iter().position(|&r| r != 0.0);
                    assert!(
                        bad.is_none(),
                        "a = {alpha}: {:e} gives non-zero",
                        block[bad.unwrap_or(0)]
                    );
                    s.zeros += block.len() as u64;
                }
                let (lo, hi) = match form {
                    Form::Pow => (lo.max(live_lo), hi),
                    Form::OneMinus => (lo, hi.min(live_hi)),
                };
                let mut prev: Option<f32> = None;
                let mut bits = lo;
                while bits <= hi {
                    let cur = bits;
                    bits += stride(cur);
                    let bits = cur;
                    let u = f32::from_bits(bits);
                    let got = eval(form, u, a);
                    let exact = reference(form, u, a64);
                    let ulp = f32_ulp_at(exact);
                    let e = (f64::from(got) - exact).abs() / ulp;
                    s.checked += 1;
                    if e > s.max_ulps {
                        s.max_ulps = e;
                        s.worst = (bits, alpha, got);
                    }
                    // Monotone in c: increasing bits = increasing c (Pow) or x (OneMinus).
                    if let Some(p) = prev {
                        let rev = match form {
                            Form::Pow => p - got,
                            Form::OneMinus => got - p,
                        };
                        if rev > 0.0 {
                            s.rev_c += 1;
                            s.rev_c_ulps = s.rev_c_ulps.max(f64::from(rev) / ulp);
                        }
                    }
                    prev = Some(got);
                    let up = eval(form, u, a_up);
                    if up > got {
                        s.rev_a += 1;
                        s.rev_a_ulps = s.rev_a_ulps.max(f64::from(up - got) / ulp);
                    }
                }
                s
            })
        })
        .collect();
    let mut total = Stats::default();
    for h in handles {
        total.merge(&h.join().unwrap());
    }
    total
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let show_worst = args.iter().any(|a| a == "--worst");
    let only: Option<f32> = args
        .iter()
        .position(|a| a == "--alpha")
        .map(|i| args[i + 1].parse().expect("--alpha takes a number"));
    let alphas: Vec<f32> = only.map_or(ALPHAS.to_vec(), |a| vec![a]);
    let start = std::time::Instant::now();
    let threads = 2;
    let mut ok = true;
    let mut grand = Stats::default();
    println!(
        "Faithful (f32, {}): every f32 c in (0, 1] for c^a, a sample of x for (1-x)^a, {threads} threads; bound {} ulps",
        Faithful::NAME,
        Faithful::MAX_ULPS_F32
    );
    println!(
        "| form | alpha | checked | exact 0 | max ulps | worst input | reversals in c (max ulps) | reversals in alpha (max ulps) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for form in [Form::Pow, Form::OneMinus] {
        for &alpha in &alphas {
            let s = sweep(form, alpha, threads);
            let name = match form {
                Form::Pow => "c^a",
                Form::OneMinus => "(1-x)^a",
            };
            println!(
                "| {name} | {alpha} | {} | {} | {:.4} | {:e} | {} ({:.2}) | {} ({:.2}) |",
                s.checked,
                s.zeros,
                s.max_ulps,
                f32::from_bits(s.worst.0),
                s.rev_c,
                s.rev_c_ulps,
                s.rev_a,
                s.rev_a_ulps
            );
            if show_worst {
                let kind = if form == Form::Pow {
                    "pow"
                } else {
                    "one_minus"
                };
                println!(
                    "worst {kind} {:#010x} {:#010x} {:#010x} {:.9}",
                    s.worst.0,
                    s.worst.1.to_bits(),
                    s.worst.2.to_bits(),
                    s.max_ulps
                );
            }
            ok &=
                s.max_ulps <= Faithful::MAX_ULPS_F32 && s.rev_c_ulps <= 1.0 && s.rev_a_ulps <= 1.0;
            grand.merge(&s);
        }
    }
    println!(
        "total: {} points checked against the reference, {} checked to be exact 0, max {:.4} ulps (bound {}), {:.0} s",
        grand.checked,
        grand.zeros,
        grand.max_ulps,
        Faithful::MAX_ULPS_F32,
        start.elapsed().as_secs_f64()
    );
    if !ok {
        eprintln!("FAIL: the bound or the one-ulp monotonicity bound is exceeded");
        std::process::exit(1);
    }
}
