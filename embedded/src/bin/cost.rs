//! Cost firmware for a Cortex-M4F (`thumbv7em-none-eabihf`): instructions per evaluation of the
//! specular power `c^α` for every registered precision tier (`phong::registry`), and per shaded
//! pixel of `Shader<Clamped, BlinnPhong<P>>` with one directional light, printed as Markdown
//! tables over semihosting.
//!
//! Method: QEMU's `-icount shift=0` advances virtual time by exactly 1 ns per executed
//! instruction, and SysTick on the processor clock (the mps2-an386's 25 MHz SYSCLK) counts down
//! once every 40 ns, so one tick is exactly [`INSTRUCTIONS_PER_TICK`] instructions. The firmware
//! checks that conversion first, on code of known length (a block of `nop`s and a `subs`/`bne`
//! loop), and exits with a failure if it does not hold (for example without `-icount`). Each
//! tier runs the same loop over the same inputs, with inputs and results passed through
//! `black_box`; the cost of the loop itself, measured with a kernel that returns its input, is
//! subtracted. These are instructions, not cycles: on silicon the FPU's division and square
//! root take 14 cycles, loads and taken branches more than one.
//!
//! Run under QEMU (the runner, with `-icount shift=0`, is set in `.cargo/config.toml`):
//!
//! ```sh
//! cd embedded && cargo run --release --bin cost
//! ```
#![no_std]
#![no_main]

use core::arch::asm;
use core::fmt;
use core::hint::black_box;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;
use phong::precision::Pow;
use phong::registry::{for_each_tier, TierVisitor};
use phong::{
    BlinnPhong, Clamped, Exact, Exponent, Fast, Float, Light, Material, NearMirror, NoSpecular,
    Rgb, Shader, Specular, Vec3,
};

/// Instructions per SysTick tick: `-icount shift=0` is 2⁰ ns of virtual time per instruction,
/// and SysTick on the processor clock ticks at the board's SYSCLK, 25 MHz (QEMU
/// `hw/arm/mps2.c`), once every 40 ns.
const INSTRUCTIONS_PER_TICK: u32 = 40;

/// SysTick's 24-bit reload value: a measurement must stay below 2²⁴ ticks (6.7·10⁸
/// instructions), far above any here.
const RELOAD: u32 = 0x00FF_FFFF;

/// Cosines per exponent: `cos θ` for `θ = (i + ½)·(π/2)/COSINES`, evenly spaced angles over the
/// lit hemisphere (0.0123 to 0.99992).
const COSINES: usize = 64;

/// Exponents `10^(k/2)`, `k = 0…8`: 1 to 10⁴, evenly spaced in `log α`.
const EXPONENTS: usize = 9;

/// Passes over all inputs per measurement: 8 × 64 × 9 = 4608 evaluations, so the tick's
/// resolution (40 instructions at each end) is below 0.02 instructions per evaluation.
const ROUNDS: u32 = 8;

/// Evaluations per measurement.
const EVALUATIONS: u32 = ROUNDS * (COSINES * EXPONENTS) as u32;

/// Passes when each `(c, α)` is timed on its own, for the spread over the inputs: the loop has
/// the same shape as over all inputs (the one `c` repeated [`COSINES`] times, one `α`), so its
/// overhead is the same, and 2 × 64 = 128 evaluations resolve ±0.7 instructions each.
const SPREAD_ROUNDS: u32 = 2;

/// Evaluations per measurement of one input.
const SPREAD_EVALUATIONS: u32 = SPREAD_ROUNDS * COSINES as u32;

/// SysTick's current value (it counts down).
#[inline(always)]
fn now() -> u32 {
    SYST::get_current()
}

/// Ticks from `start` to `end` of the down-counter, across at most one wrap.
#[inline(always)]
fn elapsed(start: u32, end: u32) -> u32 {
    start.wrapping_sub(end) & RELOAD
}

/// Ticks taken by exactly 4000 `nop`s (and the two reads of the counter).
#[inline(never)]
fn time_nops() -> u32 {
    let start = now();
    // SAFETY: `nop` has no effect on registers, memory or flags.
    unsafe {
        asm!(
            ".rept 4000",
            "nop",
            ".endr",
            options(nomem, nostack, preserves_flags)
        )
    };
    elapsed(start, now())
}

