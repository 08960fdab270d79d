//! Test firmware for a Cortex-M4F (`thumbv7em-none-eabihf`): runs `phong`'s reference cases and
//! invariant checks on the target, in `f32` (hardware FPU) and `f64` (software float), prints a
//! summary over semihosting and exits with a non-zero status if anything failed. A panic also
//! ends the run with a failure (`panic-semihosting`'s `exit` feature).
//!
//! Run under QEMU (the runner is set in `.cargo/config.toml`):
//!
//! ```sh
//! cd embedded && cargo run --release
//! ```
#![no_std]
#![no_main]

mod checks;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;

#[entry]
fn main() -> ! {
    // The FPU must be on (CPACR CP10/CP11 full access, set by cortex-m-rt's reset handler for
    // eabihf), or the f32 checks below would not be running on it.
    // SAFETY: CPACR (0xE000_ED88) is an always-mapped System Control Block register; reading it
    // has no side effects.
    let cpacr = unsafe { core::ptr::read_volatile(0xE000_ED88 as *const u32) };
    let fpu_on = (cpacr >> 20) & 0xF == 0xF;
    hprintln!("phong firmware on Cortex-M4F: FPU enabled = {}", fpu_on);

    let mut kit = checks::Kit::default();
    if !fpu_on {
        kit.fail("FPU enabled", format_args!("CPACR = {cpacr:#010x}"));
    }
    checks::run::<f32>(&mut kit, "f32");
    checks::run::<f64>(&mut kit, "f64");

    hprintln!("{} passed, {} failed", kit.passed, kit.failed);
    if kit.failed == 0 {
        debug::exit(debug::EXIT_SUCCESS);
    } else {
        debug::exit(debug::EXIT_FAILURE);
    }
    loop {
        cortex_m::asm::wfi();
    }
}
