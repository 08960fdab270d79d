//! The full Phong model at the exact tier (libm's `powf`), one directional light.
#![no_std]
#![no_main]

use phong::{Clamped, Exact, Phong};
use phong_size as _;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, Phong<Exact>>();
    }
}