/// Ticks taken by a `subs`/`bne` loop of `n ≥ 1` iterations: exactly `2n` instructions (and the
/// reads of the counter).
#[inline(never)]
fn time_spin(n: u32) -> u32 {
    let start = now();
    // SAFETY: only the named register and the flags are changed; `n ≥ 1`, so the loop ends.
    unsafe {
        asm!(
            "2:",
            "subs {n}, #1",
            "bne 2b",
            n = inout(reg) n => _,
            options(nomem, nostack),
        );
    }
    elapsed(start, now())
}

/// The inputs every tier gets: cosines, `x = 1 − cos` for the near-mirror kernels, exponents,
/// and unit normals whose cosine with the halfway vector `z` is the cosine list.
struct Inputs {
    c: [f32; COSINES],
    x: [f32; COSINES],
    alpha: [Exponent<f32>; EXPONENTS],
    normals: [Vec3<f32>; COSINES],
}

impl Inputs {
    fn new() -> Self {
        let mut c = [0.0; COSINES];
        let mut x = [0.0; COSINES];
        let mut normals = [Vec3::Z; COSINES];
        for i in 0..COSINES {
            let theta = (i as f32 + 0.5) * core::f32::consts::FRAC_PI_2 / COSINES as f32;
            let half = (theta * 0.5).sin();
            c[i] = theta.cos();
            x[i] = 2.0 * half * half; // 1 − cos θ without cancellation
            normals[i] = Vec3::new(theta.sin(), 0.0, c[i]);
        }
        let alpha = core::array::from_fn(|k| {
            Exponent::new(Float::from_f64(10f64.powf(k as f64 / 2.0))).expect("valid exponent")
        });
        Self {
            c,
            x,
            alpha,
            normals,
        }
    }
}

/// Ticks for `rounds` passes of `f` over every exponent and argument (a cosine or `1 − cos`).
#[inline(never)]
fn time_pow<F: Fn(f32, Exponent<f32>) -> f32>(
    f: &F,
    args: &[f32],
    alpha: &[Exponent<f32>],
    rounds: u32,
) -> u32 {
    let start = now();
    for _ in 0..rounds {
        for &a in alpha {
            for &c in args {
                black_box(f(black_box(c), black_box(a)));
            }
        }
    }
    elapsed(start, now())
}

/// Ticks for [`ROUNDS`] passes of `f` over every material (with lobe parameters `L`) and
/// normal.
#[inline(never)]
fn time_pixels<L>(
    f: impl Fn(&Material<f32, L>, Vec3<f32>) -> Rgb<f32>,
    materials: &[Material<f32, L>],
    normals: &[Vec3<f32>],
) -> u32 {
    let start = now();
    for _ in 0..ROUNDS {
        for m in materials {
            for &n in normals {
                black_box(f(m, black_box(n)));
            }
        }
    }
    elapsed(start, now())
}

/// Instructions per evaluation: `ticks` net of the loop's `base` ticks, over [`EVALUATIONS`].
fn per_evaluation(ticks: u32, base: u32) -> f32 {
    per(ticks, base, EVALUATIONS)
}

/// Instructions per evaluation: `ticks` net of `base`, over `evaluations`.
fn per(ticks: u32, base: u32, evaluations: u32) -> f32 {
    (ticks as f32 - base as f32) * INSTRUCTIONS_PER_TICK as f32 / evaluations as f32
}

/// The least and the most instructions per evaluation over the inputs, each `(arg, α)` timed
/// on its own ([`SPREAD_ROUNDS`]), net of the same loop's `base` ticks.
fn spread<F: Fn(f32, Exponent<f32>) -> f32>(
    f: &F,
    args: &[f32],
    alpha: &[Exponent<f32>],
    base: u32,
) -> (f32, f32) {
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    for a in alpha.chunks(1) {
        for &c in args {
            let ticks = time_pow(f, &[c; COSINES], a, SPREAD_ROUNDS);
            let n = per(ticks, base, SPREAD_EVALUATIONS);
            lo = lo.min(n);
            hi = hi.max(n);
        }
    }
    (lo, hi)
}

/// A type name with each path shortened to its last segment (`NearMirror<Fast>`), and the
/// default parameter that `type_name` leaves out of a bare `NearMirror` written in.
struct Short(&'static str);

/// `NearMirror`'s default parameter: this compiles only while it is `Exact`.
fn _near_mirror_default_is_exact(p: NearMirror) -> NearMirror<Exact> {
    p
}

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut rest = self.0;
        while !rest.is_empty() {
            // A path runs up to the next `<`, `>`, `,` or space; keep what follows its last `::`.
            let end = rest.find(['<', '>', ',', ' ']).unwrap_or(rest.len());
            let (path, tail) = rest.split_at(end);
            let name = path.rsplit("::").next().unwrap_or(path);
            f.write_str(name)?;
            if name == "NearMirror" && !tail.starts_with('<') {
                f.write_str("<Exact>")?;
            }
            let delimiter = tail.chars().next().map_or(0, char::len_utf8);
            f.write_str(&tail[..delimiter])?;
            rest = &tail[delimiter..];
        }
        Ok(())
    }
}

/// Instructions per `c^α` for each registered tier, as table rows.
struct PowCost<'a> {
    inputs: &'a Inputs,
    /// The loop's ticks over all inputs, and over one input ([`spread`]).
    base: u32,
    base_one: u32,
    fast: f32,
}

impl PowCost<'_> {
    fn row<F: Fn(f32, Exponent<f32>) -> f32>(&self, name: Short, kernel: &str, f: F, args: &[f32]) {
        let alpha = &self.inputs.alpha;
        let n = per_evaluation(time_pow(&f, args, alpha, ROUNDS), self.base);
        let (lo, hi) = spread(&f, args, alpha, self.base_one);
        hprintln!(
            "| `{}` | {} | {:.1} | {:.0} | {:.0} | {:.2} |",
            name,
            kernel,
            n,
            lo,
            hi,
            n / self.fast
        );
    }
}

impl TierVisitor for PowCost<'_> {
    fn visit<P: Pow>(&mut self) {
        let name = Short(core::any::type_name::<P>());
        if P::NEAR_MIRROR {
            let kernel = "`pow_one_minus(1 − c, α)`";
            self.row(name, kernel, P::pow_one_minus::<f32>, &self.inputs.x);
        } else {
            self.row(name, "`pow(c, α)`", P::pow::<f32>, &self.inputs.c);
        }
    }
}

/// Instructions per pixel of `Shader<Clamped, S>` with one directional light.
struct PixelCost<'a> {
    inputs: &'a Inputs,
    materials: &'a [Material<f32>; EXPONENTS],
    light: Light<f32>,
    base: u32,
}

impl PixelCost<'_> {
    /// Instructions per pixel for specular choice `S`.
    fn measure<S: Specular>(&self) -> f32 {
        // l and v symmetric about z: the halfway vector is exactly z, so n·h is the cosine list
        // and n·l > 0 for every normal (every pixel lit).
        let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8));
        let inc = Shader::<Clamped, S>::prepare(l, v);
        let light = self.light;
        let materials = self.materials.map(|m| m.for_lobe::<S>());
        let ticks = time_pixels(
            |m, n| Shader::<Clamped, S>::shade(m, &light, &inc, n),
            &materials,
            &self.inputs.normals,
        );
        per_evaluation(ticks, self.base)
    }
}

/// The pixel table's rows: `BlinnPhong<P>` for each registered tier.
struct PixelRows<'a> {
    cost: PixelCost<'a>,
    fast: f32,
}

impl TierVisitor for PixelRows<'_> {
    fn visit<P: Pow>(&mut self) {
        let n = self.cost.measure::<BlinnPhong<P>>();
        hprintln!(
            "| `Shader<Clamped, BlinnPhong<{}>>` | {:.1} | {:.2} |",
            Short(core::any::type_name::<P>()),
            n,
            n / self.fast
        );
    }
}

/// The calibration's result: whether one tick is [`INSTRUCTIONS_PER_TICK`] instructions.
fn calibrate() -> bool {
    let mut ok = true;
    let mut check = |what: &str, ticks: u32, instructions: u32| {
        // The counter is read at two points of a 40-instruction tick: ±1 tick.
        let expected = instructions / INSTRUCTIONS_PER_TICK;
        let good = ticks.abs_diff(expected) <= 1;
        ok &= good;
        hprintln!(
            "calibration: {}: {} ticks × {} = {} instructions, expected {} ({})",
            what,
            ticks,
            INSTRUCTIONS_PER_TICK,
            ticks * INSTRUCTIONS_PER_TICK,
            instructions,
            if good { "ok" } else { "MISMATCH" }
        );
    };
    check("4000 nop", time_nops(), 4000);
    let (n1, n2) = (100_000, 1_000_000);
    let (t1, t2) = (time_spin(n1), time_spin(n2));
    check("subs/bne loop of 10^5 iterations", t1, 2 * n1);
    check("subs/bne loop of 10^6 iterations", t2, 2 * n2);
    // The slope, free of the fixed cost of the calls and the counter reads.
    check("difference of the two loops", t2 - t1, 2 * (n2 - n1));
    ok
}

#[entry]
fn main() -> ! {
    let mut cp = cortex_m::Peripherals::take().expect("peripherals taken once");
    cp.SYST.disable_interrupt();
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();

    hprintln!("phong tier cost on Cortex-M4F (QEMU mps2-an386, -icount shift=0, SysTick)");
    if !calibrate() {
        hprintln!(
            "FAIL: a SysTick tick is not {} instructions; run QEMU with -icount shift=0",
            INSTRUCTIONS_PER_TICK
        );
        debug::exit(debug::EXIT_FAILURE);
    }

    let inputs = Inputs::new();
    hprintln!(
        "inputs: {} cosines cos((i + 1/2)·π/{}) in [{:.4}, {:.5}] × {} exponents 10^(k/2) in \
         [1, 10^4], {} rounds: {} evaluations per row (f32)",
        COSINES,
        2 * COSINES,
        inputs.c[COSINES - 1],
        inputs.c[0],
        EXPONENTS,
        ROUNDS,
        EVALUATIONS
    );

    // The loop with a kernel that returns its argument: loads, black_box and loop control.
    let identity = |c, _| c;
    let (c, alpha) = (&inputs.c, &inputs.alpha);
    let base = time_pow(&identity, c, alpha, ROUNDS);
    let base_one = time_pow(&identity, &[c[0]; COSINES], &alpha[..1], SPREAD_ROUNDS);
    let fast = per_evaluation(time_pow(&Fast::pow::<f32>, c, alpha, ROUNDS), base);
    hprintln!(
        "\nInstructions per evaluation of c^α, net of the loop ({:.1} per evaluation); min and \
         max over the {} inputs, each timed on its own ({} evaluations, ±1):\n",
        base as f32 * INSTRUCTIONS_PER_TICK as f32 / EVALUATIONS as f32,
        COSINES * EXPONENTS,
        SPREAD_EVALUATIONS
    );
    hprintln!("| tier | kernel | instructions | min | max | × `Fast` |");
    hprintln!("|---|---|---:|---:|---:|---:|");
    for_each_tier(&mut PowCost {
        inputs: &inputs,
        base,
        base_one,
        fast,
    });

    // The crate's one square root (libm's `sqrtf`: its generic integer routine on this target,
    // not VSQRT.F32), which every normalisation calls, over the same cosines.
    let sqrt = |c: f32, _| Float::sqrt(c);
    let n = per_evaluation(time_pow(&sqrt, c, alpha, ROUNDS), base);
    let (lo, hi) = spread(&sqrt, c, alpha, base_one);
    hprintln!(
        "\nsquare root (`Float::sqrt`, libm's `sqrtf`): {:.1} instructions per call (min {:.0}, \
         max {:.0}), {:.2} × `Fast`'s `c^α`",
        n,
        lo,
        hi,
        n / fast
    );

    let materials = inputs.alpha.map(|a| {
        Material::new([0.1; 3], [0.6, 0.2, 0.2], [0.3; 3], a.get()).expect("valid material")
    });
    let light = Light::new([0.2; 3], [1.0; 3], [1.0; 3]).expect("valid light");
    let base = time_pixels(|_, n| Rgb::new(n.x, n.y, n.z), &materials, &inputs.normals);
    hprintln!(
        "\nInstructions per pixel, one directional light, α = 10^(k/2) (net of the loop, {:.1} \
         per pixel):\n",
        base as f32 * INSTRUCTIONS_PER_TICK as f32 / EVALUATIONS as f32
    );
    hprintln!("| shader | instructions | × `Fast` |");
    hprintln!("|---|---:|---:|");
    let cost = PixelCost {
        inputs: &inputs,
        materials: &materials,
        light,
        base,
    };
    let fast = cost.measure::<BlinnPhong<Fast>>();
    let none = cost.measure::<NoSpecular>();
    hprintln!(
        "| `Shader<Clamped, NoSpecular>` | {:.1} | {:.2} |",
        none,
        none / fast
    );
    for_each_tier(&mut PixelRows { cost, fast });

    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}
